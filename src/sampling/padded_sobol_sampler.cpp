#include "sampling/padded_sobol_sampler.h"

#include "sampling/binary_scrambling.h"
#include "core/hash.h"
#include "sampling/sobol.h"

namespace pathlab {

PaddedSobolSampler::PaddedSobolSampler(int samplesPerPixel, Randomization randomization,
                                       uint64_t seed)
    : samplesPerPixel_(samplesPerPixel),
      randomization_(randomization),
      seed_(seed),
      reversed_(sobolValuesReversed(randomization)),
      dimension0_(sobolNibbleTable(0, reversed_)),
      dimension1_(sobolNibbleTable(1, reversed_)),
      dimensionHashes_(size_t(CachedDimensions)) {}

uint64_t PaddedSobolSampler::shuffledIndex(uint64_t dimensionHash) const {
  return roundBase_ + uint64_t(permutationElement(sampleInRound_, uint32_t(samplesPerPixel_),
                                                  uint32_t(dimensionHash)));
}

void PaddedSobolSampler::startPixelSample(Point2i pixel, int sampleIndex, int dim) {
  if (!havePixel_ || pixel.x != pixel_.x || pixel.y != pixel_.y) {
    havePixel_ = true;
    pixel_ = pixel;
    pixelKey_ = hashValues(pixel, seed_);
    ++pixelGeneration_;
  }
  sampleIndex_ = sampleIndex;
  dimension_ = dim;
  // Round r = i / spp and j = i % spp, once per sample instead of once per draw.
  const uint64_t spp = uint64_t(samplesPerPixel_), i = uint64_t(sampleIndex_);
  const uint64_t j = i % spp;
  roundBase_ = i - j;  // r * spp
  sampleInRound_ = uint32_t(j);
}

// hashCombine(pixelKey_, dim) and its second mix, from the cache when this pixel filled it.
inline PaddedSobolSampler::DimensionHashes PaddedSobolSampler::dimensionHashes(int dim) {
  auto compute = [&] {
    const uint64_t h = hashCombine(pixelKey_, uint64_t(dim));
    return DimensionHashes{pixelGeneration_, h, mixBits(h)};
  };
  if (unsigned(dim) >= unsigned(CachedDimensions)) return compute();
  DimensionHashes& entry = dimensionHashes_[size_t(dim)];
  if (entry.generation != pixelGeneration_) entry = compute();
  return entry;
}

// Sobol' dimension 0 at index a, in table form: reversed, it is the index itself; otherwise the
// index is below (round + 1) * spp, so the nibble table takes one or two steps.
inline uint32_t PaddedSobolSampler::dimension0(uint64_t a) const {
  return reversed_ ? uint32_t(a) : dimension0_.bits(a);
}

float PaddedSobolSampler::get1D() {
  const DimensionHashes hashes = dimensionHashes(dimension_++);
  const uint32_t key = uint32_t(hashes.h >> 32);
  return scrambledUnitFloatOfTableValue(dimension0(shuffledIndex(hashes.h)), randomization_, key);
}

Point2f PaddedSobolSampler::get2D() {
  const DimensionHashes hashes = dimensionHashes(dimension_);
  dimension_ += 2;
  const uint64_t a = shuffledIndex(hashes.h);
  // Scramble keys for the two coordinates from a second, independent mix of the hash (the low
  // 32 bits of h already chose the shuffle).
  const uint64_t keys = hashes.keys2D;
  return {scrambledUnitFloatOfTableValue(dimension0(a), randomization_, uint32_t(keys)),
          scrambledUnitFloatOfTableValue(dimension1_.bits(a), randomization_,
                                         uint32_t(keys >> 32))};
}

}  // namespace pathlab
