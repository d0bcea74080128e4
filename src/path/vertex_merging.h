// Vertex merging (Georgiev, Křivánek, Davidovič, Slusallek 2012, "Light transport simulation with
// vertex connection and merging", §4; Hachisuka et al. 2012 call it unified path sampling): a
// camera-subpath vertex z and a stored light-subpath vertex y closer than the radius r are used as
// if they were one vertex, the density-estimation kernel taking the place of a connection edge.
// With a constant kernel 1 / (pi r^2) over the disk of radius r and n_VM light paths merged,
//   C_merge = beta_z * f_z(z.wPrev, y.wPrev) |y.wPrev . ns| / |y.wPrev . ng| * beta_y / (n_VM pi r^2)
// (the shading-normal factor as in the rest of the path-space core, docs/bdpt.md "Adjoint
// transport"; beta_y is the light subpath's throughput on arrival, i.e. photon power per unit
// area, so no cosine at y). The estimate is biased by the kernel's blur, O(r^2); the radius
// shrinks with the iterations (progressive, eq. 20 of the paper), so the bias vanishes.
//
// The merge's MIS weight (tech. report eqs. 38-39) uses z's BSDF for both sides' densities: the
// two points are treated as the same vertex, as in SmallVCM (so the stored record needs no BSDF).
#pragma once

#include <cstdint>

#include "path/mis_recursion.h"
#include "path/path_vertex.h"

namespace pathlab {

// A light-subpath vertex kept for merging: what a merge reads of y, 48 bytes.
struct StoredLightVertex {
  Point3f p;
  RGB beta;            // throughput on arrival (before y scatters)
  Vec3f wPrev;         // unit direction towards the previous vertex of its subpath
  float dVCM = 0, dVM = 0;
  uint32_t vertices = 0;  // s: light-subpath vertices up to and including y (y = y_{s-1}, s >= 2)
};
static_assert(sizeof(StoredLightVertex) <= 64, "keep the light-vertex store compact");

// Only non-Dirac surface vertices after the light itself can be merged.
inline bool mergeable(const PathVertex& v) { return v.type == VertexType::Surface && !v.delta; }

inline StoredLightVertex storeLightVertex(const PathVertex& y, int s) {
  return {y.p, y.beta, y.wPrev, y.dVCM, y.dVM, uint32_t(s)};
}

struct MergeResult {
  RGB L;             // unweighted contribution (already divided by n_VM pi r^2)
  float weight = 0;  // MIS weight (1 when `unweighted`)
};

// Merges camera vertex z (mergeable) with light vertex y. `normalization` = 1 / (n_VM pi r^2).
// With `unweighted` (progressive photon mapping: merging alone, at the first non-specular camera
// vertex) the weight is 1; otherwise the weight of tech. report eq. 38 with `mis`'s factors
// (vm, vc: connections switched off give vc = 0, so only merges compete).
MergeResult mergeVertices(const MisSettings& mis, const PathVertex& z, const StoredLightVertex& y,
                          float normalization, bool unweighted);

// The MIS weight alone (for the tests): z's and y's MIS quantities, y's incoming direction.
float vertexMergeWeight(const MisSettings& mis, const PathVertex& z, const Vec3f& yWPrev,
                        float yDVCM, float yDVM);

}  // namespace pathlab
