#include "tools/compare_figures.h"

#include <algorithm>
#include <cmath>

#include "film/image_metrics.h"

namespace pathlab {

std::vector<float> relativeErrorPerPixel(const Image& test, const Image& ref) {
  std::vector<float> e(test.pixelCount(), 0.f);
  for (int y = 0; y < test.height(); ++y)
    for (int x = 0; x < test.width(); ++x) {
      double sum = 0;
      for (int c = 0; c < 3; ++c) {
        double t = test(x, y)[c], r = ref(x, y)[c];
        sum += (t - r) * (t - r) / (r * r + RelMseEpsilon);
      }
      float v = float(std::sqrt(sum / 3));
      e[size_t(y) * test.width() + x] = std::isfinite(v) ? v : 0.f;
    }
  return e;
}

const std::vector<std::array<float, 3>>& errorMapStops() {
  // Sampled from matplotlib's viridis (CC0): dark where the error is small, so the eye goes to
  // the bright regions, and ordered in lightness, so it reads in grey too.
  static const std::vector<std::array<float, 3>> stops = {
      {0.267f, 0.005f, 0.329f}, {0.283f, 0.141f, 0.458f}, {0.254f, 0.265f, 0.530f},
      {0.207f, 0.372f, 0.553f}, {0.164f, 0.471f, 0.558f}, {0.128f, 0.567f, 0.551f},
      {0.135f, 0.659f, 0.518f}, {0.267f, 0.749f, 0.441f}, {0.478f, 0.821f, 0.318f},
      {0.741f, 0.873f, 0.150f}, {0.993f, 0.906f, 0.144f}};
  return stops;
}

Image errorMapImage(const std::vector<float>& error, int width, int height) {
  const auto& stops = errorMapStops();
  const float lo = float(std::log10(ErrorMapMin)), hi = float(std::log10(ErrorMapMax));
  Image out(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      float e = std::max(error[size_t(y) * width + x], float(ErrorMapMin));
      float u = std::clamp((std::log10(e) - lo) / (hi - lo), 0.f, 1.f) * float(stops.size() - 1);
      int i = std::min(int(u), int(stops.size()) - 2);
      float f = u - float(i);
      RGB c;
      // Interpolate in sRGB (the ramp's own space), then store linear: the PNG writer encodes.
      for (int k = 0; k < 3; ++k)
        c[k] = srgbToLinear(stops[i][k] * (1 - f) + stops[i + 1][k] * f);
      out(x, y) = c;
    }
  return out;
}

Image cropEnlarged(const Image& image, const PixelRect& rect, int factor) {
  int x0 = std::clamp(rect.x0, 0, image.width()), x1 = std::clamp(rect.x1, x0, image.width());
  int y0 = std::clamp(rect.y0, 0, image.height()), y1 = std::clamp(rect.y1, y0, image.height());
  factor = std::max(factor, 1);
  Image out((x1 - x0) * factor, (y1 - y0) * factor);
  for (int y = 0; y < out.height(); ++y)
    for (int x = 0; x < out.width(); ++x) out(x, y) = image(x0 + x / factor, y0 + y / factor);
  return out;
}

std::vector<PixelRect> largestErrorRegions(const std::vector<float>& error, int width, int height,
                                           int count) {
  const int side = std::min({std::max(16, std::min(width, height) / 8), width, height});
  const int step = std::max(1, side / 4);
  // Summed-area table: every candidate window's sum in O(1).
  std::vector<double> sat(size_t(width + 1) * (height + 1), 0.0);
  auto at = [&](int x, int y) -> double& { return sat[size_t(y) * (width + 1) + x]; };
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      at(x + 1, y + 1) = error[size_t(y) * width + x] + at(x, y + 1) + at(x + 1, y) - at(x, y);
  struct Candidate {
    PixelRect rect;
    double sum;
  };
  std::vector<Candidate> candidates;
  auto starts = [&](int extent) {
    std::vector<int> s;
    for (int v = 0; v + side <= extent; v += step) s.push_back(v);
    if (s.empty() || s.back() != extent - side) s.push_back(extent - side);  // reach the edge
    return s;
  };
  for (int y : starts(height))
    for (int x : starts(width)) {
      double sum = at(x + side, y + side) - at(x, y + side) - at(x + side, y) + at(x, y);
      candidates.push_back({{x, y, x + side, y + side}, sum});
    }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.sum > b.sum; });
  std::vector<PixelRect> chosen;
  for (const Candidate& c : candidates) {
    if (int(chosen.size()) >= count) break;
    bool overlaps = std::any_of(chosen.begin(), chosen.end(), [&](const PixelRect& r) {
      return c.rect.x0 < r.x1 && r.x0 < c.rect.x1 && c.rect.y0 < r.y1 && r.y0 < c.rect.y1;
    });
    if (!overlaps) chosen.push_back(c.rect);
  }
  return chosen;
}

}  // namespace pathlab
