// Path tracing, light tracing and BDPT estimate the same path integral (Veach thesis ch. 10), so
// on small self-contained scenes their images must agree: per 8x8 block and channel, the means
// over K = 24 independent renders each (seeds differ) must agree within 6 standard errors of the
// difference (errors estimated from the K renders). With Welch's t at >= 23 degrees of freedom
// P(|t| > 6) <= 4e-6, so over the ~1000 comparisons below a false alarm has probability < 0.5%;
// a real bias of a few percent is many standard errors (checked: the relative standard error of
// the block means is printed and is ~1%).
//
// Excluded explicitly: the light tracer on the glass-sphere scene. Paths whose camera-side
// vertex is specular cannot be connected to a pinhole (integrators/light_tracer.h): the sphere
// is black there, which is correct, so only path vs BDPT is compared on that scene.
#include <gtest/gtest.h>

#include <cmath>

#include "agreement_scenes.h"
#include "render_test_util.h"

namespace pathlab {
namespace {

using namespace test::agreement;

TEST(BdptAgreement, PathLightTracerAndBdptEstimateTheSameImage) {
  constexpr int K = 24;
  int compared = 0;
  for (const AgreementScene& sc : scenes()) {
    test::BlockStats path = renderK(sc.text, "path", K);
    test::BlockStats bdpt = renderK(sc.text, "bdpt", K);
    double rel;
    compared += compare(path, bdpt, std::string(sc.name) + ": path vs bdpt", &rel);
    std::printf("%-14s path vs bdpt: mean relative standard error %.4f\n", sc.name, rel);
    if (sc.lightTracerCanSeeEverything) {
      test::BlockStats light = renderK(sc.text, "lighttracer", K);
      compared += compare(path, light, std::string(sc.name) + ": path vs lighttracer", &rel);
      std::printf("%-14s path vs lighttracer: mean relative standard error %.4f\n", sc.name,
                  rel);
      compared += compare(bdpt, light, std::string(sc.name) + ": bdpt vs lighttracer", &rel);
    }
  }
  EXPECT_EQ(compared, 16 * 3 * (7 + 2 * 6));
}

// The blind spot is real: on the glass-sphere scene the light tracer misses the light refracted
// through the sphere towards the pinhole, so blocks covering the sphere are darker than the path
// tracer's by far more than the noise (in all three channels), and no block is brighter.
TEST(BdptAgreement, LightTracerIsBlindToGlassSeenThroughAPinhole) {
  constexpr int K = 12;
  const AgreementScene sc = scenes()[2];
  test::BlockStats path = renderK(sc.text, "path", K);
  test::BlockStats light = renderK(sc.text, "lighttracer", K);
  int darkerBlocks = 0;
  for (size_t b = 0; b < path.mean.size() / 3; ++b) {
    int darker = 0;
    for (int c = 0; c < 3; ++c) {
      size_t i = 3 * b + c;
      double se = std::sqrt(path.stdErr[i] * path.stdErr[i] + light.stdErr[i] * light.stdErr[i]);
      darker += light.mean[i] < path.mean[i] - 6 * se;
      EXPECT_LE(light.mean[i], path.mean[i] + 6 * se) << "block " << b << " channel " << c;
    }
    darkerBlocks += darker == 3;
  }
  EXPECT_GE(darkerBlocks, 2);
}

}  // namespace
}  // namespace pathlab
