// The techniques (s, t) of bidirectional path tracing (Veach thesis §10.2): each joins a light
// subpath y_0 .. y_{s-1} and a camera subpath z_0 .. z_{t-1} into one path of s + t - 1 segments
// and returns its unweighted contribution and its MIS weight. The weights come from the
// recursive quantities stored in the vertices (Georgiev et al. 2012), so each costs O(1); the
// brute-force reference in mis_reference.h checks them in the tests.
//
//   s = 0       the camera subpath reached an emitter (connectEmitter)
//   s = 1, t>1  next-event estimation: a new light point sampled from z_{t-1} (connectLight)
//   s>1, t>1    an edge between two existing vertices (connectVertices)
//   t = 1       light tracing: a new lens point sampled from y_{s-1} (connectCamera)
//   t = 0       the light subpath crossed the thin lens (lensCrossingContribution)
//
// Contributions with t <= 1 land at their own raster position (`splat`).
#pragma once

#include "path/camera_endpoint.h"
#include "path/mis_recursion.h"
#include "path/path_vertex.h"
#include "path/random_walk.h"
#include "render/render_control.h"
#include "render/scene.h"

namespace pathlab {

struct TechniqueContribution {
  RGB L;                 // unweighted contribution (zero: nothing to add)
  RGB Lw;                // MIS-weighted contribution
  float misWeight = 0;   // Lw = misWeight * L (for s = 0 with several infinite lights: the last)
  bool splat = false;    // t <= 1: add at pRaster through the film's filter
  Point2f pRaster;
};

struct ConnectionContext {
  const Scene& scene;
  const CameraEndpoint& camera;
  MisSettings mis;  // with merging on (mis.vm > 0) the weights count the merging techniques too
};

// s = 0. camera[t-1] is a surface vertex with an area light, or an escaped vertex at infinity
// (then all of the scene's infinite lights contribute). t >= 2.
TechniqueContribution connectEmitter(const ConnectionContext& c, const PathVertex* camera, int t);

// s = 1, t >= 2. `sampled` receives the light vertex (for tests and visualisation).
TechniqueContribution connectLight(const ConnectionContext& c, const PathVertex* camera, int t,
                                   PathCounters& counters, PathVertex* sampled = nullptr);

// t = 1, s >= 1. `sampled` receives the lens vertex.
TechniqueContribution connectCamera(const ConnectionContext& c, const PathVertex* light, int s,
                                    PathCounters& counters, PathVertex* sampled = nullptr);

// s >= 2, t >= 2.
TechniqueContribution connectVertices(const ConnectionContext& c, const PathVertex* light, int s,
                                      const PathVertex* camera, int t, PathCounters& counters);

// t = 0 (thin lens only).
TechniqueContribution lensCrossingContribution(const ConnectionContext& c,
                                               const LensCrossing& crossing);

// The lens vertex of a crossing, with the crossing's MIS quantities (for tests).
PathVertex lensVertex(const CameraEndpoint& camera, const LensCrossing& crossing);

// The MIS weights alone, from the subpaths' stored quantities (the connect functions above use
// them; the tests call them on the subpaths of every split of one path to check that the weights
// add up to 1).
// s = 0: camera[t-1] on an emitter of `light` (or at infinity, `light` one infinite light).
float emitterHitWeight(const ConnectionContext& c, const PathVertex* camera, int t,
                       const Light& light);
// s = 1, t >= 2: x0 the light vertex sampled from camera[t-1].
// directPdfW: Light::sampleLi's density if known (else evaluated).
float lightSampleWeight(const ConnectionContext& c, const PathVertex* camera, int t,
                        const PathVertex& x0, float directPdfW = -1);
// t = 1: z0 the lens vertex sampled from light[s-1].
// cameraPdfDir: the camera's direction density towards light[s-1] if known (else evaluated).
float cameraSampleWeight(const ConnectionContext& c, const PathVertex* light, int s,
                         const PathVertex& z0, float cameraPdfDir = -1);
// s >= 2, t >= 2.
float vertexConnectionWeight(const ConnectionContext& c, const PathVertex* light, int s,
                             const PathVertex* camera, int t);
// t = 0: `lens` is the light subpath's last vertex on the lens (wPrev towards the light side,
// dVCM/dVC converted to the lens point).
float lensHitWeight(const ConnectionContext& c, const PathVertex& lens);

}  // namespace pathlab
