// SPPM's photon pass (Hachisuka and Jensen 2009, §3 "photon tracing pass"; pbrt book 3rd ed.
// §16.2.4): photons leave the lights along the shared light random walk (path/random_walk.h,
// TransportMode::Importance, so their throughput is the adjoint of the camera path's, with
// Veach's shading-normal correction) and, at every surface they hit after the first, add their
// flux to each visible point whose search radius contains the hit. The first hit is skipped:
// next-event estimation in the camera pass already accounts for direct lighting.
//
// Determinism (docs/sppm.md): photon j of iteration i takes its random numbers from a pure
// function of (i, j, seed) (PhotonSequence), and the per-pixel flux is summed with integer
// arithmetic (film/exact_sum.h), which is associative: the sums do not depend on which thread
// traced which photon or in what order.
#pragma once

#include <cstdint>
#include <vector>

#include "film/exact_sum.h"
#include "integrators/sppm_camera_pass.h"
#include "integrators/sppm_grid.h"
#include "render/progress.h"
#include "render/render_control.h"
#include "render/scene.h"
#include "sampling/radical_inverse.h"

namespace pathlab {

// The random numbers of photon paths. The five that start a photon (light choice, point on the
// light, emitted direction) are point `photon` (the global index i * photons + j) of a Halton
// sequence with random digit permutations keyed by the seed, as pbrt-v4's SPPM draws its
// photons: one low-discrepancy sequence across all photons of all iterations, so the photons of
// an iteration are stratified over the lights and their emission. The bounces' numbers are
// hashed independent values of (photon, dimension, seed): pbrt-v4 continues the Halton sequence
// there, in prime bases 13, 17, ..., which on the Cornell box (docs/sppm.md) gave no measurable
// difference in noise but cost 27% of the render time (a radical inverse is a loop of 64-bit
// divisions, one per digit).
class PhotonSequence {
 public:
  static constexpr int HaltonDimensions = 5;  // the photon's start

  explicit PhotonSequence(uint64_t seed);
  float get(uint64_t photon, int dim) const;

 private:
  uint64_t seed_;
  std::vector<DigitPermutation> permutations_;
};

// Flux Phi and photon count M per pixel for one photon pass, safe to add to from any thread in
// any order (exact sums). Flux is stored in units of `unit` (the scenes's total emitted power:
// every photon carries about that much), so the fixed-point sums have the same relative
// precision whatever the scene's radiometric scale.
class PhotonFlux {
 public:
  void reset(size_t pixels, double unit);
  // Adds one photon's flux at a pixel's visible point and counts the photon. Returns false
  // (adding nothing) if the flux is too large for the exact sum.
  bool add(uint32_t pixel, const RGB& phi);
  // The pass's totals for a pixel.
  void totals(uint32_t pixel, double phi[3], uint64_t* m) const;

 private:
  struct Cell {
    ExactSum phi[3];
    uint64_t m = 0;
  };
  std::vector<Cell> cells_;
  double unit_ = 1, invUnit_ = 1;
};

struct PhotonPassSettings {
  int maxDepth = 5;
  int iteration = 0;
  uint64_t photons = 0;  // photons traced this pass (indices i * photons .. i * photons + photons - 1)
};

struct PhotonPassResult {
  bool completed = false;  // false if control.stop cut the pass short
  uint64_t deposits = 0;   // photon contributions added to visible points
  uint64_t refused = 0;    // contributions too large for the exact sums (dropped)
};

// Traces the pass's photons in parallel (fixed blocks of photons; the thread count only changes
// who traces a block). `visiblePoints` is indexed by the grid entries' ids. Rays and dropped bad
// contributions (NaN/Inf, negative: counted as nanSamples / negativeSamples) go to `counters`.
PhotonPassResult tracePhotons(const Scene& scene, const PhotonSequence& sequence,
                              const PhotonPassSettings& settings, const VisiblePointGrid& grid,
                              const std::vector<VisiblePoint>& visiblePoints, PhotonFlux& flux,
                              RenderControl& control, ProgressReporter& progress,
                              PathCounters& counters);

}  // namespace pathlab
