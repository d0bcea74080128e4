#include "path/vertex_merging.h"

namespace pathlab {

float vertexMergeWeight(const MisSettings& mis, const PathVertex& z, const Vec3f& yWPrev,
                        float yDVCM, float yDVM) {
  const MisHeuristic h = mis.h;
  // Densities of the merged vertex's two edges under z's BSDF: the camera subpath continuing
  // towards y's predecessor (techniques with fewer light vertices), and the light subpath
  // continuing towards z's predecessor (more light vertices).
  float pdfCameraDir = z.bsdf.pdf(z.wPrev, yWPrev, TransportMode::Radiance);
  float pdfLightDir = z.bsdf.pdf(yWPrev, z.wPrev, TransportMode::Importance);
  // Relative to this merge: the connections ending at y's or z's side (dVCM * vc) and the merges
  // at other vertices (dVM times the density that only this edge knows).
  float wLight = yDVCM * mis.vc + yDVM * misPow(h, pdfCameraDir);
  float wCamera = z.dVCM * mis.vc + z.dVM * misPow(h, pdfLightDir);
  return 1 / (1 + wLight + wCamera);
}

MergeResult mergeVertices(const MisSettings& mis, const PathVertex& z, const StoredLightVertex& y,
                          float normalization, bool unweighted) {
  MergeResult r;
  float cosG = absDot(y.wPrev, z.ng);
  if (!(cosG > 0)) return r;
  RGB f = z.bsdf.f(z.wPrev, y.wPrev, TransportMode::Radiance);
  if (f.isBlack()) return r;
  r.L = z.beta * f * y.beta * (absDot(y.wPrev, z.ns) / cosG * normalization);
  r.weight = unweighted ? 1.f : vertexMergeWeight(mis, z, y.wPrev, y.dVCM, y.dVM);
  return r;
}

}  // namespace pathlab
