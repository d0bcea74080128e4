// `pathlab compare`: several integrators on the same scene, for the same render time (or the same
// spp), one after the other on all cores, and an HTML page that puts them side by side (issue
// 11): tone-mapped images, throughput, error against a reference, false-colour error maps,
// enlarged crops and error-against-time convergence with fitted slopes. Every render goes
// through runRenderJob (tools/render_job.h), so it is exactly what `pathlab render --integrator
// NAME` would give, scene maxdepth kept; every number is compareImages' (film/image_metrics.h),
// with the reference resampled by the scene's pixel filter, as `pathlab diff --scene` does.
#pragma once

#include <algorithm>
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
  // Registry names (integratorRegistry()), each optionally with parameters for it alone:
  // "path:strategy=bsdf" (parseCompareVariant).
  std::vector<std::string> integrators;
  double timeBudget = 0;                   // seconds per integrator; exactly one of timeBudget
  int spp = 0;                             // and spp is set
  Point2i resolution{-1, -1};              // -1: the scene's
  std::vector<PixelRect> crops;            // none + a reference: chosen automatically
  std::optional<uint64_t> seed;
  int threads = 0;     // 0 = all cores
  bool quiet = false;  // no progress or per-integrator lines
  // Technique grids of the integrators that record them (bdpt, vcm), up to this many pixels
  // (their EXRs take ~100 MB and the grid PNG ~3600x2600 at 512x512).
  bool techniques = true;
  long techniquesMaxPixels = 512 * 512;
};

// Error against the reference after `spp` samples per pixel, `seconds` into the render.
struct ConvergencePoint {
  int spp = 0;
  double seconds = 0;
  double rmse = 0, relMse = 0;
};

// An integrator's technique images (its "techniquesdir" parameter), from a second render with the
// timed render's seed and spp (see runCompare).
struct TechniqueRender {
  std::string directory;           // inside the output directory; "" = none recorded
  std::vector<std::string> grids;  // the grid PNGs (weighted, unweighted), relative paths
  double seconds = 0;              // that render's time
  bool identical = false;          // its image equals the timed render's, bit for bit
};

// One column of the comparison: "NAME[:KEY=VALUE]...", e.g. "path:strategy=light" (Veach's
// MIS comparison: the same integrator with one technique switched off). The parameters are
// applied like `render --set`, on top of the scene's kept ones.
struct CompareVariant {
  std::string label;       // the spec as given: the page's name for it
  std::string integrator;  // registry name
  std::vector<std::pair<std::string, std::string>> set;
  std::string fileStem;    // label with every character but [A-Za-z0-9_.] replaced by '-'
};
// Throws InputError for an unknown integrator (listing the known ones), a parameter it does not
// declare, or a malformed KEY=VALUE.
CompareVariant parseCompareVariant(const std::string& spec);

struct CompareEntry {
  std::string name;  // CompareVariant::label
  std::string fileStem;
  RenderJobResult job;
  std::string exrFile, pngFile, errorMapFile;  // file names inside the output directory
  std::optional<ImageDiff> diff;               // with a reference
  std::vector<ConvergencePoint> convergence;   // at each doubling of spp, then the final image
  std::optional<LogLogFit> rmseVsTime;         // fitted when >= 2 distinct times
  std::vector<std::string> cropFiles;          // one per CompareResult::crops
  TechniqueRender techniques;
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
  std::vector<std::string> skipped;  // not rendered: the comparison was interrupted before them
  std::string techniquesSkipped;     // why no technique grids were recorded; "" = not skipped
  bool interrupted() const {
    return !skipped.empty() ||
           std::any_of(entries.begin(), entries.end(),
                       [](const CompareEntry& e) { return e.job.stats.interrupted; });
  }
};

// Renders, measures and writes DIR/index.html (and its table as DIR/summary.md) with NAME.exr, NAME.png, NAME-error.png,
// cropI-NAME.png, reference.png, cropI-reference.png and convergence.svg beside it. Throws
// InputError for bad input (unknown integrator: the message lists the known ones; both or neither
// of time and spp; an unreadable reference) before rendering anything where it can; images
// already written stay on disk. `interrupt` (optional) is the control a signal handler stops:
// then the render in progress writes what it has, the integrators after it are skipped
// (CompareResult::skipped), and the page is written for what was rendered.
CompareResult runCompare(const CompareOptions& options, std::ostream& log,
                         RenderControl* interrupt = nullptr);

// "x0,y0,x1,y1" (pixels, x1 > x0, y1 > y0) -> PixelRect. Throws InputError.
PixelRect parseCrop(const std::string& text);

}  // namespace pathlab
