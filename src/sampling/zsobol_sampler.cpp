#include "sampling/zsobol_sampler.h"

#include <algorithm>
#include <array>

#include "sampling/binary_scrambling.h"
#include "core/hash.h"
#include "sampling/sobol.h"

namespace pathlab {

namespace {

// All 24 permutations of {0,1,2,3}, the p-th being the one with Lehmer code p (generated, not
// typed).
constexpr std::array<std::array<uint8_t, 4>, 24> makeFourWayPermutations() {
  std::array<std::array<uint8_t, 4>, 24> perms{};
  for (int p = 0; p < 24; ++p) {
    uint8_t pool[4] = {0, 1, 2, 3};
    int n = 4, code = p;
    for (int k = 0; k < 4; ++k) {
      int fact = 1;
      for (int f = 2; f < n; ++f) fact *= f;  // (n-1)!
      int pick = code / fact;
      code %= fact;
      perms[p][k] = pool[pick];
      for (int q = pick; q + 1 < n; ++q) pool[q] = pool[q + 1];
      --n;
    }
  }
  return perms;
}
constexpr auto FourWayPermutations = makeFourWayPermutations();

uint64_t spreadBits16(uint32_t v) {
  uint64_t x = v & 0xffffu;
  x = (x | (x << 8)) & 0x00ff00ffu;
  x = (x | (x << 4)) & 0x0f0f0f0fu;
  x = (x | (x << 2)) & 0x33333333u;
  x = (x | (x << 1)) & 0x55555555u;
  return x;
}

int log2Floor(int v) {
  int m = 0;
  while ((int64_t(2) << m) <= v) ++m;
  return m;
}

int log2Ceil(int v) {
  int m = 0;
  while ((int64_t(1) << m) < v) ++m;
  return m;
}

}  // namespace

uint64_t encodeMorton2(uint32_t x, uint32_t y) { return spreadBits16(x) | (spreadBits16(y) << 1); }

ZSobolSampler::ZSobolSampler(int samplesPerPixel, Point2i fullResolution,
                             Randomization randomization, uint64_t seed)
    : randomization_(randomization),
      seed_(seed),
      seedKey_(mixBits(seed ^ 0x5eed5eed5eed5eedull)),
      pixelDigits_(size_t(CachedDimensions)),
      reversed_(sobolValuesReversed(randomization)),
      dimension0_(sobolNibbleTable(0, reversed_)),
      dimension1_(sobolNibbleTable(1, reversed_)) {
  log2SamplesPerPixel_ = log2Floor(std::max(samplesPerPixel, 1));
  int log2Res = log2Ceil(std::max({fullResolution.x, fullResolution.y, 1}));
  nBase4Digits_ = log2Res + (log2SamplesPerPixel_ + 1) / 2;
  const int odd = log2SamplesPerPixel_ & 1;
  firstPixelDigit_ = odd;
  while (2 * firstPixelDigit_ - odd < log2SamplesPerPixel_) ++firstPixelDigit_;
  cachedSampleBits_ = std::min(log2SamplesPerPixel_, 4);
  auto keys = std::make_shared<std::vector<uint64_t>>(size_t(CachedDimensions));
  for (int d = 0; d < CachedDimensions; ++d)
    (*keys)[size_t(d)] = hashCombine(seedKey_, uint64_t(d));
  dimensionKeys_ = std::move(keys);
}

void ZSobolSampler::startPixelSample(Point2i pixel, int sampleIndex, int dim) {
  dimension_ = dim;
  const uint64_t spp = uint64_t(1) << log2SamplesPerPixel_;
  const uint64_t i = uint64_t(uint32_t(sampleIndex));
  // Round bits go above every digit that the pixel and sample can occupy.
  const int digitBits = 2 * nBase4Digits_ - (log2SamplesPerPixel_ & 1);
  mortonIndex_ = ((i >> log2SamplesPerPixel_) << digitBits) |
                 (encodeMorton2(uint32_t(pixel.x), uint32_t(pixel.y)) << log2SamplesPerPixel_) |
                 (i & (spp - 1));
  pixelBits_ = mortonIndex_ >> log2SamplesPerPixel_;
}

// Which of the 24 permutations digit d uses: picked by hashing the digits above it with the
// dimension's key (dimKey ^ seedKey_).
inline int ZSobolSampler::digitPermutation(uint64_t higherDigits, uint64_t key) {
  return int((mixBits(higherDigits ^ key) >> 24) % 24);
}

// The permuted digit d (d >= oddLog2, at bit 2d - oddLog2) of index m.
inline uint64_t ZSobolSampler::permutedDigit(uint64_t m, int d, uint64_t key) const {
  const int shift = 2 * d - (log2SamplesPerPixel_ & 1);
  const int digit = int((m >> shift) & 3);
  const int p = digitPermutation(m >> (shift + 2), key);
  return uint64_t(FourWayPermutations[size_t(p)][size_t(digit)]) << shift;
}

// With an odd log2(spp) the index has a lone lowest binary digit below the base-4 digits; it is
// flipped by a hashed coin (a random permutation of {0,1}).
inline uint64_t ZSobolSampler::permutedLoneBit(uint64_t m, uint64_t key) const {
  return (m & 1) ^ (mixBits((m >> 1) ^ key) & 1);
}

uint64_t ZSobolSampler::sampleIndex() const { return permutedIndexDirect(dimension_); }

uint64_t ZSobolSampler::permutedIndexDirect(int dim) const {
  const int odd = log2SamplesPerPixel_ & 1;
  const uint64_t key = (0x55555555ull * uint64_t(uint32_t(dim))) ^ seedKey_;
  const int digitBits = 2 * nBase4Digits_ - odd;
  uint64_t index = mortonIndex_ >> digitBits << digitBits;  // round bits, unpermuted
  for (int d = nBase4Digits_ - 1; d >= odd; --d) index |= permutedDigit(mortonIndex_, d, key);
  if (odd) index |= permutedLoneBit(mortonIndex_, key);
  return index;
}

// permutedIndexDirect for the current pixel, filled into pixelDigits_[dim]: the digits above the
// sample bits (and the round bits) as they are, and the permutation of the top cachedSampleBits_
// sample bits as a table of 2^T entries of T bits. Every permutation there is picked by digits of
// the pixel and of the sample bits above it, so T = 4 costs 1 + 4 hashes (the top digit's
// permutation, and the next digit's for each value of the top digit).
//
// The entry still holds the digits of the pixel it was last filled for. A pixel digit and its
// permutation depend only on the index bits from the digit up, so the digits above the highest
// bit in which the two pixels' Morton codes differ are kept: for the next pixel of a row, all but
// ~2 digits (of 8 at 256x256) on average.
void ZSobolSampler::fillPixelDigits(int dim, PixelDigits& entry) const {
  const int odd = log2SamplesPerPixel_ & 1;
  const int L = log2SamplesPerPixel_, T = cachedSampleBits_;
  const uint64_t key = (0x55555555ull * uint64_t(uint32_t(dim))) ^ seedKey_;
  const int digitBits = 2 * nBase4Digits_ - odd;
  const uint64_t changed = entry.pixelBits ^ pixelBits_;  // index bits L and up
  uint64_t high;
  int firstKept = nBase4Digits_;  // digits >= firstKept are kept from the entry
  if (entry.pixelBits != PixelDigits::Empty && changed != 0 && changed >> (digitBits - L) == 0) {
    // Same round: keep the digits above the highest changed bit.
    const int topChanged = 63 - __builtin_clzll(changed) + L;  // an index bit
    firstKept = std::min((topChanged + odd) / 2 + 1, nBase4Digits_);  // lowest d: 2d - odd > top
    const int keptShift = 2 * firstKept - odd;
    high = entry.high >> keptShift << keptShift;
  } else {
    high = mortonIndex_ >> digitBits << digitBits;  // round bits, unpermuted
  }
  for (int d = firstKept - 1; d >= firstPixelDigit_; --d)
    high |= permutedDigit(mortonIndex_, d, key);
  // The cached sample bits (T = min(log2 spp, 4) from the top): digit A just below the pixel
  // digits, whose permutation is picked by the pixel bits; then digit B, picked by the pixel bits
  // and digit A (or, for log2 spp = 1 or 3, the lone bit, its coin picked the same way). Entry u
  // of the table is the permuted value of input bits u.
  auto permutation = [&](uint64_t higherDigits) {
    return FourWayPermutations[size_t(digitPermutation(higherDigits, key))];
  };
  auto coin = [&](uint64_t higherBits) { return mixBits(higherBits ^ key) & 1; };
  uint64_t table = 0;
  switch (T) {
    case 4: {  // digits A (input bits 3-2) and B (bits 1-0)
      const auto pa = permutation(pixelBits_);
      for (uint64_t da = 0; da < 4; ++da) {
        const auto pb = permutation((pixelBits_ << 2) | da);
        for (uint64_t db = 0; db < 4; ++db)
          table |= (uint64_t(pa[da]) << 2 | pb[db]) << (4 * (4 * da + db));
      }
      break;
    }
    case 3: {  // log2 spp = 3: digit A (bits 2-1) and the lone bit
      const auto pa = permutation(pixelBits_);
      for (uint64_t da = 0; da < 4; ++da) {
        const uint64_t c = coin((pixelBits_ << 2) | da);
        for (uint64_t bit = 0; bit < 2; ++bit)
          table |= (uint64_t(pa[da]) << 1 | (bit ^ c)) << (3 * (2 * da + bit));
      }
      break;
    }
    case 2: {  // log2 spp = 2: digit A
      const auto pa = permutation(pixelBits_);
      for (uint64_t da = 0; da < 4; ++da) table |= uint64_t(pa[da]) << (2 * da);
      break;
    }
    case 1: {  // log2 spp = 1: the lone bit
      const uint64_t c = coin(pixelBits_);
      table = c | (c ^ 1) << 1;
      break;
    }
    default: break;  // one sample per pixel: nothing to tabulate
  }
  entry = {pixelBits_, high, table, dimension0_.bits(high), dimension1_.bits(high)};
}

// Sobol' dimensions 0 and 1 (in table form) at permutedIndexDirect(dim), from the cache: the
// index is the cached high digits | the permuted sample bits, and the matrix-vector product is
// linear, so the high digits' part comes from the entry and only the sample bits are looked up
// (one nibble at 16 spp). Only sample bits below the cached ones (log2(spp) > 4) are hashed.
inline ZSobolSampler::SobolPair ZSobolSampler::sobolValues(int dim) {
  if (!isCached(dim)) {
    const uint64_t a = permutedIndexDirect(dim);
    return {dimension0_.bits(a), dimension1_.bits(a)};
  }
  PixelDigits& entry = pixelDigits_[size_t(dim)];
  if (entry.pixelBits != pixelBits_) fillPixelDigits(dim, entry);
  const int odd = log2SamplesPerPixel_ & 1;
  const int T = cachedSampleBits_, lo = log2SamplesPerPixel_ - T;
  const uint64_t u = (mortonIndex_ >> lo) & ((uint64_t(1) << T) - 1);
  uint64_t low = ((entry.sampleTable >> (T * u)) & ((uint64_t(1) << T) - 1)) << lo;
  if (lo > 0) {
    const uint64_t key = (0x55555555ull * uint64_t(uint32_t(dim))) ^ seedKey_;
    for (int d = (lo + odd) / 2 - 1; d >= odd; --d) low |= permutedDigit(mortonIndex_, d, key);
    if (odd) low |= permutedLoneBit(mortonIndex_, key);
  }
  return {entry.high0 ^ dimension0_.bits(low), entry.high1 ^ dimension1_.bits(low)};
}

float ZSobolSampler::get1D() {
  const int dim = dimension_++;
  return scrambledUnitFloatOfTableValue(sobolValues(dim).x0, randomization_,
                                        uint32_t(dimensionKey(dim)));
}

Point2f ZSobolSampler::get2D() {
  const int dim = dimension_;
  dimension_ += 2;
  const SobolPair x = sobolValues(dim);
  const uint64_t keys = dimensionKey(dim);
  return {scrambledUnitFloatOfTableValue(x.x0, randomization_, uint32_t(keys)),
          scrambledUnitFloatOfTableValue(x.x1, randomization_, uint32_t(keys >> 32))};
}

}  // namespace pathlab
