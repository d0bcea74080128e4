// The global Sobol' sampler (pbrt-v4 SobolSampler; book §8.7.5): one Sobol' sequence spread over
// the whole image. Dimensions 0-1, scaled by 2^m (2^m = the resolution rounded up to a power of
// two), cover the image, and the samples of pixel p are the points of the sequence whose first m
// binary digits in dimensions 0 and 1 spell p, in sequence order: sample i is the point with index
// (i << 2m) | L(p, i), where the 2m low index bits L solve a linear system over GF(2)
// (Grünschloß et al. 2012, "Enumerating Quasi-Monte Carlo Point Sequences in Elementary
// Intervals"). Because the sequence is a (t,s)-sequence in all its dimensions together, a
// pixel's samples are stratified jointly across the dimensions of one path, not just pairwise.
//
// Dimensions 0-1 are the film offset inside the pixel: the digits after the first m, which form
// a (0,2)-sequence per pixel, scrambled by the same randomization keyed by hash(pixel, d, seed)
// (pbrt-v4 leaves them unrandomized; see sobol_sampler.cpp for why). Dimension d in [2, 3667) is
// Sobol' dimension d randomized per `randomization` (none / permutedigits = random XOR /
// fastowen (default) / owen), keyed by hash(d, seed). Past the table (d >= 3667) values are
// independent hashes of (pixel, sample index, dimension, seed): deliberate padding, never a wrap.
// Sample indices >= samplesPerPixel() continue the sequence (time-budget renders).
//
// Cost (docs/qmc.md, "Cost per draw"): the global index and its nibble split are computed once
// per startPixelSample, the per-dimension scramble keys once per sampler, the pixel's hashes once
// per pixel; a draw is then a few table lookups and the scramble.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "sampling/randomization.h"
#include "sampling/sampler.h"
#include "sampling/sobol.h"

namespace pathlab {

// Maps (pixel, sample index) to the global Sobol' index for an image of 2^m x 2^m pixels.
class SobolPixelIndexer {
 public:
  explicit SobolPixelIndexer(int log2Scale);
  int log2Scale() const { return m_; }
  // Index of the `sampleIndex`-th point (in sequence order) with floor(2^m x_0) = p.x and
  // floor(2^m x_1) = p.y; requires 0 <= p < 2^m and sampleIndex < 2^(64 - 2m).
  uint64_t index(Point2i p, uint64_t sampleIndex) const;

 private:
  int m_;
  SobolNibbleTable dimension1_;  // for the leading digits of x_1
  // The inverse map by nibbles: inverseNibbles_[q][x] is the low-index-bit pattern whose first m
  // digits of (x_0, x_1), as the 2m-bit vector (x_0 digits << m | x_1 digits), are x << 4q.
  uint64_t inverseNibbles_[8][16];
};

class SobolSampler final : public Sampler {
 public:
  SobolSampler(int samplesPerPixel, Point2i fullResolution, Randomization randomization,
               uint64_t seed);

  std::string name() const override { return "sobol"; }
  int samplesPerPixel() const override { return samplesPerPixel_; }
  Randomization randomization() const { return randomization_; }
  uint64_t seed() const { return seed_; }
  int log2Scale() const { return indexer_.log2Scale(); }

  void startPixelSample(Point2i pixel, int sampleIndex, int dim = 0) override;
  float get1D() override;
  Point2f get2D() override;
  std::unique_ptr<Sampler> clone() const override { return std::make_unique<SobolSampler>(*this); }

  uint64_t sobolIndex() const { return sobolIndex_; }

 private:
  float sampleDimension(int dim) const;
  float tableDimension(int dim) const;  // the common case of sampleDimension

  int samplesPerPixel_;
  Randomization randomization_;
  uint64_t seed_;
  uint64_t seedKey_;  // mixed seed, for the per-dimension scramble keys
  SobolPixelIndexer indexer_;
  const SobolNibbleTable* tables_;  // sobolNibbleTables(reversed_)
  bool reversed_;                   // sobolValuesReversed(randomization_)
  // The scramble key of every table dimension, uint32_t(hashCombine(seedKey_, d)): computed once
  // per sampler (shared by its clones) instead of once per draw.
  std::shared_ptr<const std::vector<uint32_t>> dimensionKeys_;
  const uint32_t* keys_;  // dimensionKeys_->data()
  // The current pixel and what depends on it alone, recomputed only when the pixel changes.
  bool havePixel_ = false;
  Point2i pixel_{0, 0};
  uint64_t pixelKey_ = 0;           // hash of (pixel, seed)
  uint32_t offsetKeys_[2] = {0, 0};  // scramble keys of the film offsets (dimensions 0 and 1)
  int sampleIndex_ = 0;
  int dimension_ = 0;
  uint64_t sobolIndex_ = 0;
  SobolNibbleIndex nibbles_;  // of sobolIndex_
};

}  // namespace pathlab
