// repairMesh (scene/mesh_repair.h): each rule, the counts, the order they are applied in, and the
// one warning they become. The PLY reader's use of it is in ply_reader_test.cpp, trianglemesh's
// and the render-level consequences in tests/integrators/mesh_repair_scene_test.cpp,
// bilinearmesh's in tests/geometry/bilinear_patch_mesh_test.cpp.
#include "scene/mesh_repair.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace pathlab {
namespace {

const float NaN = std::numeric_limits<float>::quiet_NaN();

// Two triangles sharing the edge 0-2 of the unit square in z = 0.
struct Square {
  std::vector<Point3f> p{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  std::vector<Normal3f> n;
  std::vector<Point2f> uv;
  std::vector<int> indices{0, 1, 2, 0, 2, 3};
  MeshRepairCounts repair() { return repairMesh(p, n, uv, indices, 3); }
};

TEST(MeshRepair, ACleanMeshIsUntouched) {
  Square m;
  m.n.assign(4, Normal3f(0, 0, 1));
  m.uv = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  MeshRepairCounts c = m.repair();
  EXPECT_FALSE(c.any());
  EXPECT_EQ(c.facesKept, 2);
  EXPECT_EQ(m.indices, (std::vector<int>{0, 1, 2, 0, 2, 3}));
  EXPECT_EQ(meshRepairMessage(c), "");
}

TEST(MeshRepair, NonFiniteNormalsBecomeTheZeroMarkerAndZeroOnesAreCounted) {
  Square m;
  m.n = {{NaN, 0, 1}, {0, 0, 1}, {0, Infinity, 0}, {0, 0, 0}};
  MeshRepairCounts c = m.repair();
  EXPECT_EQ(c.nonFiniteNormals, 2);
  EXPECT_EQ(c.zeroNormals, 1);
  EXPECT_EQ(m.n[0], Normal3f(0, 0, 0));
  EXPECT_EQ(m.n[1], Normal3f(0, 0, 1));
  EXPECT_EQ(m.n[2], Normal3f(0, 0, 0));
  for (const Normal3f& n : m.n) EXPECT_TRUE(isFinite(n));
  EXPECT_TRUE(isInvalidNormal(m.n[0]) && isInvalidNormal(m.n[3]) && !isInvalidNormal(m.n[1]));
  // Tiny is not zero: a normal of the file's own scale is kept (the transform renormalizes it).
  Square t;
  t.n.assign(4, Normal3f(0, 0, 1e-30f));
  EXPECT_FALSE(t.repair().any());
  // Faces are not affected by their normals.
  EXPECT_EQ(c.facesKept, 2);
}

TEST(MeshRepair, NonFiniteUVsBecomeTheNaNMarker) {
  Square m;
  m.uv = {{0, 0}, {Infinity, 0}, {1, NaN}, {0, 1}};
  MeshRepairCounts c = m.repair();
  EXPECT_EQ(c.nonFiniteUVs, 2);
  EXPECT_TRUE(isInvalidUV(m.uv[1]) && std::isnan(m.uv[1].y));
  EXPECT_TRUE(isInvalidUV(m.uv[2]) && std::isnan(m.uv[2].x));
  EXPECT_FALSE(isInvalidUV(m.uv[0]) || isInvalidUV(m.uv[3]));
  EXPECT_EQ(c.facesKept, 2);
}

TEST(MeshRepair, NonFinitePositionsDropTheFacesUsingThemAndAreOverwritten) {
  Square m;
  m.p.push_back({NaN, 0, 0});  // vertex 4
  m.indices.insert(m.indices.end(), {0, 4, 1, 4, 2, 3});
  MeshRepairCounts c = m.repair();
  EXPECT_EQ(c.nonFinitePositions, 1);
  EXPECT_EQ(c.facesWithNonFinitePositions, 2);
  EXPECT_EQ(c.facesKept, 2);
  EXPECT_EQ(m.indices, (std::vector<int>{0, 1, 2, 0, 2, 3}));
  // Moved onto the first vertex of the first kept face: no array holds a non-finite value, and
  // bounds over all vertices do not grow.
  EXPECT_EQ(m.p[4], m.p[0]);
}

TEST(MeshRepair, OutOfRangeIndicesDropTheirFaces) {
  Square m;
  m.indices = {0, 1, 2, 0, -1, 3, 4, 2, 3, 0, 2, 3};
  MeshRepairCounts c = m.repair();
  EXPECT_EQ(c.facesOutOfRange, 2);
  EXPECT_EQ(m.indices, (std::vector<int>{0, 1, 2, 0, 2, 3}));  // order kept
}

TEST(MeshRepair, DegenerateTrianglesAreDroppedButSmallOnesKept) {
  Square m;
  m.p.push_back({2, 0, 0});  // 4: collinear with 0 and 1
  m.p.push_back({1e-20f, 0, 0});
  m.p.push_back({0, 1e-20f, 0});  // 5, 6: a tiny triangle with 0; its float cross underflows
  m.indices = {0, 1, 1,  2, 2, 2,  0, 1, 4,  0, 5, 6,  0, 2, 3};
  MeshRepairCounts c = m.repair();
  EXPECT_EQ(c.degenerateFaces, 3);
  EXPECT_EQ(m.indices, (std::vector<int>{0, 5, 6, 0, 2, 3}));
}

TEST(MeshRepair, EachDroppedFaceIsCountedOnceUnderTheFirstRuleItBreaks) {
  Square m;
  m.p.push_back({NaN, NaN, NaN});  // 4
  // out of range and non-finite; non-finite and repeated; repeated only.
  m.indices = {4, 9, 1,  4, 4, 1,  0, 0, 1};
  MeshRepairCounts c = m.repair();
  EXPECT_EQ(c.facesOutOfRange, 1);
  EXPECT_EQ(c.facesWithNonFinitePositions, 1);
  EXPECT_EQ(c.degenerateFaces, 1);
  EXPECT_EQ(c.facesKept, 0);
  EXPECT_TRUE(c.nothingLeft());
  EXPECT_TRUE(m.indices.empty());
  EXPECT_EQ(m.p[4], Point3f(0, 0, 0));  // nothing kept to move it onto
}

TEST(MeshRepair, BilinearPatchesAreDroppedOnlyForNoArea) {
  std::vector<Point3f> p{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 0, 0}, {3, 0, 0},
                         {NaN, 0, 0}};
  std::vector<Normal3f> n;
  std::vector<Point2f> uv;
  std::vector<int> indices{
      0, 1, 2, 3,  // a square: kept
      0, 0, 2, 3,  // one collapsed edge: a triangle-shaped patch, kept
      0, 1, 4, 5,  // four collinear corners: no area
      0, 1, 1, 1,  // two distinct points: no area
      0, 1, 2, 7,  // out of range
      0, 1, 2, 6,  // non-finite position
  };
  MeshRepairCounts c = repairMesh(p, n, uv, indices, 4);
  EXPECT_EQ(c.degenerateFaces, 2);
  EXPECT_EQ(c.facesOutOfRange, 1);
  EXPECT_EQ(c.facesWithNonFinitePositions, 1);
  EXPECT_EQ(c.facesKept, 2);
  EXPECT_EQ(indices, (std::vector<int>{0, 1, 2, 3, 0, 0, 2, 3}));
  EXPECT_EQ(meshRepairMessage(c),
            "1 vertex with a non-finite position (1 patch using it dropped), 1 patch with "
            "out-of-range vertex indices dropped, 2 degenerate patches dropped");
}

TEST(MeshRepair, TheMessageNamesEveryKindOnce) {
  MeshRepairCounts c;
  c.nonFiniteNormals = 241;
  c.degenerateFaces = 3;
  c.facesKept = 10;
  EXPECT_EQ(meshRepairMessage(c),
            "241 vertices with non-finite normals (they use their faces' geometric normal), "
            "3 degenerate faces dropped");
  c = MeshRepairCounts();
  c.nonFiniteNormals = 2;
  c.zeroNormals = 1;
  c.nonFiniteUVs = 1;
  c.nonFinitePositions = 2;
  c.facesWithNonFinitePositions = 5;
  c.facesOutOfRange = 1;
  c.facesKept = 1;
  EXPECT_EQ(meshRepairMessage(c),
            "2 vertices with non-finite normals and 1 with a zero-length normal (they use their "
            "faces' geometric normal), 1 vertex with a non-finite uv (faces using it take the "
            "default uv parameterization), 2 vertices with non-finite positions (5 faces using "
            "them dropped), 1 face with out-of-range vertex indices dropped");
  c = MeshRepairCounts();
  c.zeroNormals = 1;
  c.nonFiniteUVs = 4;
  c.facesKept = 1;
  EXPECT_EQ(meshRepairMessage(c),
            "1 vertex with a zero-length normal (it uses its faces' geometric normal), 4 "
            "vertices with non-finite uvs (faces using them take the default uv "
            "parameterization)");
  c = MeshRepairCounts();
  c.degenerateFaces = 1;
  EXPECT_TRUE(c.nothingLeft());
  EXPECT_EQ(meshRepairMessage(c), "1 degenerate face dropped; no faces are left: the shape is "
                                  "skipped");
}

TEST(MeshRepair, OneWarningAtTheShapeWithThePrefix) {
  std::vector<std::string> got;
  setWarningSink([&](const std::string& w) { got.push_back(w); });
  Square m;
  m.n = {{NaN, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  m.indices.insert(m.indices.end(), {1, 1, 2});
  warnMeshRepairs(SourceLoc{"scene.pbrt", 7, 1}, "plymesh: models/m.ply: ", m.repair());
  Square clean;
  warnMeshRepairs(SourceLoc{"scene.pbrt", 8, 1}, "plymesh: models/n.ply: ", clean.repair());
  setWarningSink(nullptr);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0], "scene.pbrt:7:1: warning: plymesh: models/m.ply: 1 vertex with a non-finite "
                    "normal (it uses its faces' geometric normal), 1 degenerate face dropped");
}

}  // namespace
}  // namespace pathlab
