// Comparing a rendered image with a reference: the numbers `pathlab diff` prints and the
// convergence tests check. Conventions:
//  - rmse: sqrt(mean over pixels and channels of (t - r)^2).
//  - relMse: mean of (t - r)^2 / (r^2 + RelMseEpsilon), RelMseEpsilon = 1e-2 — the "relative
//    MSE" of pbrt-v4's imgtool and of the rendering literature (e.g. Rousselle et al. 2011), where
//    the epsilon keeps near-black reference pixels from dominating.
//  - rmseClamped, topErrorShare: see below; they tell fireflies from noise.
//  - meanRatio: per channel mean(test) / mean(ref): a biased estimator shows up here first.
//  - blockMeanRelDiff: both images averaged over blockSize^2 blocks (edge blocks use the pixels
//    they have), then the mean over blocks and channels of |t_b - r_b| / r_b. Block means cancel
//    most per-pixel noise, so this measures local bias; blocks with r_b below
//    BlockDarkFraction * mean(ref) of that channel are skipped (the ratio is meaningless there).
// Pixels where either image is not finite are excluded from every metric and counted.
#pragma once

#include <string>
#include <vector>

#include "core/rgb.h"
#include "film/filter.h"
#include "film/image.h"

namespace pathlab {

inline constexpr double RelMseEpsilon = 1e-2;
inline constexpr double BlockDarkFraction = 1e-4;
// rmseClamped compares min(value, ClampValue): the error without the outliers' magnitude (an
// estimator whose plain RMSE is decided by a few fireflies shows a much lower clamped RMSE).
inline constexpr double ClampValue = 1.0;

struct ImageDiff {
  int width = 0, height = 0;        // of the test image (the compared size)
  int refWidth = 0, refHeight = 0;  // of the reference as read
  bool refResampled = false;        // ref was area-averaged down to the test size
  bool refIntegerFactor = false;    // ... by an integer factor in both axes
  std::string filterName;           // the pixel filter used to resample ref ("" = area average)
  double rmse = 0;
  double relMse = 0;
  double rmseClamped = 0;    // RMSE of values clamped to ClampValue
  double topErrorShare = 0;  // share of the squared error from the 0.1% of pixels erring most
  RGB meanTest, meanRef, meanRatio;
  double blockMeanRelDiff = 0;
  int blockSize = 0;
  int blocksUsed = 0;      // (block, channel) pairs that entered blockMeanRelDiff
  int blocksSkipped = 0;   // (block, channel) pairs skipped as too dark
  double worstBlockRelDiff = 0;
  int worstBlockX = 0, worstBlockY = 0;  // pixel coordinates of its top-left corner
  long long nonFiniteTest = 0, nonFiniteRef = 0;  // pixels excluded
  std::vector<std::string> notes;  // e.g. aspect-ratio mismatch
};

// Throws InputError if the reference is smaller than the test image in either axis.
// The reference is brought to the test's size by area averaging (a one-pixel box), or, when
// `testFilter` is given, by the filter the test image was rendered with, scaled to test pixels:
// each test pixel is compared with the reference weighted by that filter around its centre, as the
// renderer weighted the scene. Without it, a wide filter (pbrt's triangle of radius 1, say) blurs
// the test more than the reference and leaves an error floor no sampler can remove.
ImageDiff compareImages(const Image& test, const Image& ref, int block = 8,
                        const Filter* testFilter = nullptr);

// The reference resampled to width x height with `filter` (radius in target pixels).
Image resampleWithFilter(const Image& ref, int width, int height, const Filter& filter);

// Multi-line human-readable summary (used by `pathlab diff`).
std::string formatImageDiff(const ImageDiff& diff, const std::string& testName = "test",
                            const std::string& refName = "reference");

}  // namespace pathlab
