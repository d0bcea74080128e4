// `pathlab compare` end to end on a tiny box: the page's numbers are those `pathlab diff --scene`
// prints for the images it wrote, every file the page names exists, the convergence plot has one
// curve per integrator, and bad input is refused clearly (exit status 1) without deleting what was
// already rendered. Plus the image helpers the page is made of (tools/compare_figures.h).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <regex>
#include <sstream>
#include <string>

#include "core/error.h"
#include "film/image.h"
#include "support/box_scene.h"
#include "support/cli_fixture.h"
#include "tools/compare_command.h"
#include "tools/compare_figures.h"
#include "tools/svg_check.h"

namespace fs = std::filesystem;

namespace pathlab {
namespace {

// A closed diffuse box lit by an area light (as in checkpoint_test.cpp, without the glass sphere:
// lower variance, so few samples give a meaningful error).
const std::string kBox = test::closedBoxScene(R"(Film "rgb" "integer xresolution" [ 40 ] "integer yresolution" [ 32 ]
Sampler "independent" "integer pixelsamples" [ 16 ]
PixelFilter "gaussian"
Integrator "path" "integer maxdepth" [ 4 ])");

class CompareCli : public test::CliFixture {
 protected:
  void SetUp() override {
    CliFixture::SetUp();
    scene_ = write("box.pbrt", kBox);
  }
  // A reference twice the size, so the page's numbers go through the filtered resampling.
  std::string makeReference() {
    std::string ref = path("ref.exr");
    test::CliRun r = run("render " + scene_ + " --spp 256 --resolution 80x64 --quiet -o " + ref);
    EXPECT_EQ(r.status, 0) << r.err;
    return ref;
  }
  std::string scene_;
};

// The page's data: the JSON object in <script id="data"> (the rest is the template's code).
std::string pageData(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"data\">";
  size_t a = html.find(open);
  if (a == std::string::npos) return "";
  a += open.size();
  return html.substr(a, html.find("</script>", a) - a);
}

// The value of `"key": number` in the n-th integrator object of the page's JSON.
double jsonNumber(const std::string& html, const std::string& integrator, const std::string& key) {
  size_t at = html.find("{\"name\": \"" + integrator + "\"");
  if (at == std::string::npos) return NAN;
  std::smatch m;
  std::string rest = html.substr(at, html.find("\"convergence\"", at) - at);
  if (!std::regex_search(rest, m, std::regex("\"" + key + "\": ([-0-9.e+]+)"))) return NAN;
  return std::stod(m[1]);
}

// "  RMSE            0.0550891" -> 0.0550891 from `pathlab diff` output.
double diffNumber(const std::string& out, const std::string& label) {
  std::smatch m;
  if (!std::regex_search(out, m, std::regex("\\n  " + label + " +([-0-9.e+]+)"))) return NAN;
  return std::stod(m[1]);
}

TEST_F(CompareCli, PageNumbersAreThoseOfDiffAndEveryReferencedFileExists) {
  std::string ref = makeReference();
  std::string out = path("out");
  test::CliRun r = run("compare " + scene_ + " --integrators path,lighttracer,bdpt --spp 16 --ref " +
                       ref + " --seed 3 --quiet -o " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string page = slurp(out + "/index.html"), html = pageData(page);
  ASSERT_FALSE(html.empty());

  for (const char* name : {"path", "lighttracer", "bdpt"}) {
    test::CliRun d = run(std::string("diff ") + out + "/" + name + ".exr " + ref + " --scene " + scene_);
    ASSERT_EQ(d.status, 0) << d.err;
    // diff prints 6 significant digits, the page 9.
    for (auto [key, label] : {std::pair{"rmse", "RMSE"}, std::pair{"relMse", "relMSE"}}) {
      double page = jsonNumber(html, name, key), printed = diffNumber(d.out, label);
      ASSERT_TRUE(std::isfinite(page) && std::isfinite(printed)) << name << " " << key;
      EXPECT_NEAR(page, printed, 6e-6 * printed) << name << " " << key;
    }
    EXPECT_EQ(jsonNumber(html, name, "spp"), 16) << name;
    EXPECT_GT(jsonNumber(html, name, "raysPerSecond"), 0) << name;
  }

  // Every file the page names ("....png", ".exr", ".svg" in quotes) is there.
  std::regex file("\"([A-Za-z0-9_.-]+\\.(png|svg|exr))\"");
  int files = 0;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), file); it != std::sregex_iterator();
       ++it, ++files)
    EXPECT_TRUE(fs::exists(out + "/" + (*it)[1].str())) << (*it)[1].str();
  // 3 x (exr, png, error map, 2 automatic crops) + reference, its 2 crops, the plot.
  EXPECT_GE(files, 3 * 5 + 4);
  EXPECT_NE(html.find("\"cropsAutomatic\": true"), std::string::npos);
  EXPECT_EQ(page.find("http://"), std::string::npos);  // nothing from the network
  EXPECT_EQ(page.find("https://"), std::string::npos);

  // summary.md: the same numbers as a Markdown table, one row per integrator.
  const std::string md = slurp(out + "/summary.md");
  for (const char* name : {"path", "lighttracer", "bdpt"}) {
    std::smatch m;
    ASSERT_TRUE(std::regex_search(md, m, std::regex(std::string("\\| ") + name +
                                                    " \\| 16 \\|[^\n]*\\| ([0-9.e+-]+) \\| ([0-9.e+-]+) \\| [0-9.]+ [0-9.]+ [0-9.]+ \\|")))
        << name << "\n" << md;
    EXPECT_NEAR(std::stod(m[1]), jsonNumber(html, name, "rmse"), 1e-4 * jsonNumber(html, name, "rmse"));
    EXPECT_NEAR(std::stod(m[2]), jsonNumber(html, name, "relMse"), 1e-4 * jsonNumber(html, name, "relMse"));
  }

  test::SvgCheck svg = test::checkSvg(slurp(out + "/convergence.svg"));
  ASSERT_TRUE(svg.wellFormed) << svg.error;
  EXPECT_EQ(svg.elementCounts["polyline"], 3);
}

TEST_F(CompareCli, WithoutReferenceNamesNoBestAndKeepsGivenCrops) {
  std::string out = path("out");
  test::CliRun r = run("compare " + scene_ + " --integrators path,bdpt --time 0.2 --crop 4,4,20,20 "
                       "--quiet -o " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  std::string html = slurp(out + "/index.html"), data = pageData(html);
  ASSERT_FALSE(data.empty());
  EXPECT_NE(data.find("\"reference\": \"\""), std::string::npos);
  EXPECT_EQ(data.find("\"rmse\""), std::string::npos);  // no error numbers at all
  EXPECT_NE(html.find("so the errors are unknown and no"), std::string::npos);
  EXPECT_TRUE(fs::exists(out + "/crop0-path.png"));
  EXPECT_TRUE(fs::exists(out + "/crop0-bdpt.png"));
  EXPECT_FALSE(fs::exists(out + "/convergence.svg"));
  Image crop = readImage(out + "/crop0-path.png");
  EXPECT_EQ(crop.width() % 16, 0);  // whole-pixel enlargement
  EXPECT_GT(crop.width(), 16);
}

TEST_F(CompareCli, BadInputIsRefusedWithExitStatus1) {
  std::string out = path("out");
  test::CliRun r = run("compare " + scene_ + " --integrators path,nosuch --spp 4 -o " + out);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("unknown integrator \"nosuch\""), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("bdpt"), std::string::npos) << "lists the known ones: " << r.err;

  r = run("compare " + scene_ + " --integrators path --spp 4 --time 1 -o " + out);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("exactly one of --time"), std::string::npos) << r.err;
  r = run("compare " + scene_ + " --integrators path -o " + out);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("exactly one of --time"), std::string::npos) << r.err;

  r = run("compare " + scene_ + " --integrators path --spp 4 --ref " + path("missing.exr") +
          " -o " + out);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("missing.exr"), std::string::npos) << r.err;

  // A crop outside the image is found after the first render: that image stays.
  r = run("compare " + scene_ + " --integrators path,bdpt --spp 2 --crop 0,0,100,10 --quiet -o " +
          out);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("outside the 40x32 image"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(out + "/path.exr"));

  r = run("compare " + scene_ + " --integrators path --spp 2 --crop 5,5,2,9 -o " + out);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--crop 5,5,2,9"), std::string::npos) << r.err;
}

// bdpt's technique grid comes from a second render with the timed render's seed and spp: its
// image must be the timed one bit for bit (the page says so), and the grid files must exist.
// The path tracer records no techniques, so it gets none.
// With zsobol, whose layout depends on its spp (another --spp is rounded down to a power of two),
// so the second render must repeat the time mode with an spp limit, not ask for --spp N.
TEST_F(CompareCli, TechniqueGridsComeFromARenderOfTheSameImage) {
  std::string out = path("out"), text = kBox;
  text.replace(text.find("\"independent\""), 13, "\"zsobol\"");
  const std::string scene = write("box-zsobol.pbrt", text);
  test::CliRun r = run("compare " + scene + " --integrators path,bdpt --time 0.3 --quiet -o " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  std::string data = pageData(slurp(out + "/index.html"));
  size_t at = data.find("\"techniques\": {\"directory\": \"bdpt-techniques\"");
  ASSERT_NE(at, std::string::npos) << data;
  EXPECT_EQ(data.find("\"techniques\"", at + 1), std::string::npos) << "only bdpt has them";
  EXPECT_NE(data.find("\"identical\": true", at), std::string::npos) << data.substr(at, 300);
  for (const char* kind : {"weighted", "unweighted"}) {
    std::string grid = std::string("bdpt-techniques/bdpt_techniques_") + kind + ".png";
    EXPECT_NE(data.find(grid), std::string::npos) << grid;
    EXPECT_TRUE(fs::exists(out + "/" + grid)) << grid;
  }
  // The identity check can fail: the technique render's own image, against the timed one.
  Image timed = readImage(out + "/bdpt.exr"), again = readImage(out + "/bdpt-techniques/bdpt.exr");
  ASSERT_EQ(timed.pixelCount(), again.pixelCount());
  EXPECT_EQ(0, std::memcmp(timed.data(), again.data(), sizeof(RGB) * timed.pixelCount()));

  r = run("compare " + scene_ + " --integrators bdpt --spp 2 --no-techniques --quiet -o " +
          path("out2"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(pageData(slurp(path("out2") + "/index.html")).find("\"techniques\""), std::string::npos);
  EXPECT_FALSE(fs::exists(path("out2") + "/bdpt-techniques"));
}

// Without a reference the automatic crops go where the integrators differ most from their mean:
// a glass sphere in the middle of the box, black for the light tracer (no connection to the
// camera through a specular vertex), lit for the path tracer.
TEST_F(CompareCli, WithoutReferenceCropsGoWhereTheIntegratorsDiffer) {
  const std::string glass = test::closedBoxScene(R"(Film "rgb" "integer xresolution" [ 40 ] "integer yresolution" [ 32 ]
Sampler "independent" "integer pixelsamples" [ 16 ]
Integrator "path" "integer maxdepth" [ 4 ])", R"(Material "dielectric" "float eta" [ 1.5 ]
Shape "sphere" "float radius" [ 0.4 ]
)", /*lightFacingDown=*/true);
  std::string out = path("out");
  test::CliRun r = run("compare " + write("glass.pbrt", glass) +
                       " --integrators path,lighttracer --spp 16 --quiet -o " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  std::string data = pageData(slurp(out + "/index.html"));
  EXPECT_NE(data.find("\"cropsAutomatic\": true"), std::string::npos) << data;
  // The sphere projects to about 5 pixels around the image centre (20, 16): one of the two crops
  // holds it.
  std::regex rect("\"x0\": (\\d+), \"y0\": (\\d+), \"x1\": (\\d+), \"y1\": (\\d+)");
  int crops = 0, holdSphere = 0;
  for (auto it = std::sregex_iterator(data.begin(), data.end(), rect); it != std::sregex_iterator();
       ++it, ++crops) {
    const std::smatch& m = *it;
    holdSphere += std::stoi(m[1]) <= 17 && std::stoi(m[3]) >= 23 && std::stoi(m[2]) <= 13 &&
                  std::stoi(m[4]) >= 19;
  }
  EXPECT_GE(crops, 1);  // a second 16-pixel square may not fit beside the first in 40x32
  EXPECT_EQ(holdSphere, 1) << data.substr(data.find("\"crops\""), 200);
  EXPECT_TRUE(fs::exists(out + "/crop0-lighttracer.png"));
}

// Over techniquesMaxPixels (512x512 by default: 400 MB of technique EXRs at 1024x1024) the grids
// are skipped, and the page says why instead of silently showing none.
TEST_F(CompareCli, TechniqueGridsAreSkippedWithANoteForLargeImages) {
  CompareOptions o;
  o.scenePath = scene_;
  o.integrators = {"bdpt"};
  o.spp = 1;
  o.outDir = path("out");
  o.quiet = true;
  o.techniquesMaxPixels = 40 * 32 - 1;
  std::ostringstream log;
  CompareResult r = runCompare(o, log);
  EXPECT_NE(r.techniquesSkipped.find("No technique grids at 40x32"), std::string::npos);
  EXPECT_TRUE(r.entries.at(0).techniques.directory.empty());
  EXPECT_FALSE(fs::exists(path("out") + "/bdpt-techniques"));
  EXPECT_NE(slurp(r.htmlPath).find("No technique grids at 40x32"), std::string::npos);
}

// Veach's MIS comparison is one integrator three times with one technique switched off: each
// variant renders with its parameter (light-only and BSDF-only differ from MIS, and from each
// other), under a file name that is also a plain relative URL.
TEST_F(CompareCli, IntegratorVariantsRenderWithTheirParameters) {
  std::string out = path("out");
  test::CliRun r = run("compare " + scene_ +
                       " --integrators path,path:strategy=light,path:strategy=bsdf --spp 4 "
                       "--quiet -o " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  std::string data = pageData(slurp(out + "/index.html"));
  EXPECT_NE(data.find("{\"name\": \"path:strategy=light\""), std::string::npos) << data;
  EXPECT_NE(data.find("\"png\": \"path-strategy-bsdf.png\""), std::string::npos) << data;
  EXPECT_NE(data.find("\"strategy\": \"bsdf\""), std::string::npos) << "effective params";
  Image mis = readImage(out + "/path.exr"), light = readImage(out + "/path-strategy-light.exr"),
        bsdf = readImage(out + "/path-strategy-bsdf.exr");
  auto differ = [](const Image& a, const Image& b) {
    return std::memcmp(a.data(), b.data(), sizeof(RGB) * a.pixelCount()) != 0;
  };
  EXPECT_TRUE(differ(mis, light));
  EXPECT_TRUE(differ(mis, bsdf));
  EXPECT_TRUE(differ(light, bsdf));

  for (const char* bad : {"path:nosuch=1", "path:strategy", "path:=light", "nosuch:strategy=light"}) {
    r = run("compare " + scene_ + " --integrators " + bad + " --spp 1 -o " + path("bad"));
    EXPECT_EQ(r.status, 1) << bad;
    EXPECT_NE(r.err.find(bad), std::string::npos) << bad << ": " << r.err;
    EXPECT_FALSE(fs::exists(path("bad") + "/index.html")) << "refused before rendering";
  }
}

// SIGINT during the first render: it writes what it has, the rest is skipped, the page is written
// for what was rendered and says so, and the exit status is 130.
TEST_F(CompareCli, InterruptWritesThePageForWhatWasRendered) {
  std::string out = path("out");
  test::CliRun r = runInterrupted("compare " + scene_ + " --integrators path,bdpt --time 60 "
                                  "--quiet -o " + out, 1.5);
  ASSERT_EQ(r.status, 130) << r.err;
  EXPECT_NE(r.err.find("not rendered: bdpt"), std::string::npos) << r.err;
  std::string data = pageData(slurp(out + "/index.html"));
  EXPECT_NE(data.find("\"skipped\": [\"bdpt\"]"), std::string::npos) << data;
  EXPECT_NE(data.find("\"interrupted\": true"), std::string::npos) << data;
  EXPECT_TRUE(fs::exists(out + "/path.exr"));
  EXPECT_GT(jsonNumber(data, "path", "spp"), 0);
}

TEST(CompareFigures, LargestErrorRegionsFindTheHotSpotsWithoutOverlap) {
  int w = 64, h = 48;
  std::vector<float> e(size_t(w) * h, 0.01f);
  for (int y = 30; y < 40; ++y)
    for (int x = 40; x < 50; ++x) e[size_t(y) * w + x] = 5;
  for (int y = 2; y < 6; ++y)
    for (int x = 2; x < 6; ++x) e[size_t(y) * w + x] = 3;
  std::vector<PixelRect> r = largestErrorRegions(e, w, h, 2);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].width(), 16);
  EXPECT_TRUE(r[0].x0 <= 40 && r[0].x1 >= 50 && r[0].y0 <= 30 && r[0].y1 >= 40);
  EXPECT_TRUE(r[1].x0 <= 2 && r[1].x1 >= 6 && r[1].y0 <= 2 && r[1].y1 >= 6);
}

TEST(CompareFigures, CropIsEnlargedPixelForPixel) {
  Image img(4, 4);
  img(1, 2) = RGB(1.f);
  Image c = cropEnlarged(img, {1, 1, 3, 3}, 3);
  ASSERT_EQ(c.width(), 6);
  EXPECT_EQ(c(0, 3).r, 1.f);
  EXPECT_EQ(c(2, 5).r, 1.f);
  EXPECT_EQ(c(3, 3).r, 0.f);
  EXPECT_EQ(c(0, 2).r, 0.f);
}

TEST(CompareFigures, ErrorMapUsesTheSharedScale) {
  Image m = errorMapImage({0.f, 1e-3f, 1.f, 100.f}, 4, 1);
  const auto& stops = errorMapStops();
  EXPECT_NEAR(linearToSrgb(m(0, 0).r), stops.front()[0], 1e-5);
  EXPECT_NEAR(linearToSrgb(m(1, 0).g), stops.front()[1], 1e-5);
  EXPECT_NEAR(linearToSrgb(m(2, 0).b), stops.back()[2], 1e-5);
  EXPECT_NEAR(linearToSrgb(m(3, 0).r), stops.back()[0], 1e-5);
}

TEST(CompareOptions, ParseCrop) {
  PixelRect r = parseCrop("1,2,30,40");
  EXPECT_EQ(r.x0, 1);
  EXPECT_EQ(r.y1, 40);
  for (const char* bad : {"", "1,2,3", "1,2,3,4,5", "4,0,2,8", "a,b,c,d", "-1,0,4,4"})
    EXPECT_THROW(parseCrop(bad), InputError) << bad;
}

}  // namespace
}  // namespace pathlab
