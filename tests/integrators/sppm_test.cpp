// Stochastic progressive photon mapping (integrators/sppm.h) in process: its direct lighting is
// the path tracer's, bit for bit; its indirect light converges to the path tracer's and its
// bias shrinks with the iterations; its images do not depend on the thread count; a render
// stopped and resumed between iterations is bit-identical to an uninterrupted one; an interrupt
// keeps the image of the iterations completed; bad contributions are dropped and counted. The
// command line (checkpoint files, SIGINT, --time, errors, pbrt-v4 files) is in
// sppm_cli_test.cpp.
#include <gtest/gtest.h>

#include <tbb/parallel_for.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <functional>
#include <map>
#include <thread>
#include <tuple>

#include "render_test_util.h"

namespace pathlab {
namespace {

// A closed diffuse box lit by an area light under the ceiling, with a diffuse sphere: nothing
// specular, so SPPM samples the same paths as the path tracer (no SDS paths) and both converge
// to one image. The floor has interpolated normals (the photons' shading-normal correction).
std::string boxScene(float radius, int photons, const char* filter = "box") {
  return std::string(R"(
LookAt 0 1 2.9   0 0.95 0   0 1 0
Camera "perspective" "float fov" [ 50 ]
Film "rgb" "integer xresolution" [ 32 ] "integer yresolution" [ 32 ]
Sampler "independent" "integer pixelsamples" [ 16 ]
PixelFilter ")") + filter + R"("
Integrator "sppm" "integer maxdepth" [ 4 ] "float radius" [ )" + std::to_string(radius) +
         R"( ] "integer photonsperiteration" [ )" + std::to_string(photons) + R"( ]
WorldBegin
Material "diffuse" "rgb reflectance" [ 0.7 0.7 0.7 ]
Shape "trianglemesh" "point3 P" [ -1 0 -1   1 0 -1   1 0 3   -1 0 3 ]
  "normal N" [ 0.12 1 0   -0.1 1 0.1   0 1 -0.12   0.1 1 0.1 ]
  "integer indices" [ 0 2 1  0 3 2 ]
Shape "trianglemesh"
  "point3 P" [ -1 2 -1   -1 2 3   1 2 3   1 2 -1   -1 0 -1   -1 2 -1   1 2 -1   1 0 -1
               -1 0 3   1 0 3   1 2 3   -1 2 3 ]
  "integer indices" [ 0 2 1  0 3 2   4 6 5  4 7 6   8 10 9  8 11 10 ]
AttributeBegin
  Material "diffuse" "rgb reflectance" [ 0.65 0.12 0.1 ]
  Shape "trianglemesh" "point3 P" [ -1 0 -1  -1 0 3  -1 2 3  -1 2 -1 ] "integer indices" [ 0 1 2  0 2 3 ]
AttributeEnd
AttributeBegin
  Material "diffuse" "rgb reflectance" [ 0.12 0.55 0.12 ]
  Shape "trianglemesh" "point3 P" [ 1 0 -1  1 2 -1  1 2 3  1 0 3 ] "integer indices" [ 0 1 2  0 2 3 ]
AttributeEnd
AttributeBegin
  Translate -0.3 0.35 -0.25
  Material "diffuse" "rgb reflectance" [ 0.5 0.5 0.8 ]
  Shape "sphere" "float radius" [ 0.35 ]
AttributeEnd
AttributeBegin
  AreaLightSource "diffuse" "rgb L" [ 5 5 4 ]
  Material "diffuse" "rgb reflectance" [ 0 0 0 ]
  Shape "trianglemesh" "point3 P" [ -0.4 1.99 -0.4  0.4 1.99 -0.4  0.4 1.99 0.4  -0.4 1.99 0.4 ]
    "integer indices" [ 0 1 2  0 2 3 ]
AttributeEnd
)";
}

// The path tracer on the same scene (the file's Integrator replaced, as --integrator path does).
Image renderPath(const std::string& text, int maxDepth, int spp, uint64_t seed) {
  RenderOptions opt;
  opt.integrator = "path";
  opt.maxDepth = maxDepth;
  opt.spp = spp;
  opt.seed = seed;
  return test::renderText(text, opt).image;
}

// One in-process SPPM render of `iterations`. The film holds the current estimate after every
// iteration, so the `captureAt` iteration counts are copied from it in the between-iterations
// callback (where checkpoints are written); `stopAfter` requests a stop there, as SIGINT would.
// With `resume`, the film and integrator start from a previous run's final state.
struct SppmRun {
  std::map<int, Image> images;  // by iterations done; the final image under the final count
  RenderStats stats;
  std::string filmState, integratorState;  // what a checkpoint at the end holds
};

SppmRun renderSppm(const std::string& text, uint64_t seed, int iterations,
                   const std::vector<int>& captureAt = {}, int stopAfter = -1,
                   const SppmRun* resume = nullptr, int threads = 0,
                   double stopAfterSeconds = 0) {
  RenderOptions opt;
  opt.seed = seed;
  opt.spp = iterations;
  std::unique_ptr<Scene> scene = buildScene(parseSceneString(text, "sppm.pbrt"), opt);
  std::unique_ptr<Integrator> integrator =
      createIntegrator(resolveIntegratorEntity(scene->integrator, opt));
  RenderControl control;
  control.progress = false;
  control.threads = threads;
  SppmRun run;
  if (resume) {
    scene->film->setState(resume->filmState);
    integrator->restoreCheckpointState(resume->integratorState);
    run.stats = resume->stats;
    run.stats.interrupted = false;
  }
  Film& film = *scene->film;
  control.passCompleted = [&](const RenderStats& stats) {
    for (int n : captureAt)
      if (n == stats.sppDone) run.images[n] = film.image(film.lightPathSplatScale());
    if (stats.sppDone == stopAfter) control.stop = true;
  };
  std::thread stopper;
  if (stopAfterSeconds > 0)
    stopper = std::thread([&] {
      std::this_thread::sleep_for(std::chrono::duration<double>(stopAfterSeconds));
      control.stop = true;
    });
  integrator->render(*scene, control, run.stats);
  if (stopper.joinable()) stopper.join();
  run.images[run.stats.sppDone] = film.image(film.lightPathSplatScale());
  run.filmState = film.state();
  run.integratorState = integrator->checkpointState();
  return run;
}

const Image& finalImage(const SppmRun& run) { return run.images.rbegin()->second; }

size_t differingValues(const Image& a, const Image& b) {
  EXPECT_EQ(a.width(), b.width());
  EXPECT_EQ(a.height(), b.height());
  size_t n = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x)
      for (int c = 0; c < 3; ++c) {
        const float u = a(x, y)[c], v = b(x, y)[c];
        n += std::memcmp(&u, &v, sizeof(float)) != 0;
      }
  return n;
}

Image minus(const Image& a, const Image& b) {
  Image d(a.width(), a.height());
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x)
      for (int c = 0; c < 3; ++c) d(x, y)[c] = a(x, y)[c] - b(x, y)[c];
  return d;
}

// K independent renders of one estimator: per (8x8 block, channel) mean and standard error
// (render_test_util.h), and per channel the mean of the renders' image means with its standard
// error, both estimated from the spread of the K renders.
struct Estimates {
  test::BlockStats blocks;
  test::ChannelMean mean[3];
};

Estimates estimates(const std::vector<Image>& renders) {
  Estimates e;
  e.blocks = test::blockStats(renders, 8);
  const double K = double(renders.size());
  for (int c = 0; c < 3; ++c) {
    double m = 0, m2 = 0;
    for (const Image& img : renders) {
      const double v = test::channelMean(img, c).mean;
      m += v;
      m2 += v * v;
    }
    m /= K;
    e.mean[c] = {m, std::sqrt(std::max(0.0, (m2 - K * m * m) / (K - 1)) / K)};
  }
  return e;
}

// The comparison renders. SPPM's direct lighting (Ld) is the path tracer's at maxdepth 1 with
// the same seed and sample count, bit for bit (DirectLightingIsThePathTracersBitForBit), so
// subtracting that render leaves SPPM's photon estimate: the indirect light, where the two
// estimators differ, compared without the direct lighting's noise. The path tracer's indirect
// light is its maxdepth-4 image minus its maxdepth-1 image with the same seed (the same camera
// samples and first-vertex light samples: the direct part cancels exactly).
constexpr int K = 8;
constexpr int PathSpp = 256;

// Runs f(0) .. f(K - 1) concurrently: the renders are small (32x32, a few tiles and photon
// blocks each), so running several at once is what keeps both cores busy. Each render's image
// does not depend on the scheduling (SppmDeterminism, and the path tracer's loop).
void forEachRender(const std::function<void(int)>& f) {
  tbb::parallel_for(0, K, [&](int k) { f(k); });
}

struct PathReference {
  std::vector<Image> indirectRenders;
  Estimates full, indirect;
};

// The path tracer ignores the scene's SPPM parameters: one reference serves every radius.
const PathReference& pathReference() {
  static const PathReference ref = [] {
    const std::string text = boxScene(0.1f, 1);
    std::vector<Image> full(K), indirect(K);
    forEachRender([&](int k) {
      full[k] = renderPath(text, 4, PathSpp, 1000 + k);
      indirect[k] = minus(full[k], renderPath(text, 1, PathSpp, 1000 + k));
    });
    return PathReference{indirect, estimates(full), estimates(indirect)};
  }();
  return ref;
}

TEST(SppmAgreement, DirectLightingIsThePathTracersBitForBit) {
  // At maxdepth 1 no photon contributes (the first photon hit is direct lighting, which is left
  // to next-event estimation), so SPPM's image is its Ld: the same camera rays, light samples
  // and MIS weights as the path tracer's, weighted by the same filter weights. A Gaussian filter
  // makes the weights vary.
  for (const char* filter : {"box", "gaussian"}) {
    std::string text = boxScene(0.1f, 256, filter);
    RenderOptions opt;
    opt.maxDepth = 1;
    opt.spp = 6;
    opt.seed = 11;
    Image sppm = test::renderText(text, opt).image;
    Image path = renderPath(text, 1, 6, 11);
    EXPECT_EQ(differingValues(sppm, path), 0u) << filter;
    EXPECT_GT(test::channelMean(sppm, 0).mean, 0.05) << filter;
  }
}

// SPPM at 128 iterations from a small initial radius (about the pixel footprint, 0.096 here)
// against the path tracer: the image means agree within 6 standard errors of their difference
// (Welch's t with >= 7 degrees of freedom: P(|t| > 6) < 1e-3 per channel), both for the whole
// image (dominated by the direct lighting's noise) and for the indirect light alone (about 17%
// of the image, its mean known to ~0.1%).
TEST(SppmAgreement, IndirectLightConvergesToThePathTracers) {
  const std::string text = boxScene(0.08f, 4096);
  const PathReference& path = pathReference();
  std::vector<Image> full(K), indirect(K);
  forEachRender([&](int k) {
    full[k] = finalImage(renderSppm(text, 2000 + k, 128));
    indirect[k] = minus(full[k], renderPath(text, 1, 128, 2000 + k));
  });
  const Estimates sFull = estimates(full), sIndirect = estimates(indirect);
  for (int c = 0; c < 3; ++c) {
    for (const auto& [what, s, p] : {std::tuple{"image", sFull.mean[c], path.full.mean[c]},
                                     std::tuple{"indirect", sIndirect.mean[c],
                                                path.indirect.mean[c]}}) {
      const double se = std::hypot(s.stdErr, p.stdErr);
      std::printf("channel %d %-8s: sppm %.5f path %.5f difference %+.5f (se %.5f, %+.2f%%)\n",
                  c, what, s.mean, p.mean, s.mean - p.mean, se, 100 * (s.mean / p.mean - 1));
      EXPECT_LE(std::abs(s.mean - p.mean), 6 * se) << what << " channel " << c;
    }
  }
}

// The squared bias of the block means, relative to the reference's squared block means:
// sum (d^2 - se^2) / sum ref^2, with d the difference of the block means over the renders and
// se^2 its estimated variance (E[d^2] = bias^2 + se^2).
double squaredBias(const std::vector<Image>& renders, const std::vector<Image>& refRenders) {
  const test::BlockStats s = test::blockStats(renders, 8), ref = test::blockStats(refRenders, 8);
  double sum = 0, refSum = 0;
  for (size_t i = 0; i < s.mean.size(); ++i) {
    const double d = s.mean[i] - ref.mean[i];
    sum += d * d - s.stdErr[i] * s.stdErr[i] - ref.stdErr[i] * ref.stdErr[i];
    refSum += ref.mean[i] * ref.mean[i];
  }
  return sum / refSum;
}

// From a large initial radius (5 pixel footprints) the density estimate's blur is a clear bias
// at 16 iterations; by 128 the radii have shrunk (R^2 by about 2: the 2/3 rule makes it fall
// like i^(-1/3)) and the bias of the block means with them. The statistics' standard
// deviations are jackknife estimates over the K (SPPM, path) render pairs, which accounts for
// every correlation (channels, neighbouring blocks, the two iteration counts of one render);
// both effects must exceed 4 of them (Student's t with K - 1 = 7 degrees of freedom: a false
// alarm has probability < 0.3%).
TEST(SppmAgreement, BiasShrinksWithTheIterations) {
  const std::string text = boxScene(0.5f, 4096);
  const PathReference& path = pathReference();
  std::vector<Image> at16(K), at128(K);
  forEachRender([&](int k) {
    SppmRun run = renderSppm(text, 2000 + k, 128, {16});
    at16[k] = minus(run.images.at(16), renderPath(text, 1, 16, 2000 + k));
    at128[k] = minus(run.images.at(128), renderPath(text, 1, 128, 2000 + k));
  });
  // (bias^2 at 16, bias^2 at 16 - bias^2 at 128) over the renders `use`.
  auto statistics = [&](const std::vector<int>& use) {
    std::vector<Image> s16, s128, ref;
    for (int k : use) {
      s16.push_back(at16[size_t(k)]);
      s128.push_back(at128[size_t(k)]);
      ref.push_back(path.indirectRenders[size_t(k)]);
    }
    const double b16 = squaredBias(s16, ref), b128 = squaredBias(s128, ref);
    return std::pair{b16, b16 - b128};
  };
  std::vector<int> all(K);
  for (int k = 0; k < K; ++k) all[size_t(k)] = k;
  const auto [b16, drop] = statistics(all);
  double m16 = 0, mDrop = 0, v16 = 0, vDrop = 0;
  std::vector<std::pair<double, double>> leaveOneOut;
  for (int k = 0; k < K; ++k) {
    std::vector<int> use;
    for (int j = 0; j < K; ++j)
      if (j != k) use.push_back(j);
    leaveOneOut.push_back(statistics(use));
    m16 += leaveOneOut.back().first / K;
    mDrop += leaveOneOut.back().second / K;
  }
  for (const auto& [a, b] : leaveOneOut) {
    v16 += (a - m16) * (a - m16) * (K - 1) / K;
    vDrop += (b - mDrop) * (b - mDrop) * (K - 1) / K;
  }
  std::printf("relative squared bias of the indirect light's block means: 16 iterations %.3g +- "
              "%.2g, 128 iterations %.3g; decrease %.3g +- %.2g\n",
              b16, std::sqrt(v16), b16 - drop, drop, std::sqrt(vDrop));
  EXPECT_GT(b16, 4 * std::sqrt(v16)) << "no measurable bias at 16 iterations";
  EXPECT_GT(drop, 4 * std::sqrt(vDrop)) << "the bias does not shrink";
}

TEST(SppmDeterminism, ThreadCountDoesNotChangeTheImage) {
  const std::string text = boxScene(0.1f, 3000);
  Image one = finalImage(renderSppm(text, 5, 4, {}, -1, nullptr, 1));
  Image two = finalImage(renderSppm(text, 5, 4, {}, -1, nullptr, 2));
  Image three = finalImage(renderSppm(text, 5, 4, {}, -1, nullptr, 3));
  EXPECT_EQ(differingValues(one, two), 0u);
  EXPECT_EQ(differingValues(one, three), 0u);
  EXPECT_GT(test::channelMean(one, 1).mean, 0.05);
}

TEST(SppmDeterminism, StoppedAndResumedBetweenIterationsIsBitIdentical) {
  const std::string text = boxScene(0.1f, 3000);
  const SppmRun whole = renderSppm(text, 9, 10, {3, 7});
  // Stopped after 3 iterations (the fourth is abandoned at its start), resumed from the state
  // a checkpoint would hold, stopped again after 7, resumed to the end.
  const SppmRun first = renderSppm(text, 9, 10, {}, 3);
  EXPECT_TRUE(first.stats.interrupted);
  EXPECT_EQ(first.stats.sppDone, 3);
  EXPECT_EQ(differingValues(whole.images.at(3), finalImage(first)), 0u);
  const SppmRun second = renderSppm(text, 9, 10, {}, 7, &first);
  EXPECT_EQ(second.stats.sppDone, 7);
  EXPECT_EQ(differingValues(whole.images.at(7), finalImage(second)), 0u);
  const SppmRun last = renderSppm(text, 9, 10, {}, -1, &second);
  EXPECT_EQ(last.stats.sppDone, 10);
  EXPECT_FALSE(last.stats.interrupted);
  EXPECT_EQ(differingValues(finalImage(whole), finalImage(last)), 0u);
  // Resuming a finished render changes nothing.
  const SppmRun again = renderSppm(text, 9, 10, {}, -1, &last);
  EXPECT_EQ(differingValues(finalImage(whole), finalImage(again)), 0u);
}

TEST(SppmDeterminism, AnInterruptKeepsTheImageOfTheIterationsCompleted) {
  // Stopped from another thread at an arbitrary moment (usually inside an iteration): the image
  // is that of the iterations completed, bit for bit, as a render of that many iterations.
  const std::string text = boxScene(0.1f, 20000);
  for (double seconds : {0.05, 0.2}) {
    const SppmRun cut = renderSppm(text, 4, 1000, {}, -1, nullptr, 0, seconds);
    ASSERT_TRUE(cut.stats.interrupted);
    const int done = cut.stats.sppDone;
    if (done == 0) {
      EXPECT_EQ(test::channelMean(finalImage(cut), 0).mean, 0.0);
      continue;
    }
    const SppmRun ref = renderSppm(text, 4, done);
    EXPECT_EQ(differingValues(finalImage(cut), finalImage(ref)), 0u) << done << " iterations";
  }
}

TEST(SppmRobustness, NegativeContributionsAreDroppedAndCounted) {
  // A light with a negative red emission: camera samples that see it and photons it emits have
  // negative red values. They are dropped and counted; the image stays finite and non-negative.
  std::string text = boxScene(0.1f, 2000);
  text.replace(text.find("\"rgb L\" [ 5 5 4 ]"), 17, "\"rgb L\" [ -1 5 4 ]");
  RenderOptions opt;
  opt.spp = 3;
  test::RenderResult r = test::renderText(text, opt);
  EXPECT_GT(r.stats.negativeSamples, 0u);
  EXPECT_EQ(r.stats.nanSamples, 0u);
  for (int y = 0; y < r.image.height(); ++y)
    for (int x = 0; x < r.image.width(); ++x) {
      const RGB p = r.image(x, y);
      ASSERT_TRUE(p.isFinite() && p.r >= 0 && p.g >= 0 && p.b >= 0) << x << "," << y;
    }
}

}  // namespace
}  // namespace pathlab
