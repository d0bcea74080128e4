// RangeGrid build (counting sort into buckets) and the cell box of a query.
#include "path/range_grid.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace pathlab {

namespace {

// Largest cell coordinate per axis: the box loops and the hash stay in int32 however far an
// outlier sits; the cells beyond merge into the last one, which costs time, never correctness.
constexpr float MaxCellCoord = 0x1p30f;
// Larger tables than this would cost more memory than they save collisions.
constexpr size_t MaxBuckets = size_t(1) << 30;

size_t roundUpPow2(size_t n) {
  size_t p = 1;
  while (p < n && p < MaxBuckets) p <<= 1;
  return p;
}

}  // namespace

void RangeGrid::build(const Point3f* first, size_t count, size_t stride, float radius) {
  if (count > std::numeric_limits<uint32_t>::max())
    throw std::length_error("RangeGrid: more than 2^32 - 1 points");
  auto point = [&](size_t i) -> const Point3f& {
    return *reinterpret_cast<const Point3f*>(reinterpret_cast<const char*>(first) + i * stride);
  };

  // Bounds of the finite points only: an Inf would make every cell coordinate Inf. Non-finite
  // points still get a (clamped) cell; the distance test rejects them like brute force does.
  Bounds3f bounds;
  for (size_t i = 0; i < count; ++i)
    if (isFinite(point(i))) bounds.extend(point(i));
  if (bounds.empty()) bounds.pMin = bounds.pMax = Point3f{0, 0, 0};
  origin_ = bounds.pMin;
  boundsMax_ = bounds.pMax;

  // A radius that is not positive (or a cell whose inverse overflows) gives one cell: slow,
  // still exact.
  float cell = options_.cellScale * radius;
  invCellSize_ = cell > 0 && std::isfinite(1 / cell) ? 1 / cell : 0;
  for (int a = 0; a < 3; ++a)
    maxCell_[a] = std::floor(std::min((boundsMax_[a] - origin_[a]) * invCellSize_, MaxCellCoord));

  size_t buckets = roundUpPow2(options_.tableSize ? options_.tableSize : count);
  bucketMask_ = uint32_t(buckets - 1);
  for (tableShift_ = 0; (size_t(1) << tableShift_) < buckets;) ++tableShift_;
  dimX_ = uint64_t(maxCell_[0]) + 1;
  dimY_ = uint64_t(maxCell_[1]) + 1;
  auto bucket = [&](const Point3f& p) {
    return bucketOf(cellCoord(p.x, 0), cellCoord(p.y, 1), cellCoord(p.z, 2));
  };

  // Counting sort (as SmallVCM's HashGrid::Reserve/Build): count per bucket, prefix sums give
  // each bucket's end, then filling from the last point down leaves each bucket's start in
  // bucketStart_ and its points in ascending index order. The cell is recomputed in the second
  // pass rather than stored: the pass reads the point anyway, and no scratch array is kept.
  bucketStart_.assign(buckets + 1, 0);
  for (size_t i = 0; i < count; ++i) ++bucketStart_[bucket(point(i))];
  uint32_t sum = 0;
  for (size_t b = 0; b < buckets; ++b) {
    sum += bucketStart_[b];
    bucketStart_[b] = sum;
  }
  bucketStart_[buckets] = sum;
  entries_.resize(count);
  for (size_t i = count; i-- > 0;) {
    const Point3f& p = point(i);
    entries_[--bucketStart_[bucket(p)]] = Entry{p, uint32_t(i)};
  }
}

bool RangeGrid::cellBox(const Point3f& p, float r, CellBox* box) const {
  for (int a = 0; a < 3; ++a) {
    float pa = p[a];
    // Every point the float test distanceSquared <= r*r accepts is within r (1 + 2^-23) of p
    // per axis, or within 2^-75 when the squares underflow; p -/+ r rounds by at most
    // 2^-24 (|p| + r). The margin covers both, so the box never misses an accepted point.
    float margin = (std::abs(pa) + r) * 0x1p-20f + 0x1p-70f;
    float lo = pa - (r + margin), hi = pa + (r + margin);
    // Accepted points are finite (for a finite r), hence inside the bounds; NaN goes on.
    if (lo > boundsMax_[a] || hi < origin_[a]) return false;
    box->lo[a] = cellCoord(lo, a);  // NaN -> 0
    box->hi[a] = std::isnan(hi) ? int32_t(maxCell_[a]) : cellCoord(hi, a);
  }
  return true;
}

}  // namespace pathlab
