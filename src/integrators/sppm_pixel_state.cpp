#include "integrators/sppm_pixel_state.h"

#include <cmath>
#include <cstring>
#include <numbers>
#include <type_traits>

#include "core/error.h"

namespace pathlab {

void sppmUpdate(SppmPixelStats& s, uint64_t m, const double phi[3]) {
  if (m == 0) return;
  constexpr double gamma = 2.0 / 3.0;  // the fraction of new photons kept (alpha in the paper)
  const double nNew = s.n + gamma * double(m);
  const double rNew = s.radius * std::sqrt(nNew / (s.n + double(m)));
  // The flux found within R is rescaled to the flux within R', assuming it is uniform over the
  // disc (the paper's approximation).
  const double areaRatio = (rNew * rNew) / (s.radius * s.radius);
  for (int c = 0; c < 3; ++c) s.tau[c] = (s.tau[c] + phi[c]) * areaRatio;
  s.n = nNew;
  s.radius = rNew;
}

RGB sppmEstimate(const SppmPixelStats& s, double photonsPerIteration) {
  if (s.weight == 0) return {};
  const double photonNorm = s.weight * photonsPerIteration * std::numbers::pi * s.radius * s.radius;
  RGB L;
  for (int c = 0; c < 3; ++c) L[c] = float(s.ld[c] / s.weight + s.tau[c] / photonNorm);
  return L;
}

void SppmState::reset(size_t pixelCount, double initialRadius) {
  iterations = 0;
  photonsTraced = 0;
  gridSeconds = 0;
  pixels.assign(pixelCount, SppmPixelStats{});
  for (SppmPixelStats& p : pixels) p.radius = initialRadius;
}

double SppmState::meanRadius() const {
  double sum = 0;
  for (const SppmPixelStats& p : pixels) sum += p.radius;
  return pixels.empty() ? 0.0 : sum / double(pixels.size());
}

namespace {
constexpr char StateMagic[8] = {'S', 'P', 'P', 'M', 'v', '1', '\0', '\0'};
static_assert(std::is_trivially_copyable_v<SppmPixelStats>);

struct StateHeader {
  char magic[8];
  uint64_t pixelCount;
  uint64_t photonsTraced;
  double gridSeconds;
  int64_t iterations;
};
static_assert(sizeof(StateHeader) == 40, "no padding: the header is written as raw bytes");
}  // namespace

std::string SppmState::toBytes() const {
  StateHeader h{};
  std::memcpy(h.magic, StateMagic, sizeof(StateMagic));
  h.pixelCount = pixels.size();
  h.photonsTraced = photonsTraced;
  h.gridSeconds = gridSeconds;
  h.iterations = iterations;
  std::string bytes(sizeof(h) + pixels.size() * sizeof(SppmPixelStats), '\0');
  std::memcpy(bytes.data(), &h, sizeof(h));
  std::memcpy(bytes.data() + sizeof(h), pixels.data(), pixels.size() * sizeof(SppmPixelStats));
  return bytes;
}

void SppmState::fromBytes(const std::string& bytes, size_t pixelCount) {
  StateHeader h;
  if (bytes.size() < sizeof(h))
    throw InputError("the checkpoint holds no SPPM state (was it written by another integrator?)");
  std::memcpy(&h, bytes.data(), sizeof(h));
  if (std::memcmp(h.magic, StateMagic, sizeof(StateMagic)) != 0)
    throw InputError("the checkpoint's integrator state is not SPPM state");
  if (h.pixelCount != pixelCount ||
      bytes.size() != sizeof(h) + pixelCount * sizeof(SppmPixelStats))
    throw InputError("the checkpoint's SPPM state is for " + std::to_string(h.pixelCount) +
                     " pixels, this film has " + std::to_string(pixelCount));
  if (h.iterations < 0) throw InputError("the checkpoint's SPPM state is damaged");
  iterations = int(h.iterations);
  photonsTraced = h.photonsTraced;
  gridSeconds = h.gridSeconds;
  pixels.resize(pixelCount);
  std::memcpy(static_cast<void*>(pixels.data()), bytes.data() + sizeof(h),
              pixelCount * sizeof(SppmPixelStats));
}

}  // namespace pathlab
