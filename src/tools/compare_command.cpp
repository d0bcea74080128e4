#include "tools/compare_command.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <ostream>

#include "core/error.h"
#include "film/image.h"
#include "integrators/integrator.h"
#include "tools/compare_report.h"
#include "tools/comparison_filter.h"
#include "tools/svg_plot.h"

namespace pathlab {

namespace fs = std::filesystem;

PixelRect parseCrop(const std::string& text) {
  PixelRect r;
  char c1 = 0, c2 = 0, c3 = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c%d%c%d%c", &r.x0, &c1, &r.y0, &c2, &r.x1, &c3, &r.y1,
                  &extra) != 7 || c1 != ',' || c2 != ',' || c3 != ',' || r.x0 < 0 || r.y0 < 0 ||
      r.x1 <= r.x0 || r.y1 <= r.y0)
    throw InputError("--crop " + text + ": expected x0,y0,x1,y1 in pixels with x1 > x0 >= 0 and "
                     "y1 > y0 >= 0");
  return r;
}

static bool declaresParam(const IntegratorInfo& info, const std::string& param) {
  return std::any_of(info.params.begin(), info.params.end(),
                     [&](const IntegratorParamSpec& p) { return p.name == param; });
}

CompareVariant parseCompareVariant(const std::string& spec) {
  CompareVariant v;
  v.label = spec;
  size_t colon = spec.find(':');
  v.integrator = spec.substr(0, colon);
  const IntegratorInfo* info = findIntegrator(v.integrator);
  if (!info) {
    std::string known;
    for (const IntegratorInfo& i : integratorRegistry()) known += (known.empty() ? "" : ", ") + i.name;
    throw InputError("--integrators: unknown integrator \"" + v.integrator + "\"" +
                     (spec != v.integrator ? " in \"" + spec + "\"" : "") + " (known: " + known + ")");
  }
  while (colon != std::string::npos) {
    size_t next = spec.find(':', colon + 1);
    std::string kv = spec.substr(colon + 1, next == std::string::npos ? next : next - colon - 1);
    size_t eq = kv.find('=');
    if (eq == 0 || eq == std::string::npos || eq + 1 == kv.size())
      throw InputError("--integrators: \"" + spec + "\": expected NAME:KEY=VALUE[:KEY=VALUE...]");
    std::string key = kv.substr(0, eq);
    if (!declaresParam(*info, key)) {
      std::string known;
      for (const IntegratorParamSpec& p : info->params) known += (known.empty() ? "" : ", ") + p.name;
      throw InputError("--integrators: \"" + spec + "\": " + v.integrator +
                       " has no parameter \"" + key + "\" (it has: " + known + ")");
    }
    v.set.emplace_back(key, kv.substr(eq + 1));
    colon = next;
  }
  // A file name that is also a relative URL: ':' would read as a URL scheme on the page.
  for (char c : spec) v.fileStem += std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' ? c : '-';
  return v;
}

namespace {

void checkOptions(const CompareOptions& o) {
  if (o.integrators.empty()) throw InputError("compare: --integrators needs at least one name");
  for (size_t i = 0; i < o.integrators.size(); ++i)
    if (std::count(o.integrators.begin(), o.integrators.end(), o.integrators[i]) > 1)
      throw InputError("--integrators: \"" + o.integrators[i] + "\" is named twice");
  if ((o.timeBudget > 0) == (o.spp > 0))
    throw InputError("compare: give exactly one of --time SECONDS (same render time for every "
                     "integrator) and --spp N (same samples per pixel)");
  if (o.outDir.empty()) throw InputError("compare: -o DIR is required");
}

// The render as the job wrote it, plus the film at every doubling of spp on the way.
struct RenderedImage {
  Image image;
  std::vector<std::pair<RenderStats, Image>> snapshots;
};

RenderOptions renderOptions(const CompareOptions& o, const CompareVariant& v,
                            const std::string& exrPath) {
  RenderOptions ro;
  ro.outFile = exrPath;
  ro.integrator = v.integrator;
  ro.set = v.set;
  ro.spp = o.spp > 0 ? o.spp : -1;
  ro.timeBudget = o.timeBudget;
  ro.resolution = o.resolution;
  ro.seed = o.seed;
  ro.threads = o.threads;
  ro.quiet = o.quiet;
  return ro;
}

RenderedImage renderOne(const CompareOptions& o, const CompareVariant& v,
                        const std::string& exrPath, RenderControl& control, RenderJobResult* job) {
  RenderOptions ro = renderOptions(o, v, exrPath);
  control.timeBudget = o.timeBudget;
  control.progress = !o.quiet;
  RenderedImage out;
  int nextSpp = 1;
  // Only a copy of the film happens here, during the render (its time counts against the
  // budget, about a millisecond at 256x256); the comparisons wait until the render is over.
  PassObserver snapshot = [&](const RenderStats& stats, const Film& film) {
    if (stats.sppDone < nextSpp) return;
    out.snapshots.emplace_back(stats, film.image(film.lightPathSplatScale()));
    while (nextSpp <= stats.sppDone) nextSpp *= 2;
  };
  *job = runRenderJob(o.scenePath, ro, control, snapshot);
  // Measured on the file as written, so the page's numbers are `pathlab diff`'s on that file.
  out.image = readImage(exrPath);
  return out;
}

// The technique images of an integrator that records them (one declaring "techniquesdir": bdpt,
// vcm), for the page's technique grids. They come from a second render with the timed render's
// seed and spp rather than from the timed render itself: recording them costs time (bdpt on the
// Cornell box at 256^2: 26% slower) and would tilt an equal-time comparison. Rendering is
// deterministic, so they are the techniques of the image shown; `identical` checks that.
void renderTechniques(const CompareOptions& o, const CompareVariant& v, CompareEntry& e,
                      const Image& timedImage, RenderControl& control) {
  const std::string dirName = v.fileStem + "-techniques";
  const std::string dir = (fs::path(o.outDir) / dirName).string();
  RenderOptions ro = renderOptions(o, v, (fs::path(dir) / (v.fileStem + ".exr")).string());
  ro.quiet = true;
  ro.set.emplace_back("techniquesdir", dir);
  // The same sampler set-up as the timed render: in time mode the sampler keeps the file's spp
  // (zsobol, say, would round another --spp down to a power of two), so repeat the time mode
  // with the timed render's spp as the limit instead.
  control.timeBudget = ro.timeBudget > 0 ? 1e30 : 0;
  control.sppLimit = ro.timeBudget > 0 ? e.job.stats.sppDone : 0;
  control.progress = false;
  RenderJobResult job = runRenderJob(o.scenePath, ro, control);
  control.sppLimit = 0;
  if (job.stats.interrupted) return;  // the technique images are of fewer samples: not shown
  e.techniques.directory = dirName;
  e.techniques.seconds = job.stats.renderSeconds;
  Image again = readImage(ro.outFile);
  e.techniques.identical =
      again.width() == timedImage.width() && again.height() == timedImage.height() &&
      std::memcmp(again.data(), timedImage.data(), sizeof(RGB) * again.pixelCount()) == 0;
  // The grids are PREFIX_techniques_KIND.png (integrators/bdpt_technique_images.h).
  for (const fs::directory_entry& f : fs::directory_iterator(dir)) {
    std::string file = f.path().filename().string();
    if (file.find("_techniques_") != std::string::npos && f.path().extension() == ".png")
      e.techniques.grids.push_back(dirName + "/" + file);
  }
  std::sort(e.techniques.grids.begin(), e.techniques.grids.end());
}

void checkCropsInside(const std::vector<PixelRect>& crops, int w, int h) {
  for (const PixelRect& c : crops)
    if (c.x1 > w || c.y1 > h)
      throw InputError(fmt::format("--crop {},{},{},{}: outside the {}x{} image", c.x0, c.y0, c.x1,
                                   c.y1, w, h));
}

}  // namespace

CompareResult runCompare(const CompareOptions& o, std::ostream& log, RenderControl* interrupt) {
  checkOptions(o);
  std::vector<CompareVariant> variants;
  for (const std::string& spec : o.integrators) variants.push_back(parseCompareVariant(spec));
  RenderControl ownControl;
  RenderControl& control = interrupt ? *interrupt : ownControl;
  std::optional<Image> ref;
  if (!o.refPath.empty()) ref = readImage(o.refPath);  // before any render: fail fast
  // The filter the scene renders with: a larger reference is resampled with it, as `pathlab diff
  // --scene` does, so both sides weight the scene alike.
  std::shared_ptr<const Filter> filter = comparisonFilter("", 0, o.scenePath);
  std::error_code ec;
  fs::create_directories(o.outDir, ec);
  if (ec) throw InputError("cannot create output directory '" + o.outDir + "': " + ec.message());
  auto inDir = [&](const std::string& file) { return (fs::path(o.outDir) / file).string(); };

  CompareResult result;
  result.filterName = filter->name();
  std::vector<Image> images;
  Image refAtSize;                // the reference resampled to the render's size
  std::vector<float> errorSum;   // per pixel, over integrators: where to put automatic crops
  for (const CompareVariant& v : variants) {
    const std::string& name = v.label;
    if (control.stop.load()) {
      result.skipped.push_back(name);
      continue;
    }
    CompareEntry e;
    e.name = name;
    e.exrFile = v.fileStem + ".exr";
    e.pngFile = v.fileStem + ".png";
    RenderedImage r = renderOne(o, v, inDir(e.exrFile), control, &e.job);
    const Image& image = r.image;
    writeImage(image, inDir(e.pngFile));
    if (images.empty()) {
      result.width = image.width();
      result.height = image.height();
      checkCropsInside(o.crops, result.width, result.height);
      if (ref) {
        ImageDiff probe = compareImages(image, *ref, 8, filter.get());  // throws if ref is smaller
        refAtSize = probe.refResampled
                        ? resampleWithFilter(*ref, image.width(), image.height(), *filter)
                        : *ref;
        result.referencePngFile = "reference.png";
        writeImage(refAtSize, inDir(result.referencePngFile));
        errorSum.assign(image.pixelCount(), 0.f);
      }
    }
    if (ref) {
      e.diff = compareImages(image, *ref, 8, filter.get());
      for (const auto& [stats, snap] : r.snapshots) {
        ImageDiff d = compareImages(snap, refAtSize);
        e.convergence.push_back({stats.sppDone, stats.renderSeconds, d.rmse, d.relMse});
      }
      if (e.convergence.empty() || e.convergence.back().spp < e.job.stats.sppDone)
        e.convergence.push_back(
            {e.job.stats.sppDone, e.job.stats.renderSeconds, e.diff->rmse, e.diff->relMse});
      std::vector<float> err = relativeErrorPerPixel(image, refAtSize);
      for (size_t i = 0; i < err.size(); ++i) errorSum[i] += err[i];
      e.errorMapFile = v.fileStem + "-error.png";
      writeImage(errorMapImage(err, image.width(), image.height()), inDir(e.errorMapFile));
    }
    if (!o.quiet) {
      const RenderStats& s = e.job.stats;
      log << fmt::format("{:>12}  {:6} spp  {:8.3f} s", name, s.sppDone, s.renderSeconds);
      if (e.diff) log << fmt::format("  rmse {:.5e}  relmse {:.5e}", e.diff->rmse, e.diff->relMse);
      log << "\n" << std::flush;
    }
    const bool recordsTechniques = declaresParam(*findIntegrator(v.integrator), "techniquesdir");
    const long pixels = long(image.width()) * image.height();
    if (o.techniques && recordsTechniques && pixels > o.techniquesMaxPixels &&
        result.techniquesSkipped.empty())
      result.techniquesSkipped = fmt::format(
          "No technique grids at {}x{}: over {} pixels their images take too much space (about "
          "400 MB at 1024x1024). Compare at --resolution 512x512 or less, or render one "
          "integrator with pathlab render --write-techniques DIR.",
          image.width(), image.height(), o.techniquesMaxPixels);
    if (o.techniques && recordsTechniques && pixels <= o.techniquesMaxPixels &&
        !control.stop.load() && e.job.stats.sppDone > 0) {
      renderTechniques(o, v, e, image, control);
      if (!o.quiet && !e.techniques.directory.empty())
        log << fmt::format("{:>12}  technique images in {}/ ({:.3f} s, {})\n", "",
                           e.techniques.directory, e.techniques.seconds,
                           e.techniques.identical ? "same image as the timed render"
                                                  : "NOT the timed render's image");
    }
    images.push_back(image);
    e.fileStem = v.fileStem;
    result.entries.push_back(std::move(e));
  }

  result.crops = o.crops;
  if (result.crops.empty() && !ref && images.size() >= 2) {
    // No reference: where the integrators differ most, from each other's mean (the glass a
    // light tracer cannot see, one integrator's fireflies).
    Image mean(result.width, result.height);
    for (const Image& img : images)
      for (size_t i = 0; i < mean.pixelCount(); ++i)
        mean.data()[i] += img.data()[i] * (1.f / float(images.size()));
    errorSum.assign(mean.pixelCount(), 0.f);
    for (const Image& img : images) {
      std::vector<float> err = relativeErrorPerPixel(img, mean);
      for (size_t i = 0; i < err.size(); ++i) errorSum[i] += err[i];
    }
  }
  if (result.crops.empty() && !errorSum.empty()) {
    result.crops = largestErrorRegions(errorSum, result.width, result.height, 2);
    result.cropsChosenAutomatically = true;
  }
  for (size_t c = 0; c < result.crops.size(); ++c) {
    const PixelRect& rect = result.crops[c];
    // About 192 pixels on the page whatever the crop's size, in whole pixels.
    int factor = std::max(1, 192 / std::max(rect.width(), rect.height()));
    for (size_t i = 0; i < images.size(); ++i) {
      std::string file = fmt::format("crop{}-{}.png", c, result.entries[i].fileStem);
      writeImage(cropEnlarged(images[i], rect, factor), inDir(file));
      result.entries[i].cropFiles.push_back(file);
    }
    if (ref) {
      std::string file = fmt::format("crop{}-reference.png", c);
      writeImage(cropEnlarged(refAtSize, rect, factor), inDir(file));
      result.referenceCropFiles.push_back(file);
    }
  }

  if (ref) {
    std::vector<LogLogSeries> series;
    for (CompareEntry& e : result.entries) {
      LogLogSeries s{e.name, {}, {}};
      for (const ConvergencePoint& p : e.convergence)
        if (p.seconds > 0 && p.rmse > 0) {
          s.x.push_back(p.seconds);
          s.y.push_back(p.rmse);
        }
      if (s.x.size() >= 2 && s.x.front() != s.x.back()) e.rmseVsTime = fitLogLog(s.x, s.y);
      series.push_back(std::move(s));
    }
    LogLogPlotOptions po;
    po.title = fmt::format("RMSE vs render time at {}x{}", result.width, result.height);
    po.xLabel = "render time (s)";
    po.yLabel = "RMSE against the reference";
    result.plotFile = "convergence.svg";
    writeTextFileAtomic(inDir(result.plotFile), logLogPlotSvg(series, po));
  }

  writeTextFileAtomic(inDir("summary.md"), compareSummaryMarkdown(result, o));
  result.htmlPath = inDir("index.html");
  writeTextFileAtomic(result.htmlPath, compareReportHtml(result, o));
  return result;
}

}  // namespace pathlab
