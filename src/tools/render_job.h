// One `pathlab render` run: parse, build, render, write the image (atomically) and the figures.
#pragma once

#include <functional>
#include <string>

#include "film/film.h"
#include "render/render_control.h"
#include "render/render_options.h"
#include "render/scene.h"

namespace pathlab {

struct RenderJobResult {
  RenderStats stats;
  double wallSeconds = 0;  // parse + build + render + write
  double loadSeconds = 0;  // parse + build
  double parseSeconds = 0;
  Scene::BuildTimes buildTimes;   // textures, shapes, BVH, the rest
  double loadPeakMemoryMiB = 0;   // peak resident memory after loading
  double peakMemoryMiB = 0;       // ... at the end
  bool resumed = false;
  int resumedAtSpp = 0;
  int checkpointsWritten = 0;
  std::string checkpointFile;
  std::string replay;             // --pixel/--sample-index: the printed path
  std::string outputFile;
  int width = 0, height = 0;
  std::string integrator, sampler;  // what actually ran
  std::string integratorParams;     // its effective parameters, as a JSON object
};

// Sees the film between passes (control.passCompleted's moment: no sample in flight), e.g. to
// snapshot the image at every doubling of spp for a convergence plot (`pathlab compare`). The
// film belongs to the job, so a caller cannot reach it otherwise. Not called after the last pass:
// the written image is that one.
using PassObserver = std::function<void(const RenderStats& stats, const Film& film)>;

// Throws InputError for bad input. `control.stop` may be set asynchronously (SIGINT): the render
// stops after the tiles in flight and what was rendered is written.
RenderJobResult runRenderJob(const std::string& scenePath, const RenderOptions& options,
                             RenderControl& control, const PassObserver& onPass = {});

// The --stats JSON document.
std::string renderStatsJson(const RenderJobResult& r);
// The human-readable summary printed at the end.
std::string renderSummary(const RenderJobResult& r);

}  // namespace pathlab
