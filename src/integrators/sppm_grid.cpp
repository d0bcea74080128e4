#include "integrators/sppm_grid.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

namespace pathlab {

namespace {
// Cells per axis at most: keeps cell coordinates far from integer overflow when a few points
// have tiny radii in a huge scene (the cells then grow beyond the largest radius).
constexpr int32_t MaxResolution = 1 << 20;
// Points per build task. Fixed, so the work split (and with it every intermediate array) is the
// same for any thread count.
constexpr size_t PointsPerChunk = 4096;
// The counting sort runs in two stable passes: first by the top bits of the bucket ("parts",
// at most 2^PartBits of them, each sorted by one task), then by the rest within each part.
constexpr int PartBits = 8;

bool usable(const VisiblePointGrid::Point& pt) {
  return pt.radius > 0 && std::isfinite(pt.radius) && std::isfinite(pt.p.x) &&
         std::isfinite(pt.p.y) && std::isfinite(pt.p.z);
}
}  // namespace

void VisiblePointGrid::build(const std::vector<Point>& points) {
  entries_.clear();
  pointCount_ = 0;
  Bounds3f bounds;
  float maxRadius = 0;
  for (const Point& pt : points) {
    if (!usable(pt)) continue;
    const Vec3f r(pt.radius, pt.radius, pt.radius);
    bounds.extend(pt.p - r);
    bounds.extend(pt.p + r);
    maxRadius = std::max(maxRadius, pt.radius);
    ++pointCount_;
  }
  if (pointCount_ == 0) {
    bucketMask_ = 0;
    bucketStart_.assign(2, 0);
    for (int a = 0; a < 3; ++a) resolution_[a] = 0;
    return;
  }

  // Cells as wide as the largest radius (pbrt-v4): a sphere overlaps at most 3 cells per axis.
  const Vec3f diag = bounds.pMax - bounds.pMin;
  const float maxDiag = std::max(diag.x, std::max(diag.y, diag.z));
  const float cellSize = std::max(maxRadius, maxDiag / float(MaxResolution));
  invCellSize_ = 1 / cellSize;
  origin_ = bounds.pMin;
  for (int a = 0; a < 3; ++a)
    resolution_[a] = std::clamp(int32_t(diag[a] * invCellSize_) + 1, int32_t(1), MaxResolution);
  int bucketBits = 0;
  while ((size_t(1) << bucketBits) < pointCount_) ++bucketBits;
  const size_t buckets = size_t(1) << bucketBits;
  bucketMask_ = uint32_t(buckets - 1);
  const int partShift = std::max(0, bucketBits - PartBits);
  const size_t parts = buckets >> partShift;

  // 1. Per chunk of points, in parallel: the (bucket, point) pairs of every point, in point
  // order, and how many fall into each part.
  const size_t chunks = (points.size() + PointsPerChunk - 1) / PointsPerChunk;
  pairs_.resize(chunks);
  partCounts_.assign(chunks * parts, 0);
  // The same monotone map from coordinate to cell as forEachContaining, clamped to the grid, so
  // a point inside a sphere always falls in one of the cells listed for it.
  auto cellCoord = [&](float x, int a) {
    float t = (x - origin_[a]) * invCellSize_;
    return std::clamp(int32_t(std::max(0.f, t)), int32_t(0), resolution_[a] - 1);
  };
  tbb::parallel_for(tbb::blocked_range<size_t>(0, chunks, 1),
                    [&](const tbb::blocked_range<size_t>& range) {
    for (size_t chunk = range.begin(); chunk != range.end(); ++chunk) {
      std::vector<uint64_t>& out = pairs_[chunk];
      out.clear();
      uint32_t* counts = &partCounts_[chunk * parts];
      const size_t end = std::min(points.size(), (chunk + 1) * PointsPerChunk);
      for (size_t i = chunk * PointsPerChunk; i < end; ++i) {
        const Point& pt = points[i];
        if (!usable(pt)) continue;
        int32_t lo[3], hi[3];
        for (int a = 0; a < 3; ++a) {
          lo[a] = cellCoord(pt.p[a] - pt.radius, a);
          hi[a] = cellCoord(pt.p[a] + pt.radius, a);
        }
        // The cells are at least as wide as every radius, so a sphere spans at most 3 cells
        // per axis, or 4 when rounding puts both of its ends just past a cell boundary.
        uint32_t cellBuckets[64];
        int n = 0;
        for (int32_t z = lo[2]; z <= hi[2]; ++z)
          for (int32_t y = lo[1]; y <= hi[1]; ++y)
            for (int32_t x = lo[0]; x <= hi[0]; ++x) cellBuckets[n++] = bucketOf(x, y, z);
        std::sort(cellBuckets, cellBuckets + n);
        n = int(std::unique(cellBuckets, cellBuckets + n) - cellBuckets);
        for (int k = 0; k < n; ++k) {
          out.push_back(uint64_t(cellBuckets[k]) << 32 | uint64_t(i));
          ++counts[cellBuckets[k] >> partShift];
        }
      }
    }
  });

  // 2. Where each (part, chunk) run starts: parts in order, chunks in order within a part.
  std::vector<size_t> runStart(chunks * parts);
  std::vector<size_t> partStart(parts + 1, 0);
  size_t total = 0;
  for (size_t part = 0; part < parts; ++part) {
    partStart[part] = total;
    for (size_t chunk = 0; chunk < chunks; ++chunk) {
      runStart[chunk * parts + part] = total;
      total += partCounts_[chunk * parts + part];
    }
  }
  partStart[parts] = total;
  byPart_.resize(total);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, chunks, 1),
                    [&](const tbb::blocked_range<size_t>& range) {
    for (size_t chunk = range.begin(); chunk != range.end(); ++chunk) {
      size_t* cursor = &runStart[chunk * parts];
      for (uint64_t pair : pairs_[chunk]) byPart_[cursor[(pair >> 32) >> partShift]++] = pair;
    }
  });

  // 3. Within each part (a contiguous run of buckets and of pairs, already in point order), a
  // stable counting sort by bucket writes the entries and the buckets' starts.
  entries_.resize(total);
  bucketStart_.resize(buckets + 1);
  bucketStart_[buckets] = uint32_t(total);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, parts, 1),
                    [&](const tbb::blocked_range<size_t>& range) {
    for (size_t part = range.begin(); part != range.end(); ++part) {
      const size_t b0 = part << partShift, b1 = (part + 1) << partShift;
      uint32_t* start = &bucketStart_[b0];
      std::fill(start, start + (b1 - b0), 0);
      for (size_t k = partStart[part]; k < partStart[part + 1]; ++k)
        ++start[(byPart_[k] >> 32) - b0];
      uint32_t offset = uint32_t(partStart[part]);
      for (size_t b = 0; b < b1 - b0; ++b) {
        const uint32_t count = start[b];
        start[b] = offset;
        offset += count;
      }
      // start[] now holds each bucket's first entry; advance copies as write cursors.
      std::vector<uint32_t> cursor(start, start + (b1 - b0));
      for (size_t k = partStart[part]; k < partStart[part + 1]; ++k) {
        const uint64_t pair = byPart_[k];
        const Point& pt = points[size_t(pair & 0xffffffffu)];
        entries_[cursor[(pair >> 32) - b0]++] = Entry{pt.p, pt.radius * pt.radius, pt.id};
      }
    }
  });
}

}  // namespace pathlab
