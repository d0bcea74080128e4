// The fast paths of the Sobol'-family samplers (docs/qmc.md, "Cost per draw") against the
// straightforward computation, bit for bit: nibble tables against the column-by-column product,
// the Owen scramble evaluated three digits at a time and stopped at 24 digits against the plain
// 31-digit loop, the nibble-table pixel indexer against Gauss-Jordan + bit loop (and both against
// brute-force enumeration), and every draw of the sobol, zsobol and paddedsobol samplers, for every
// randomization, against the samplers' definitions written out here the slow way (what the code
// computed before the fast paths, per-dimension hashing and all).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/hash.h"
#include "sampling/binary_scrambling.h"
#include "sampling/padded_sobol_sampler.h"
#include "sampling/rng.h"
#include "sampling/sobol.h"
#include "sampling/sobol_sampler.h"
#include "sampling/zsobol_sampler.h"

namespace pathlab {
namespace {

const Randomization AllRandomizations[] = {Randomization::None, Randomization::PermuteDigits,
                                           Randomization::FastOwen, Randomization::Owen};

// ---- Reference implementations (slow; used only here) ----

// Owen scrambling one digit at a time, all 31 hashed digits.
uint32_t referenceOwenScramble(uint32_t v, uint32_t seed) {
  if (seed & 1u) v ^= 1u << 31;
  for (int b = 1; b < 32; ++b) {
    uint32_t prefix = v >> (32 - b);
    uint64_t coin =
        mixBits((uint64_t(prefix) << 6 | uint64_t(b)) ^ (uint64_t(seed) << 37) ^ uint64_t(seed));
    if (coin & 1u) v ^= 1u << (31 - b);
  }
  return v;
}

uint32_t referenceFastOwenScramble(uint32_t v, uint32_t seed) {
  v = reverseBits32(v);
  v += seed;
  v ^= v * 0x6c50b47cu;
  v ^= v * 0xb82f1e52u;
  v ^= v * 0xc7afe638u;
  v ^= v * 0x8d22f6e6u;
  return reverseBits32(v);
}

uint32_t referenceScramble(uint32_t v, Randomization r, uint32_t seed) {
  switch (r) {
    case Randomization::None: return v;
    case Randomization::PermuteDigits: return v ^ seed;
    case Randomization::FastOwen: return referenceFastOwenScramble(v, seed);
    case Randomization::Owen: return referenceOwenScramble(v, seed);
  }
  return v;
}

float referenceFloat(uint32_t v, Randomization r, uint32_t seed) {
  return fixedPointToUnitFloat(referenceScramble(v, r, seed));
}

// sobolBits (sobol.h) is the column-by-column product C_j a: the reference for the tables.

int log2Ceil(int v) {
  int m = 0;
  while ((int64_t(1) << m) < v) ++m;
  return m;
}

uint64_t referenceLeadingDigits(uint64_t a, int m) {
  if (m == 0) return 0;
  return (uint64_t(sobolBits(a, 0) >> (32 - m)) << m) | (sobolBits(a, 1) >> (32 - m));
}

// The pixel indexer by Gauss-Jordan elimination and a bit-by-bit inverse.
class ReferenceIndexer {
 public:
  explicit ReferenceIndexer(int m) : m_(m) {
    const int n = 2 * m_;
    std::pair<uint64_t, uint64_t> rows[64];
    for (int i = 0; i < n; ++i) rows[i] = {referenceLeadingDigits(uint64_t(1) << i, m_), 1ull << i};
    for (int j = 0; j < n; ++j) {
      int pivot = j;
      while (!((rows[pivot].first >> j) & 1)) ++pivot;
      std::swap(rows[j], rows[pivot]);
      for (int r = 0; r < n; ++r)
        if (r != j && ((rows[r].first >> j) & 1)) {
          rows[r].first ^= rows[j].first;
          rows[r].second ^= rows[j].second;
        }
    }
    for (int j = 0; j < n; ++j) inverse_[j] = rows[j].second;
  }
  uint64_t index(Point2i p, uint64_t sampleIndex) const {
    if (m_ == 0) return sampleIndex;
    const uint64_t high = sampleIndex << (2 * m_);
    uint64_t wanted = ((uint64_t(uint32_t(p.x)) << m_) | uint64_t(uint32_t(p.y))) ^
                      referenceLeadingDigits(high, m_);
    uint64_t low = 0;
    for (int j = 0; wanted != 0; wanted >>= 1, ++j)
      if (wanted & 1) low ^= inverse_[j];
    return high | low;
  }

 private:
  int m_;
  uint64_t inverse_[64] = {};
};

uint64_t seedKeyOf(uint64_t seed) { return mixBits(seed ^ 0x5eed5eed5eed5eedull); }

// The global Sobol' sampler's value of dimension `dim` (sobol_sampler.h).
float referenceSobolValue(const ReferenceIndexer& indexer, int m, Randomization r, uint64_t seed,
                          Point2i p, int i, int dim) {
  const uint64_t pixelKey = hashValues(p, seed);
  const int mask = (1 << m) - 1;
  const uint64_t a = indexer.index({p.x & mask, p.y & mask}, uint64_t(i));
  if (dim < 2) {
    uint32_t offset = sobolBits(a, dim) << m;
    if (r != Randomization::None)
      offset = referenceScramble(offset, r, uint32_t(hashCombine(pixelKey, uint64_t(dim))));
    return fixedPointToUnitFloat(offset);
  }
  if (dim >= SobolDimensions)
    return uniformFloatFromHash(hashCombine(hashCombine(pixelKey, uint64_t(i)), uint64_t(dim)));
  return referenceFloat(sobolBits(a, dim), r,
                        uint32_t(hashCombine(seedKeyOf(seed), uint64_t(dim))));
}

// The ZSobol sampler's Sobol' index of dimension `dim`, every base-4 digit hashed.
constexpr std::array<std::array<uint8_t, 4>, 24> fourWayPermutations() {
  std::array<std::array<uint8_t, 4>, 24> perms{};
  for (int p = 0; p < 24; ++p) {
    uint8_t pool[4] = {0, 1, 2, 3};
    int n = 4, code = p;
    for (int k = 0; k < 4; ++k) {
      int fact = 1;
      for (int f = 2; f < n; ++f) fact *= f;
      int pick = code / fact;
      code %= fact;
      perms[p][k] = pool[pick];
      for (int q = pick; q + 1 < n; ++q) pool[q] = pool[q + 1];
      --n;
    }
  }
  return perms;
}

uint64_t referenceZSobolIndex(int log2Spp, int log2Res, uint64_t seed, Point2i p, int i, int dim) {
  static constexpr auto perms = fourWayPermutations();
  const int nDigits = log2Res + (log2Spp + 1) / 2;
  const bool odd = log2Spp & 1;
  const uint64_t spp = uint64_t(1) << log2Spp, ui = uint64_t(uint32_t(i));
  const int digitBits = 2 * nDigits - (odd ? 1 : 0);
  const uint64_t morton = ((ui >> log2Spp) << digitBits) |
                          (encodeMorton2(uint32_t(p.x), uint32_t(p.y)) << log2Spp) |
                          (ui & (spp - 1));
  const uint64_t dimKey = 0x55555555ull * uint64_t(uint32_t(dim)), seedKey = seedKeyOf(seed);
  uint64_t index = morton >> digitBits << digitBits;
  for (int d = nDigits - 1; d >= (odd ? 1 : 0); --d) {
    int shift = 2 * d - (odd ? 1 : 0);
    int digit = int((morton >> shift) & 3);
    int q = int((mixBits((morton >> (shift + 2)) ^ dimKey ^ seedKey) >> 24) % 24);
    index |= uint64_t(perms[size_t(q)][size_t(digit)]) << shift;
  }
  if (odd) index |= (morton & 1) ^ (mixBits((morton >> 1) ^ dimKey ^ seedKey) & 1);
  return index;
}

// ---- The helpers of the fast paths ----

TEST(SamplerFastPath, NibbleTablesEqualTheColumnProduct) {
  RNG rng(11);
  for (bool reversed : {false, true}) {
    const SobolNibbleTable* tables = sobolNibbleTables(reversed);
    for (int n = 0; n < 20000; ++n) {
      int dim = n < 64 ? n : int(rng.uniformU32() % uint32_t(SobolDimensions));
      if (n % 1000 == 999) dim = SobolDimensions - 1;
      // Indices of every length: a random 64-bit value cut to a random number of bits.
      int bits = int(rng.uniformU32() % 65);
      uint64_t a = (uint64_t(rng.uniformU32()) << 32 | rng.uniformU32());
      a = bits == 64 ? a : a & ((uint64_t(1) << bits) - 1);
      uint32_t expected = reversed ? reverseBits32(sobolBits(a, dim)) : sobolBits(a, dim);
      ASSERT_EQ(tables[dim].bits(a), expected) << "dim " << dim << " index " << a;
      ASSERT_EQ(sobolNibbleTable(dim, reversed).bits(a), expected) << "dim " << dim;
    }
  }
}

TEST(SamplerFastPath, ScramblesEqualTheOneDigitAtATimeDefinitions) {
  RNG rng(12);
  for (int n = 0; n < 200000; ++n) {
    uint32_t v = rng.uniformU32(), seed = rng.uniformU32();
    if (n < 64) v = n % 2 ? ~0u << (n / 2) : 0u, seed = uint32_t(n) * 0x9e3779b9u;
    ASSERT_EQ(owenScramble(v, seed), referenceOwenScramble(v, seed)) << v << " " << seed;
    ASSERT_EQ(fastOwenScramble(v, seed), referenceFastOwenScramble(v, seed));
    ASSERT_EQ(fastOwenScrambleOfReversed(reverseBits32(v), seed),
              referenceFastOwenScramble(v, seed));
    for (Randomization r : AllRandomizations) {
      ASSERT_EQ(scrambleBits(v, r, seed), referenceScramble(v, r, seed));
      // The samplers' float path: Owen stops after the 24 digits the float keeps.
      ASSERT_EQ(scrambledUnitFloat(v, r, seed), referenceFloat(v, r, seed)) << randomizationName(r);
      uint32_t tableForm = sobolValuesReversed(r) ? reverseBits32(v) : v;
      ASSERT_EQ(scrambledUnitFloatOfTableValue(tableForm, r, seed), referenceFloat(v, r, seed));
    }
    int digits = int(rng.uniformU32() % 33);
    uint32_t partial = owenScrambleLeadingDigits(v, seed, digits);
    uint32_t mask = digits == 0 ? 0u : ~0u << (32 - digits);
    ASSERT_EQ(partial & mask, referenceOwenScramble(v, seed) & mask) << digits;
    ASSERT_EQ(partial & ~mask, (digits == 0 && (seed & 1u) ? v ^ (1u << 31) : v) & ~mask);
  }
}

// The indexer against the reference, and the reference against its definition: the i-th index
// (in sequence order) whose first m digits in dimensions 0 and 1 spell the pixel.
TEST(SamplerFastPath, PixelIndexerEqualsGaussJordanAndEnumeration) {
  for (int m : {0, 1, 2, 3, 4}) {
    SobolPixelIndexer fast(m);
    ReferenceIndexer ref(m);
    const int side = 1 << m;
    for (int y = 0; y < side; ++y)
      for (int x = 0; x < side; ++x) {
        int found = 0;
        for (uint64_t a = 0; found < 6; ++a)
          if (referenceLeadingDigits(a, m) == ((uint64_t(x) << m) | uint64_t(y))) {
            ASSERT_EQ(ref.index({x, y}, uint64_t(found)), a) << "m " << m;
            ASSERT_EQ(fast.index({x, y}, uint64_t(found)), a) << "m " << m;
            ++found;
          }
      }
  }
  RNG rng(13);
  for (int m = 5; m <= 16; ++m) {
    SobolPixelIndexer fast(m);
    ReferenceIndexer ref(m);
    for (int n = 0; n < 2000; ++n) {
      Point2i p{int(rng.uniformU32() >> (32 - m)), int(rng.uniformU32() >> (32 - m))};
      uint64_t i = rng.uniformU32() >> (m > 12 ? 8 : 0);
      ASSERT_EQ(fast.index(p, i), ref.index(p, i)) << "m " << m;
    }
  }
}

// ---- Every draw of the samplers against the definitions ----

// Drives a sampler the way the integrators do (startPixelSample, then get1D/get2D/getPixel2D in
// a random mix), also starting at random dimensions, revisiting pixels, crossing into later
// rounds (index >= spp), jumping to dimensions near the cache and table ends, and continuing on
// a clone; `expected(p, i, dim, is2D)` is the reference value of the draw at dimension dim.
template <typename Expected>
void compareDraws(Sampler& sampler, int spp, Point2i res, uint64_t rngSeed, const std::string& what,
                  Expected expected) {
  RNG rng(rngSeed);
  int draws = 0;
  // One camera sample: startPixelSample at `dim`, then `calls` draws in a random mix.
  auto sample = [&](Sampler& s, Point2i p, int i, int dim, int calls) {
    s.startPixelSample(p, i, dim);
    for (int call = 0; call < calls; ++call) {
      int kind = int(rng.uniformU32() % 3);
      if (call == 0 && dim == 0) kind = 2;
      if (kind == 0) {
        float got = s.get1D();
        ASSERT_EQ(got, expected(p, i, dim, false).x)
            << what << " 1D pixel " << p.x << "," << p.y << " index " << i << " dim " << dim;
        dim += 1;
      } else {
        Point2f got = kind == 1 ? s.get2D() : s.getPixel2D();
        Point2f e = expected(p, i, dim, true);
        ASSERT_EQ(got.x, e.x) << what << " 2D.x pixel " << p.x << "," << p.y << " index " << i
                              << " dim " << dim;
        ASSERT_EQ(got.y, e.y) << what << " 2D.y pixel " << p.x << "," << p.y << " index " << i
                              << " dim " << dim;
        dim += 2;
      }
      ++draws;
    }
  };
  // Neighbours that share a row or a column, far pixels, random ones, and a pixel seen before
  // (the per-pixel caches must not be stale); each with all its samples (up to 16; for more, 16
  // in order from a random start, wrapping, and the last one), one of a later round (index >=
  // spp) and one of round 0 again. Some samples start at random dimensions or near the ends of
  // the caches and tables. The second half runs on a clone.
  std::vector<Point2i> pixels = {{0, 0},
                                 {0, 1 % res.y},
                                 {1 % res.x, 1 % res.y},
                                 {res.x - 1, res.y - 1},
                                 {res.x / 2, res.y / 3}};
  for (int k = 0; k < 3; ++k)
    pixels.push_back(
        {int(rng.uniformU32() % uint32_t(res.x)), int(rng.uniformU32() % uint32_t(res.y))});
  pixels.push_back(pixels[0]);
  std::unique_ptr<Sampler> clone;
  Sampler* s = &sampler;
  for (size_t pi = 0; pi < pixels.size(); ++pi) {
    if (pi == 4) {
      clone = s->clone();
      s = clone.get();
    }
    std::vector<int> indices;
    const int first = spp <= 16 ? 0 : int(rng.uniformU32() % uint32_t(spp));
    for (int k = 0; k < std::min(spp, 16); ++k) indices.push_back((first + k) % spp);
    if (spp > 16) indices.push_back(spp - 1);
    indices.push_back(spp + int(rng.uniformU32() % uint32_t(2 * spp)));
    indices.push_back(int(rng.uniformU32() % uint32_t(spp)));
    for (int i : indices) {
      // Around the end of the per-pixel caches (1024) and of the Sobol' table.
      static const int farDims[] = {1018, 1022, 1023, 1024, 1030, SobolDimensions - 3,
                                    SobolDimensions - 1, SobolDimensions + 2};
      int r = int(rng.uniformU32() % 8);
      int dim = r < 5 ? 0 : r < 7 ? int(rng.uniformU32() % 60) : farDims[rng.uniformU32() % 8];
      sample(*s, pixels[pi], i, dim, 24);
      if (::testing::Test::HasFatalFailure()) return;
    }
  }
  // Tiles walked row by row as the renderer does (a few samples per pixel, dimensions from 0),
  // in round 0 and in a later round: consecutive pixels share most Morton digits.
  for (int round : {0, 3})
    for (Point2i corner : {Point2i{0, 0}, Point2i{res.x / 3, res.y / 2}})
      for (int y = corner.y; y < std::min(corner.y + 6, res.y); ++y)
        for (int x = corner.x; x < std::min(corner.x + 12, res.x); ++x)
          for (int k = 0; k < 2; ++k) {
            sample(*s, {x, y}, round * spp + int(rng.uniformU32() % uint32_t(spp)), 0, 12);
            if (::testing::Test::HasFatalFailure()) return;
          }
  EXPECT_GT(draws, 0);
}

TEST(SamplerFastPath, SobolDrawsEqualTheDefinition) {
  for (Randomization r : AllRandomizations)
    for (auto [spp, res] : {std::pair{16, Point2i{256, 256}}, std::pair{4, Point2i{37, 100}},
                            std::pair{12, Point2i{1, 1}}, std::pair{2, Point2i{70000 / 2, 3}}})
      for (uint64_t seed : {0ull, 7ull}) {
        SobolSampler s(spp, res, r, seed);
        const int m = log2Ceil(std::max(res.x, res.y));
        ReferenceIndexer indexer(m);
        std::string what = std::string("sobol/") + randomizationName(r) + " spp " +
                           std::to_string(spp) + " res " + std::to_string(res.x);
        compareDraws(s, spp, res, seed + 100, what, [&](Point2i p, int i, int dim, bool) {
          return Point2f{referenceSobolValue(indexer, m, r, seed, p, i, dim),
                         referenceSobolValue(indexer, m, r, seed, p, i, dim + 1)};
        });
      }
}

TEST(SamplerFastPath, ZSobolDrawsEqualTheDefinition) {
  for (Randomization r : AllRandomizations)
    // Every log2(spp) from 0 to 8 (odd ones have the lone binary digit; above 4 the lowest
    // digits are hashed per sample), square and non-square images.
    for (int log2Spp = 0; log2Spp <= 8; ++log2Spp)
      for (Point2i res : {Point2i{64, 64}, Point2i{100, 37}})
        for (uint64_t seed : {0ull, 7ull}) {
          const int spp = 1 << log2Spp;
          ZSobolSampler s(spp, res, r, seed);
          const int log2Res = log2Ceil(std::max(res.x, res.y));
          std::string what = std::string("zsobol/") + randomizationName(r) + " spp " +
                             std::to_string(spp) + " res " + std::to_string(res.x);
          compareDraws(
              s, spp, res, seed + 200 + uint64_t(log2Spp), what,
              [&](Point2i p, int i, int dim, bool is2D) {
                uint64_t a = referenceZSobolIndex(log2Spp, log2Res, seed, p, i, dim);
                uint64_t keys = hashCombine(seedKeyOf(seed), uint64_t(dim));
                float x = referenceFloat(sobolBits(a, 0), r, uint32_t(keys));
                if (!is2D) return Point2f{x, 0.f};
                return Point2f{x, referenceFloat(sobolBits(a, 1), r, uint32_t(keys >> 32))};
              });
          // sampleIndex() is the definition too.
          s.startPixelSample({3, 5}, 2 * spp + 1, 9);
          EXPECT_EQ(s.sampleIndex(),
                    referenceZSobolIndex(log2Spp, log2Res, seed, {3, 5}, 2 * spp + 1, 9));
        }
}

TEST(SamplerFastPath, PaddedSobolDrawsEqualTheDefinition) {
  for (Randomization r : AllRandomizations)
    for (int spp : {1, 2, 12, 16, 64})
      for (uint64_t seed : {0ull, 7ull}) {
        PaddedSobolSampler s(spp, r, seed);
        std::string what =
            std::string("paddedsobol/") + randomizationName(r) + " spp " + std::to_string(spp);
        compareDraws(s, spp, {64, 48}, seed + 300 + uint64_t(spp), what,
                     [&](Point2i p, int i, int dim, bool is2D) {
                       const uint64_t pixelKey = hashValues(p, seed);
                       const uint64_t h = hashCombine(pixelKey, uint64_t(dim));
                       const uint64_t n = uint64_t(spp), ui = uint64_t(i);
                       const uint64_t a =
                           ui / n * n +
                           uint64_t(permutationElement(uint32_t(ui % n), uint32_t(n), uint32_t(h)));
                       if (!is2D)
                         return Point2f{referenceFloat(sobolBits(a, 0), r, uint32_t(h >> 32)), 0.f};
                       const uint64_t keys = mixBits(h);
                       return Point2f{referenceFloat(sobolBits(a, 0), r, uint32_t(keys)),
                                      referenceFloat(sobolBits(a, 1), r, uint32_t(keys >> 32))};
                     });
      }
}

}  // namespace
}  // namespace pathlab
