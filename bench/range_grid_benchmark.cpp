// Which structure for vertex merging's range queries, measured: RangeGrid (src/path/range_grid.h)
// at cell size = radius and = 2 * radius, against a median-split kd-tree as in Jensen's photon
// map (Jensen 2001, "Realistic Image Synthesis Using Photon Mapping") over the same points
// with the same query semantics. Google Benchmark; run with
//
//   build/pathlab_bench --benchmark_filter=RangeSearch
//
// The points stand in for one iteration's light-subpath vertices in a Cornell-like box: 2^20
// points on the six walls of the unit cube, 40% of them in 24 tight clusters (the area around a
// light, caustics), the rest uniform. Queries (2^16) are drawn the same way with another seed,
// as camera vertices lie on the same walls, with r = 0.003 * scene diameter (the unit cube's
// diagonal; SmallVCM's vertexcm.hxx likewise sets its base radius as a factor times the scene
// size), and 3x that. Two query orders: random (later camera vertices) and sorted along a
// Morton curve (first hits of neighbouring pixels, which the renderer queries in a row).
// Single thread: per-thread cost is what the renderer multiplies. Arguments are in tenths:
// GridQuery/20/10/1 = cell of 2.0 radii, query radius 1.0 build radius, coherent order.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/vecmath.h"
#include "path/range_grid.h"
#include "sampling/rng.h"

namespace pathlab::bench {
namespace {

constexpr size_t PointCount = size_t(1) << 20;
constexpr size_t QueryCount = size_t(1) << 16;
constexpr float RadiusOverDiameter = 0.003f;

struct RangeCase {
  std::vector<Point3f> points, queries, coherentQueries;
  float radius = 0;
};

std::vector<Point3f> pointsOnWalls(uint64_t seed, size_t n) {
  RNG rng(seed);
  std::vector<Point3f> centers(24);
  for (Point3f& c : centers) c = {rng.uniform(), rng.uniform(), rng.uniform()};
  std::vector<Point3f> pts(n);
  for (Point3f& p : pts) {
    if (rng.uniform() < 0.4f) {
      const Point3f& c = centers[rng.uniformU32() % centers.size()];
      for (int a = 0; a < 3; ++a)  // a bell of width ~0.06 (sum of three uniforms)
        p[a] = clamp(c[a] + 0.06f * (rng.uniform() + rng.uniform() + rng.uniform() - 1.5f),
                     0.f, 1.f);
    } else {
      p = {rng.uniform(), rng.uniform(), rng.uniform()};
    }
    p[int(rng.uniformU32() % 3)] = rng.uniform() < 0.5f ? 0.f : 1.f;  // onto a wall
  }
  return pts;
}

// 10 bits per axis interleaved (Morton 1966): sorting by it keeps neighbours together.
uint32_t mortonCode(const Point3f& p) {
  uint32_t code = 0;
  for (int a = 0; a < 3; ++a) {
    uint32_t c = uint32_t(clamp(p[a], 0.f, 1.f) * 1023.f);
    for (int b = 0; b < 10; ++b) code |= ((c >> b) & 1u) << (3 * b + a);
  }
  return code;
}

const RangeCase& boxWalls() {
  static const RangeCase c = [] {
    RangeCase rc;
    rc.points = pointsOnWalls(1, PointCount);
    rc.queries = pointsOnWalls(2, QueryCount);
    rc.coherentQueries = rc.queries;
    std::sort(rc.coherentQueries.begin(), rc.coherentQueries.end(),
              [](const Point3f& u, const Point3f& v) { return mortonCode(u) < mortonCode(v); });
    rc.radius = RadiusOverDiameter * std::sqrt(3.f);
    return rc;
  }();
  return c;
}

// A kd-tree stored implicitly in one array: the node of range [lo, hi) is its median element
// mid = (lo + hi) / 2, split along the axis of largest extent of the range, with [lo, mid) on
// the low side and (mid, hi) on the high side; ranges of <= LeafSize points are leaves.
class KdTree {
 public:
  void build(const std::vector<Point3f>& pts) {
    nodes_.resize(pts.size());
    for (size_t i = 0; i < pts.size(); ++i) nodes_[i] = {pts[i], uint32_t(i)};
    axis_.assign(pts.size(), 0);
    buildRange(0, nodes_.size());
  }
  template <class F>
  void query(const Point3f& p, float r, F&& visit) const {
    queryRange(p, r, r * r, 0, nodes_.size(), visit);
  }
  size_t memoryBytes() const {
    return nodes_.capacity() * sizeof(Node) + axis_.capacity() * sizeof(uint8_t);
  }

 private:
  struct Node {
    Point3f p;
    uint32_t index;
  };
  static constexpr size_t LeafSize = 8;

  void buildRange(size_t lo, size_t hi) {
    if (hi - lo <= LeafSize) return;
    Bounds3f b;
    for (size_t i = lo; i < hi; ++i) b.extend(nodes_[i].p);
    Vec3f d = b.pMax - b.pMin;
    int a = d.x >= d.y && d.x >= d.z ? 0 : (d.y >= d.z ? 1 : 2);
    size_t mid = (lo + hi) / 2;
    std::nth_element(nodes_.begin() + lo, nodes_.begin() + mid, nodes_.begin() + hi,
                     [a](const Node& u, const Node& v) { return u.p[a] < v.p[a]; });
    axis_[mid] = uint8_t(a);
    buildRange(lo, mid);
    buildRange(mid + 1, hi);
  }
  template <class F>
  void queryRange(const Point3f& p, float r, float r2, size_t lo, size_t hi, F& visit) const {
    if (hi - lo <= LeafSize) {  // branchless, as RangeGrid's candidate test
      uint32_t hits[LeafSize];
      int n = 0;
      for (size_t i = lo; i < hi; ++i) {
        hits[n] = nodes_[i].index;
        n += distanceSquared(nodes_[i].p, p) <= r2;
      }
      for (int k = 0; k < n; ++k) visit(size_t(hits[k]));
      return;
    }
    size_t mid = (lo + hi) / 2;
    const Node& n = nodes_[mid];
    float d = p[axis_[mid]] - n.p[axis_[mid]];
    if (d <= r) queryRange(p, r, r2, lo, mid, visit);
    if (distanceSquared(n.p, p) <= r2) visit(size_t(n.index));
    if (d >= -r) queryRange(p, r, r2, mid + 1, hi, visit);
  }

  std::vector<Node> nodes_;
  std::vector<uint8_t> axis_;
};

// The benchmark argument is the cell scale in tenths: 10 = cell of the radius, 20 = twice it.
RangeGrid::Options gridOptions(const benchmark::State& state) {
  return RangeGrid::Options{float(state.range(0)) / 10.f, 0};
}

void RangeSearchGridBuild(benchmark::State& state) {
  const RangeCase& c = boxWalls();
  RangeGrid grid(gridOptions(state));
  for (auto _ : state) {
    grid.build(c.points.data(), c.points.size(), sizeof(Point3f), c.radius);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(int64_t(state.iterations() * c.points.size()));
  state.counters["bytes/point"] = double(grid.memoryBytes()) / double(c.points.size());
}

void RangeSearchKdTreeBuild(benchmark::State& state) {
  const RangeCase& c = boxWalls();
  KdTree tree;
  for (auto _ : state) {
    tree.build(c.points);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(int64_t(state.iterations() * c.points.size()));
  state.counters["bytes/point"] = double(tree.memoryBytes()) / double(c.points.size());
}

// Sums the visited indices so nothing can be optimized away; a query costs what a merge with a
// trivial kernel costs.
template <class Structure>
void runQueries(benchmark::State& state, const Structure& s, float r, bool coherent) {
  const RangeCase& c = boxWalls();
  const std::vector<Point3f>& queries = coherent ? c.coherentQueries : c.queries;
  uint64_t found = 0, sum = 0;
  for (auto _ : state) {
    for (const Point3f& q : queries)
      s.query(q, r, [&](size_t i) {
        ++found;
        sum += i;
      });
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(int64_t(state.iterations() * queries.size()));
  state.counters["time/query"] = benchmark::Counter(
      double(queries.size()),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["found/query"] =
      double(found) / double(state.iterations() * c.queries.size());
}

// Arguments: cell scale, query radius / build radius (both in tenths), coherent order.
void RangeSearchGridQuery(benchmark::State& state) {
  const RangeCase& c = boxWalls();
  RangeGrid grid(gridOptions(state));
  grid.build(c.points.data(), c.points.size(), sizeof(Point3f), c.radius);
  runQueries(state, grid, c.radius * float(state.range(1)) / 10.f, state.range(2) != 0);
}

void RangeSearchKdTreeQuery(benchmark::State& state) {
  const RangeCase& c = boxWalls();
  KdTree tree;
  tree.build(c.points);
  runQueries(state, tree, c.radius * float(state.range(0)) / 10.f, state.range(1) != 0);
}

// The machine is shared: with --benchmark_repetitions=N the minimum over repetitions is the
// figure least disturbed by other processes (reported as the _min aggregate).
double minimum(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

BENCHMARK(RangeSearchGridBuild)
    ->Arg(10)
    ->Arg(20)
    ->Unit(benchmark::kMillisecond)
    ->ComputeStatistics("min", minimum);
BENCHMARK(RangeSearchKdTreeBuild)->Unit(benchmark::kMillisecond)->ComputeStatistics("min", minimum);
BENCHMARK(RangeSearchGridQuery)
    ->ArgsProduct({{10, 20}, {10, 30}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->ComputeStatistics("min", minimum);
BENCHMARK(RangeSearchKdTreeQuery)
    ->ArgsProduct({{10, 30}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->ComputeStatistics("min", minimum);

}  // namespace
}  // namespace pathlab::bench
