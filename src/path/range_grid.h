// Fixed-radius range queries over a set of points: the "which light-subpath vertices lie within r
// of this camera vertex" lookup of vertex merging / photon mapping (Georgiev et al. 2012, "Light
// Transport Simulation with Vertex Connection and Merging", §4; Hachisuka and Jensen 2009,
// "Stochastic Progressive Photon Mapping"). A hashed uniform grid, as SmallVCM's HashGrid and
// pbrt-v4's SPPM grid: integer cell coordinates map to a power-of-two table of about as many
// buckets as points, and a counting sort lays the points out bucket by bucket in one array, so a
// query reads a few contiguous runs.
//
// Measured (bench/range_grid_benchmark.cpp: 2^20 points on the walls of a box, r = 0.003 x the
// scene diameter, one thread; three runs on a shared 2-core machine): cells of 2r answer
// queries of radius r 1.3-1.9x faster than cells of r, and of radius 3r 1.4-3x faster (a query
// box covers 2x2x2 cells instead of 3x3x3, and with 8x fewer cells the table stays a dense
// grid), though they test ~35% more candidates; builds take the same time. Against a
// median-split kd-tree (Jensen's photon map): 1.3-2.6x faster queries of radius r, from parity
// to 2.7x at 3r, and 4-5x faster builds.
//
// Correctness never rests on the hash or on r <= the build radius: every candidate's distance is
// tested, the buckets of the cells a query covers are deduplicated before they are read (two cells
// sharing a bucket would otherwise report its points twice, as SmallVCM's can), and a query wider
// than the table reads every point once. Build and query are single-threaded and deterministic;
// concurrent queries on a built grid are safe (query is const and touches no shared scratch).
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
    // covers 2x2x2 cells), 1 about pbrt-v4's SPPM grid (3x3x3 cells, fewer points to test);
    // 2 measured faster (see above).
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
  // The original indices in the grid's storage order. A caller that keeps per-point data can
  // store it in this order and build again: queries then read that data front to back within a
  // run instead of at random (VCM's light-vertex store; one cache miss less per candidate).
  std::vector<uint32_t> storageOrder() const {
    std::vector<uint32_t> order(entries_.size());
    for (size_t i = 0; i < entries_.size(); ++i) order[i] = entries_[i].index;
    return order;
  }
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
  // The bucket of a cell. Cells are numbered in x-major linear order, lin = x + X (y + Y z), and
  // lin mod T (T = table size) is a dense grid: neighbouring cells along x get neighbouring
  // buckets, so after the counting sort their points are neighbours in memory too and a query
  // reads a few long runs instead of one random run per cell. Each slab of T consecutive cells is
  // shifted by a hash of its number (mixBits(0) = 0: a grid of <= T cells is exactly dense), so
  // that cells far apart share a bucket at random rather than on a lattice (a power-of-two X
  // would otherwise stack whole z-layers into one bucket). Against a plain hash of (x, y, z)
  // (SmallVCM's, after Teschner et al. 2003, "Optimized Spatial Hashing for Collision Detection
  // of Deformable Objects", or mixBits of it) on the benchmark's scene: 1.6x faster queries at
  // the build radius, 2-3x at 3x. Unsigned overflow of lin (outliers) only wraps: still a
  // function of the cell.
  uint32_t bucketOf(int32_t x, int32_t y, int32_t z) const {
    uint64_t lin = uint64_t(x) + dimX_ * (uint64_t(y) + dimY_ * uint64_t(z));
    return uint32_t(lin + mixBits(lin >> tableShift_)) & bucketMask_;
  }
  // The cells a query (p, r) must read; false when no point can lie within r of p.
  bool cellBox(const Point3f& p, float r, CellBox* box) const;
  // Visits the points of entries [e, end) within sqrt(r2) of p, in order. The test is
  // branchless (hits are compacted into a small buffer, then visited): about one candidate in
  // five passes, a branch on it mispredicts often, and removing it made queries ~30% faster.
  template <class F>
  static void scanRun(const Entry* e, const Entry* end, const Point3f& p, float r2, F& visit) {
    constexpr ptrdiff_t Chunk = 32;
    uint32_t hits[Chunk];
    while (e != end) {
      const Entry* stop = end - e > Chunk ? e + Chunk : end;
      int n = 0;
      for (; e != stop; ++e) {
        hits[n] = e->index;
        n += distanceSquared(e->p, p) <= r2;
      }
      for (int k = 0; k < n; ++k) visit(size_t(hits[k]));
    }
  }

  Options options_;
  std::vector<Entry> entries_;         // points in bucket order, by index within a bucket
  std::vector<uint32_t> bucketStart_;  // bucket b holds entries_[bucketStart_[b], [b + 1])
  uint32_t bucketMask_ = 0;
  int tableShift_ = 0;                 // log2 of the table size
  uint64_t dimX_ = 1, dimY_ = 1;       // cells along x and y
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
  if (cells > buckets) {  // wider than the table: every bucket, once
    scanRun(entries_.data(), entries_.data() + entries_.size(), p, r2, visit);
    return;
  }

  // The buckets of the box's cells, sorted and unique: collisions between cells of one query
  // cannot report a point twice, and ascending buckets read entries_ front to back. A query of
  // the build radius covers <= 27 cells (cell = 2 radius; <= 64 for cell = radius), so the stack
  // buffer only overflows for queries several times wider.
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

  // Consecutive buckets are one run of entries_ (bucket b ends where b + 1 starts).
  for (size_t k = 0; k < n;) {
    uint32_t first = list[k], last = list[k];
    while (++k < n && list[k] == last + 1) ++last;
    scanRun(entries_.data() + bucketStart_[first], entries_.data() + bucketStart_[last + 1], p,
            r2, visit);
  }
}

}  // namespace pathlab
