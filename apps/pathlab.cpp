// pathlab command line: flags -> library calls, nothing else.
//   pathlab render SCENE.pbrt [options]     render a pbrt-v4 scene
//   pathlab diff TEST REF [--block N]        image-error metrics against a reference
//   pathlab convert IN OUT [--exposure E]    convert between EXR, PFM, PNG
//   pathlab sampler --name NAME [options]    print, measure, plot or sweep a point set
//   pathlab converge SCENE --ref REF [opts]  error vs spp per sampler: CSV + log-log SVG
//   pathlab compare SCENE --integrators a,b  integrators side by side: DIR/index.html
#include <CLI/CLI.hpp>

#include <fmt/format.h>

#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "film/image.h"
#include "film/image_metrics.h"
#include "sampling/point_sets.h"
#include "tools/compare_command.h"
#include "tools/comparison_filter.h"
#include "tools/converge_command.h"
#include "tools/render_job.h"
#include "tools/sampler_command.h"

using namespace pathlab;

namespace {

RenderControl* gControl = nullptr;

volatile std::sig_atomic_t gSignal = 0;

extern "C" void onInterrupt(int sig) {
  // First SIGINT or SIGTERM: stop after the tiles in flight and write what was rendered.
  // A second one of either gets the default action (exit at once).
  gSignal = sig;
  if (gControl) gControl->stop.store(true);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

Point2i parseResolution(const std::string& s) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(s.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X') ||
      w <= 0 || h <= 0)
    throw InputError("--resolution " + s + ": expected WxH with positive integers, e.g. 640x480");
  return {w, h};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"pathlab: a physically based renderer for studying light transport"};
  app.require_subcommand(1);

  RenderOptions opt;
  std::string scenePath, resolution, statsFile;
  std::vector<std::string> sets;
  int64_t seed = -1;
  auto* render = app.add_subcommand("render", "render a pbrt-v4 scene");
  render->add_option("scene", scenePath, "scene file (.pbrt)")->required();
  render->add_option("-o,--outfile", opt.outFile, "output image (.exr, .png, .pfm)");
  render->add_option("--spp", opt.spp, "samples per pixel (overrides the scene)")
      ->check(CLI::PositiveNumber);
  render->add_option("--time", opt.timeBudget,
                     "render whole 1-spp passes until SECONDS have passed")
      ->check(CLI::PositiveNumber);
  render->add_option("--integrator", opt.integrator,
                     "integrator name (path, lighttracer, bdpt, normals, albedo)");
  render->add_option("--sampler", opt.sampler, "sampler name (independent, stratified, ...)");
  render->add_option("--maxdepth", opt.maxDepth, "maximum path depth")->check(CLI::NonNegativeNumber);
  render->add_option("--seed", seed, "random seed")->check(CLI::NonNegativeNumber);
  render->add_option("--threads,--nthreads", opt.threads, "worker threads (default: all cores)")
      ->check(CLI::NonNegativeNumber);
  render->add_option("--resolution", resolution, "film resolution WxH (same camera)");
  render->add_option("--set", sets, "KEY=VALUE integrator parameter override (repeatable)");
  std::string techniquesDir;
  render->add_option("--write-techniques", techniquesDir,
                     "bdpt: write every (s,t) technique's weighted and unweighted image and a grid "
                     "to DIR (same as --set techniquesdir=DIR)");
  render->add_option("--stats", statsFile, "write render figures as JSON");
  render->add_flag("--quiet", opt.quiet, "no progress line, warnings or summary");
  render->add_option("--checkpoint", opt.checkpointFile,
                     "keep an atomic checkpoint of the render in FILE (written every "
                     "--checkpoint-every seconds, on interrupt and at the end)");
  render->add_option("--checkpoint-every", opt.checkpointEvery,
                     "seconds between checkpoints (default 60)")
      ->check(CLI::NonNegativeNumber);
  render->add_option("--resume", opt.resumeFile,
                     "continue the render saved in checkpoint FILE (same scene and options); "
                     "the result is bit-identical to an uninterrupted render");
  std::string replayPixel;
  render->add_option("--pixel", replayPixel,
                     "X,Y: re-render only camera sample --sample-index of this pixel and print "
                     "its path (to replay a logged bad sample)");
  render->add_option("--sample-index", opt.replaySampleIndex, "sample index for --pixel")
      ->check(CLI::NonNegativeNumber);
  render->add_flag("--lenient", opt.lenient,
                   "missing texture images and PLY files: warn and render with a neutral "
                   "fallback instead of failing");

  std::string testPath, refPath;
  int block = 8;
  auto* diff = app.add_subcommand("diff", "compare an image with a reference");
  diff->add_option("test", testPath, "image to check")->required();
  diff->add_option("ref", refPath, "reference image (box-filtered to the test's size)")->required();
  std::string diffFilter, diffScene;
  float diffFilterRadius = -1;
  diff->add_option("--filter", diffFilter,
                   "resample the reference with this pixel filter (box, triangle, gaussian, "
                   "mitchell, sinc) as the test was rendered, instead of area averaging");
  diff->add_option("--filter-radius", diffFilterRadius, "radius of --filter in test pixels");
  diff->add_option("--scene", diffScene, "take --filter from this scene's PixelFilter");
  diff->add_option("--block", block, "block size for the block-average metric")
      ->check(CLI::PositiveNumber);

  std::string inPath, outPath;
  float exposure = 0;
  auto* convert = app.add_subcommand("convert", "convert an image (EXR, PFM, PNG)");
  convert->add_option("in", inPath)->required();
  convert->add_option("out", outPath)->required();
  convert->add_option("--exposure", exposure, "PNG output: multiply by 2^E before sRGB");

  SamplerCommandOptions samplerOpt;
  std::string pair = "0,1";
  int64_t samplerSeed = 0;
  bool listPointSets = false;
  auto* sampler = app.add_subcommand("sampler", "print, measure, plot or sweep a point set");
  sampler->add_option("--name", samplerOpt.name, "point set (--list shows the names)");
  sampler->add_option("--count,-n", samplerOpt.count, "number of points N")
      ->check(CLI::PositiveNumber);
  sampler->add_option("--dims,-d", samplerOpt.dims, "dimensions D")->check(CLI::PositiveNumber);
  sampler->add_option("--seed", samplerSeed, "seed of the randomization")
      ->check(CLI::NonNegativeNumber);
  sampler->add_option("--randomization", samplerOpt.randomization,
                      "none, permutedigits, fastowen, owen (rendering samplers)");
  sampler->add_option("--discrepancy", samplerOpt.discrepancy,
                      "star (exact, 2D projection --pair) or l2star (Warnock, all dims)");
  sampler->add_option("--plot", samplerOpt.plotFile, "write an SVG scatter plot of --pair");
  sampler->add_option("--pair", pair, "two dimensions I,J for --plot and star discrepancy");
  sampler->add_flag("--csv", samplerOpt.csv, "comma-separated output with a header row");
  sampler->add_flag("--sweep", samplerOpt.sweep,
                    "discrepancy for N = 2^4..2^14 and the fitted log-log slope");
  sampler->add_flag("--list", listPointSets, "list the point-set names");

  ConvergeOptions convergeOpt;
  std::string convergeSamplers, convergeSpp = "1..1024", convergeResolution;
  int64_t convergeSeed = -1;
  auto* converge = app.add_subcommand("converge", "error against a reference vs spp, per sampler");
  converge->add_option("scene", convergeOpt.scenePath, "scene file (.pbrt)")->required();
  converge->add_option("--ref", convergeOpt.refPath, "reference image")->required();
  converge->add_option("--samplers", convergeSamplers, "comma-separated sampler names")
      ->required();
  converge->add_option("--spp", convergeSpp, "comma-separated spp list, or LO..HI (powers of 2)");
  converge->add_option("--resolution", convergeResolution, "film resolution WxH (same camera)");
  converge->add_option("--integrator", convergeOpt.integrator, "integrator name");
  converge->add_option("--filter", convergeOpt.filter,
                       "pixel filter replacing the scene's (the reference is resampled with the "
                       "render's filter either way)");
  converge->add_option("--seed", convergeSeed, "random seed")->check(CLI::NonNegativeNumber);
  converge->add_option("--threads,--nthreads", convergeOpt.threads, "worker threads")
      ->check(CLI::NonNegativeNumber);
  converge->add_option("-o,--outdir", convergeOpt.outDir, "output directory")->required();
  converge->add_flag("--quiet", convergeOpt.quiet, "no progress lines or warnings");
  converge->add_flag("--save-images", convergeOpt.saveImages, "also write DIR/SAMPLER-Nspp.exr");

  CompareOptions compareOpt;
  std::string compareIntegrators, compareResolution;
  std::vector<std::string> compareCrops;
  int64_t compareSeed = -1;
  auto* compare = app.add_subcommand(
      "compare", "render several integrators for the same time or spp; HTML report in DIR");
  compare->add_option("scene", compareOpt.scenePath, "scene file (.pbrt)")->required();
  compare->add_option("--integrators", compareIntegrators, "comma-separated integrator names")
      ->required();
  compare->add_option("--time", compareOpt.timeBudget, "render SECONDS per integrator")
      ->check(CLI::PositiveNumber);
  compare->add_option("--spp", compareOpt.spp, "samples per pixel per integrator")
      ->check(CLI::PositiveNumber);
  compare->add_option("--ref", compareOpt.refPath, "reference image (errors, maps, convergence)");
  compare->add_option("--resolution", compareResolution, "film resolution WxH (same camera)");
  compare->add_option("--crop", compareCrops, "x0,y0,x1,y1: region to enlarge (repeatable)");
  compare->add_option("--seed", compareSeed, "random seed")->check(CLI::NonNegativeNumber);
  compare->add_option("--threads,--nthreads", compareOpt.threads, "worker threads")
      ->check(CLI::NonNegativeNumber);
  compare->add_option("-o,--outdir", compareOpt.outDir, "output directory")->required();
  compare->add_flag("--quiet", compareOpt.quiet, "no progress lines or warnings");
  bool noTechniques = false;
  compare->add_flag("--no-techniques", noTechniques,
                    "skip the technique grids (a second render of bdpt and vcm)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;
  }

  try {
    if (*render) {
      if (!resolution.empty()) opt.resolution = parseResolution(resolution);
      if (seed >= 0) opt.seed = uint64_t(seed);
      for (const auto& kv : sets) {
        auto eq = kv.find('=');
        if (eq == std::string::npos || eq == 0)
          throw InputError("--set " + kv + ": expected KEY=VALUE");
        opt.set.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
      }
      if (!techniquesDir.empty()) opt.set.emplace_back("techniquesdir", techniquesDir);
      if (!replayPixel.empty()) {
        int x = 0, y = 0;
        char comma = 0, extra = 0;
        if (std::sscanf(replayPixel.c_str(), "%d%c%d%c", &x, &comma, &y, &extra) != 3 ||
            comma != ',')
          throw InputError("--pixel " + replayPixel + ": expected X,Y (integers)");
        opt.replayPixel = Point2i{x, y};
      }
      setWarningsQuiet(opt.quiet);
      RenderControl control;
      control.timeBudget = opt.timeBudget;
      control.progress = !opt.quiet;
      gControl = &control;
      std::signal(SIGINT, onInterrupt);
      std::signal(SIGTERM, onInterrupt);
      RenderJobResult r = runRenderJob(scenePath, opt, control);
      gControl = nullptr;
      if (opt.replayPixel) {
        std::cout << r.replay;
        return 0;
      }
      if (!statsFile.empty()) writeFileAtomic(statsFile, renderStatsJson(r));
      if (!opt.quiet) std::cerr << renderSummary(r) << "\n";
      // The shell convention for "ended by signal N": 130 for SIGINT, 143 for SIGTERM.
      return r.stats.interrupted ? 128 + (gSignal ? int(gSignal) : SIGINT) : 0;
    }
    if (*diff) {
      Image test = readImage(testPath), ref = readImage(refPath);
      std::shared_ptr<const Filter> filter = comparisonFilter(diffFilter, diffFilterRadius, diffScene);
      ImageDiff d = compareImages(test, ref, block, filter.get());
      std::cout << formatImageDiff(d);
      return 0;
    }
    if (*sampler) {
      if (listPointSets) {
        for (const auto& [name, description] : pointSetNames())
          std::cout << name << "\t" << description << "\n";
        return 0;
      }
      char comma = 0, extra = 0;
      if (std::sscanf(pair.c_str(), "%d%c%d%c", &samplerOpt.pairI, &comma, &samplerOpt.pairJ,
                      &extra) != 3 || comma != ',')
        throw InputError("--pair " + pair + ": expected I,J (two dimension indices)");
      samplerOpt.seed = uint64_t(samplerSeed);
      runSamplerCommand(samplerOpt, std::cout);
      return 0;
    }
    if (*converge) {
      convergeOpt.samplers = splitCommaList(convergeSamplers);
      convergeOpt.spp = parseSppList(convergeSpp);
      if (!convergeResolution.empty()) convergeOpt.resolution = parseResolution(convergeResolution);
      if (convergeSeed >= 0) convergeOpt.seed = uint64_t(convergeSeed);
      setWarningsQuiet(convergeOpt.quiet);
      ConvergeResult r = runConverge(convergeOpt, std::cout);
      if (!convergeOpt.quiet)
        std::cout << "wrote " << r.csvPath << ", " << r.svgPath << ", " << r.relMseSvgPath << "\n";
      return 0;
    }
    if (*compare) {
      compareOpt.integrators = splitCommaList(compareIntegrators);
      compareOpt.techniques = !noTechniques;
      if (!compareResolution.empty()) compareOpt.resolution = parseResolution(compareResolution);
      for (const std::string& c : compareCrops) compareOpt.crops.push_back(parseCrop(c));
      if (compareSeed >= 0) compareOpt.seed = uint64_t(compareSeed);
      setWarningsQuiet(compareOpt.quiet);
      RenderControl control;
      gControl = &control;
      std::signal(SIGINT, onInterrupt);
      std::signal(SIGTERM, onInterrupt);
      CompareResult r = runCompare(compareOpt, std::cout, &control);
      gControl = nullptr;
      if (!compareOpt.quiet) std::cout << "wrote " << r.htmlPath << "\n";
      if (r.interrupted()) {
        std::cerr << "compare: interrupted; the page shows what was rendered"
                  << (r.skipped.empty() ? "" : " (not rendered: " + fmt::format("{}", fmt::join(r.skipped, ", ")) + ")")
                  << "\n";
        return 128 + (gSignal ? int(gSignal) : SIGINT);
      }
      return 0;
    }
    if (*convert) {
      Image img = readImage(inPath);
      ImageWriteOptions wo;
      wo.exposure = exposure;
      writeImage(img, outPath, wo);
      return 0;
    }
  } catch (const InputError& e) {
    std::cerr << e.what() << "\n";
    return 1;
  } catch (const std::bad_alloc&) {
    std::cerr << "error: out of memory\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
