// The visible points of one SPPM iteration, arranged for the photon pass's question "which
// visible points have this photon hit inside their search radius?" (pbrt book 3rd ed. §16.2.3,
// SPPM's grid of visible points). A uniform grid with cells as wide as the largest radius, hashed
// into a table of about as many buckets as points; each point is listed in the bucket of every
// cell its search sphere overlaps, so a photon reads one bucket and tests the distance of each
// point there against that point's own radius.
//
// Why not path/range_grid.h (the fixed-radius grid of vertex merging): SPPM radii differ per
// pixel (each shrinks with its own photon count), and the query is a photon position against
// many radii, not one radius around a query point; listing each point under the cells of its
// own sphere reads one bucket per photon where a fixed-radius query would have to use the
// largest radius for every point.
//
// Deterministic: the table is built by a stable counting sort over fixed chunks of points (in
// parallel, but every intermediate array is the same for any thread count), so a bucket lists
// its points in the order they were given (pixel order); lookups are const and may run
// concurrently. A point whose cells share a bucket (hash collision) is listed
// there once, so a photon is never counted twice for one point (pbrt-v4's lists can do that).
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "core/hash.h"
#include "core/vecmath.h"

namespace pathlab {

class VisiblePointGrid {
 public:
  struct Point {
    Point3f p;
    float radius = 0;  // search radius; points with radius <= 0 (or NaN) are left out
    uint32_t id = 0;   // the caller's index (the pixel)
  };
  // What a bucket stores per point: position and squared radius next to the id, so a candidate
  // costs one 20-byte read.
  struct Entry {
    Point3f p;
    float radius2;
    uint32_t id;
  };

  // Builds over `points` (replacing any previous contents; memory is reused).
  void build(const std::vector<Point>& points);

  // Calls visit(entry) for every point whose search sphere contains q (distance <= radius),
  // each exactly once, in the order the points were given to build().
  template <class F>
  void forEachContaining(const Point3f& q, F&& visit) const {
    if (entries_.empty()) return;
    int32_t c[3];
    for (int a = 0; a < 3; ++a) {
      float t = (q[a] - origin_[a]) * invCellSize_;
      // Well outside the points' bounds (or NaN): no sphere can contain q. Just outside, q is
      // clamped to the border cell as build() clamps the spheres' ends, so float rounding at
      // the bounds cannot lose a point.
      if (!(t > -1.f && t < float(resolution_[a]) + 1.f)) return;
      c[a] = std::min(int32_t(std::max(0.f, t)), resolution_[a] - 1);
    }
    const uint32_t b = bucketOf(c[0], c[1], c[2]);
    for (uint32_t i = bucketStart_[b], end = bucketStart_[b + 1]; i != end; ++i) {
      const Entry& e = entries_[i];
      if (distanceSquared(e.p, q) <= e.radius2) visit(e);
    }
  }

  size_t pointCount() const { return pointCount_; }
  size_t entryCount() const { return entries_.size(); }
  size_t memoryBytes() const {
    return entries_.capacity() * sizeof(Entry) + bucketStart_.capacity() * sizeof(uint32_t);
  }

 private:
  uint32_t bucketOf(int32_t x, int32_t y, int32_t z) const {
    // Teschner et al. 2003 ("Optimized Spatial Hashing for Collision Detection of Deformable
    // Objects") multiply by large primes; mixBits then spreads the bits so the power-of-two
    // mask does not keep only the low bits of the coordinates.
    uint64_t key = uint64_t(uint32_t(x)) * 73856093ull ^ uint64_t(uint32_t(y)) * 19349663ull ^
                   uint64_t(uint32_t(z)) * 83492791ull;
    return uint32_t(mixBits(key)) & bucketMask_;
  }

  Point3f origin_;
  float invCellSize_ = 1;
  int32_t resolution_[3] = {0, 0, 0};
  uint32_t bucketMask_ = 0;
  size_t pointCount_ = 0;
  std::vector<uint32_t> bucketStart_;  // bucket b lists entries_[bucketStart_[b], [b + 1])
  std::vector<Entry> entries_;
  // Build-time arrays, kept to reuse their memory: (bucket << 32 | point) pairs per chunk of
  // points, the chunks' counts per part of the table, and the pairs ordered by part.
  std::vector<std::vector<uint64_t>> pairs_;
  std::vector<uint32_t> partCounts_;
  std::vector<uint64_t> byPart_;
};

}  // namespace pathlab
