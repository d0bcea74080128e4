// The per-pixel statistics of stochastic progressive photon mapping that carry over from one
// iteration to the next (Hachisuka and Jensen 2009, "Stochastic Progressive Photon Mapping", §4;
// pbrt book 3rd ed. §16.2, SPPMPixel), the progressive update, the pixel estimate, and the bytes
// a checkpoint stores (render/checkpoint.h). Everything the next iteration depends on is here, so
// saving this and the iteration index is enough to resume bit for bit.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/rgb.h"

namespace pathlab {

struct SppmPixelStats {
  // Camera samples are weighted by their filter weight w (pbrt-v4 §8.8.1, as the film does for
  // every camera sample), so the pixel is  sum w_i L_i / sum w_i  over iterations i. For box and
  // triangle filters w is a constant and this is the plain mean over iterations.
  double ld[3] = {0, 0, 0};   // sum w_i Ld_i: emission and direct lighting along the camera path
  double weight = 0;          // sum w_i over the camera samples kept (dropped bad samples excluded)
  double tau[3] = {0, 0, 0};  // sum of w_i Phi_i, rescaled to the current radius (tau, §4)
  double n = 0;               // N: photons accumulated so far, after the 2/3 reduction
  double radius = 0;          // R: current search radius (world units)
};

// The SPPM radius and flux update after an iteration that found `m` photons within the radius
// with total (filter-weighted) flux `phi` (Hachisuka and Jensen 2009, §4; pbrt book 3rd ed.
// §16.2.1): with gamma = 2/3 of the new photons kept,
//   N' = N + gamma M,   R' = R sqrt(N' / (N + M)),   tau' = (tau + Phi) R'^2 / R^2.
// Nothing changes when m = 0 (then phi is zero too).
void sppmUpdate(SppmPixelStats& s, uint64_t m, const double phi[3]);

// The pixel's radiance after the iterations in s, each of which traced `photonsPerIteration`
// photons:  L = Ld / W + tau / (W Np pi R^2)  (pbrt's  Ld / i + tau / (i Np pi R^2)  with the
// filter weights of the camera samples; zero before any sample).
RGB sppmEstimate(const SppmPixelStats& s, double photonsPerIteration);

// Everything SPPM keeps between iterations: the per-pixel statistics, the iteration index and
// the running totals reported by --stats.
struct SppmState {
  int iterations = 0;          // complete iterations
  uint64_t photonsTraced = 0;  // photons of the complete iterations
  double gridSeconds = 0;      // time spent building visible-point grids
  std::vector<SppmPixelStats> pixels;

  void reset(size_t pixelCount, double initialRadius);
  // Raw bytes (native byte order, as the rest of the checkpoint). fromBytes throws InputError if
  // the bytes are not SPPM state for `pixelCount` pixels.
  std::string toBytes() const;
  void fromBytes(const std::string& bytes, size_t pixelCount);
  double meanRadius() const;
};

}  // namespace pathlab
