#include "geometry/bilinear_patch_mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "geometry/embree_scene.h"
#include "geometry/triangle.h"
#include "sampling/rng.h"

namespace pathlab {
namespace {

BilinearPatchMesh onePatch(Point3f p00, Point3f p10, Point3f p01, Point3f p11) {
  BilinearPatchMesh m;
  m.p = {p00, p10, p01, p11};
  m.indices = {0, 1, 2, 3};
  return m;
}

TEST(BilinearPatchMesh, PlanarPatchIsTwoTrianglesWithTheSameHitsAsATriangleMesh) {
  // A planar, non-rectangular convex quad.
  BilinearPatchMesh patch = onePatch({0, 0, 0}, {2, 0.2f, 0}, {-0.3f, 1.5f, 0}, {1.8f, 1.9f, 0});
  TriangleMesh tess = tessellateBilinearMesh(patch);
  ASSERT_EQ(tess.triangleCount(), 2);
  EXPECT_TRUE(tess.n.empty());
  auto a = std::make_shared<TriangleMesh>(tess);
  auto b = std::make_shared<TriangleMesh>();
  b->p = patch.p;
  b->indices = {0, 1, 3, 0, 3, 2};  // the same quad written as a trianglemesh
  EmbreeScene sa, sb;
  GeometryRecord ra, rb;
  ra.mesh = a;
  rb.mesh = b;
  sa.top().addMesh(std::move(ra));
  sb.top().addMesh(std::move(rb));
  sa.commit();
  sb.commit();
  RNG rng(3);
  int hitsA = 0, mismatches = 0;
  for (int i = 0; i < 20000; ++i) {
    Ray r{{rng.uniform() * 3 - 0.6f, rng.uniform() * 2.5f - 0.3f, 2},
          {0.2f * (rng.uniform() - 0.5f), 0.2f * (rng.uniform() - 0.5f), -1}, Infinity};
    SurfaceInteraction x, y;
    bool ha = sa.intersect(r, &x), hb = sb.intersect(r, &y);
    hitsA += ha;
    if (ha != hb || (ha && (std::abs(x.t - y.t) > 1e-5f || dot(x.n, y.n) < 0.9999f)))
      ++mismatches;
  }
  EXPECT_GT(hitsA, 5000);
  EXPECT_EQ(mismatches, 0);
}

TEST(BilinearPatchMesh, DefaultUVAndOrientationFollowPbrt) {
  BilinearPatchMesh patch = onePatch({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0});
  TriangleMesh m = tessellateBilinearMesh(patch);
  ASSERT_EQ(m.uv.size(), 4u);
  // Vertices in the order p00 p10 p01 p11 (grid rows of v): uv = parametric (u, v).
  EXPECT_EQ(m.uv[0], Point2f(0, 0));
  EXPECT_EQ(m.uv[1], Point2f(1, 0));
  EXPECT_EQ(m.uv[2], Point2f(0, 1));
  EXPECT_EQ(m.uv[3], Point2f(1, 1));
  // Normal = cross(dp/du, dp/dv) = +z; ReverseOrientation flips it.
  SurfaceInteraction si;
  triangleInteraction(m, 0, 0.2f, 0.1f, {0, 0, -1}, &si);
  EXPECT_GT(si.n.z, 0.999f);
  patch.reverseOrientation = true;
  TriangleMesh r = tessellateBilinearMesh(patch);
  triangleInteraction(r, 0, 0.2f, 0.1f, {0, 0, -1}, &si);
  EXPECT_LT(si.n.z, -0.999f);
}

// The hyperbolic paraboloid z = u v: every tessellated point lies within the documented bound of
// the surface point with the same (u, v) (the grid's uvs are the parameters), and the bound is
// not vacuous (the worst point comes within a factor 2 of it).
TEST(BilinearPatchMesh, NonPlanarPatchStaysWithinTheErrorBound) {
  Point3f p00{0, 0, 0}, p10{1, 0, 0}, p01{0, 1, 0}, p11{1, 1, 1};
  BilinearPatchMesh patch = onePatch(p00, p10, p01, p11);
  int n = bilinearGridResolution(p00, p10, p01, p11);
  ASSERT_GE(n, 2);
  TriangleMesh m = tessellateBilinearMesh(patch);
  EXPECT_EQ(m.triangleCount(), 2 * n * n);
  ASSERT_EQ(m.n.size(), m.p.size());
  float L = std::sqrt(2.f);  // longest edge
  float bound = BilinearRelativeTolerance * L;
  float analytic = length(p00 - p10 - p01 + p11) / (4.f * n * n);
  EXPECT_LE(analytic, bound * 1.0001f);
  RNG rng(11);
  float worst = 0;
  for (int t = 0; t < m.triangleCount(); ++t)
    for (int k = 0; k < 50; ++k) {
      float b1 = rng.uniform(), b2 = rng.uniform();
      if (b1 + b2 > 1) b1 = 1 - b1, b2 = 1 - b2;
      if (k == 0) b1 = b2 = 0.5f;  // edge midpoints carry the largest error
      Point3f p;
      Point2f uv;
      trianglePointUV(m, t, b1, b2, &p, &uv);
      Point3f q = bilinearPoint(p00, p10, p01, p11, uv.x, uv.y);
      worst = std::max(worst, distance(p, q));
    }
  EXPECT_LE(worst, bound * 1.001f);
  EXPECT_GT(worst, 0.5f * analytic);
  // Shading normals are the exact patch normals: at the centre, normalize(-v, -u, 1).
  int centre = (n / 2) * (n + 1) + n / 2;
  if (n % 2 == 0) {
    Vec3f expect = normalize(Vec3f(-0.5f, -0.5f, 1));
    EXPECT_GT(dot(m.n[centre], expect), 0.9999f);
  }
}

TEST(BilinearPatchMesh, ParamsValidation) {
  ParamSet ps;
  EXPECT_THROW(bilinearMeshFromParams(ps, SourceLoc{}), InputError);
}

Param numbers(const std::string& type, const std::string& name, std::vector<double> values) {
  Param p;
  p.type = type;
  p.name = name;
  p.numbers = std::move(values);
  return p;
}

std::vector<std::string> warningsOf(const std::function<void()>& f) {
  std::vector<std::string> got;
  setWarningSink([&](const std::string& w) { got.push_back(w); });
  f();
  setWarningSink(nullptr);
  return got;
}

// The rules of scene/mesh_repair.h on "bilinearmesh" parameters (issue 14), which used to refuse
// out-of-range indices and non-finite positions. The tokenizer refuses NaN in a scene file, so
// the NaN values here come from the parameter list built in code (as a converter might).
TEST(BilinearPatchMesh, ParamsAreRepairedWithOneWarning) {
  const double nan = std::nan("");
  ParamSet ps;
  ps.add(numbers("point3", "P", {0, 0, 0,  1, 0, 0,  0, 1, 0,  1, 1, 0,  2, 0, 0,  3, 0, 0,
                                 nan, 0, 0}));
  ps.add(numbers("integer", "indices", {0, 1, 2, 3,  0, 1, 4, 5,  0, 1, 2, 7,  0, 6, 2, 3}));
  ps.add(numbers("normal", "N", {nan, 0, 1,  0, 0, 1,  0, 0, 0,  0, 0, 1,  0, 0, 1,  0, 0, 1,
                                 0, 0, 1}));
  ps.add(numbers("point2", "uv", {0, 0,  1, 0,  0, 1,  nan, 1,  0, 0,  0, 0,  0, 0}));
  BilinearPatchMesh m;
  std::vector<std::string> w =
      warningsOf([&] { m = bilinearMeshFromParams(ps, SourceLoc{"s.pbrt", 3, 1}); });
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0], "s.pbrt:3:1: warning: bilinearmesh: 1 vertex with a non-finite normal and 1 "
                  "with a zero-length normal (they use their patches' geometric normal), 1 "
                  "vertex with a non-finite uv (patches using it take the default uv "
                  "parameterization), 1 vertex with a non-finite position (1 patch using it "
                  "dropped), 1 patch with out-of-range vertex indices dropped, 1 degenerate "
                  "patch dropped");
  EXPECT_EQ(m.indices, (std::vector<int>{0, 1, 2, 3}));
  for (const Point3f& q : m.p) EXPECT_TRUE(isFinite(q));

  // Everything dropped: a warning, and an empty mesh (the shape is skipped), not an error.
  ParamSet bad;
  bad.add(numbers("point3", "P", {0, 0, 0,  1, 0, 0,  2, 0, 0,  3, 0, 0}));
  w = warningsOf([&] { m = bilinearMeshFromParams(bad, SourceLoc{"s.pbrt", 4, 1}); });
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0], "s.pbrt:4:1: warning: bilinearmesh: 1 degenerate patch dropped; no patches are "
                  "left: the shape is skipped");
  EXPECT_EQ(m.patchCount(), 0);
  EXPECT_EQ(tessellateBilinearMesh(m).triangleCount(), 0);
}

TEST(BilinearPatchMesh, InvalidCornerNormalsAndUVsTakeThePatchsOwn) {
  BilinearPatchMesh patch = onePatch({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0});
  const Normal3f tilted = normalize(Vec3f(0.3f, 0, 1));
  patch.n = {{0, 0, 0}, tilted, tilted, tilted};  // corner p00 marked invalid
  const float nan = std::nanf("");
  patch.uv = {{0.5f, 0.5f}, {nan, nan}, {0.5f, 0.5f}, {0.5f, 0.5f}};
  TriangleMesh m = tessellateBilinearMesh(patch);
  ASSERT_EQ(m.n.size(), 4u);
  EXPECT_EQ(m.n[0], Normal3f(0, 0, 1));  // the patch's own normal at p00
  EXPECT_EQ(m.n[1], tilted);
  // An invalid uv at one corner: the whole patch has the parametric (u, v).
  EXPECT_EQ(m.uv[0], Point2f(0, 0));
  EXPECT_EQ(m.uv[1], Point2f(1, 0));
  EXPECT_EQ(m.uv[3], Point2f(1, 1));
  SurfaceInteraction si;
  triangleInteraction(m, 0, 0, 0, {0, 0, -1}, &si);  // at p00: shading normal = geometric
  EXPECT_EQ(si.ns, si.n);
  EXPECT_EQ(si.n, Normal3f(0, 0, 1));
}

}  // namespace
}  // namespace pathlab
