// The padded Sobol' sampler (pbrt-v4 PaddedSobolSampler; book §8.7.6): every pixel uses the
// first samplesPerPixel points of Sobol' dimensions 0 (for a 1D draw) or 0-1 (for a 2D draw),
// which are a (0,1)- and a (0,2)-sequence. Each dimension (pair) is decorrelated from the others
// by its own pseudo-random shuffle of the sample indices and its own scramble of the values, both
// keyed by hash(pixel, dimension, seed) -- "padding" low-dimensional point sets (Kollig & Keller
// 2002) instead of using one high-dimensional sequence. There is no table to run out of: any
// dimension works the same way.
//
// randomization: none (every pixel and dimension gets the same points, only shuffled),
// permutedigits (random XOR), fastowen (default), owen. Best with a power-of-two sample count:
// the first 2^k points of the sequence are a (0,k,2)-net; other counts work but stratify less
// (pbrt-v4 warns and keeps the count; so does createSampler).
//
// Sample indices >= samplesPerPixel() (time-budget renders): index i = r * spp + j uses, for
// round r, Sobol' index r * spp + shuffle(j) -- the next block of the sequence, so after R full
// rounds a pixel has the first R * spp points (for power-of-two spp the union is again a net).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "sampling/randomization.h"
#include "sampling/sampler.h"
#include "sampling/sobol.h"

namespace pathlab {

class PaddedSobolSampler final : public Sampler {
 public:
  PaddedSobolSampler(int samplesPerPixel, Randomization randomization, uint64_t seed);

  std::string name() const override { return "paddedsobol"; }
  int samplesPerPixel() const override { return samplesPerPixel_; }
  Randomization randomization() const { return randomization_; }
  uint64_t seed() const { return seed_; }

  void startPixelSample(Point2i pixel, int sampleIndex, int dim = 0) override;
  float get1D() override;
  Point2f get2D() override;
  std::unique_ptr<Sampler> clone() const override {
    return std::make_unique<PaddedSobolSampler>(*this);
  }

 private:
  // The Sobol' index this pixel sample uses in the current dimension, and the scramble keys.
  uint64_t shuffledIndex(uint64_t dimensionHash) const;
  // The hashes of (pixel, dimension): h = hashCombine(pixelKey_, dim) picks the shuffle (low 32
  // bits) and the 1D scramble (high 32), keys2D = mixBits(h) the 2D scrambles. They are the same
  // for all samples of a pixel, so they are cached per pixel for the first CachedDimensions.
  struct DimensionHashes {
    uint64_t generation = 0;  // == pixelGeneration_ when filled for the current pixel
    uint64_t h = 0, keys2D = 0;
  };
  static constexpr int CachedDimensions = 1024;
  DimensionHashes dimensionHashes(int dim);
  uint32_t dimension0(uint64_t a) const;

  int samplesPerPixel_;
  Randomization randomization_;
  uint64_t seed_;
  bool reversed_;               // sobolValuesReversed(randomization_)
  SobolNibbleTable dimension0_;  // sobolNibbleTable(0, reversed_)
  SobolNibbleTable dimension1_;  // sobolNibbleTable(1, reversed_)
  // The current pixel and its hash, recomputed only when the pixel changes.
  bool havePixel_ = false;
  Point2i pixel_{0, 0};
  uint64_t pixelKey_ = 0;  // hash of (pixel, seed); dimension hashes derive from it
  uint64_t pixelGeneration_ = 1;  // incremented whenever the pixel changes
  std::vector<DimensionHashes> dimensionHashes_;
  int sampleIndex_ = 0;
  uint64_t roundBase_ = 0;      // (sampleIndex_ / spp) * spp
  uint32_t sampleInRound_ = 0;  // sampleIndex_ % spp
  int dimension_ = 0;
};

}  // namespace pathlab
