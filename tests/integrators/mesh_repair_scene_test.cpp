// Tolerant mesh loading through the scene builder and the path tracer (issue 14; the rules are
// scene/mesh_repair.h, unit-tested in tests/scene/mesh_repair_test.cpp): a PLY file with NaN
// vertex normals renders (pbrt-v4 renders it; pathlab used to refuse the scene) with no NaN
// sample dropped, exactly as if those vertices had their faces' geometric normal; trianglemesh,
// plymesh and bilinearmesh report what they repaired in one warning at the Shape, and a mesh left
// without faces is skipped, not refused.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>

#include "render/scene.h"
#include "render_test_util.h"

namespace pathlab {
namespace {

class Scratch {
 public:
  Scratch() {
    dir_ = std::filesystem::temp_directory_path() /
           ("pathlab_mesh_repair_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  ~Scratch() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  std::string write(const std::string& name, const std::string& bytes) const {
    std::string p = (dir_ / name).string();
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

 private:
  std::filesystem::path dir_;
};

const float NaN = std::numeric_limits<float>::quiet_NaN();

// A 2 x 2 grid of quads in z = 0 over [-1, 1]^2 (vertex j * 3 + i at (i - 1, j - 1)), facing +z,
// as a binary little-endian PLY with normals. `normal(i)` gives vertex i's normal.
std::string gridPly(const std::function<Normal3f(int)>& normal) {
  std::string body;
  auto put = [&](const void* p, size_t n) { body.append(static_cast<const char*>(p), n); };
  for (int v = 0; v < 9; ++v) {
    Normal3f n = normal(v);
    float rec[6] = {float(v % 3 - 1), float(v / 3 - 1), 0, n.x, n.y, n.z};
    put(rec, sizeof(rec));
  }
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) {
      uint8_t four = 4;
      int32_t a = j * 3 + i, q[4] = {a, a + 1, a + 4, a + 3};
      put(&four, 1);
      put(q, sizeof(q));
    }
  return "ply\nformat binary_little_endian 1.0\nelement vertex 9\nproperty float x\n"
         "property float y\nproperty float z\nproperty float nx\nproperty float ny\n"
         "property float nz\nelement face 4\nproperty list uchar int vertex_indices\n"
         "end_header\n" +
         body;
}

// Vertices 0, 1, 3, 4 (the corners of the quad at x, y < 0, and the centre) have NaN normals
// (`bad`), the others are tilted towards +x.
Normal3f mixedNormal(int v, Normal3f bad) {
  return v == 0 || v == 1 || v == 3 || v == 4 ? bad : normalize(Vec3f(0.5f, 0, 1));
}

std::string sceneText(const std::string& shapes) {
  return R"(LookAt 0 0 4  0 0 0  0 1 0
Camera "perspective" "float fov" [ 40 ]
Film "rgb" "integer xresolution" [ 24 ] "integer yresolution" [ 24 ]
Sampler "independent" "integer pixelsamples" [ 8 ]
Integrator "path" "integer maxdepth" [ 3 ]
WorldBegin
LightSource "point" "rgb I" [ 8 8 8 ] "point3 from" [ 0.5 0.5 3 ]
AttributeBegin
  AreaLightSource "diffuse" "rgb L" [ 2 2 2 ]
  Translate 2 0 3
  ReverseOrientation
  Shape "disk" "float radius" 0.5
AttributeEnd
Material "diffuse" "rgb reflectance" [ 0.6 0.6 0.6 ]
)" + shapes;
}

std::vector<std::string> warningsOf(const std::function<void()>& f) {
  std::vector<std::string> got;
  setWarningSink([&](const std::string& w) { got.push_back(w); });
  f();
  setWarningSink(nullptr);
  return got;
}

RenderOptions quiet() {
  RenderOptions o;
  o.quiet = true;
  o.seed = 3;
  return o;
}

TEST(MeshRepairScene, NaNNormalsRenderAsTheFacesGeometricNormal) {
  Scratch dir;
  dir.write("nan.ply", gridPly([](int v) { return mixedNormal(v, Normal3f(NaN, NaN, NaN)); }));
  dir.write("flat.ply", gridPly([](int v) { return mixedNormal(v, Normal3f(0, 0, 1)); }));
  std::string scene = dir.write(
      "nan.pbrt", sceneText("Shape \"plymesh\" \"string filename\" \"nan.ply\"\n"));
  std::string flat = dir.write(
      "flat.pbrt", sceneText("Shape \"plymesh\" \"string filename\" \"flat.ply\"\n"));

  // One warning, at the Shape (line 15 of the scene), with the file and the count.
  test::RenderResult r;
  std::vector<std::string> w = warningsOf([&] { r = test::renderFile(scene, quiet()); });
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0], scene + ":15:1: warning: plymesh: " + dir.path("nan.ply") +
                      ": 4 vertices with non-finite normals (they use their faces' geometric "
                      "normal)");
  EXPECT_EQ(r.stats.nanSamples, 0u);
  for (size_t i = 0; i < r.image.pixelCount(); ++i)
    ASSERT_TRUE(std::isfinite(r.image.data()[i].r)) << "pixel " << i;
  EXPECT_GT(test::channelMean(r.image, 0).mean, 0.01);

  // The faces here are coplanar, so "the face's geometric normal" is (0, 0, 1) for each: the
  // image is the one of the same mesh with (0, 0, 1) written at those vertices, bit for bit.
  test::RenderResult ref;
  EXPECT_TRUE(warningsOf([&] { ref = test::renderFile(flat, quiet()); }).empty());
  ASSERT_EQ(ref.image.pixelCount(), r.image.pixelCount());
  int differing = 0;
  for (size_t i = 0; i < r.image.pixelCount(); ++i)
    differing += !(r.image.data()[i] == ref.image.data()[i]);
  EXPECT_EQ(differing, 0);

  // At the vertices concerned, the shading normal is the geometric normal: exactly inside the
  // quad whose corners are all NaN, and at the centre vertex (within the barycentrics' round-off)
  // in a quad whose other corners are tilted.
  std::unique_ptr<Scene> s = buildScene(parseSceneFile(scene), quiet());
  SurfaceInteraction si;
  ASSERT_TRUE(s->intersect(Ray{{-0.4f, -0.7f, 4}, {0, 0, -1}}, &si));
  EXPECT_EQ(si.n, Normal3f(0, 0, 1));
  EXPECT_EQ(si.ns, si.n);
  ASSERT_TRUE(s->intersect(Ray{{1e-4f, 2e-4f, 4}, {0, 0, -1}}, &si));
  EXPECT_EQ(si.n, Normal3f(0, 0, 1));
  EXPECT_GT(dot(si.ns, si.n), 1 - 1e-6f) << si.ns.x << " " << si.ns.y << " " << si.ns.z;
  // ... while away from them it is the tilted interpolation.
  ASSERT_TRUE(s->intersect(Ray{{0.9f, 0.8f, 4}, {0, 0, -1}}, &si));
  EXPECT_GT(si.ns.x, 0.3f);
}

TEST(MeshRepairScene, TriangleMeshIndicesAndNormalsAreRepairedWithOneWarning) {
  // Out-of-range index, repeated vertex, collinear vertices, a zero normal: these refused the
  // scene before (index out of range) or went unreported.
  const std::string mesh =
      "Shape \"trianglemesh\" \"point3 P\" [ -1 -1 0  1 -1 0  1 1 0  -1 1 0  0 -1 0 ]\n"
      "  \"integer indices\" [ 0 1 2  0 2 3  0 2 7  1 1 2  0 4 1 ]\n"
      "  \"normal N\" [ 0 0 1  0 0 1  0 0 0  0 0 1  0 0 1 ]\n";
  test::RenderResult r;
  std::vector<std::string> w =
      warningsOf([&] { r = test::renderText(sceneText(mesh), quiet(), "tm.pbrt"); });
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0], "tm.pbrt:15:1: warning: trianglemesh: 1 vertex with a zero-length normal (it "
                  "uses its faces' geometric normal), 1 face with out-of-range vertex indices "
                  "dropped, 2 degenerate faces dropped");
  EXPECT_EQ(r.stats.nanSamples, 0u);

  // NaN cannot be written in a scene file (the tokenizer refuses it), but a converter building
  // the parameter list in code can pass one: a NaN position drops the faces using it.
  SceneDescription desc = parseSceneString(sceneText(mesh), "tm.pbrt");
  Param p;
  p.type = "point3";
  p.name = "P";
  p.numbers = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0, std::nan(""), 0, 0};
  desc.shapes.back().params.add(p);
  std::unique_ptr<Scene> s;
  w = warningsOf([&] { s = buildScene(desc, quiet()); });
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("1 vertex with a non-finite position (1 face using it dropped)"),
            std::string::npos)
      << w[0];
  EXPECT_EQ(s->triangleCount, 2u);
}

TEST(MeshRepairScene, AMeshLeftWithoutFacesIsSkippedNotRefused) {
  Scratch dir;
  std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n2 0 0\n3 0 1 2\n3 0 1 5\n";
  dir.write("line.ply", ply);
  std::string scene = dir.write(
      "s.pbrt", sceneText("Shape \"plymesh\" \"string filename\" \"line.ply\"\n"
                          "Shape \"trianglemesh\" \"point3 P\" [ 0 0 0  1 0 0  0 1 0 ]\n"
                          "  \"integer indices\" [ 0 1 3 ]\n"
                          "Shape \"bilinearmesh\" \"point3 P\" [ 0 0 0  1 0 0  2 0 0  3 0 0 ]\n"
                          "Shape \"sphere\" \"float radius\" 0.5\n"));
  std::unique_ptr<Scene> s;
  std::vector<std::string> w = warningsOf([&] { s = buildScene(parseSceneFile(scene), quiet()); });
  ASSERT_EQ(w.size(), 3u);
  EXPECT_EQ(w[0], scene + ":15:1: warning: plymesh: " + dir.path("line.ply") +
                      ": 1 face with out-of-range vertex indices dropped, 1 degenerate face "
                      "dropped; no faces are left: the shape is skipped");
  EXPECT_EQ(w[1], scene + ":16:1: warning: trianglemesh: 1 face with out-of-range vertex indices "
                          "dropped; no faces are left: the shape is skipped");
  EXPECT_EQ(w[2], scene + ":18:1: warning: bilinearmesh: 1 degenerate patch dropped; no patches "
                          "are left: the shape is skipped");
  EXPECT_EQ(s->triangleCount, 0u);
  SurfaceInteraction si;
  ASSERT_TRUE(s->intersect(Ray{{0, 0, -4}, {0, 0, 1}}, &si));  // the sphere is there
  EXPECT_NEAR(si.p.z, -0.5f, 1e-4f);
}

}  // namespace
}  // namespace pathlab
