// The command line, end to end: broken inputs give one `file:line:col: message` error and exit
// status 1 without crashing, hanging or writing an output image; good inputs render, honour the
// overrides and write the --stats figures.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "support/cli_fixture.h"
#include "film/image.h"

namespace fs = std::filesystem;

namespace {

using RunResult = pathlab::test::CliRun;
using CliTest = pathlab::test::CliFixture;

const char* kGood = R"(LookAt 0 0 -3  0 0 0  0 1 0
Camera "perspective" "float fov" [ 40 ]
Film "rgb" "integer xresolution" [ 16 ] "integer yresolution" [ 16 ]
Sampler "independent" "integer pixelsamples" [ 4 ]
WorldBegin
LightSource "infinite" "rgb L" [ 1 1 1 ]
Material "diffuse" "rgb reflectance" [ 1 1 1 ]
Shape "sphere" "float radius" [ 1 ]
)";

// Every broken input: exit 1, exactly one non-warning line on stderr, pointing at file:line:col.
TEST_F(CliTest, BrokenScenesGiveOneLocatedErrorAndExit1) {
  std::string good = kGood;
  struct Case {
    std::string name, text;
  };
  std::vector<Case> cases = {
      {"empty", ""},
      {"truncated", good.substr(0, good.find("[ 40 ]") + 3)},
      {"bad_number", good.substr(0, good.find("40")) + "4.0.1" + good.substr(good.find("40") + 2)},
      {"unbalanced", good.substr(0, good.find("[ 40 ]")) + "[ 40 " + good.substr(good.find("[ 40 ]") + 6)},
      {"wrong_type", good + "Shape \"sphere\" \"float radius\" \"big\"\n"},
      {"nan_transform", good + "Translate 0 nan 0\nShape \"sphere\"\n"},
      {"singular_transform", good + "Scale 0 1 1\nShape \"sphere\"\n"},
      // Out-of-range indices are repaired now (RepairableMeshesRenderWithOneWarning); an index
      // count that is no multiple of 3 is still a broken mesh.
      {"index_count",
       good + "Shape \"trianglemesh\" \"point3 P\" [0 0 0 1 0 0 0 1 0] \"integer indices\" [0 1]\n"},
      {"missing_ply", good + "Shape \"plymesh\" \"string filename\" \"nope.ply\"\n"},
      {"garbage", std::string("WorldBegin\n\x01\x02\xff\xfe garbage \x00 bytes\n", 32)},
      {"unterminated_string", good + "Shape \"sphere\n"},
      {"attribute_end_without_begin", good + "AttributeEnd\n"},
      {"missing_include", good + "Include \"nothere.pbrt\"\n"},
  };
  for (const auto& c : cases) {
    std::string scene = write(c.name + ".pbrt", c.text);
    std::string out = (dir_ / (c.name + ".exr")).string();
    RunResult r = run("render " + scene + " -o " + out + " --spp 1");
    EXPECT_EQ(r.status, 1) << c.name << ": " << r.err;
    int errorLines = 0;
    std::string errorLine;
    std::istringstream lines(r.err);
    for (std::string line; std::getline(lines, line);)
      if (!line.empty() && line.find(": warning: ") == std::string::npos) {
        ++errorLines;
        errorLine = line;
      }
    EXPECT_EQ(errorLines, 1) << c.name << ": " << r.err;
    std::regex located("^" + std::regex_replace(scene, std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)") +
                       R"(:\d+:\d+: .+)");
    EXPECT_TRUE(std::regex_match(errorLine, located)) << c.name << ": " << errorLine;
    EXPECT_FALSE(fs::exists(out)) << c.name;
  }
}

// Mesh data that used to refuse the scene (an out-of-range index here) is repaired with one
// warning at the Shape, and the scene renders (scene/mesh_repair.h).
TEST_F(CliTest, RepairableMeshesRenderWithOneWarning) {
  std::string scene = write("repair.pbrt", std::string(kGood) +
                                               "Shape \"trianglemesh\" \"point3 P\" [0 0 0 1 0 0 0 1 0]"
                                               " \"integer indices\" [0 1 2 0 1 7]\n");
  std::string out = (dir_ / "repair.exr").string();
  RunResult r = run("render " + scene + " -o " + out + " --spp 1");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find(scene + ":9:1: warning: trianglemesh: 1 face with out-of-range vertex "
                               "indices dropped\n"),
            std::string::npos)
      << r.err;
  int warnings = 0;
  for (size_t at = r.err.find(": warning: "); at != std::string::npos;
       at = r.err.find(": warning: ", at + 1))
    ++warnings;
  EXPECT_EQ(warnings, 1) << r.err;
  EXPECT_TRUE(fs::exists(out));
}

TEST_F(CliTest, BadCommandLineValuesExit1) {
  std::string scene = write("good.pbrt", kGood);
  for (const std::string& args :
       {std::string("--resolution 12by4"), std::string("--set nosuchparam=3"),
        std::string("--set maxdepth=deep"), std::string("--integrator nosuch"),
        std::string("-o out.bmp")}) {
    RunResult r = run("render " + scene + " " + args + " --spp 1");
    EXPECT_EQ(r.status, 1) << args << ": " << r.err;
    EXPECT_FALSE(r.err.empty()) << args;
  }
  RunResult r = run("render " + (dir_ / "missing.pbrt").string());
  EXPECT_EQ(r.status, 1);
}

TEST_F(CliTest, RendersWithOverridesAndWritesStats) {
  std::string scene = write("good.pbrt", kGood);
  std::string out = (dir_ / "img.pfm").string(), stats = (dir_ / "s.json").string();
  RunResult r = run("render " + scene + " -o " + out + " --spp 3 --resolution 20x10 --seed 5 "
                    "--maxdepth 2 --set strategy=bsdf --threads 1 --stats " + stats + " --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << "--quiet prints nothing: " << r.err;
  pathlab::Image img = pathlab::readImage(out);
  EXPECT_EQ(img.width(), 20);
  EXPECT_EQ(img.height(), 10);
  std::ifstream f(stats);
  std::string json((std::istreambuf_iterator<char>(f)), {});
  for (const char* key : {"\"spp\": 3", "\"wall_s\"", "\"render_s\"", "\"rays\"",
                          "\"samples_per_s\"", "\"mrays_per_s\"", "\"nan_samples\": 0"})
    EXPECT_NE(json.find(key), std::string::npos) << key << " in " << json;
  // A white furnace (albedo-1 convex sphere, uniform environment): with cosine-weighted BSDF
  // sampling every sample is exactly 1, so the image is 1 up to float rounding.
  EXPECT_NEAR(img.mean().g, 1.0, 1e-4);
}

TEST_F(CliTest, SameSeedSameImageWhateverTheThreadCount) {
  std::string scene = write("good.pbrt", kGood);
  std::string a = (dir_ / "a.pfm").string(), b = (dir_ / "b.pfm").string();
  ASSERT_EQ(run("render " + scene + " -o " + a + " --threads 1 --quiet").status, 0);
  ASSERT_EQ(run("render " + scene + " -o " + b + " --threads 2 --quiet").status, 0);
  pathlab::Image ia = pathlab::readImage(a), ib = pathlab::readImage(b);
  ASSERT_EQ(ia.pixelCount(), ib.pixelCount());
  for (size_t i = 0; i < ia.pixelCount(); ++i) {
    ASSERT_EQ(ia.data()[i].r, ib.data()[i].r) << "pixel " << i;
    ASSERT_EQ(ia.data()[i].g, ib.data()[i].g) << "pixel " << i;
    ASSERT_EQ(ia.data()[i].b, ib.data()[i].b) << "pixel " << i;
  }
}

// `make demo` renders scenes/demo: it must load with no warning at all and give a finite image.
TEST_F(CliTest, DemoSceneRendersCleanly) {
  std::string out = (dir_ / "demo.exr").string();
  RunResult r = run("render " + std::string(PATHLAB_SOURCE_DIR) + "/scenes/demo/scene.pbrt -o " +
                    out + " --spp 2 --resolution 32x32");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
  pathlab::Image img = pathlab::readImage(out);
  EXPECT_GT(img.mean().r, 0.01f);
  EXPECT_TRUE(img.mean().isFinite());
  // The frame stays inside the room: no black strip where the camera would see past the floor
  // (the bottom row is lit floor) or the walls' front edges (the side columns are walls).
  const float mean = img.mean().luminance();
  for (int x = 0; x < img.width(); ++x)
    EXPECT_GT(img(x, img.height() - 1).luminance(), 0.05f * mean) << "bottom row, x = " << x;
  for (int y = 0; y < img.height(); ++y) {
    EXPECT_GT(img(0, y).luminance(), 0.05f * mean) << "left column, y = " << y;
    EXPECT_GT(img(img.width() - 1, y).luminance(), 0.05f * mean) << "right column, y = " << y;
  }
}

TEST_F(CliTest, DiffPrintsMetrics) {
  std::string scene = write("good.pbrt", kGood);
  std::string a = (dir_ / "a.exr").string();
  ASSERT_EQ(run("render " + scene + " -o " + a + " --quiet").status, 0);
  RunResult r = run("diff " + a + " " + a + " --block 4");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* key : {"RMSE", "relMSE", "mean ratio", "block"})
    EXPECT_NE(r.out.find(key), std::string::npos) << key << " in " << r.out;
}

}  // namespace

// pbrt-v4's RGB film sensor: ISO and the shutter interval scale the image (exposure time * ISO /
// 100); maxcomponentvalue clamps each sample's largest component.
TEST_F(CliTest, FilmIsoShutterAndMaxComponentValueActAsInPbrtV4) {
  auto withFilm = [](const std::string& filmParams, const std::string& cameraParams) {
    std::string s = kGood;
    auto append = [&s](const std::string& after, const std::string& extra) {
      s.insert(s.find(after) + after.size(), " " + extra);
    };
    append("Camera \"perspective\" \"float fov\" [ 40 ]", cameraParams);
    append("\"integer yresolution\" [ 16 ]", filmParams);
    return s;
  };
  std::string base = write("base.pbrt", withFilm("", ""));
  std::string iso = write("iso.pbrt", withFilm("\"float iso\" 400", "\"float shutterclose\" 0.5"));
  std::string clamp = write("clamp.pbrt", withFilm("\"float maxcomponentvalue\" 0.3", ""));
  for (auto [scene, out] : {std::pair{base, "base.pfm"}, {iso, "iso.pfm"}, {clamp, "clamp.pfm"}}) {
    RunResult r = run("render " + scene + " -o " + path(out) + " --seed 4");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err.find("unused"), std::string::npos) << r.err;
  }
  pathlab::Image a = pathlab::readImage(path("base.pfm")), b = pathlab::readImage(path("iso.pfm")),
                 c = pathlab::readImage(path("clamp.pfm"));
  float maxBase = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x)
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(b(x, y)[k], 2 * a(x, y)[k], 1e-5f * (1 + a(x, y)[k]));  // 0.5 s * 400 / 100
        EXPECT_LE(c(x, y)[k], 0.3f * (1 + 1e-6f));
        maxBase = std::max(maxBase, a(x, y)[k]);
      }
  EXPECT_GT(maxBase, 0.3f);  // the clamp had something to do
}
