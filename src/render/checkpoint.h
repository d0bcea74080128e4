// Render checkpoints (`pathlab render --checkpoint FILE`, `--resume FILE`): everything a render
// has accumulated — the film's unnormalised sums, filter weights, splat sums and per-pixel sample
// progress (Film::state) — and the figures so far, with what identifies the render they belong to.
//
// A resumed render continues every pixel at its next sample index. Samplers are functions of
// (pixel, sample index, dimension, seed), a pixel's camera samples are added in index order and
// splats are summed exactly (film/exact_sum.h), so a render interrupted and resumed any number of
// times gives the same image, bit for bit, as one uninterrupted render with the same seed and spp.
//
// File layout (native byte order; a marker rejects files from the other order), version 2:
//   "PATHLAB-CHECKPOINT\n", u32 version, u32 byte-order marker 0x01020304,
//   identity: u64 scene hash, u64 seed, i32 spp, i32 resolution x, y, i32 pixel bounds (4),
//             string integrator, string sampler, string program version,
//   figures:  i32 spp done, u64 camera samples, rays, NaN samples, negative samples, f64 seconds,
//   u64 film state size + bytes,
//   u64 integrator state size + bytes (Integrator::checkpointState; empty for integrators whose
//       whole state is the film; version 2),
//   u64 hash of everything before it.
// Strings are u32 length + bytes. Written atomically (core/atomic_file.h).
#pragma once

#include <cstdint>
#include <string>

#include "film/film.h"
#include "render/render_control.h"

namespace pathlab {

// What must match for a checkpoint to be resumed.
struct CheckpointIdentity {
  uint64_t sceneHash = 0;  // scene files and every option that changes the image
  uint64_t seed = 0;
  int spp = 0;
  Point2i resolution;
  Bounds2i pixelBounds;
  std::string integrator, sampler;
};

constexpr uint32_t CheckpointVersion = 2;

// `integratorState` is Integrator::checkpointState() (may be empty).
void writeCheckpoint(const std::string& path, const CheckpointIdentity& id, const Film& film,
                     const RenderStats& stats, const std::string& integratorState);

// Reads `path`, checks it belongs to `expected` (else InputError saying what differs: another
// scene, seed, spp, resolution, integrator, sampler, program version, or a damaged file), loads
// the film state, stores the integrator's state in *integratorState (for
// Integrator::restoreCheckpointState) and returns the figures (spp done, samples, rays, bad
// samples, seconds).
RenderStats readCheckpoint(const std::string& path, const CheckpointIdentity& expected, Film& film,
                           std::string* integratorState);

}  // namespace pathlab
