// The pictures of `pathlab compare` that are computed from images rather than rendered: a
// false-colour map of the per-pixel relative error, crops enlarged without smoothing (so noise
// stays visible pixel by pixel), and the choice of crops where the integrators err most.
#pragma once

#include <array>
#include <vector>

#include "film/image.h"

namespace pathlab {

// A pixel rectangle [x0, x1) x [y0, y1).
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  int width() const { return x1 - x0; }
  int height() const { return y1 - y0; }
};

// Per-pixel relative error sqrt(mean over channels of (t - r)^2 / (r^2 + RelMseEpsilon)): the
// square root of the quantity relMSE averages (film/image_metrics.h), so the map shows where the
// relMSE comes from. Non-finite pixels get 0. Images must have the same size.
std::vector<float> relativeErrorPerPixel(const Image& test, const Image& ref);

// The error-map colour scale, shared by every integrator so their maps can be compared: log10 of
// the relative error from ErrorMapMin (darkest stop) to ErrorMapMax (brightest), through the
// sRGB colours of errorMapStops() (a perceptually ordered dark-blue..yellow ramp).
inline constexpr double ErrorMapMin = 1e-3, ErrorMapMax = 1;
const std::vector<std::array<float, 3>>& errorMapStops();  // sRGB in [0, 1]

// The false-colour map of `error` (width x height values), as a linear image whose PNG shows the
// stops' sRGB colours.
Image errorMapImage(const std::vector<float>& error, int width, int height);

// `image` restricted to `rect` (clipped to the image) and enlarged `factor` times, each pixel a
// factor x factor block (nearest neighbour).
Image cropEnlarged(const Image& image, const PixelRect& rect, int factor);

// Up to `count` non-overlapping square regions of side max(16, min(w, h) / 8) (smaller only when
// the image is) with the largest summed `error` (width x height values), largest first. Regions
// are searched on a grid of a quarter side.
std::vector<PixelRect> largestErrorRegions(const std::vector<float>& error, int width, int height,
                                           int count);

}  // namespace pathlab
