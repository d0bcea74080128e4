// The default merging radius of vcm / bpm / ppm (integrators/merge_radius.h): a pixel's footprint
// at the first hit, measured exactly where the geometry makes it known (orthographic: the pixel
// spacing; perspective facing a plane: distance x pixel angle), blind to geometry out of view
// (the classroom's exterior made SmallVCM's scene-radius default 13x too large), and, on the
// real scene that showed the leak, vcm agrees with BDPT again.
#include <gtest/gtest.h>

#include <cmath>

#include "integrators/merge_radius.h"
#include "integrators/render_test_util.h"
#include "render/scene.h"
#include "support/box_scene.h"

namespace pathlab {
namespace {

using test::RenderResult;

std::unique_ptr<Scene> build(const std::string& text) {
  return buildScene(parseSceneString(text, "radius.pbrt"), RenderOptions());
}

// A large diffuse plane at z = 5 facing the camera at the origin.
const char* kPlaneAt5 = R"(
WorldBegin
Material "diffuse"
Shape "trianglemesh" "point3 P" [ -100 -100 5  100 -100 5  100 100 5  -100 100 5 ]
  "integer indices" [ 0 1 2  0 2 3 ]
)";

TEST(MergeRadius, OrthographicFootprintIsThePixelSpacing) {
  // Screen window [-1, 1]^2 over 64 pixels: 2/64 world units per pixel, at any depth.
  auto scene = build(std::string(R"(LookAt 0 0 0  0 0 1  0 1 0
Camera "orthographic"
Film "rgb" "integer xresolution" [ 64 ] "integer yresolution" [ 64 ])") + kPlaneAt5);
  std::optional<float> fp = medianPixelFootprint(*scene);
  ASSERT_TRUE(fp);
  EXPECT_NEAR(*fp, 2.0 / 64, 1e-5);
}

TEST(MergeRadius, PerspectiveFootprintIsDistanceTimesPixelAngle) {
  // fov 10 degrees over 64 pixels at distance 5: 5 * 2 tan(5 deg) / 64 on the axis; off the
  // axis the two rays' points at the same distance along them are closer by cos(angle) <= 1, by
  // at most 0.4% here (the median pixel is nearer the axis than that).
  auto scene = build(std::string(R"(LookAt 0 0 0  0 0 1  0 1 0
Camera "perspective" "float fov" [ 10 ]
Film "rgb" "integer xresolution" [ 64 ] "integer yresolution" [ 64 ])") + kPlaneAt5);
  std::optional<float> fp = medianPixelFootprint(*scene);
  ASSERT_TRUE(fp);
  double onAxis = 5 * 2 * std::tan(5 * M_PI / 180) / 64;
  EXPECT_LE(*fp, onAxis * (1 + 1e-5));
  EXPECT_GE(*fp, onAxis * 0.996);
}

TEST(MergeRadius, NothingInViewHasNoFootprint) {
  auto scene = build(R"(LookAt 0 0 0  0 0 1  0 1 0
Camera "perspective"
Film "rgb" "integer xresolution" [ 16 ] "integer yresolution" [ 16 ]
WorldBegin
AttributeBegin
  Translate 0 0 -10  # behind the camera
  Shape "sphere"
AttributeEnd
)");
  EXPECT_FALSE(medianPixelFootprint(*scene));
}

double figure(const RenderResult& r, const std::string& name) {
  for (const auto& [n, v] : r.stats.figures)
    if (n == name) return v;
  ADD_FAILURE() << "no figure " << name;
  return -1;
}

// A huge plane far behind the camera changes the scene's bounding sphere by a factor of ~1000
// (SmallVCM's default radius with it) but not a pixel of what the camera sees: the default radius
// must not move, and it is radiusfactor (0.5) footprints.
TEST(MergeRadius, VcmDefaultIgnoresGeometryOutOfView) {
  const std::string opts = R"(Film "rgb" "integer xresolution" [ 32 ] "integer yresolution" [ 32 ]
Sampler "independent" "integer pixelsamples" [ 1 ])";
  const std::string box = test::closedBoxScene(opts);
  const std::string far = box + R"(Shape "trianglemesh"
  "point3 P" [ -2000 -2000 -1000  2000 -2000 -1000  2000 2000 -1000  -2000 2000 -1000 ]
  "integer indices" [ 0 1 2  0 2 3 ])";
  RenderOptions opt;
  opt.integrator = "vcm";
  RenderResult a = test::renderText(box, opt), b = test::renderText(far, opt);
  EXPECT_EQ(figure(a, "radius_initial"), figure(b, "radius_initial"));
  EXPECT_FLOAT_EQ(figure(a, "radius_initial"), 0.5f * figure(a, "pixel_footprint"));  // default
  EXPECT_GT(figure(a, "pixel_footprint"), 0);
  const Bounds3f bounds = build(far)->bounds;  // (the plane did enlarge the bounds)
  EXPECT_GT(distance(bounds.pMin, bounds.pMax), 1e3);

  opt.set = {{"radiusfactor", "2.5"}};
  RenderResult c = test::renderText(box, opt);
  EXPECT_FLOAT_EQ(figure(c, "radius_initial"), 2.5f * figure(a, "pixel_footprint"));
}

// The real scene that showed the leak (docs/vcm.md): on Bitterli's classroom the scene-radius
// default gave r_1 = 0.47 m, and vcm's image was 3% (160x120) to 12% (80x60) brighter than
// BDPT's. vcm and BDPT with the same seed share their subpaths, so the per-seed difference of
// their image means is a paired estimate of vcm's bias with a small spread; over 4 seeds it must
// be within 6 of its standard errors of zero and below 1% — a bias bound 100x that standard
// error (measured: 1e-4) and 12x below the leak's. Skipped without ../shared.
TEST(MergeRadius, ClassroomVcmAgreesWithBdptOnTheSameSubpaths) {
  const std::string file = std::string(PATHLAB_SHARED_DIR) + "/scenes/classroom/scene.pbrt";
  if (!test::sharedScenesAvailable("classroom")) GTEST_SKIP() << "no " << file;
  const int K = 4;
  double d[3][K];
  for (int k = 0; k < K; ++k) {
    RenderOptions opt;
    opt.resolution = {80, 60};
    opt.spp = 8;
    opt.seed = uint64_t(k + 1);
    opt.quiet = true;
    opt.integrator = "vcm";
    Image vcm = test::renderFile(file, opt).image;
    opt.integrator = "bdpt";
    Image bdpt = test::renderFile(file, opt).image;
    for (int c = 0; c < 3; ++c) {
      double b = test::channelMean(bdpt, c).mean;
      d[c][k] = (test::channelMean(vcm, c).mean - b) / b;
    }
  }
  for (int c = 0; c < 3; ++c) {
    double mean = 0, var = 0;
    for (double x : d[c]) mean += x / K;
    for (double x : d[c]) var += (x - mean) * (x - mean) / (K - 1);
    double se = std::sqrt(var / K);
    EXPECT_LE(std::abs(mean), 6 * se + 1e-7) << "channel " << c << ": vcm/bdpt - 1 = " << mean;
    EXPECT_LT(std::abs(mean), 0.01) << "channel " << c << ": vcm/bdpt - 1 = " << mean;
  }
}

}  // namespace
}  // namespace pathlab
