// A vertex of a light-transport path, shared by every bidirectional method (light tracing, BDPT;
// VCM and Metropolis later). Veach thesis ch. 10 describes paths x_0 ... x_k from a light (x_0)
// to the camera (x_k); a technique (s, t) joins a light subpath of s vertices to a camera subpath
// of t vertices. pbrt-v4 §16.3 (Vertex) was the model for which data a vertex needs.
//
// Conventions:
//  - Densities are per unit area at the vertex (area measure), except for vertices at infinity
//    (infinite and distant lights), whose "position" is a direction and whose density is per unit
//    solid angle. Delta distributions (point lights, distant lights, pinhole, specular lobes) are
//    represented by their discrete probability: every technique that can sample such a vertex
//    shares the same Dirac factor, so it cancels in MIS ratios.
//  - beta is the subpath throughput *before* this vertex scatters: the measurement contribution
//    of the subpath up to and including this vertex's position divided by its density. For a
//    camera subpath it carries radiance-transport factors, for a light subpath emitted radiance
//    and importance-transport factors (with Veach's shading-normal correction, §5.3).
//  - dVCM, dVC and dVM are the recursive MIS quantities of Georgiev et al. 2012 ("Implementing
//    Vertex Connection and Merging", tech. report, §4; dVM is zero without merging), already
//    raised to the heuristic's exponent; see docs/bdpt.md and docs/vcm.md for their definition
//    in this code.
#pragma once

#include <cstdint>

#include "core/rgb.h"
#include "core/vecmath.h"
#include "geometry/interaction.h"
#include "materials/bxdf.h"

namespace pathlab {

class Light;

// How bidirectional techniques are combined (Veach thesis §9.2). `None` gives every technique
// that can sample a path the same weight (1 / their number): unbiased, but without MIS's
// variance reduction.
enum class MisHeuristic { Balance, Power, None };

// p -> p^beta of the heuristic (beta = 1 balance, 2 power, 0 none; 0 stays 0 for every choice,
// so impossible techniques drop out).
inline float misPow(MisHeuristic h, float p) {
  switch (h) {
    case MisHeuristic::Balance: return p;
    case MisHeuristic::Power: return p * p;
    case MisHeuristic::None: return p > 0 ? 1.f : 0.f;
  }
  return p;
}

enum class VertexType : uint8_t { Camera, Light, Surface };

struct PathVertex {
  VertexType type = VertexType::Surface;
  // Surface: the BSDF has only Dirac lobes (cannot be connected to). Light: a delta light (point,
  // spot, distant). Camera: a pinhole (no lens area).
  bool delta = false;
  // Light vertices of infinite and distant lights: `wInf` holds the direction from the scene
  // towards the light, `p` a point far outside the scene.
  bool atInfinity = false;
  Point3f p;
  Normal3f ng;  // geometric normal (lights: emitting side; camera: viewing direction)
  Normal3f ns;  // shading normal (equal to ng off surfaces)
  Point2f uv;
  Vec3f wPrev;  // unit direction towards the previous vertex of its own subpath (zero at the start)
  Vec3f wInf;   // see atInfinity
  RGB beta;
  float pdfFwd = 0;  // density of this vertex when sampled by its own subpath
  float pdfRev = 0;  // density when sampled from the other side (set once the next vertex exists)
  float dVCM = 0, dVC = 0, dVM = 0;
  const Light* light = nullptr;  // Light vertex: its light. Surface vertex: area light hit, if any.
  BSDF bsdf;                     // Surface vertices only
  // Random numbers reserved for this vertex's connection (docs/bdpt.md "sample layout"): camera
  // vertices: light choice + point for the s = 1 connection; light vertices: lens point (t = 1).
  float uConnect[3] = {0, 0, 0};

  bool onSurface() const { return type == VertexType::Surface; }
  // A vertex a connection edge may end at: not a Dirac BSDF. Lights and cameras are handled by
  // their own connection strategies.
  bool connectible() const { return type != VertexType::Surface || !delta; }
  LightSampleContext lightContext() const { return {p, ng, ns}; }
};

// True if a BSDF has only Dirac lobes. A BSDF without any lobe (black diffuse) is not delta:
// connections to it carry zero contribution, and MIS weights of zero-contribution paths do not
// matter.
inline bool isDeltaBsdf(const BSDF& bsdf) {
  return (bsdf.flags() & BxDFSpecular) && !bsdf.bxdf()->hasNonSpecular();
}

}  // namespace pathlab
