// Fixed-radius range queries over a set of points: the "which light-subpath vertices lie within r
// of this camera vertex" lookup of vertex merging / photon mapping (Georgiev et al. 2012, "Light
// Transport Simulation with Vertex Connection and Merging", §4; Hachisuka and Jensen 2009,
// "Stochastic Progressive Photon Mapping"). A hashed uniform grid, as SmallVCM's HashGrid and
// pbrt-v4's SPPM grid: integer cell coordinates are hashed into a power-of-two table of about as
// many buckets as points (Teschner et al. 2003, "Optimized Spatial Hashing for Collision Detection
// of Deformable Objects"), and a counting sort lays the points out bucket by bucket in one array,
// so that a query reads a few contiguous runs. The grid was measured against a median-split
// kd-tree (Jensen's photon map) and at two cell sizes: bench/range_grid_benchmark.cpp.
//
// Correctness never rests on the hash or on r <= the build radius: every candidate's distance is
// tested, the buckets of the cells a query covers are deduplicated before they are read (two cells
// sharing a bucket would otherwise report its points twice), and a query wider than the table
// reads every point once. Build and query are single-threaded and deterministic; concurrent
// queries on a built grid are safe (query is const and touches no shared scratch).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/hash.h"
#include "core/vecmath.h"

namespace pathlab {

class RangeGrid {
 public:
  // Knobs for the tests and the benchmark; the defaults are the measured choice.
  struct Options {
    // Cell edge = cellScale * build radius. 2 is SmallVCM's choice (a query of the build radius
    // covers at most 2x2x2 cells), 1 pbrt-v4's (3x3x3 smaller cells, fewer points to test).
    float cellScale = 2.f;
    // Hash buckets, rounded up to a power of two; 0: the smallest power of two >= the point
    // count. Tests set it tiny to force collisions.
    size_t tableSize = 0;
  };

  RangeGrid() = default;
  explicit RangeGrid(const Options& options) : options_(options) {}

  // Builds over `count` points; the point i is at *(const Point3f*)((const char*)first + i*stride).
  // `radius` > 0 is the largest query radius expected (sets the cell size). Deterministic:
  // the structure depends only on the points, never on thread scheduling. May be called again
  // to rebuild (reuses memory). At most 2^32 - 1 points (std::length_error otherwise).
  void build(const Point3f* first, size_t count, size_t stride, float radius);

  // Calls visit(i) for every point i with distanceSquared(point_i, p) <= r*r, each exactly once,
  // in an order that depends only on the built points and p. Any r >= 0 is correct (a larger r
  // than the build radius visits more cells); a negative or NaN r finds nothing.
  template <class F>
  void query(const Point3f& p, float r, F&& visit) const;

  size_t size() const { return entries_.size(); }
  size_t memoryBytes() const {
    return sizeof(*this) + entries_.capacity() * sizeof(Entry) +
           bucketStart_.capacity() * sizeof(uint32_t);
  }

 private:
  // A point copied next to its original index: a candidate costs one 16-byte read.
  struct Entry {
    Point3f p;
    uint32_t index;
  };
  // Inclusive cell-coordinate box of a query.
  struct CellBox {
    int32_t lo[3], hi[3];
  };

  // The cell coordinate of x along `axis`. Monotone non-decreasing in x (a float subtraction, a
  // multiplication by a positive constant, floor and clamps all are), which is what makes the
  // query box complete: a point inside [p - r, p + r] has a cell inside the box's cells. Clamped
  // to the cells of the points' bounds, so a far outlier widens no loop and overflows no integer.
  int32_t cellCoord(float x, int axis) const {
    float t = (x - origin_[axis]) * invCellSize_;
    t = std::floor(std::min(std::max(0.f, t), maxCell_[axis]));  // max(0, NaN) = 0
    return int32_t(t);
  }
  // Odd multipliers spread the three coordinates over 64 bits and mixBits makes every bit
  // depend on all of them: a power-of-two mask keeps only low bits, which Teschner's XOR of
  // primes alone leaves correlated with the low bits of x, y and z.
  uint32_t bucketOf(int32_t x, int32_t y, int32_t z) const {
    uint64_t key = uint64_t(uint32_t(x)) * 0x9e3779b97f4a7c15ull ^
                   uint64_t(uint32_t(y)) * 0xc2b2ae3d27d4eb4full ^
                   uint64_t(uint32_t(z)) * 0x165667b19e3779f9ull;
    return uint32_t(mixBits(key)) & bucketMask_;
  }
  // The cells a query (p, r) must read; false when no point can lie within r of p.
  bool cellBox(const Point3f& p, float r, CellBox* box) const;
  // Scratch-free path for queries covering more cells than the table has buckets.
  template <class F>
  void scanAll(const Point3f& p, float r2, F& visit) const {
    for (const Entry& e : entries_)
      if (distanceSquared(e.p, p) <= r2) visit(size_t(e.index));
  }

  Options options_;
  std::vector<Entry> entries_;         // points in bucket order, by index within a bucket
  std::vector<uint32_t> bucketStart_;  // bucket b holds entries_[bucketStart_[b], [b + 1])
  uint32_t bucketMask_ = 0;
  Point3f origin_;                     // lower corner of the finite points' bounds
  Point3f boundsMax_;
  float invCellSize_ = 1;
  float maxCell_[3] = {0, 0, 0};       // largest cell coordinate per axis, as a float
};

template <class F>
void RangeGrid::query(const Point3f& p, float r, F&& visit) const {
  if (entries_.empty() || !(r >= 0)) return;
  const float r2 = r * r;
  CellBox box;
  if (!cellBox(p, r, &box)) return;
  const uint64_t buckets = uint64_t(bucketMask_) + 1;
  uint64_t cells = 1;
  for (int a = 0; a < 3 && cells <= buckets; ++a) cells *= uint64_t(box.hi[a] - box.lo[a] + 1);
  if (cells > buckets) {
    scanAll(p, r2, visit);
    return;
  }

  // The buckets of the box's cells, sorted and unique: collisions between cells of one query
  // cannot report a point twice, and ascending buckets read entries_ front to back. A query of
  // the build radius covers <= 27 cells, so the stack buffer only overflows for wide queries.
  constexpr size_t StackCells = 256;
  uint32_t stackBuf[StackCells];
  std::vector<uint32_t> heapBuf;
  uint32_t* list = stackBuf;
  if (cells > StackCells) {
    heapBuf.resize(size_t(cells));
    list = heapBuf.data();
  }
  size_t n = 0;
  for (int32_t z = box.lo[2]; z <= box.hi[2]; ++z)
    for (int32_t y = box.lo[1]; y <= box.hi[1]; ++y)
      for (int32_t x = box.lo[0]; x <= box.hi[0]; ++x) list[n++] = bucketOf(x, y, z);
  std::sort(list, list + n);
  n = size_t(std::unique(list, list + n) - list);

  for (size_t k = 0; k < n; ++k) {
    const Entry* e = entries_.data() + bucketStart_[list[k]];
    const Entry* end = entries_.data() + bucketStart_[list[k] + 1];
    for (; e != end; ++e)
      if (distanceSquared(e->p, p) <= r2) visit(size_t(e->index));
  }
}

}  // namespace pathlab
