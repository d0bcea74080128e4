#include "integrators/bdpt_technique_images.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>

#include "core/error.h"

namespace pathlab {

TechniqueImages::TechniqueImages(const Film& film, int maxLength)
    : film_(film), maxLength_(maxLength) {
  const Bounds2i& b = film.pixelBounds();
  width_ = b.width();
  height_ = b.height();
  origin_ = b.pMin;
  size_t n = size_t(width_) * height_;
  sumW_.assign(n, 0.f);
  int count = maxLength * (maxLength + 5) / 2;  // sum of k + 2 over k = 1 .. maxLength
  weighted_.assign(count, std::vector<float>(3 * n, 0.f));
  unweighted_.assign(count, std::vector<float>(3 * n, 0.f));
}

int TechniqueImages::techniqueIndex(int s, int t) const {
  // Length k has k + 2 techniques (s = 0 .. k + 1); lengths 1 .. k-1 come first.
  int k = s + t - 1;
  return (k - 1) * (k + 4) / 2 + s;
}

size_t TechniqueImages::pixelIndex(Point2i p) const {
  return size_t(p.y - origin_.y) * size_t(width_) + size_t(p.x - origin_.x);
}

void TechniqueImages::addCameraWeight(Point2i pixel, float filterWeight) {
  sumW_[pixelIndex(pixel)] += filterWeight;
}

void TechniqueImages::addSample(int s, int t, Point2i pixel, float filterWeight,
                                const RGB& weightedRadiance, const RGB& unweightedRadiance) {
  if (!covers(s, t)) return;
  // The film's sensor scaling and clamp, so the images add up to the film's image.
  const RGB weighted = film_.sensorResponse(weightedRadiance);
  const RGB unweighted = film_.sensorResponse(unweightedRadiance);
  int i = techniqueIndex(s, t);
  size_t p = 3 * pixelIndex(pixel);
  for (int c = 0; c < 3; ++c) {
    weighted_[i][p + c] += filterWeight * weighted[c];
    unweighted_[i][p + c] += filterWeight * unweighted[c];
  }
}

void TechniqueImages::addSplat(int s, int t, Point2f pr, const RGB& weightedRadiance,
                               const RGB& unweightedRadiance) {
  if (!covers(s, t)) return;
  const RGB weighted = film_.sensorResponse(weightedRadiance);
  const RGB unweighted = film_.sensorResponse(unweightedRadiance);
  int i = techniqueIndex(s, t);
  const Filter& filter = film_.filter();
  Vec2f r = filter.radius();
  const Bounds2i& b = film_.pixelBounds();
  // The footprint rule of Film::addSplat: pixels whose centre lies within the filter radius.
  if (!(pr.x > b.pMin.x - r.x - 1 && pr.x < b.pMax.x + r.x + 1 && pr.y > b.pMin.y - r.y - 1 &&
        pr.y < b.pMax.y + r.y + 1))
    return;
  int x0 = std::max(b.pMin.x, int(std::ceil(pr.x - 0.5f - r.x)));
  int x1 = std::min(b.pMax.x, int(std::floor(pr.x - 0.5f + r.x)) + 1);
  int y0 = std::max(b.pMin.y, int(std::ceil(pr.y - 0.5f - r.y)));
  int y1 = std::min(b.pMax.y, int(std::floor(pr.y - 0.5f + r.y)) + 1);
  float inv = 1 / filter.integral();
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      float w = filter.evaluate({pr.x - (x + 0.5f), pr.y - (y + 0.5f)}) * inv;
      if (w == 0) continue;
      size_t p = 3 * pixelIndex({x, y});
      for (int c = 0; c < 3; ++c) {
        std::atomic_ref<float>(weighted_[i][p + c]).fetch_add(w * weighted[c],
                                                               std::memory_order_relaxed);
        std::atomic_ref<float>(unweighted_[i][p + c]).fetch_add(w * unweighted[c],
                                                                 std::memory_order_relaxed);
      }
    }
}

Image TechniqueImages::image(int s, int t, bool weighted, float splatScale) const {
  Image img(width_, height_);
  if (!covers(s, t)) return img;
  const std::vector<float>& buf = (weighted ? weighted_ : unweighted_)[techniqueIndex(s, t)];
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) {
      size_t p = size_t(y) * width_ + x;
      float scale = t >= 2 ? (sumW_[p] != 0 ? 1 / sumW_[p] : 0.f) : splatScale;
      img(x, y) = RGB(buf[3 * p], buf[3 * p + 1], buf[3 * p + 2]) * scale;
    }
  return img;
}

std::vector<std::string> TechniqueImages::write(const std::string& dir, float splatScale,
                                                bool weighted, bool unweighted,
                                                const std::string& prefix, bool merging) const {
  std::vector<std::string> files;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError("technique images: cannot create directory \"" + dir + "\"");
  const int gap = 2;
  const int cols = maxLength_ + 2, rows = maxLength_;
  for (int kind = 0; kind < 2; ++kind) {
    bool w = kind == 0;
    if (w ? !weighted : !unweighted) continue;
    const char* suffix = w ? "weighted" : "unweighted";
    Image grid(cols * (width_ + gap) - gap, rows * (height_ + gap) - gap, RGB(0.f));
    for (int k = 1; k <= maxLength_; ++k) {
      std::vector<Image> row;
      RGB rowMean(0.f);  // of the length-k image: the sum of the weighted techniques
      for (int s = 0; s <= k + 1; ++s) {
        row.push_back(image(s, k + 1 - s, w, splatScale));
        std::string file =
            merging ? fmt::format("{}/{}_k{}_x{}_{}.exr", dir, prefix, k, s - 1, suffix)
                    : fmt::format("{}/{}_k{}_s{}_t{}_{}.exr", dir, prefix, k, s, k + 1 - s, suffix);
        writeImage(row.back(), file);
        files.push_back(file);
        rowMean += w ? row.back().mean() : image(s, k + 1 - s, true, splatScale).mean();
      }
      float lum = rowMean.luminance();
      float scale = lum > 0 ? 0.18f / lum : 1.f;
      for (int s = 0; s <= k + 1; ++s)
        for (int y = 0; y < height_; ++y)
          for (int x = 0; x < width_; ++x)
            grid(s * (width_ + gap) + x, (k - 1) * (height_ + gap) + y) = row[s](x, y) * scale;
    }
    std::string gridFile = fmt::format("{}/{}_techniques_{}.png", dir, prefix, suffix);
    writeImage(grid, gridFile);
    files.push_back(gridFile);
  }
  return files;
}

}  // namespace pathlab
