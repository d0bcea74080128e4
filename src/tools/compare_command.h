// `pathlab compare`: several integrators on the same scene, for the same render time (or the same
// spp), one after the other on all cores, and an HTML page that puts them side by side (issue
// 11): tone-mapped images, throughput, error against a reference, false-colour error maps,
// enlarged crops and error-against-time convergence with fitted slopes. Every render goes
// through runRenderJob (tools/render_job.h), so it is exactly what `pathlab render --integrator
// NAME` would give, scene maxdepth kept; every number is compareImages' (film/image_metrics.h),
// with the reference resampled by the scene's pixel filter, as `pathlab diff --scene` does.
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "core/vecmath.h"
#include "film/image_metrics.h"
#include "tools/compare_figures.h"
#include "tools/discrepancy.h"
#include "tools/render_job.h"

namespace pathlab {

struct CompareOptions {
  std::string scenePath, refPath, outDir;  // refPath "" = no reference: no errors, no "best"
  std::vector<std::string> integrators;    // registry names (integratorRegistry())
  double timeBudget = 0;                   // seconds per integrator; exactly one of timeBudget
  int spp = 0;                             // and spp is set
  Point2i resolution{-1, -1};              // -1: the scene's
  std::vector<PixelRect> crops;            // none + a reference: chosen automatically
  std::optional<uint64_t> seed;
  int threads = 0;     // 0 = all cores
  bool quiet = false;  // no progress or per-integrator lines
};

// Error against the reference after `spp` samples per pixel, `seconds` into the render.
struct ConvergencePoint {
  int spp = 0;
  double seconds = 0;
  double rmse = 0, relMse = 0;
};

struct CompareEntry {
  std::string name;
  RenderJobResult job;
  std::string exrFile, pngFile, errorMapFile;  // file names inside the output directory
  std::optional<ImageDiff> diff;               // with a reference
  std::vector<ConvergencePoint> convergence;   // at each doubling of spp, then the final image
  std::optional<LogLogFit> rmseVsTime;         // fitted when >= 2 distinct times
  std::vector<std::string> cropFiles;          // one per CompareResult::crops
};

struct CompareResult {
  std::vector<CompareEntry> entries;
  int width = 0, height = 0;
  std::vector<PixelRect> crops;
  bool cropsChosenAutomatically = false;
  std::vector<std::string> referenceCropFiles;
  std::string referencePngFile;  // the reference resampled to the render size; "" without one
  std::string plotFile;          // convergence.svg; "" without a reference
  std::string filterName;        // the pixel filter the reference was resampled with
  std::string htmlPath;          // DIR/index.html
};

// Renders, measures and writes DIR/index.html with NAME.exr, NAME.png, NAME-error.png,
// cropI-NAME.png, reference.png, cropI-reference.png and convergence.svg beside it. Throws
// InputError for bad input (unknown integrator: the message lists the known ones; both or neither
// of time and spp; an unreadable reference) before rendering anything where it can; images
// already written stay on disk.
CompareResult runCompare(const CompareOptions& options, std::ostream& log);

// "x0,y0,x1,y1" (pixels, x1 > x0, y1 > y0) -> PixelRect. Throws InputError.
PixelRect parseCrop(const std::string& text);

}  // namespace pathlab
