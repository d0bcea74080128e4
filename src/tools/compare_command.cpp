#include "tools/compare_command.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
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

namespace {

void checkOptions(const CompareOptions& o) {
  if (o.integrators.empty()) throw InputError("compare: --integrators needs at least one name");
  for (const std::string& name : o.integrators)
    if (!findIntegrator(name)) {
      std::string known;
      for (const IntegratorInfo& info : integratorRegistry())
        known += (known.empty() ? "" : ", ") + info.name;
      throw InputError("--integrators: unknown integrator \"" + name + "\" (known: " + known + ")");
    }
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

RenderedImage renderOne(const CompareOptions& o, const std::string& integrator,
                        const std::string& exrPath, RenderJobResult* job) {
  RenderOptions ro;
  ro.outFile = exrPath;
  ro.integrator = integrator;
  ro.spp = o.spp > 0 ? o.spp : -1;
  ro.timeBudget = o.timeBudget;
  ro.resolution = o.resolution;
  ro.seed = o.seed;
  ro.threads = o.threads;
  ro.quiet = o.quiet;
  RenderControl control;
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

void checkCropsInside(const std::vector<PixelRect>& crops, int w, int h) {
  for (const PixelRect& c : crops)
    if (c.x1 > w || c.y1 > h)
      throw InputError(fmt::format("--crop {},{},{},{}: outside the {}x{} image", c.x0, c.y0, c.x1,
                                   c.y1, w, h));
}

}  // namespace

CompareResult runCompare(const CompareOptions& o, std::ostream& log) {
  checkOptions(o);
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
  for (const std::string& name : o.integrators) {
    CompareEntry e;
    e.name = name;
    e.exrFile = name + ".exr";
    e.pngFile = name + ".png";
    RenderedImage r = renderOne(o, name, inDir(e.exrFile), &e.job);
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
      e.errorMapFile = name + "-error.png";
      writeImage(errorMapImage(err, image.width(), image.height()), inDir(e.errorMapFile));
    }
    if (!o.quiet) {
      const RenderStats& s = e.job.stats;
      log << fmt::format("{:>12}  {:6} spp  {:8.3f} s", name, s.sppDone, s.renderSeconds);
      if (e.diff) log << fmt::format("  rmse {:.5e}  relmse {:.5e}", e.diff->rmse, e.diff->relMse);
      log << "\n" << std::flush;
    }
    images.push_back(image);
    result.entries.push_back(std::move(e));
  }

  result.crops = o.crops;
  if (result.crops.empty() && ref) {
    result.crops = largestErrorRegions(errorSum, result.width, result.height, 2);
    result.cropsChosenAutomatically = true;
  }
  for (size_t c = 0; c < result.crops.size(); ++c) {
    const PixelRect& rect = result.crops[c];
    // About 192 pixels on the page whatever the crop's size, in whole pixels.
    int factor = std::max(1, 192 / std::max(rect.width(), rect.height()));
    for (size_t i = 0; i < images.size(); ++i) {
      std::string file = fmt::format("crop{}-{}.png", c, result.entries[i].name);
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

  result.htmlPath = inDir("index.html");
  writeTextFileAtomic(result.htmlPath, compareReportHtml(result, o));
  return result;
}

}  // namespace pathlab
