// SPPM's visible-point grid (integrators/sppm_grid.h) against brute force: a query visits
// exactly the points whose sphere contains the query point, each once, in input order, with any
// mix of radii, with hash collisions, and for points given out of bounds or unusable.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "integrators/sppm_grid.h"

namespace pathlab {
namespace {

std::vector<uint32_t> bruteForce(const std::vector<VisiblePointGrid::Point>& points,
                                 const Point3f& q) {
  std::vector<uint32_t> ids;
  for (const auto& pt : points)
    if (pt.radius > 0 && distanceSquared(pt.p, q) <= pt.radius * pt.radius) ids.push_back(pt.id);
  return ids;
}

TEST(SppmGrid, QueriesFindExactlyThePointsWhoseSphereContainsThem) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<float> u(-1, 1);
  for (int trial = 0; trial < 4; ++trial) {
    // Points on planes (as visible points lie on surfaces) and in the volume; radii spanning a
    // factor 50, some unusable (zero, negative, NaN position) to be left out.
    std::vector<VisiblePointGrid::Point> points;
    const int n = trial == 0 ? 3 : 5000;  // few points: a tiny table, many collisions
    for (int i = 0; i < n; ++i) {
      Point3f p = i % 3 == 0 ? Point3f(u(rng), -1, u(rng))
                             : i % 3 == 1 ? Point3f(-1, u(rng), u(rng)) : Point3f(u(rng), u(rng), u(rng));
      float r = 0.004f + 0.2f * std::pow(std::abs(u(rng)), 4.f);
      if (i % 97 == 5) r = 0;
      if (i % 89 == 7) r = -0.1f;
      if (i % 101 == 9) p.x = std::nanf("");
      points.push_back({p, r, uint32_t(1000 + i)});
    }
    VisiblePointGrid grid;
    grid.build(points);
    for (int k = 0; k < 4000; ++k) {
      // Queries near the points (inside many spheres) and anywhere, also outside the bounds.
      const auto& near = points[size_t(k) % points.size()];
      Point3f q = k % 2 ? Point3f(near.p.x + 0.05f * u(rng), near.p.y + 0.05f * u(rng),
                                  near.p.z + 0.05f * u(rng))
                        : Point3f(1.5f * u(rng), 1.5f * u(rng), 1.5f * u(rng));
      if (!std::isfinite(q.x)) q.x = 0;
      std::vector<uint32_t> found;
      grid.forEachContaining(q, [&](const VisiblePointGrid::Entry& e) { found.push_back(e.id); });
      ASSERT_EQ(found, bruteForce(points, q)) << "trial " << trial << " query " << k;
    }
  }
}

TEST(SppmGrid, EmptyAndRebuilt) {
  VisiblePointGrid grid;
  grid.build({});
  int visits = 0;
  grid.forEachContaining({0, 0, 0}, [&](const VisiblePointGrid::Entry&) { ++visits; });
  EXPECT_EQ(visits, 0);
  grid.build({{{0, 0, 0}, 0.5f, 7}});
  grid.forEachContaining({0.1f, 0, 0}, [&](const VisiblePointGrid::Entry& e) {
    EXPECT_EQ(e.id, 7u);
    ++visits;
  });
  EXPECT_EQ(visits, 1);
  grid.build({});
  grid.forEachContaining({0.1f, 0, 0}, [&](const VisiblePointGrid::Entry&) { ++visits; });
  EXPECT_EQ(visits, 1);
}

}  // namespace
}  // namespace pathlab
