#include "film/image_metrics.h"

#include <algorithm>
#include <functional>

#include <fmt/format.h>

#include <cmath>

#include "core/error.h"

namespace pathlab {

namespace {

bool finitePixel(const RGB& p) { return p.isFinite(); }

}  // namespace

Image resampleWithFilter(const Image& ref, int width, int height, const Filter& filter) {
  Image out(width, height);
  const double sx = double(ref.width()) / width, sy = double(ref.height()) / height;
  const Vec2f r = filter.radius();
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      // Test pixel centre and filter support, in reference pixel coordinates.
      double cx = (x + 0.5) * sx, cy = (y + 0.5) * sy;
      int x0 = std::max(0, int(std::floor(cx - r.x * sx))), x1 = std::min(ref.width() - 1, int(std::ceil(cx + r.x * sx)));
      int y0 = std::max(0, int(std::floor(cy - r.y * sy))), y1 = std::min(ref.height() - 1, int(std::ceil(cy + r.y * sy)));
      double sum[3] = {0, 0, 0}, wsum = 0;
      for (int j = y0; j <= y1; ++j)
        for (int i = x0; i <= x1; ++i) {
          float w = filter.evaluate({float((i + 0.5 - cx) / sx), float((j + 0.5 - cy) / sy)});
          if (w == 0) continue;
          const RGB& v = ref(i, j);
          if (!v.isFinite()) continue;
          for (int c = 0; c < 3; ++c) sum[c] += w * v[c];
          wsum += w;
        }
      if (wsum != 0) out(x, y) = RGB(float(sum[0] / wsum), float(sum[1] / wsum), float(sum[2] / wsum));
    }
  return out;
}

ImageDiff compareImages(const Image& test, const Image& refIn, int block, const Filter* testFilter) {
  if (test.empty() || refIn.empty()) throw InputError("cannot compare empty images");
  if (block <= 0) throw InputError("block size must be positive");
  ImageDiff d;
  d.width = test.width();
  d.height = test.height();
  d.refWidth = refIn.width();
  d.refHeight = refIn.height();
  d.blockSize = block;
  if (refIn.width() < test.width() || refIn.height() < test.height())
    throw InputError(fmt::format("reference ({}x{}) is smaller than the test image ({}x{})",
                                 refIn.width(), refIn.height(), test.width(), test.height()));
  Image resampled;
  const Image* refPtr = &refIn;
  if (refIn.width() != test.width() || refIn.height() != test.height()) {
    d.refResampled = true;
    d.refIntegerFactor = refIn.width() % test.width() == 0 && refIn.height() % test.height() == 0;
    double sx = double(refIn.width()) / test.width(), sy = double(refIn.height()) / test.height();
    if (std::abs(sx - sy) > 1e-6 * std::max(sx, sy))
      d.notes.push_back(fmt::format("aspect ratios differ (scale {:.4g} in x, {:.4g} in y)", sx, sy));
    resampled = testFilter ? resampleWithFilter(refIn, test.width(), test.height(), *testFilter)
                           : refIn.resampled(test.width(), test.height());
    if (testFilter) d.filterName = testFilter->name();
    refPtr = &resampled;
  }
  const Image& ref = *refPtr;
  int w = test.width(), h = test.height();

  // Per-pixel metrics and means, over pixels finite in both images.
  double se = 0, rel = 0, seClamped = 0, sumT[3] = {0, 0, 0}, sumR[3] = {0, 0, 0};
  std::vector<double> pixelSe;  // per pixel, for the share of the largest errors
  pixelSe.reserve(size_t(w) * h);
  long long n = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const RGB &t = test(x, y), &r = ref(x, y);
      bool ft = finitePixel(t), fr = finitePixel(r);
      if (!ft) ++d.nonFiniteTest;
      if (!fr) ++d.nonFiniteRef;
      if (!ft || !fr) continue;
      ++n;
      double pse = 0;
      for (int c = 0; c < 3; ++c) {
        double diff = double(t[c]) - r[c];
        double dc = std::min(double(t[c]), ClampValue) - std::min(double(r[c]), ClampValue);
        seClamped += dc * dc;
        pse += diff * diff;
        se += diff * diff;
        rel += diff * diff / (double(r[c]) * r[c] + RelMseEpsilon);
        sumT[c] += t[c];
        sumR[c] += r[c];
      }
      pixelSe.push_back(pse);
    }
  if (n == 0) throw InputError("no pixel is finite in both images");
  d.rmse = std::sqrt(se / (3.0 * n));
  d.rmseClamped = std::sqrt(seClamped / (3.0 * n));
  if (se > 0) {
    // The squared error of the 0.1% of pixels that err most (at least one pixel).
    size_t top = std::max<size_t>(1, pixelSe.size() / 1000);
    std::nth_element(pixelSe.begin(), pixelSe.begin() + (top - 1), pixelSe.end(),
                     std::greater<double>());
    double topSe = 0;
    for (size_t i = 0; i < top; ++i) topSe += pixelSe[i];
    d.topErrorShare = topSe / se;
  }
  d.relMse = rel / (3.0 * n);
  for (int c = 0; c < 3; ++c) {
    d.meanTest[c] = float(sumT[c] / n);
    d.meanRef[c] = float(sumR[c] / n);
    d.meanRatio[c] = sumR[c] != 0 ? float(sumT[c] / sumR[c]) : 0.f;
  }

  // Block means of local bias.
  double relSum = 0;
  for (int by = 0; by < h; by += block)
    for (int bx = 0; bx < w; bx += block) {
      double bt[3] = {0, 0, 0}, br[3] = {0, 0, 0};
      long long m = 0;
      for (int y = by; y < std::min(h, by + block); ++y)
        for (int x = bx; x < std::min(w, bx + block); ++x) {
          const RGB &t = test(x, y), &r = ref(x, y);
          if (!finitePixel(t) || !finitePixel(r)) continue;
          ++m;
          for (int c = 0; c < 3; ++c) {
            bt[c] += t[c];
            br[c] += r[c];
          }
        }
      for (int c = 0; c < 3; ++c) {
        double threshold = BlockDarkFraction * d.meanRef[c];
        if (m == 0 || !(d.meanRef[c] > 0) || br[c] / m < threshold) {
          ++d.blocksSkipped;
          continue;
        }
        double rd = std::abs(bt[c] - br[c]) / br[c];  // the 1/m factors cancel
        relSum += rd;
        ++d.blocksUsed;
        if (rd > d.worstBlockRelDiff) {
          d.worstBlockRelDiff = rd;
          d.worstBlockX = bx;
          d.worstBlockY = by;
        }
      }
    }
  d.blockMeanRelDiff = d.blocksUsed ? relSum / d.blocksUsed : 0;
  return d;
}

std::string formatImageDiff(const ImageDiff& d, const std::string& testName,
                            const std::string& refName) {
  std::string s;
  s += fmt::format("compared {} ({}x{}) with {} ({}x{})", testName, d.width, d.height, refName,
                   d.refWidth, d.refHeight);
  if (d.refResampled)
    s += fmt::format("; reference {} to {}x{}{}", d.filterName.empty() ? "area-averaged" : "filtered (" + d.filterName + ")", d.width, d.height,
                     d.refIntegerFactor ? "" : " (non-integer factor)");
  s += "\n";
  s += fmt::format("  RMSE            {:.6g}\n", d.rmse);
  s += fmt::format("  relMSE          {:.6g}   (epsilon {:g})\n", d.relMse, RelMseEpsilon);
  s += fmt::format("  RMSE clamped    {:.6g}   (values clamped to {:g})\n", d.rmseClamped,
                   ClampValue);
  s += fmt::format("  top 0.1% share  {:.4f}   (of the squared error, from the 0.1% worst pixels)\n",
                   d.topErrorShare);
  s += fmt::format("  mean test       {:.6g} {:.6g} {:.6g}\n", d.meanTest.r, d.meanTest.g,
                   d.meanTest.b);
  s += fmt::format("  mean reference  {:.6g} {:.6g} {:.6g}\n", d.meanRef.r, d.meanRef.g,
                   d.meanRef.b);
  s += fmt::format("  mean ratio      {:.6f} {:.6f} {:.6f}\n", d.meanRatio.r, d.meanRatio.g,
                   d.meanRatio.b);
  s += fmt::format("  block {}x{} mean |rel diff|  {:.6g}  ({} used, {} dark skipped; worst "
                   "{:.4g} at block ({}, {}))\n",
                   d.blockSize, d.blockSize, d.blockMeanRelDiff, d.blocksUsed, d.blocksSkipped,
                   d.worstBlockRelDiff, d.worstBlockX, d.worstBlockY);
  if (d.nonFiniteTest || d.nonFiniteRef)
    s += fmt::format("  excluded non-finite pixels: {} in test, {} in reference\n",
                     d.nonFiniteTest, d.nonFiniteRef);
  for (const std::string& note : d.notes) s += "  note: " + note + "\n";
  return s;
}

}  // namespace pathlab
