// RangeGrid against brute force: every query must return exactly the points with
// distanceSquared(point, p) <= r*r, each once. Fixed seeds; the point sets are the cases where a
// hashed grid goes wrong: points and queries exactly on cell borders and at distance exactly r,
// query radii above the build radius, duplicates, far outliers, non-finite points, and a table so
// small that many cells share a bucket.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "path/range_grid.h"
#include "sampling/rng.h"

namespace pathlab {
namespace {

std::vector<size_t> bruteForce(const std::vector<Point3f>& pts, const Point3f& p, float r) {
  std::vector<size_t> out;
  if (!(r >= 0)) return out;
  for (size_t i = 0; i < pts.size(); ++i)
    if (distanceSquared(pts[i], p) <= r * r) out.push_back(i);
  return out;
}

std::vector<size_t> gridQuery(const RangeGrid& grid, const Point3f& p, float r) {
  std::vector<size_t> out;
  grid.query(p, r, [&](size_t i) { out.push_back(i); });
  return out;
}

// Compares one query; returns false (after reporting) on the first mismatch so a broken build
// does not print thousands of failures.
bool sameAsBruteForce(const RangeGrid& grid, const std::vector<Point3f>& pts, const Point3f& p,
                      float r) {
  std::vector<size_t> got = gridQuery(grid, p, r);
  std::sort(got.begin(), got.end());
  bool dup = std::adjacent_find(got.begin(), got.end()) != got.end();
  EXPECT_FALSE(dup) << "duplicate visit at p=(" << p.x << "," << p.y << "," << p.z << ") r=" << r;
  std::vector<size_t> want = bruteForce(pts, p, r);
  EXPECT_EQ(got, want) << "at p=(" << p.x << "," << p.y << "," << p.z << ") r=" << r;
  return !dup && got == want;
}

Point3f uniformIn(RNG& rng, const Point3f& lo, const Point3f& hi) {
  return {lerp(rng.uniform(), lo.x, hi.x), lerp(rng.uniform(), lo.y, hi.y),
          lerp(rng.uniform(), lo.z, hi.z)};
}

// Query points for a point set: uniform in (slightly beyond) the bounds, exactly on points,
// exactly on cell borders of both cell sizes, and at distance r from a point along an axis (so
// the squared distance is r*r up to one rounding, both sides of the test's boundary).
std::vector<Point3f> queriesFor(const std::vector<Point3f>& pts, float buildRadius, float r,
                                RNG& rng, int n) {
  Bounds3f b;  // of the finite points, as the grid's
  for (const Point3f& q : pts)
    if (isFinite(q)) b.extend(q);
  Point3f pad{buildRadius, buildRadius, buildRadius};
  std::vector<Point3f> qs;
  for (int i = 0; i < n; ++i) {
    const Point3f& base = pts[rng.uniformU32() % pts.size()];
    switch (i % 4) {
      case 0: qs.push_back(uniformIn(rng, b.pMin - pad, b.pMax + pad)); break;
      case 1: qs.push_back(base); break;
      case 2: {
        // On a border of the grid of cell size buildRadius (and so of 2 * buildRadius for even
        // k) along one or more axes.
        Point3f q = base;
        for (int a = 0; a < 3; ++a)
          if (rng.uniform() < 0.6f)
            q[a] = b.pMin[a] + std::round((q[a] - b.pMin[a]) / buildRadius) * buildRadius;
        qs.push_back(q);
        break;
      }
      default: {
        Point3f q = base;
        q[int(rng.uniformU32() % 3)] += rng.uniform() < 0.5f ? r : -r;
        qs.push_back(q);
      }
    }
  }
  return qs;
}

// For each cell scale and query radius (0, below, at and 3x above the build radius), all
// queries must match brute force.
void checkPointSet(const std::vector<Point3f>& pts, float buildRadius, uint64_t seed,
                   int queries = 1500, size_t tableSize = 0) {
  for (float scale : {1.f, 2.f}) {
    RangeGrid grid(RangeGrid::Options{scale, tableSize});
    grid.build(pts.data(), pts.size(), sizeof(Point3f), buildRadius);
    ASSERT_EQ(grid.size(), pts.size());
    for (float rf : {0.f, 0.5f, 1.f, 3.f}) {
      float r = rf * buildRadius;
      RNG rng(seed, uint64_t(rf * 4 + scale));
      for (const Point3f& q : queriesFor(pts, buildRadius, r, rng, queries))
        if (!sameAsBruteForce(grid, pts, q, r)) {
          ADD_FAILURE() << "cell scale " << scale << ", r = " << rf << " x build radius";
          return;
        }
    }
  }
}

TEST(RangeGrid, EmptyGridFindsNothing) {
  RangeGrid grid;
  grid.build(nullptr, 0, sizeof(Point3f), 0.1f);
  EXPECT_EQ(grid.size(), 0u);
  EXPECT_TRUE(gridQuery(grid, {0, 0, 0}, 10.f).empty());
  EXPECT_TRUE(gridQuery(grid, {0, 0, 0}, Infinity).empty());
  RangeGrid unbuilt;
  EXPECT_TRUE(gridQuery(unbuilt, {0, 0, 0}, 1.f).empty());
  EXPECT_EQ(unbuilt.size(), 0u);
}

TEST(RangeGrid, UniformPointsMatchBruteForce) {
  RNG rng(1);
  std::vector<Point3f> pts(20000);
  for (Point3f& p : pts) p = uniformIn(rng, {-1, -2, 0.5f}, {3, 1, 2});
  checkPointSet(pts, 0.05f, 11);
}

// Light vertices sit on surfaces: points on the six walls of a box, half of them in tight
// Gaussian-like clusters (caustics, the area around a light), so some cells are crowded and
// most are empty.
TEST(RangeGrid, ClusteredPointsOnPlanesMatchBruteForce) {
  RNG rng(2);
  std::vector<Point3f> pts;
  std::vector<Point3f> centers;
  for (int c = 0; c < 12; ++c) centers.push_back(uniformIn(rng, {0, 0, 0}, {1, 1, 1}));
  for (int i = 0; i < 30000; ++i) {
    Point3f p;
    if (i % 2 == 0) {
      p = uniformIn(rng, {0, 0, 0}, {1, 1, 1});
    } else {
      const Point3f& c = centers[rng.uniformU32() % centers.size()];
      // Sum of uniforms: a cheap bell of width ~0.02.
      for (int a = 0; a < 3; ++a)
        p[a] = c[a] + 0.02f * (rng.uniform() + rng.uniform() + rng.uniform() - 1.5f);
    }
    int axis = int(rng.uniformU32() % 3);
    p[axis] = rng.uniform() < 0.5f ? 0.f : 1.f;  // onto a wall
    pts.push_back(p);
  }
  checkPointSet(pts, 0.01f, 12);
}

// A lattice whose spacing divides the cell size: many points lie exactly on cell borders, and
// with r a multiple of the spacing many lie at distance exactly r (all values are exact in
// float, so the squared distances are exactly r*r).
TEST(RangeGrid, LatticePointsOnCellBordersMatchBruteForce) {
  std::vector<Point3f> pts;
  for (int x = 0; x <= 16; ++x)
    for (int y = 0; y <= 16; ++y)
      for (int z = 0; z <= 8; ++z) pts.push_back({x * 0.125f, y * 0.125f, z * 0.125f});
  for (float buildRadius : {0.25f, 0.125f}) {
    checkPointSet(pts, buildRadius, 13);
    // Every lattice point as a query, at radii that are lattice distances.
    for (float scale : {1.f, 2.f}) {
      RangeGrid grid(RangeGrid::Options{scale, 0});
      grid.build(pts.data(), pts.size(), sizeof(Point3f), buildRadius);
      for (float r : {0.f, 0.125f, 0.25f, 0.5f, 0.75f})
        for (const Point3f& q : pts)
          if (!sameAsBruteForce(grid, pts, q, r)) return;
    }
  }
}

TEST(RangeGrid, DuplicatePositionsAreEachReported) {
  RNG rng(3);
  std::vector<Point3f> pts;
  std::vector<Point3f> sites;
  for (int i = 0; i < 50; ++i) sites.push_back(uniformIn(rng, {0, 0, 0}, {1, 1, 1}));
  for (int i = 0; i < 5000; ++i) pts.push_back(sites[rng.uniformU32() % sites.size()]);
  checkPointSet(pts, 0.1f, 14);
  // All points at one position: a single cell, extent zero.
  std::vector<Point3f> same(777, Point3f{0.3f, -0.2f, 5});
  RangeGrid grid;
  grid.build(same.data(), same.size(), sizeof(Point3f), 0.01f);
  EXPECT_EQ(gridQuery(grid, same[0], 0.f).size(), 777u);
  EXPECT_TRUE(sameAsBruteForce(grid, same, same[0] + Vec3f{0.01f, 0, 0}, 0.01f));
  EXPECT_TRUE(gridQuery(grid, same[0] + Vec3f{0.02f, 0, 0}, 0.01f).empty());
}

// Far outliers (|p| ~ 1e6 with a build radius of 1e-3: ~1e9 cells along an axis, beyond the
// clamp) next to a dense cluster; queries around both.
TEST(RangeGrid, FarOutliersMatchBruteForce) {
  RNG rng(4);
  std::vector<Point3f> pts;
  for (int i = 0; i < 8000; ++i) pts.push_back(uniformIn(rng, {0, 0, 0}, {0.1f, 0.1f, 0.1f}));
  for (int i = 0; i < 200; ++i) {
    Point3f far = uniformIn(rng, {-1e6f, -1e6f, -1e6f}, {1e6f, 1e6f, 1e6f});
    pts.push_back(far);
    pts.push_back(far + Vec3f{0.0005f, 0, 0});  // a neighbour the query must find
  }
  pts.push_back({1e6f, 1e6f, 1e6f});
  pts.push_back({-1e6f, 0, 1e6f});
  checkPointSet(pts, 1e-3f, 15, 3000);
  // A radius wide enough to cover everything (the scan-all path) and an infinite one.
  RangeGrid grid;
  grid.build(pts.data(), pts.size(), sizeof(Point3f), 1e-3f);
  EXPECT_TRUE(sameAsBruteForce(grid, pts, {0, 0, 0}, 4e6f));
  EXPECT_TRUE(sameAsBruteForce(grid, pts, {0, 0, 0}, Infinity));
}

// Far from the origin a float's spacing is a sizeable part of r (at 1000, 2^-14 ~ r / 16):
// p - r and p + r round, and the box must still contain every point the test accepts.
TEST(RangeGrid, PointsFarFromTheOriginMatchBruteForce) {
  RNG rng(9);
  std::vector<Point3f> pts(10000);
  for (Point3f& p : pts) p = uniformIn(rng, {1000, -2000, 3000}, {1000.5f, -1999.5f, 3000.5f});
  checkPointSet(pts, 1e-3f, 18, 2000);
}

// NaN and Inf points are never within a finite r (brute force agrees); they must not disturb
// the cells of the finite points.
TEST(RangeGrid, NonFinitePointsMatchBruteForce) {
  RNG rng(5);
  std::vector<Point3f> pts;
  for (int i = 0; i < 3000; ++i) pts.push_back(uniformIn(rng, {0, 0, 0}, {1, 1, 1}));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  pts.push_back({nan, 0.5f, 0.5f});
  pts.push_back({Infinity, 0.5f, 0.5f});
  pts.push_back({0.5f, -Infinity, 0.5f});
  checkPointSet(pts, 0.05f, 16, 600);
  RangeGrid grid;
  grid.build(pts.data(), pts.size(), sizeof(Point3f), 0.05f);
  EXPECT_TRUE(gridQuery(grid, {nan, 0, 0}, 0.1f).empty());
  EXPECT_TRUE(gridQuery(grid, {0.5f, 0.5f, 0.5f}, -1.f).empty());
  EXPECT_TRUE(sameAsBruteForce(grid, pts, {0.5f, 0.5f, 0.5f}, Infinity));
}

// A table of 1..64 buckets for thousands of occupied cells: most cells of a query share a bucket
// with another cell of the same query (or with far cells), so any missing deduplication shows.
TEST(RangeGrid, HashCollisionsProduceNoDuplicatesOrMisses) {
  RNG rng(6);
  std::vector<Point3f> pts(6000);
  for (Point3f& p : pts) p = uniformIn(rng, {0, 0, 0}, {1, 1, 1});
  for (size_t table : {1u, 2u, 3u, 8u, 64u}) {
    SCOPED_TRACE(testing::Message() << "table size " << table);
    checkPointSet(pts, 0.04f, 17, 800, table);
  }
}

// Points inside a larger record, addressed through the stride, as light vertices are.
TEST(RangeGrid, StridedPointsReportOriginalIndices) {
  struct Vertex {
    double weight;
    Point3f p;
    int depth;
  };
  RNG rng(7);
  std::vector<Vertex> verts(4000);
  std::vector<Point3f> pts;
  for (Vertex& v : verts) {
    v.p = uniformIn(rng, {0, 0, 0}, {1, 1, 1});
    pts.push_back(v.p);
  }
  RangeGrid grid;
  grid.build(&verts[0].p, verts.size(), sizeof(Vertex), 0.05f);
  for (int i = 0; i < 500; ++i)
    if (!sameAsBruteForce(grid, pts, uniformIn(rng, {0, 0, 0}, {1, 1, 1}), 0.05f)) return;
}

// The visit order is a function of the points and the query only: a fresh grid and a rebuilt
// one (whose memory held another point set before) report the same sequences, and rebuilding
// with the same count allocates nothing new.
TEST(RangeGrid, DeterministicOrderAndRebuild) {
  RNG rng(8);
  std::vector<Point3f> a(5000), b(5000);
  for (Point3f& p : a) p = uniformIn(rng, {0, 0, 0}, {1, 1, 1});
  for (Point3f& p : b) p = uniformIn(rng, {-5, -5, -5}, {0, 0, 0});
  RangeGrid fresh, reused;
  fresh.build(a.data(), a.size(), sizeof(Point3f), 0.05f);
  reused.build(b.data(), b.size(), sizeof(Point3f), 0.2f);
  size_t bytes = reused.memoryBytes();
  reused.build(a.data(), a.size(), sizeof(Point3f), 0.05f);
  EXPECT_EQ(reused.memoryBytes(), bytes);
  EXPECT_GE(bytes, a.size() * (sizeof(Point3f) + sizeof(uint32_t)));
  for (int i = 0; i < 500; ++i) {
    Point3f q = uniformIn(rng, {0, 0, 0}, {1, 1, 1});
    float r = i % 2 ? 0.05f : 0.15f;
    ASSERT_EQ(gridQuery(fresh, q, r), gridQuery(reused, q, r));
  }
  // Shrinking to fewer points works and reports the new size.
  reused.build(a.data(), 10, sizeof(Point3f), 0.05f);
  EXPECT_EQ(reused.size(), 10u);
  std::vector<Point3f> ten(a.begin(), a.begin() + 10);
  EXPECT_TRUE(sameAsBruteForce(reused, ten, a[3], 2.f));
}

}  // namespace
}  // namespace pathlab
