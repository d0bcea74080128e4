// The recursive MIS quantities of Georgiev et al. 2012, "Implementing Vertex Connection and
// Merging" (tech. report, §4 and its appendix): every subpath vertex carries
//   dVCM = 1 / p_fwd(x_i)                              (p_fwd: its own subpath's density)
//   dVC  = sum over the connection techniques that sample more of the path from the *other*
//          side, of their density ratio to this vertex's technique, divided so that the
//          connection can multiply in the densities it alone knows
//   dVM  = the same sum for the merging techniques (zero unless merging is on)
// all raised to the heuristic's exponent. The walk updates them in three places: at the start,
// at each hit (the solid-angle -> area conversion of the incoming direction), and after each
// scattering (the new direction's forward density and the reverse density towards the previous
// vertex). docs/bdpt.md derives them with this code's density conventions (path_vertex.h).
#pragma once

#include "path/path_vertex.h"

namespace pathlab {

// The MIS settings of a bidirectional estimator: the heuristic and, for vertex merging, the two
// factors of Georgiev et al. 2012 (tech. report §4, eqs. 38-40) relating a merging technique's
// density to a connection's: eta_VCM = n_VM pi r^2 / n_VC (n_VM light paths merged with each
// camera path, n_VC = 1 connected), vm = misPow(eta_VCM) and vc = misPow(1 / eta_VCM). With
// merging off vm = 0 (no merging technique exists), with connections off vc = 0; BDPT has both
// zero and the recursion below reduces to its connection-only form. Implicitly made from a
// heuristic, so connection-only callers just pass the heuristic.
struct MisSettings {
  MisHeuristic h = MisHeuristic::Power;
  float vm = 0, vc = 0;
  MisSettings(MisHeuristic heuristic = MisHeuristic::Power, float vmFactor = 0, float vcFactor = 0)
      : h(heuristic), vm(vmFactor), vc(vcFactor) {}
  // Settings for vertex connection and merging with kernel radius r and nLightPaths light paths
  // merged per camera path; `connections` / `merging` switch either family off.
  static MisSettings vcm(MisHeuristic heuristic, float radius, double nLightPaths,
                         bool connections, bool merging) {
    double eta = double(Pi) * double(radius) * double(radius) * nLightPaths;
    return {heuristic, merging ? misPow(heuristic, float(eta)) : 0.f,
            connections ? misPow(heuristic, float(1 / eta)) : 0.f};
  }
};

struct MisQuantities {
  float dVCM = 0, dVC = 0, dVM = 0;
};

// Start of a subpath whose first vertex was sampled with density `startPdf` (lights:
// emission = emitPos * emitDir; camera: the lens and direction densities), `cosStart` the cosine
// of the first direction at that vertex (1 off surfaces), `canBeHit`: whether the other side can
// reach the start vertex (area and infinite lights, a lens with area). The light's "direct"
// density (next-event estimation) is multiplied in at the first hit by misAtHit. dVM starts as
// dVC times vc: no merging technique exists at an end point, and the techniques dVC stands for
// (the other side reaching the end point) relate to a merge at the first hit by 1 / eta.
inline MisQuantities misAtStart(const MisSettings& m, float directPdf, float startPdf,
                                float cosStart, bool canBeHit) {
  MisQuantities q;
  q.dVCM = misPow(m.h, directPdf / startPdf);
  q.dVC = canBeHit ? misPow(m.h, cosStart / startPdf) : 0.f;
  q.dVM = q.dVC * m.vc;
  return q;
}

// Arrival at a vertex: `directPdf` multiplies dVCM (the first hit of a light subpath: the
// density of x_0 by next-event estimation from here; 1 otherwise), d2 is the squared distance
// (1 after a light at infinity), cosIn the cosine at the new vertex.
inline MisQuantities misAtHit(const MisSettings& m, const MisQuantities& pending, float directPdf,
                              float d2, float cosIn) {
  float c = misPow(m.h, cosIn);
  return {pending.dVCM * misPow(m.h, directPdf * d2) / c, pending.dVC / c, pending.dVM / c};
}

// After vertex v (with v.dVCM, v.dVC, v.dVM) scattered into a direction with solid-angle
// densities pdfFwd (forward) and pdfRev (back towards the previous vertex) and cosine cosOut. A
// Dirac lobe makes connections and merges at v impossible (dVCM = 0, no vm/vc terms) and its
// forward and reverse densities cancel. Georgiev et al. 2012, tech. report eqs. 34-36.
inline MisQuantities misAfterScatter(const MisSettings& m, const PathVertex& v, bool specular,
                                     float cosOut, float pdfFwd, float pdfRev) {
  const MisHeuristic h = m.h;
  if (specular) {
    float c = misPow(h, cosOut);
    return {0.f, v.dVC * c, v.dVM * c};
  }
  float g = misPow(h, cosOut / pdfFwd), rev = misPow(h, pdfRev);
  return {misPow(h, 1 / pdfFwd), g * (v.dVC * rev + v.dVCM + m.vm),
          g * (v.dVM * rev + v.dVCM * m.vc + 1)};
}

}  // namespace pathlab
