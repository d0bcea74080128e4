// pbrt-v4's orientation rules on meshes with per-vertex normals (issue 14): ReverseOrientation
// negates the normals (pbrt-v4's TriangleMesh constructor), so the geometric normal — which
// follows the shading normals' side — and the emitting side of an area light flip with it,
// exactly as on a mesh without normals. The failure this guards: a car's glass windshield (a PLY
// with normals under ReverseOrientation) turned into a white panel by total internal reflection.
#include <gtest/gtest.h>

#include "integrators/render_test_util.h"
#include "render/scene.h"

namespace pathlab {
namespace {

// A unit quad in z = 0, wound so that cross(p1 - p0, p2 - p0) = +z, optionally with normals +z.
std::string quad(bool normals) {
  return std::string(R"(Shape "trianglemesh" "point3 P" [ -1 -1 0  1 -1 0  1 1 0  -1 1 0 ]
  "integer indices" [ 0 1 2  0 2 3 ])") +
         (normals ? R"( "normal N" [ 0 0 1  0 0 1  0 0 1  0 0 1 ])" : "") + "\n";
}

Normal3f hitNormal(const std::string& world, Normal3f* ns) {
  const std::string text = R"(LookAt 0 0 5  0 0 0  0 1 0
Camera "perspective"
Film "rgb" "integer xresolution" [ 8 ] "integer yresolution" [ 8 ]
WorldBegin
)" + world;
  auto scene = buildScene(parseSceneString(text, "orientation.pbrt"), RenderOptions());
  SurfaceInteraction si;
  Ray ray{{0.1f, 0.2f, 5}, {0, 0, -1}};
  EXPECT_TRUE(scene->intersect(ray, &si));
  *ns = si.ns;
  return si.n;
}

TEST(Orientation, ReverseOrientationFlipsMeshesWithAndWithoutNormals) {
  for (bool normals : {false, true}) {
    Normal3f ns;
    Normal3f n = hitNormal(quad(normals), &ns);
    EXPECT_GT(n.z, 0.99f) << "normals " << normals;
    EXPECT_GT(ns.z, 0.99f) << "normals " << normals;
    n = hitNormal("ReverseOrientation\n" + quad(normals), &ns);
    EXPECT_LT(n.z, -0.99f) << "normals " << normals;
    EXPECT_LT(ns.z, -0.99f) << "normals " << normals;
    // A handedness-swapping transform flips the geometric normal too; the two cancel.
    n = hitNormal("Scale 1 1 -1\nReverseOrientation\n" + quad(normals), &ns);
    EXPECT_GT(n.z, 0.99f) << "normals " << normals;
  }
}

// The same for a bilinear patch with "N" (pbrt-v4's BilinearPatchMesh negates N too).
TEST(Orientation, ReverseOrientationFlipsBilinearPatchesWithNormals) {
  const std::string patch = R"(Shape "bilinearmesh" "point3 P" [ -1 -1 0  1 -1 0  -1 1 0  1 1 0 ]
  "integer indices" [ 0 1 2 3 ] "normal N" [ 0 0 1  0 0 1  0 0 1  0 0 1 ]
)";
  Normal3f ns;
  Normal3f n = hitNormal(patch, &ns);
  EXPECT_GT(n.z, 0.99f);
  EXPECT_GT(ns.z, 0.99f);
  n = hitNormal("ReverseOrientation\n" + patch, &ns);
  EXPECT_LT(n.z, -0.99f);
  EXPECT_LT(ns.z, -0.99f);
}

// The emitting side of a one-sided area light follows the same rule: seen from +z the quad is
// bright, under ReverseOrientation it is black from +z, whether or not the mesh has normals.
TEST(Orientation, AreaLightEmitsOnTheReversedSide) {
  for (bool normals : {false, true})
    for (bool reverse : {false, true}) {
      const std::string text = R"(LookAt 0 0 5  0 0 0  0 1 0
Camera "perspective" "float fov" [ 10 ]
Film "rgb" "integer xresolution" [ 8 ] "integer yresolution" [ 8 ]
Sampler "independent" "integer pixelsamples" [ 4 ]
Integrator "path" "integer maxdepth" [ 1 ]
WorldBegin
AreaLightSource "diffuse" "rgb L" [ 1 1 1 ]
)" + std::string(reverse ? "ReverseOrientation\n" : "") + quad(normals);
      RenderOptions opt;
      opt.quiet = true;
      double mean = test::channelMean(test::renderText(text, opt).image, 1).mean;
      if (reverse)
        EXPECT_EQ(mean, 0) << "normals " << normals;
      else
        EXPECT_NEAR(mean, 1, 1e-5) << "normals " << normals;
    }
}

}  // namespace
}  // namespace pathlab
