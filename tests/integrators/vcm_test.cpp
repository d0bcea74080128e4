// Vertex connection and merging and its photon-mapping modes (integrators/vcm.h):
//  - the density estimate: a point light over a diffuse plane, where the kernel estimate at fixed
//    radius r converges to the irradiance averaged over the disk of radius r (known in closed
//    form), whose bias against the exact irradiance is -15% at r = h/2 and vanishes as r -> 0;
//  - agreement: vcm converges to the path tracer's image on the agreement scenes (statistical
//    bounds from K independent renders); bpm and ppm, which rely on merging alone, carry the
//    kernel's bias, which shrinks with the radius and with the iterations of the progressive
//    schedule;
//  - vcm with merging off is BDPT (the same image bits), and the image does not depend on the
//    thread count;
//  - bad parameters are file:line:col errors.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "agreement_scenes.h"
#include "core/error.h"
#include "render_test_util.h"

namespace pathlab {
namespace {

using test::RenderResult;

RenderResult render(const std::string& text, const std::string& integrator, int spp,
                    uint64_t seed, std::vector<std::pair<std::string, std::string>> set = {},
                    int threads = 0) {
  RenderOptions opt;
  opt.integrator = integrator;
  opt.spp = spp;
  opt.seed = seed;
  opt.set = std::move(set);
  opt.threads = threads;
  return test::renderText(text, opt);
}

// ---- Density estimation against a closed form ----

// A point light of intensity 1 at height h = 1 over an infinite diffuse plane (albedo 0.5),
// seen from above through a narrow pinhole: the image is L = rho / pi * E with
// E(x) = h / (h^2 + |x|^2)^(3/2). Progressive photon mapping at fixed radius (alpha = 1) and
// depth 1 estimates instead the disk average E_r(x) = 1 / (pi r^2) int_{|x'-x|<r} E(x') dx'.
const char* kPointOverPlane = R"(
LookAt 0 3 0   0 0 0   0 0 1
Camera "perspective" "float fov" [ 2 ]
Film "rgb" "integer xresolution" [ 8 ] "integer yresolution" [ 8 ]
Sampler "independent" "integer pixelsamples" [ 8 ]
PixelFilter "box"
Integrator "ppm" "integer maxdepth" [ 1 ] "float alpha" [ 1 ]
  "integer lightpathsperiteration" [ 200000 ]
WorldBegin
LightSource "point" "point3 from" [ 0 1 0 ] "rgb I" [ 1 1 1 ]
Material "diffuse" "rgb reflectance" [ 0.5 0.5 0.5 ]
Shape "trianglemesh" "point3 P" [ -100 0 -100   100 0 -100   100 0 100   -100 0 100 ]
  "integer indices" [ 0 1 2  0 2 3 ]
)";

double irradiance(double x, double z) { return 1 / std::pow(1 + x * x + z * z, 1.5); }

// E_r at (x, z) by polar quadrature around the point (midpoint rule; 1e-5 relative).
double diskAverage(double x, double z, double r) {
  const int nr = 64, nphi = 64;
  double sum = 0;
  for (int i = 0; i < nr; ++i) {
    double rho = (i + 0.5) / nr * r;
    for (int j = 0; j < nphi; ++j) {
      double phi = (j + 0.5) / nphi * 2 * M_PI;
      sum += irradiance(x + rho * std::cos(phi), z + rho * std::sin(phi)) * rho;
    }
  }
  return sum * (r / nr) * (2 * M_PI / nphi) / (M_PI * r * r);
}

// The image mean the estimator converges to: the disk average over the pixels' footprints
// (8 x 8 pixels over a square of half-width 3 tan(1 degree) on the plane).
double expectedImageMean(double r) {
  const double half = 3 * std::tan(M_PI / 180);
  double sum = 0;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j) {
      double x = (2 * (i + 0.5) / 8 - 1) * half, z = (2 * (j + 0.5) / 8 - 1) * half;
      sum += r > 0 ? diskAverage(x, z, r) : irradiance(x, z);
    }
  return 0.5 / M_PI * sum / 64;
}

// The mean over the image (and channels) of K renders of kPointOverPlane with seeds seed0 ..
// seed0 + K - 1, and its standard error from their spread.
std::pair<double, double> imageMeanOverSeeds(int K, int iterations, uint64_t seed0,
                                             std::vector<std::pair<std::string, std::string>> set) {
  double s = 0, s2 = 0;
  for (int k = 0; k < K; ++k) {
    RenderResult res = render(kPointOverPlane, "", iterations, seed0 + k, set);
    double m = 0;
    for (int c = 0; c < 3; ++c) m += test::channelMean(res.image, c).mean / 3;
    s += m;
    s2 += m * m;
  }
  double mean = s / K;
  return {mean, std::sqrt(std::max(0.0, s2 / K - mean * mean) / (K - 1))};
}

TEST(VcmDensityEstimation, PointLightOverPlaneConvergesToTheDiskAverage) {
  const double exact = expectedImageMean(0);
  for (double r : {0.5, 0.25, 0.1}) {
    const double expected = expectedImageMean(r);
    auto [mean, se] = imageMeanOverSeeds(6, 4, 100, {{"radius", std::to_string(r)}});
    std::printf("r = %.2f: image mean %.6f +- %.6f, disk average %.6f, exact %.6f (bias %.2f%%)\n",
                r, mean, se, expected, exact, 100 * (expected / exact - 1));
    EXPECT_NEAR(mean, expected, 4 * se + 1e-3 * expected) << "r = " << r;
    EXPECT_LT(se, 0.01 * expected) << "the test must resolve a 1% bias";
    if (r == 0.5) {
      // The blur's bias is real and is what the kernel predicts: far from the exact value.
      EXPECT_LT(expected / exact, 0.87);
      EXPECT_GT(std::abs(mean - exact), 10 * se);
    }
    if (r == 0.1) {
      EXPECT_NEAR(mean, exact, 4 * se + 0.01 * exact) << "bias vanishes as r -> 0";
    }
  }
}

// The progressive schedule r_i = r_1 i^((alpha-1)/2): the image after N iterations averages the
// N iterations' estimates, so it converges to the mean of their disk averages, whose bias falls
// as N grows. Measured against that prediction after 2 and after 32 iterations (alpha = 0.5,
// r_1 = 0.5: -13.5% predicted after 2 iterations, -5.4% after 32).
TEST(VcmDensityEstimation, ProgressiveRadiusBiasFallsWithIterations) {
  const double exact = expectedImageMean(0);
  double predictedBias[2] = {0, 0};
  int slot = 0;
  for (int iterations : {2, 32}) {
    double predicted = 0;
    for (int i = 1; i <= iterations; ++i)
      predicted += expectedImageMean(0.5 * std::pow(double(i), -0.25)) / iterations;
    auto [mean, se] = imageMeanOverSeeds(
        4, iterations, 200,
        {{"radius", "0.5"}, {"alpha", "0.5"}, {"lightpathsperiteration", "50000"}});
    std::printf("%d iterations: image mean %.6f +- %.6f, predicted %.6f (bias %.2f%%), exact %.6f\n",
                iterations, mean, se, predicted, 100 * (predicted / exact - 1), exact);
    EXPECT_NEAR(mean, predicted, 4 * se + 1e-3 * predicted) << iterations << " iterations";
    predictedBias[slot++] = predicted / exact - 1;
    EXPECT_GT(std::abs(mean - exact), 4 * se) << "the bias is resolved at " << iterations;
  }
  EXPECT_LT(std::abs(predictedBias[1]), 0.5 * std::abs(predictedBias[0]));
}

// ---- Agreement with the path tracer ----

using test::agreement::scenes;

// vcm, bpm and ppm against BDPT (which BdptAgreement shows to agree with the path tracer, and
// whose variance is far lower: a tighter test of the merging estimators), K independent renders
// each, every block and channel within 6 standard errors. The radius is large enough for merging
// to take a real share of the weight (r = 0.03 in a 2 m box), small enough for its bias to stay
// below the noise of these renders.
TEST(VcmAgreement, MergingEstimatorsAgreeWithBdpt) {
  constexpr int K = 16;
  const std::vector<std::pair<std::string, std::string>> set = {
      {"radius", "0.03"}, {"lightpathsperiteration", "8192"}};
  for (const auto& sc : scenes()) {
    test::BlockStats bdpt = test::agreement::renderK(sc.text, "bdpt", K);
    for (const char* mode : {"vcm", "bpm", "ppm"}) {
      test::BlockStats m = test::agreement::renderK(sc.text, mode, K, set);
      double rel;
      test::agreement::compare(bdpt, m, std::string(sc.name) + ": bdpt vs " + mode, &rel);
      std::printf("%-14s bdpt vs %s: mean relative standard error %.4f\n", sc.name, mode, rel);
    }
  }
}

// Fewer light paths than pixels (camera paths share light paths for their connections; the
// light-tracing splats and the camera-side densities are rescaled): still the same image.
TEST(VcmAgreement, FewerLightPathsThanPixelsAgreeWithBdpt) {
  constexpr int K = 16;
  for (int i : {0, 5}) {  // diffuse box; thin lens (t = 0 and t = 1)
    const auto sc = scenes()[size_t(i)];
    test::BlockStats bdpt = test::agreement::renderK(sc.text, "bdpt", K);
    test::BlockStats vcm = test::agreement::renderK(
        sc.text, "vcm", K, {{"radius", "0.03"}, {"lightpathsperiteration", "300"}});
    double rel;
    test::agreement::compare(bdpt, vcm, std::string(sc.name) + ": bdpt vs vcm (300 light paths)",
                             &rel);
  }
}

// ---- Shared code: vcm without merging is BDPT ----

TEST(Vcm, WithoutMergingIsBdptBitForBit) {
  for (const auto& sc : scenes()) {
    RenderResult bdpt = render(sc.text, "bdpt", 2, 5);
    RenderResult vcm = render(sc.text, "vcm", 2, 5, {{"merging", "false"}});
    ASSERT_EQ(bdpt.image.width(), vcm.image.width());
    size_t differing = 0;
    for (int y = 0; y < bdpt.image.height(); ++y)
      for (int x = 0; x < bdpt.image.width(); ++x)
        for (int c = 0; c < 3; ++c) differing += bdpt.image(x, y)[c] != vcm.image(x, y)[c];
    EXPECT_EQ(differing, 0u) << sc.name;
  }
}

TEST(Vcm, ImageDoesNotDependOnTheThreadCount) {
  const std::string text = scenes()[5].text;  // thin lens: t = 0 and t = 1 splats, merges
  for (const char* mode : {"vcm", "bpm", "ppm"}) {
    std::vector<std::pair<std::string, std::string>> set = {{"radius", "0.1"}};
    RenderResult one = render(text, mode, 3, 9, set, 1);
    RenderResult two = render(text, mode, 3, 9, set, 2);
    size_t differing = 0;
    for (int y = 0; y < one.image.height(); ++y)
      for (int x = 0; x < one.image.width(); ++x)
        for (int c = 0; c < 3; ++c) differing += one.image(x, y)[c] != two.image(x, y)[c];
    EXPECT_EQ(differing, 0u) << mode;
    EXPECT_GT(one.stats.cameraSamples, 0u);
  }
}

TEST(Vcm, StatsReportTheStoreAndTheMerges) {
  RenderResult r = render(scenes()[0].text, "vcm", 4, 1, {{"radius", "0.1"}});
  auto figure = [&](const std::string& name) {
    for (const auto& [n, v] : r.stats.figures)
      if (n == name) return v;
    ADD_FAILURE() << "no figure " << name;
    return -1.0;
  };
  EXPECT_EQ(figure("iterations"), 4);
  EXPECT_EQ(figure("light_paths_per_iteration"), 32 * 32);
  EXPECT_NEAR(figure("radius_initial"), 0.1, 1e-6);
  EXPECT_NEAR(figure("radius_final"), 0.1 * std::pow(4.0, -0.125), 1e-6);
  EXPECT_GT(figure("light_vertices_stored_per_iteration"), 500);
  EXPECT_GT(figure("merges_per_camera_vertex"), 1);
  EXPECT_GT(figure("vertex_store_mib"), 0);
}

// ---- Technique images ----

// --write-techniques (techniquesdir) writes the MIS-weighted image of every connection technique
// (vcm_connect_k<k>_s<s>_t<t>) and every merging technique (vcm_merge_k<k>_x<i>: the merge at
// path vertex x_i); together they add up to the vcm image, and merging carries a real share.
TEST(Vcm, WeightedConnectionAndMergingImagesAddUpToTheImage) {
  auto dir = std::filesystem::temp_directory_path() / "pathlab-vcm-techniques";
  std::filesystem::remove_all(dir);
  RenderOptions opt;
  opt.integrator = "vcm";
  opt.maxDepth = 3;  // path lengths 1 .. 4, all covered
  opt.seed = 5;
  opt.spp = 4;
  opt.set = {{"techniquesdir", dir.string()}, {"techniquesmaxlength", "4"}, {"radius", "0.1"}};
  Image image = test::renderText(scenes()[5].text, opt).image;  // thin lens: t = 0 too
  Image sum(image.width(), image.height()), merges(image.width(), image.height());
  int files = 0;
  for (int k = 1; k <= 4; ++k) {
    for (int s = 0; s <= k + 1; ++s) {
      Image t = readImage(fmt::format("{}/vcm_connect_k{}_s{}_t{}_weighted.exr", dir.string(), k,
                                      s, k + 1 - s));
      for (int y = 0; y < t.height(); ++y)
        for (int x = 0; x < t.width(); ++x) sum(x, y) += t(x, y);
      ++files;
    }
    for (int i = 1; i <= k - 1; ++i) {
      Image t = readImage(fmt::format("{}/vcm_merge_k{}_x{}_weighted.exr", dir.string(), k, i));
      for (int y = 0; y < t.height(); ++y)
        for (int x = 0; x < t.width(); ++x) {
          sum(x, y) += t(x, y);
          merges(x, y) += t(x, y);
        }
      ++files;
    }
  }
  EXPECT_EQ(files, (3 + 4 + 5 + 6) + (0 + 1 + 2 + 3));
  double total = 0, merged = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x)
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(sum(x, y)[c], image(x, y)[c], 1e-4f * std::max(1.f, image(x, y)[c]))
            << x << "," << y;
        total += image(x, y)[c];
        merged += merges(x, y)[c];
      }
  EXPECT_GT(merged, 0.01 * total);
  EXPECT_TRUE(std::filesystem::exists(dir / "vcm_merge_techniques_weighted.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "vcm_connect_techniques_weighted.png"));
  std::filesystem::remove_all(dir);
}

// ---- Bad parameters ----

TEST(Vcm, BadParametersAreErrorsAtTheirLocation) {
  const std::string head = std::string(test::agreement::kPinhole) + test::agreement::kFilm;
  for (const char* bad : {"\"float radius\" [ 0 ]", "\"float radius\" [ -1 ]",
                          "\"float alpha\" [ 0 ]", "\"float alpha\" [ 1.5 ]",
                          "\"integer lightpathsperiteration\" [ 0 ]",
                          "\"integer maxdepth\" [ -1 ]"}) {
    std::string text = std::string("Integrator \"vcm\" ") + bad + "\n" + head;
    try {
      render(text, "", 1, 1);
      ADD_FAILURE() << "accepted " << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("test.pbrt:1:"), std::string::npos)
          << bad << ": " << e.what();
    }
  }
}

}  // namespace
}  // namespace pathlab
