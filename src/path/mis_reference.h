// Brute-force MIS weights for bidirectional path tracing, the reference the recursive weights of
// connection.h are tested against. For a complete path x_0 (light) ... x_k (camera) it evaluates
// the density p_s of every technique s = 0 .. k+1 from scratch, as the product of each vertex's
// density under that technique (Veach thesis eq. 10.9), in double precision, and returns
// p_s^beta / sum_j p_j^beta. Slow (O(k^2) BSDF evaluations) and independent of the subpaths'
// stored quantities: only positions, normals, BSDFs, the light and the camera are read.
//
// The technique set and conventions are the same as BDPT's (docs/bdpt.md): Dirac factors
// count as 1 (a specular vertex's next vertex keeps its cos / d^2 area conversion); a technique is impossible if its connection edge ends at a Dirac BSDF, s = 0 needs
// a light the camera can hit (area or infinite), t = 0 a thin lens, and paths of length 1
// whose light is at infinity are sampled by s = 0 only. Russian roulette is not part of the
// densities.
#pragma once

#include "path/camera_endpoint.h"
#include "path/path_vertex.h"
#include "render/scene.h"

namespace pathlab {

// x[0] is the light vertex (a Light vertex, or a Surface/atInfinity vertex with `light` set), x[k]
// the camera vertex. pdfs receives k + 2 densities (0 for impossible techniques).
void referenceTechniquePdfs(const Scene& scene, const CameraEndpoint& camera, const PathVertex* x,
                            int k, double* pdfs);

// With vertex merging (Georgiev et al. 2012): also the densities of the merging techniques at
// every vertex x_i (mergePdfs, k + 1 entries; non-zero only for interior surface vertices with a
// non-Dirac BSDF), eta = n_VM pi r^2 (tech. report eq. 19); `connections` false zeroes every
// connection technique (bidirectional photon mapping). The density of x_i's merge is
// eta * prod_{j<=i} p_L(x_j) * prod_{j>=i} p_C(x_j).
void referenceVcmTechniquePdfs(const Scene& scene, const CameraEndpoint& camera,
                               const PathVertex* x, int k, double eta, bool connections,
                               double* pdfs, double* mergePdfs);
// The weight of connection technique `index` (= s) or, with `merge`, of the merge at x_index.
double referenceVcmWeight(const Scene& scene, const CameraEndpoint& camera, const PathVertex* x,
                          int k, double eta, bool connections, bool merge, int index,
                          MisHeuristic heuristic);

double referenceMisWeight(const Scene& scene, const CameraEndpoint& camera, const PathVertex* x,
                          int k, int s, MisHeuristic heuristic);

}  // namespace pathlab
