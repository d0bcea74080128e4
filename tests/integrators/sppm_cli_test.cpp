// The sppm integrator through the command line: pbrt-v4 files that ask for it render with it
// (no fallback warning) and report its figures; bad parameters are file:line:col errors; a
// render killed by SIGINT at random moments and resumed from its checkpoint, any number of
// times, writes the same image bit for bit as an uninterrupted one (the checkpoint carries the
// per-pixel photon statistics, render/checkpoint.h version 2); --time renders whole iterations.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <random>
#include <regex>
#include <string>

#include "film/image.h"
#include "support/box_scene.h"
#include "support/cli_fixture.h"

namespace fs = std::filesystem;

namespace pathlab {
namespace {

using test::CliRun;

// A small box, open towards the camera, with an area light facing down from just under the
// ceiling (support/box_scene.h), a diffuse and a glass sphere (caustics: the paths SPPM is for).
// The independent sampler's values do not depend on the sample count, so a render of N
// iterations is the first N iterations of a longer one.
const char* kIntegrator = R"(Integrator "sppm" "integer maxdepth" [ 5 ] "integer photonsperiteration" [ 10000 ]
  "float radius" [ 0.05 ]
)";
const std::string kScene = test::closedBoxScene(R"(Film "rgb" "integer xresolution" [ 40 ] "integer yresolution" [ 32 ]
Sampler "independent" "integer pixelsamples" [ 24 ]
PixelFilter "gaussian")",
                                                 R"(AttributeBegin
  Translate -0.4 -0.6 0.2
  Shape "sphere" "float radius" [ 0.35 ]
AttributeEnd
AttributeBegin
  Translate 0.35 -0.55 -0.2
  Material "dielectric" "float eta" [ 1.5 ]
  Shape "sphere" "float radius" [ 0.4 ]
AttributeEnd
)",
                                                 true);

class SppmCli : public test::CliFixture {
 protected:
  void SetUp() override {
    CliFixture::SetUp();
    scene_ = write("box.pbrt", std::string(kIntegrator) + kScene);
  }
  std::string scene_;
};

void expectBitIdentical(const std::string& a, const std::string& b) {
  Image x = readImage(a), y = readImage(b);
  ASSERT_EQ(x.width(), y.width());
  ASSERT_EQ(x.height(), y.height());
  size_t differing = 0;
  for (int j = 0; j < x.height(); ++j)
    for (int i = 0; i < x.width(); ++i)
      for (int c = 0; c < 3; ++c) {
        const float u = x(i, j)[c], v = y(i, j)[c];
        differing += std::memcmp(&u, &v, sizeof(float)) != 0;
      }
  EXPECT_EQ(differing, 0u) << a << " vs " << b;
}

std::string jsonField(const std::string& json, const std::string& name) {
  std::smatch m;
  if (!std::regex_search(json, m, std::regex("\"" + name + "\": ([^,}\\n]+)"))) return "";
  return m[1];
}

TEST_F(SppmCli, PbrtV4FileRendersWithSppmAndReportsItsFigures) {
  CliRun r = run("render " + scene_ + " --spp 4 -o " + path("out.exr") + " --stats " +
                 path("stats.json") + " --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;  // no fallback, nothing unused
  const std::string json = slurp(path("stats.json"));
  EXPECT_EQ(jsonField(json, "integrator"), "\"sppm\"");
  EXPECT_EQ(jsonField(json, "spp"), "4");
  EXPECT_EQ(jsonField(json, "iterations"), "4");
  EXPECT_EQ(jsonField(json, "photons_per_iteration"), "10000");
  EXPECT_EQ(jsonField(json, "photons_traced"), "40000");
  EXPECT_NE(jsonField(json, "visible_points"), "0");
  EXPECT_FALSE(jsonField(json, "grid_build_s").empty());
  const double meanRadius = std::stod(jsonField(json, "mean_radius"));
  EXPECT_GT(meanRadius, 0.0);
  EXPECT_LT(meanRadius, 0.05);  // radii shrink where photons arrive
  Image img = readImage(path("out.exr"));
  EXPECT_EQ(img.width(), 40);
  double sum = 0;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) sum += img(x, y).average();
  EXPECT_GT(sum, 0.0);
}

TEST_F(SppmCli, BadParametersAreErrorsAtTheirPosition) {
  struct Case {
    std::string param, message;
  };
  const std::vector<Case> cases = {
      {"\"float radius\" [ 0 ]", "\"radius\" must be positive"},
      {"\"float radius\" [ -0.5 ]", "\"radius\" must be positive"},
      {"\"integer photonsperiteration\" [ 0 ]", "\"photonsperiteration\" must be positive"},
      {"\"integer photonsperiteration\" [ -2 ]", "\"photonsperiteration\" must be positive"},
      {"\"integer maxdepth\" [ -1 ]", "\"maxdepth\" must be >= 0"},
  };
  for (const Case& c : cases) {
    // The parameter on line 2, column 3 of its file.
    const std::string file =
        write("bad.pbrt", "Integrator \"sppm\"\n  " + c.param + "\n" + std::string(kScene));
    CliRun r = run("render " + file + " --spp 1 -o " + path("bad.exr") + " --quiet");
    EXPECT_EQ(r.status, 1) << c.param << "\n" << r.err;
    EXPECT_NE(r.err.find(file + ":2:3: " + c.message), std::string::npos) << c.param << "\n"
                                                                          << r.err;
    EXPECT_FALSE(fs::exists(path("bad.exr")));
  }
  // Overrides from the command line are checked alike.
  CliRun r = run("render " + scene_ + " --spp 1 --set radius=-1 -o " + path("bad.exr"));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("\"radius\" must be positive"), std::string::npos) << r.err;
}

TEST_F(SppmCli, KilledAtRandomTimesAndResumedGivesTheSameImageBitForBit) {
  const std::string common = "render " + scene_ + " --seed 3 --quiet --spp 48";
  CliRun ref = run(common + " -o " + path("ref.exr") + " --stats " + path("ref.json"));
  ASSERT_EQ(ref.status, 0) << ref.err;
  const double renderSeconds = std::stod(jsonField(slurp(path("ref.json")), "render_s"));

  // As checkpoint_test.cpp: SIGINT at pseudo-random moments (fixed seed), resumed each time.
  const std::string ck = path("render.ck");
  InterruptedRender ir = renderWithInterrupts(common + " --stats " + path("resumed.json"),
                                              path("resumed.exr"), ck, renderSeconds, 4321);
  const bool finished = ir.finished;
  const int interrupted = ir.interrupted;
  ASSERT_TRUE(finished);
  EXPECT_GE(interrupted, 2) << "the schedule should interrupt the render at least twice";
  expectBitIdentical(path("ref.exr"), path("resumed.exr"));
  EXPECT_EQ(slurp(path("ref.exr")), slurp(path("resumed.exr")));

  // The finished checkpoint only writes the image again (restoring the photon statistics, not
  // rendering anything: no ray is added to the checkpoint's count); another integrator's is
  // refused.
  CliRun again = run(common + " -o " + path("again.exr") + " --resume " + ck + " --stats " +
                     path("again.json"));
  ASSERT_EQ(again.status, 0) << again.err;
  expectBitIdentical(path("ref.exr"), path("again.exr"));
  const std::string againJson = slurp(path("again.json"));
  EXPECT_EQ(jsonField(againJson, "resumed_at_spp"), "48");
  EXPECT_EQ(jsonField(againJson, "rays"), jsonField(slurp(path("resumed.json")), "rays"));
  CliRun other = run(common + " --integrator path -o " + path("x.exr") + " --resume " + ck);
  EXPECT_EQ(other.status, 1);
  EXPECT_NE(other.err.find("integrator \"sppm\", not \"path\""), std::string::npos) << other.err;
}

TEST_F(SppmCli, TimeBudgetRendersWholeIterations) {
  // With --time the iterations continue past the sampler's count until the budget is spent;
  // the image is that of the whole iterations done, as a render of that many iterations.
  CliRun r = run("render " + scene_ + " --seed 5 --quiet --time 0.4 -o " + path("t.exr") +
                 " --stats " + path("t.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string json = slurp(path("t.json"));
  EXPECT_EQ(jsonField(json, "time_limited"), "true");
  const std::string done = jsonField(json, "spp");
  ASSERT_GE(std::stoi(done), 1);
  EXPECT_EQ(jsonField(json, "iterations"), done);
  CliRun fixed = run("render " + scene_ + " --seed 5 --quiet --spp " + done + " -o " +
                     path("n.exr"));
  ASSERT_EQ(fixed.status, 0) << fixed.err;
  expectBitIdentical(path("t.exr"), path("n.exr"));
}

}  // namespace
}  // namespace pathlab
