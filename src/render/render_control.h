// What a running render shares with its caller: stop requests (SIGINT, time budget), thread
// count, and the figures reported at the end (--stats JSON).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace pathlab {

struct RenderStats {
  int sppRequested = 0;
  int sppDone = 0;            // complete passes over every pixel
  double renderSeconds = 0;   // wall time spent in the render loop
  uint64_t cameraSamples = 0;
  uint64_t rays = 0;          // all Embree queries (closest hit + shadow)
  uint64_t nanSamples = 0;    // samples dropped because the estimate was NaN or Inf
  uint64_t negativeSamples = 0;  // samples dropped for a negative component (render/bad_samples.h)
  uint64_t refusedSplats = 0;    // splat terms too large for the film's exact sums (film/exact_sum.h)
  bool interrupted = false;
  bool timeLimited = false;
  // Integrator-specific figures (VCM: iterations, light vertices stored, merges per camera
  // vertex, grid build time, vertex-store memory; ...), in the order the integrator added them;
  // --stats writes them as the object "integrator_figures" and the summary prints them.
  std::vector<std::pair<std::string, double>> figures;
  void setFigure(const std::string& name, double value) {
    for (auto& f : figures)
      if (f.first == name) {
        f.second = value;
        return;
      }
    figures.emplace_back(name, value);
  }
};

// Per-thread counters, summed into RenderStats when a tile finishes (no atomics per ray).
class PathLog;

struct PathCounters {
  PathLog* log = nullptr;  // set only to replay one sample (render/path_log.h)
  uint64_t rays = 0;
  uint64_t nanSamples = 0;
  uint64_t negativeSamples = 0;
  uint64_t samples = 0;
};

struct RenderControl {
  std::atomic<bool> stop{false};  // set by SIGINT: finish tiles in flight, then stop
  double timeBudget = 0;          // seconds; 0 = render all spp
  // With a time budget, also stop once this many spp are done (0: no limit). The sampler keeps
  // the spp it has in time mode (the file's), so a time-limited render can be repeated exactly:
  // `pathlab compare` re-renders bdpt to the timed render's spp to record its techniques.
  int sppLimit = 0;
  int threads = 0;                // 0 = all cores
  bool progress = true;           // live progress line (only drawn on a terminal)
  // Called by the render loop between passes, when no sample is in flight, so the film and
  // `stats` form a consistent snapshot (used to write checkpoints). Not called after the last.
  std::function<void(const RenderStats&)> passCompleted;
};

}  // namespace pathlab
