// The ZSobol sampler (Ahmed & Wonka 2020, "Screen-Space Blue-Noise Diffusion of Monte Carlo
// Sampling Error via Hierarchical Ordering of Pixels", SIGGRAPH Asia; pbrt-v4 ZSobolSampler,
// book §8.7.7). Pixels are enumerated along a Morton (Z) curve and pixel p's samples are the
// Sobol' points with index  morton(p) * spp + i : one (0,2)-sequence is split among the pixels so
// that every aligned 2x2 block of pixels, 4x4 block, ... together holds a (0,2)-net. The base-4
// digits of that index are then randomly permuted, each digit by a permutation chosen by hashing
// the digits above it and the dimension -- an Owen scramble of the index in base 4 -- so each
// pixel gets its own well-distributed set while neighbours keep covering complementary strata:
// the error is blue noise across the image (low at low spatial frequencies).
//
// Every draw uses Sobol' dimension 0 (1D) or dimensions 0-1 (2D) with the index permuted for that
// dimension and the values scrambled by hash(dimension, seed), so there is no table limit.
// randomization: none / permutedigits (random XOR) / fastowen (default) / owen.
//
// The sample count must be a power of two: like pbrt-v4 (log2SamplesPerPixel = Log2Int(spp))
// a non-power-of-two count is rounded DOWN to one, and createSampler warns. Sample indices
// >= samplesPerPixel() (time-budget renders): i = r * spp + j uses round r placed above all the
// pixel and sample digits of the index (and so also keys the digit permutations): each round is
// another scrambled block of the same sequence, so a pixel's samples stay stratified per round.
//
// Cost (docs/qmc.md, "Cost per draw"): the digit permutations that depend only on the pixel are
// hashed once per pixel and dimension (and kept across neighbouring pixels where their Morton
// digits agree), the permutation of the top 4 sample bits is tabulated per pixel and dimension,
// and the Sobol' values of those high digits are kept too; at 16 spp a draw hashes nothing.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/hash.h"
#include "sampling/randomization.h"
#include "sampling/sampler.h"
#include "sampling/sobol.h"

namespace pathlab {

class ZSobolSampler final : public Sampler {
 public:
  ZSobolSampler(int samplesPerPixel, Point2i fullResolution, Randomization randomization,
                uint64_t seed);

  std::string name() const override { return "zsobol"; }
  int samplesPerPixel() const override { return 1 << log2SamplesPerPixel_; }
  Randomization randomization() const { return randomization_; }
  uint64_t seed() const { return seed_; }

  void startPixelSample(Point2i pixel, int sampleIndex, int dim = 0) override;
  float get1D() override;
  Point2f get2D() override;
  std::unique_ptr<Sampler> clone() const override {
    return std::make_unique<ZSobolSampler>(*this);
  }

  // The Sobol' index used for the current dimension (exposed for tests): the straightforward
  // computation, every base-4 digit hashed; get1D/get2D reach the same index through the cache.
  uint64_t sampleIndex() const;

 private:
  // What permutedIndexDirect(dim) gives for one pixel and round, apart from the sample: the
  // permuted digits above the log2(spp) sample bits, and a table of the permuted values of the
  // top cachedSampleBits_ sample bits. Refilled when the pixel changes, not once per sample: at
  // 16 spp a draw then hashes nothing.
  struct PixelDigits {
    // pixelBits_ < 2^63 for every sample index >= 0 (the round is below 2^31, its bits start at
    // 2 log2(resolution) + log2(spp) <= 32 + log2(spp)), so this value marks an empty entry.
    static constexpr uint64_t Empty = ~0ull;
    uint64_t pixelBits = Empty;  // the pixelBits_ it holds the digits of
    uint64_t high = 0;
    uint64_t sampleTable = 0;  // entry u (T bits) at bit T * u, T = cachedSampleBits_
    uint32_t high0 = 0, high1 = 0;  // Sobol' dimensions 0 and 1 at `high` (table form)
  };
  struct SobolPair {
    uint32_t x0, x1;
  };
  static constexpr int CachedDimensions = 1024;
  static bool isCached(int dim) { return unsigned(dim) < unsigned(CachedDimensions); }
  // hashCombine(seedKey_, dim): the values' scramble keys (one per coordinate of a 2D draw).
  uint64_t dimensionKey(int dim) const {
    return isCached(dim) ? (*dimensionKeys_)[size_t(dim)] : hashCombine(seedKey_, uint64_t(dim));
  }

  static int digitPermutation(uint64_t higherDigits, uint64_t key);
  uint64_t permutedDigit(uint64_t m, int d, uint64_t key) const;
  uint64_t permutedLoneBit(uint64_t m, uint64_t key) const;
  // The Sobol' index of dimension `dim` for the current sample, every digit hashed: the
  // definition (and sampleIndex()).
  uint64_t permutedIndexDirect(int dim) const;
  // Sobol' dimensions 0 and 1 at that index, in the form of sobolNibbleTables(reversed_), through
  // pixelDigits_ (bit-identical; tests/sampling/sampler_fast_path_test.cpp).
  SobolPair sobolValues(int dim);
  void fillPixelDigits(int dim, PixelDigits& entry) const;

  Randomization randomization_;
  uint64_t seed_;
  uint64_t seedKey_;  // mixed seed
  int log2SamplesPerPixel_;
  int nBase4Digits_;  // digits of morton(p) * spp, rounded up to whole base-4 digits
  int firstPixelDigit_;  // the lowest digit that lies above the sample bits
  int cachedSampleBits_;  // min(log2(spp), 4): the top sample bits tabulated per pixel
  uint64_t mortonIndex_ = 0;
  int dimension_ = 0;
  // The scramble keys hashCombine(seedKey_, d) of the first CachedDimensions dimensions, computed
  // once per sampler and shared by its clones.
  std::shared_ptr<const std::vector<uint64_t>> dimensionKeys_;
  uint64_t pixelBits_ = 0;  // mortonIndex_ >> log2(spp): the pixel and round
  std::vector<PixelDigits> pixelDigits_;
  bool reversed_;               // sobolValuesReversed(randomization_)
  SobolNibbleTable dimension0_;  // sobolNibbleTable(0, reversed_)
  SobolNibbleTable dimension1_;  // sobolNibbleTable(1, reversed_)
};

// Interleaves the bits of x (even positions) and y (odd positions), 16 bits each.
uint64_t encodeMorton2(uint32_t x, uint32_t y);

}  // namespace pathlab
