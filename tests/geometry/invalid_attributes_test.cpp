// How a triangle mesh uses the markers repairMesh leaves (scene/mesh_repair.h): a vertex normal
// (0, 0, 0) is, in each face, that face's oriented geometric normal; a face with a NaN uv has the
// default parameterization; the transform to render space keeps the marker and renormalizes
// normals whose length under- or overflows in float.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "geometry/triangle.h"
#include "geometry/triangle_mesh.h"
#include "sampling/rng.h"
#include "scene/mesh_repair.h"

namespace pathlab {
namespace {

const float NaN = std::numeric_limits<float>::quiet_NaN();

void expectNear(const Vec3f& a, const Vec3f& b, float tol = 1e-6f) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

TEST(InvalidAttributes, AnInvalidVertexNormalIsTheFacesOrientedNormal) {
  TriangleMesh m;
  m.p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};  // geometric normal +z
  m.indices = {0, 1, 2};
  const Normal3f n1 = normalize(Vec3f(0.6f, 0, 0.8f));
  m.n = {{0, 0, 0}, n1, {0, 0, 1}};
  SurfaceInteraction si;
  // At the vertex concerned the shading normal is the geometric normal.
  triangleInteraction(m, 0, 0, 0, {0, 0, -1}, &si);
  EXPECT_EQ(si.n, Normal3f(0, 0, 1));
  EXPECT_EQ(si.ns, si.n);
  triangleInteraction(m, 0, 1, 0, {0, 0, -1}, &si);
  expectNear(si.ns, n1);
  // Between, the interpolation with the substitute.
  triangleInteraction(m, 0, 0.5f, 0, {0, 0, -1}, &si);
  expectNear(si.ns, normalize(Vec3f(0, 0, 1) * 0.5f + n1 * 0.5f));
  EXPECT_TRUE(isFinite(si.ns));

  // ReverseOrientation (meshFromShape has negated the valid normals): the substitute is the
  // flipped face normal, consistent with them.
  m.reverseOrientation = true;
  m.n = {{0, 0, 0}, -n1, {0, 0, -1}};
  triangleInteraction(m, 0, 0, 0, {0, 0, -1}, &si);
  EXPECT_EQ(si.n, Normal3f(0, 0, -1));
  EXPECT_EQ(si.ns, si.n);
  triangleInteraction(m, 0, 0.5f, 0, {0, 0, -1}, &si);
  expectNear(si.ns, -normalize(Vec3f(0, 0, 1) * 0.5f + n1 * 0.5f));

  // All three invalid: the mesh shades flat, and light sampling uses the same rule.
  m.reverseOrientation = false;
  m.n.assign(3, Normal3f(0, 0, 0));
  RNG rng(5);
  for (int i = 0; i < 100; ++i) {
    float b1 = rng.uniform(), b2 = rng.uniform();
    if (b1 + b2 > 1) b1 = 1 - b1, b2 = 1 - b2;
    triangleInteraction(m, 0, b1, b2, {0, 0, -1}, &si);
    ASSERT_EQ(si.n, Normal3f(0, 0, 1));
    ASSERT_EQ(si.ns, si.n);
  }
  Triangle tri(&m, 0);
  auto ss = tri.sampleArea({0.3f, 0.6f});
  ASSERT_TRUE(ss);
  EXPECT_EQ(ss->n, Normal3f(0, 0, 1));
}

TEST(InvalidAttributes, AFaceWithAnInvalidUVHasTheDefaultParameterization) {
  TriangleMesh m;
  m.p = {{0, 0, 0}, {2, 0, 0}, {2, 4, 0}, {0, 4, 0}};
  m.uv = {{0, 0}, {0, 1}, {1, 1}, {NaN, NaN}};  // u runs along y, v along x
  m.indices = {0, 1, 2, 0, 2, 3};
  SurfaceInteraction si;
  triangleInteraction(m, 0, 0.5f, 0.25f, {0, 0, -1}, &si);  // face 0 keeps its uvs
  EXPECT_NEAR(si.uv.x, 0.25f, 1e-6);
  EXPECT_NEAR(si.uv.y, 0.75f, 1e-6);
  expectNear(si.dpdu, Vec3f(0, 4, 0), 1e-5f);
  // Face 1 uses vertex 3: (0,0), (1,0), (1,1) at its corners, dpdu = p1 - p0.
  triangleInteraction(m, 1, 0.5f, 0.25f, {0, 0, -1}, &si);
  EXPECT_NEAR(si.uv.x, 0.75f, 1e-6);
  EXPECT_NEAR(si.uv.y, 0.25f, 1e-6);
  EXPECT_EQ(si.dpdu, m.p[2] - m.p[0]);
  Point3f p;
  Point2f uv;
  trianglePointUV(m, 1, 0.5f, 0.25f, &p, &uv);  // what an alpha texture reads
  EXPECT_NEAR(uv.x, 0.75f, 1e-6);
  EXPECT_NEAR(uv.y, 0.25f, 1e-6);
  Triangle tri(&m, 1);
  auto ss = tri.sampleArea({0.3f, 0.6f});
  ASSERT_TRUE(ss);
  EXPECT_TRUE(std::isfinite(ss->uv.x) && std::isfinite(ss->uv.y));
}

TEST(InvalidAttributes, TheTransformKeepsTheMarkerAndRenormalizesExtremeNormals) {
  TriangleMesh m;
  m.p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.indices = {0, 1, 2};
  m.n = {{0, 0, 0}, {0, 0, 1e-30f}, {0, 3e30f, 3e30f}};
  m.transform(Transform::scale(2, 2, 2));
  EXPECT_TRUE(isInvalidNormal(m.n[0]));
  expectNear(m.n[1], Vec3f(0, 0, 1));
  expectNear(m.n[2], normalize(Vec3f(0, 1, 1)));
}

}  // namespace
}  // namespace pathlab
