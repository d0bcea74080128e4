#include "integrators/sppm_photon_pass.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <mutex>

#include "core/float_mode.h"
#include "core/hash.h"
#include "path/random_walk.h"
#include "render/bad_samples.h"
#include "sampling/primes.h"

namespace pathlab {

PhotonSequence::PhotonSequence(uint64_t seed) : seed_(seed) {
  permutations_.reserve(HaltonDimensions);
  for (int d = 0; d < HaltonDimensions; ++d) permutations_.emplace_back(prime(d), seed);
}

float PhotonSequence::get(uint64_t photon, int dim) const {
  if (dim < HaltonDimensions) return scrambledRadicalInverse(permutations_[size_t(dim)], photon);
  uint64_t h = hashValues(photon, uint64_t(dim), seed_);
  return std::min(OneMinusEpsilon, float(h >> 40) * 0x1p-24f);
}

void PhotonFlux::reset(size_t pixels, double unit) {
  cells_.assign(pixels, Cell{});
  unit_ = unit;
  invUnit_ = 1 / unit;
}

bool PhotonFlux::add(uint32_t pixel, const RGB& phi) {
  Cell& cell = cells_[pixel];
  for (int c = 0; c < 3; ++c) {
    // Check every channel first, so a refused contribution adds nothing at all.
    if (!(std::abs(double(phi[c]) * invUnit_) < ExactSum::MaxTerm)) return false;
  }
  for (int c = 0; c < 3; ++c) cell.phi[c].add(double(phi[c]) * invUnit_);
  std::atomic_ref<uint64_t>(cell.m).fetch_add(1, std::memory_order_relaxed);
  return true;
}

void PhotonFlux::totals(uint32_t pixel, double phi[3], uint64_t* m) const {
  const Cell& cell = cells_[pixel];
  for (int c = 0; c < 3; ++c) phi[c] = cell.phi[c].value() * unit_;
  *m = std::atomic_ref<uint64_t>(const_cast<uint64_t&>(cell.m)).load(std::memory_order_relaxed);
}

namespace {

struct PhotonThread {
  ScratchBuffer scratch;
  std::vector<PathVertex> vertices;
};

// Photons per task: large enough that scheduling costs nothing, small enough that an interrupt
// is seen quickly. Fixed, so the work split never depends on the thread count (it would not
// change the image anyway: the sums are exact).
constexpr uint64_t PhotonsPerBlock = 1024;

}  // namespace

PhotonPassResult tracePhotons(const Scene& scene, const PhotonSequence& sequence,
                              const PhotonPassSettings& settings, const VisiblePointGrid& grid,
                              const std::vector<VisiblePoint>& visiblePoints, PhotonFlux& flux,
                              RenderControl& control, ProgressReporter& progress,
                              PathCounters& counters) {
  const int maxDepth = settings.maxDepth;
  // Vertex 0 is on the light, vertex k is the photon's k-th hit (k - 1 scattering events before
  // it). With a visible point at camera depth d the path has k - 1 + d scattering events, at
  // most maxDepth: for d = 1 (a diffuse surface seen directly) that allows k = maxDepth, the
  // last hit pbrt-v4 deposits at too.
  const int maxVertices = maxDepth + 1;
  tbb::enumerable_thread_specific<PhotonThread> threads(
      [&] { return PhotonThread{ScratchBuffer(), std::vector<PathVertex>(size_t(maxVertices))}; });
  std::atomic<uint64_t> deposits{0}, refused{0};
  std::atomic<bool> skipped{false};
  std::mutex countersMutex;
  const uint64_t blocks = (settings.photons + PhotonsPerBlock - 1) / PhotonsPerBlock;
  const uint64_t first = uint64_t(settings.iteration) * settings.photons;

  tbb::parallel_for(tbb::blocked_range<uint64_t>(0, blocks, 1),
                    [&](const tbb::blocked_range<uint64_t>& range) {
    FlushDenormalsScope denormalsAreZero;  // defined FP mode whoever made the thread pool
    PhotonThread& ts = threads.local();
    PathCounters local;
    uint64_t localDeposits = 0, localRefused = 0;
    for (uint64_t block = range.begin(); block != range.end(); ++block) {
      if (control.stop.load(std::memory_order_relaxed)) {
        skipped.store(true, std::memory_order_relaxed);
        break;
      }
      const uint64_t j0 = block * PhotonsPerBlock;
      const uint64_t j1 = std::min(settings.photons, j0 + PhotonsPerBlock);
      for (uint64_t j = j0; j < j1; ++j) {
        const uint64_t photon = first + j;
        int dim = 0;
        auto next = [&] { return sequence.get(photon, dim++); };
        RandomWalk::Settings walkSettings;
        walkSettings.maxVertices = maxVertices;
        walkSettings.rrStartDepth = 1;
        RandomWalk walk(ts.vertices.data(), walkSettings);
        const float uChoice = next();
        const Point2f uPos{next(), next()};
        const Point2f uDir{next(), next()};
        walk.startLight(scene, uChoice, uPos, uDir);
        while (walk.alive()) {
          // Every bounce draws its four numbers, used or not, so dimensions never depend on
          // the path.
          WalkNumbers u;
          u.uLobe = next();
          u.uDir = Point2f{next(), next()};
          u.uRR = next();
          const int before = walk.size();
          walk.extend(scene, u, ts.scratch, local);
          const int k = walk.size() - 1;
          if (walk.size() == before || k < 2) continue;
          const PathVertex& v = ts.vertices[size_t(k)];
          if (v.type != VertexType::Surface) continue;
          const Vec3f wi = v.wPrev;  // towards where the photon came from
          // beta is flux per unit area across the surface the photon hit (geometric cosine);
          // the visible point's reflected radiance needs its shading cosine instead (Veach
          // thesis §5.3, the same factor BDPT's connections apply on the light side).
          const float invCosHit = 1 / absDot(wi, v.ng);
          grid.forEachContaining(v.p, [&](const VisiblePointGrid::Entry& e) {
            const VisiblePoint& vp = visiblePoints[e.id];
            if (k - 1 + vp.depth > maxDepth) return;
            RGB phi = vp.beta * v.beta * vp.bsdf.f(vp.wo, wi) * (absDot(wi, vp.ns) * invCosHit);
            if (SampleDefect d = sampleDefect(phi); d != SampleDefect::None) {
              ++(d == SampleDefect::Negative ? local.negativeSamples : local.nanSamples);
              return;
            }
            if (flux.add(e.id, phi)) ++localDeposits;
            else ++localRefused;
          });
        }
        ts.scratch.reset();
      }
      progress.update(j1 - j0);
    }
    deposits.fetch_add(localDeposits, std::memory_order_relaxed);
    refused.fetch_add(localRefused, std::memory_order_relaxed);
    std::lock_guard<std::mutex> lock(countersMutex);
    counters.rays += local.rays;
    counters.nanSamples += local.nanSamples;
    counters.negativeSamples += local.negativeSamples;
  });

  PhotonPassResult r;
  r.completed = !skipped.load();
  r.deposits = deposits.load();
  r.refused = refused.load();
  return r;
}

}  // namespace pathlab
