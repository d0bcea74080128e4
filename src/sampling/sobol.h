// The Sobol' sequence (Sobol' 1967; pbrt-v4 book §8.7) with Joe & Kuo's direction numbers
// (new-joe-kuo-6.21201: "Constructing Sobol sequences with better two-dimensional projections",
// SIAM J. Sci. Comput. 30, 2008). The primitive polynomials and initial direction numbers are
// read from Boost.Random's copy of that table (boost/random/detail/sobol_table.hpp), which Boost
// cut at the first 3667 dimensions; nothing is retyped here.
//
// Dimension j is the digital sequence with generator matrix C_j over GF(2): for index
// a = sum_i a_i 2^i, the 32 binary digits of x_j(a) are C_j (a_0, a_1, ...)^T, i.e.
// x_j(a) = XOR of the columns C_j[i] for the set bits i of a. Columns are stored as 32-bit
// fixed-point values (the first digit in the most significant bit), one per index bit, for
// SobolIndexBits index bits. Dimension 0 is the van der Corput sequence (C_0 = reversal),
// dimension 1 has the Pascal matrix mod 2, and together they form a (0,2)-sequence.
//
// Index bits past 31 still contribute (the direction numbers v_k = m_k 2^-k are truncated to
// 32 bits, exactly), so indices up to 2^SobolIndexBits are distinct points; but only the first
// 2^32 points carry the net structure of a 32-digit sequence.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/vecmath.h"
#include "sampling/binary_scrambling.h"
#include "sampling/bit_ops.h"
#include "sampling/randomization.h"

namespace pathlab {

constexpr int SobolDimensions = 3667;  // Boost's cut of the Joe-Kuo table (checked in sobol.cpp)
constexpr int SobolIndexBits = 64;

// The generator-matrix columns of all dimensions: column i of dimension j is at
// [j * SobolIndexBits + i]. Computed on first use (~1 MB) by the Joe-Kuo recurrence.
const uint32_t* sobolMatrices();

// The 32-bit fixed-point value of dimension `dim` at index `a`, before randomization.
inline uint32_t sobolBits(uint64_t a, int dim) {
  // Dimension 0's matrix is the bit reversal (its columns past 32 are zero): no table walk.
  if (dim == 0) return reverseBits32(uint32_t(a));
  const uint32_t* c = sobolMatrices() + size_t(dim) * SobolIndexBits;
  uint32_t v = 0;
  for (; a != 0; a >>= 1, ++c) v ^= *c & (0u - uint32_t(a & 1));  // branch-free XOR of columns
  return v;
}

// The same product for samplers that draw many dimensions per index (sobol, zsobol,
// paddedsobol), split by index nibble: entry[q][x] of dimension j's table is the XOR of the
// columns 4q..4q+3 of C_j selected by the bits of x, so C_j a is the XOR over the nonzero nibbles
// q of a of entry[q][nibble q]: one 64-byte cache line per nibble, 5 loads for a 20-bit index
// instead of 20 column steps (measured 1.3 ns against 9.4 ns per dimension, docs/qmc.md "Cost per
// draw"). With `reversed` every column is bit-reversed, so the product is reverseBits32(C_j a):
// what fast Owen scrambling starts from (fastOwenScrambleOfReversed).
struct SobolNibbleTable {
  uint32_t entry[16][16];
  uint32_t bits(uint64_t a) const {
    uint32_t v = 0;
    for (const uint32_t(*e)[16] = entry; a != 0; a >>= 4, ++e) v ^= (*e)[a & 15];
    return v;
  }
};
SobolNibbleTable sobolNibbleTable(int dim, bool reversed);

// An index split once into the table offsets of its nonzero nibbles, for a sampler that evaluates
// many dimensions at the same index (the global Sobol' sampler): then a dimension costs one load
// and one XOR per nibble.
class SobolNibbleIndex {
 public:
  SobolNibbleIndex() = default;
  explicit SobolNibbleIndex(uint64_t a) {
    for (int q = 0; a != 0; a >>= 4, ++q)
      if (a & 15) offset_[count_++] = uint16_t(q * 16 + int(a & 15));
  }
  uint32_t bits(const SobolNibbleTable& t) const {
    const uint32_t* e = &t.entry[0][0];
    uint32_t v = 0;
    switch (count_) {  // unrolled: 5 nibbles at 256x256 and 16 spp
      case 16: v ^= e[offset_[15]]; [[fallthrough]];
      case 15: v ^= e[offset_[14]]; [[fallthrough]];
      case 14: v ^= e[offset_[13]]; [[fallthrough]];
      case 13: v ^= e[offset_[12]]; [[fallthrough]];
      case 12: v ^= e[offset_[11]]; [[fallthrough]];
      case 11: v ^= e[offset_[10]]; [[fallthrough]];
      case 10: v ^= e[offset_[9]]; [[fallthrough]];
      case 9: v ^= e[offset_[8]]; [[fallthrough]];
      case 8: v ^= e[offset_[7]]; [[fallthrough]];
      case 7: v ^= e[offset_[6]]; [[fallthrough]];
      case 6: v ^= e[offset_[5]]; [[fallthrough]];
      case 5: v ^= e[offset_[4]]; [[fallthrough]];
      case 4: v ^= e[offset_[3]]; [[fallthrough]];
      case 3: v ^= e[offset_[2]]; [[fallthrough]];
      case 2: v ^= e[offset_[1]]; [[fallthrough]];
      case 1: v ^= e[offset_[0]]; [[fallthrough]];
      default: break;
    }
    return v;
  }

 private:
  int count_ = 0;
  uint16_t offset_[16] = {};
};

// The tables of all SobolDimensions dimensions: 3667 KB for each of the two forms, each built on
// first use (a sobol sampler uses one; zsobol and paddedsobol keep their own dimensions 0-1).
const SobolNibbleTable* sobolNibbleTables(bool reversed);

// The samplers keep their values bit-reversed exactly for fast Owen scrambling.
inline bool sobolValuesReversed(Randomization r) { return r == Randomization::FastOwen; }

// v / 2^32 rounded down to a multiple of 2^-24: below 1, exact in float, and it keeps every value
// in its dyadic interval of size >= 2^-24. Rounding float(v) to nearest, as pbrt-v4 does, moves
// values within 2^-25 of an interval's right end into the next interval, which breaks the
// (0,m,2)-net property of scrambled points for m >= 9 or so. (Truncating to 24 bits instead of
// rounding down to the nearest float costs resolution only below 2^-8, where 2^-24 steps remain;
// it avoids a double conversion and nextafter on every draw: measured 1.2% of a render.)
inline float fixedPointToUnitFloat(uint32_t v) { return float(v >> 8) * 0x1p-24f; }

// owenScrambleLeadingDigits(v, seed, 24), compiled out of line (sobol.cpp) so that the samplers'
// draw functions stay small for the other randomizations.
uint32_t owenScrambleFloatDigits(uint32_t v, uint32_t seed);

// fixedPointToUnitFloat(scrambleBits(v, r, seed)), bit for bit, the way the samplers compute it:
// an Owen scramble stops after the 24 digits the float keeps.
inline float scrambledUnitFloat(uint32_t v, Randomization r, uint32_t seed) {
  switch (r) {
    case Randomization::None: break;
    case Randomization::PermuteDigits: v = randomXorScramble(v, seed); break;
    case Randomization::FastOwen: v = fastOwenScramble(v, seed); break;
    case Randomization::Owen: v = owenScrambleFloatDigits(v, seed); break;
  }
  return fixedPointToUnitFloat(v);
}

// scrambledUnitFloat of the value v whose form x comes from sobolNibbleTables(
// sobolValuesReversed(r)): x = reverseBits32(v) for fast Owen, x = v otherwise.
inline float scrambledUnitFloatOfTableValue(uint32_t x, Randomization r, uint32_t seed) {
  if (sobolValuesReversed(r)) return fixedPointToUnitFloat(fastOwenScrambleOfReversed(x, seed));
  return scrambledUnitFloat(x, r, seed);
}

// Sobol' dimension `dim` at index `a`, with `scramble(bits)` applied to the 32-bit value
// (binary_scrambling.h: randomXorScramble, owenScramble, fastOwenScramble, or identity).
template <typename Scrambler>
inline float sobolSample(uint64_t a, int dim, Scrambler scramble) {
  return fixedPointToUnitFloat(scramble(sobolBits(a, dim)));
}

inline float sobolSample(uint64_t a, int dim) {
  return fixedPointToUnitFloat(sobolBits(a, dim));
}

}  // namespace pathlab
