// Randomizations of base-2 digit expansions, applied to a 32-bit fixed-point value v
// (value = v / 2^32, most significant bit = first binary digit). They turn a deterministic
// (t,m,s)-net into a randomized one (pbrt-v4 book §8.7.4 and util/lowdiscrepancy.h):
//
//   randomXorScramble   random digital shift: v XOR seed. Flips the same digits of every point,
//                       so it permutes elementary intervals and keeps nets nets (Kollig & Keller
//                       2002), but all points move "together": no variance reduction beyond
//                       unbiasedness. pbrt-v4 calls this "permutedigits" for base 2.
//   owenScramble        nested uniform scrambling (Owen 1995): digit k is flipped or not by a
//                       random bit that depends on digits 0..k-1, i.e. each node of the binary
//                       interval tree gets its own coin. The coins come from hashing the prefix,
//                       so nothing is stored. Exact, 31 hashes per value (24 digits, 23 hashes,
//                       for the samplers' floats), evaluated three digits at a time.
//   fastOwenScramble    the hash-based approximation of Laine & Karras 2011 as improved by Burley
//                       2020, "Practical Hash-based Owen Scrambling" (JCGT 9(4)), §3-4: on the
//                       bit-reversed value, additions and multiplications by even constants only
//                       carry towards more significant bits, so after reversal every output digit
//                       depends only on the digits before it -- a nested scramble, though not
//                       every scramble tree is reachable. About as fast as the XOR.
//
// All three are bijections on 32-bit values that map each dyadic interval [j 2^-k, (j+1) 2^-k)
// onto another one of the same size, which is why scrambled Sobol points stay (0,m,2)-nets
// (tests/sampling/sobol_test.cpp checks it for m = 1..12).
#pragma once

#include <cstdint>

#include "sampling/bit_ops.h"
#include "core/hash.h"
#include "sampling/randomization.h"

namespace pathlab {

inline uint32_t randomXorScramble(uint32_t v, uint32_t seed) { return v ^ seed; }

// The coin of the tree node reached by the `b` digits `prefix` (owenScramble's hash).
inline uint32_t owenCoin(uint32_t prefix, int b, uint64_t seedBits) {
  return uint32_t(mixBits((uint64_t(prefix) << 6 | uint64_t(b)) ^ seedBits)) & 1u;
}

// owenScramble on the first `digits` binary digits only, the others left as they are. Digit b's
// coin depends on digits 0..b-1 alone, so in those digits this is exactly owenScramble: the
// samplers, whose floats keep 24 digits (fixedPointToUnitFloat), hash 23 prefixes instead of 31.
//
// The digits are a chain (each prefix includes the digits flipped before it), so one hash per
// digit would cost a full hash latency per digit. Three digits at a time instead: from the known
// prefix p, the coin of p, the coins of both one-digit extensions and of all four two-digit
// extensions (7 independent hashes) are computed together, and the two digits found select among
// them: the same coins, a third of the dependent steps (measured 1.7x faster, docs/qmc.md).
inline uint32_t owenScrambleLeadingDigits(uint32_t v, uint32_t seed, int digits) {
  const uint64_t seedBits = (uint64_t(seed) << 37) ^ uint64_t(seed);
  // Digit 0 (the most significant bit) has an empty prefix: its coin is a bit of the seed.
  if (seed & 1u) v ^= 1u << 31;
  // The prefix is digits 0..b-1 of the *input*; digits already flipped above change the prefix
  // bijectively, which still gives every tree node an independent coin, so we may hash the
  // current v instead of keeping a copy.
  int b = 1;
  for (; b + 2 < digits; b += 3) {
    const uint32_t p = v >> (32 - b);
    const uint32_t c0 = owenCoin(p, b, seedBits);
    const uint32_t c1[2] = {owenCoin(p << 1, b + 1, seedBits),
                            owenCoin((p << 1) | 1, b + 1, seedBits)};
    const uint32_t c2[4] = {owenCoin(p << 2, b + 2, seedBits),
                            owenCoin((p << 2) | 1, b + 2, seedBits),
                            owenCoin((p << 2) | 2, b + 2, seedBits),
                            owenCoin((p << 2) | 3, b + 2, seedBits)};
    const uint32_t d0 = ((v >> (31 - b)) & 1u) ^ c0;  // output digit b
    const uint32_t coin1 = c1[d0];
    const uint32_t d1 = ((v >> (30 - b)) & 1u) ^ coin1;  // output digit b + 1
    const uint32_t coin2 = c2[2 * d0 + d1];
    v ^= (c0 << (31 - b)) | (coin1 << (30 - b)) | (coin2 << (29 - b));
  }
  for (; b < digits; ++b) v ^= owenCoin(v >> (32 - b), b, seedBits) << (31 - b);
  return v;
}

inline uint32_t owenScramble(uint32_t v, uint32_t seed) {
  return owenScrambleLeadingDigits(v, seed, 32);
}

// fastOwenScramble of the value whose bit reversal is `reversed`: it starts by reversing, so a
// caller that has the reversed value at hand (Sobol' dimension 0 is the reversed index; the
// reversed nibble tables of sobol.h) saves one reversal.
inline uint32_t fastOwenScrambleOfReversed(uint32_t reversed, uint32_t seed) {
  // Burley 2020, listing 3 (the constants are from that paper's hash search). Every step maps
  // bit k of the reversed value from bits <= k: x += seed and x *= odd carry upward; x ^= x * even
  // xors in a function of strictly lower bits.
  uint32_t v = reversed;
  v += seed;
  v ^= v * 0x6c50b47cu;
  v ^= v * 0xb82f1e52u;
  v ^= v * 0xc7afe638u;
  v ^= v * 0x8d22f6e6u;
  return reverseBits32(v);
}

inline uint32_t fastOwenScramble(uint32_t v, uint32_t seed) {
  return fastOwenScrambleOfReversed(reverseBits32(v), seed);
}

// The base-2 randomization `r` keyed by `seed` (PermuteDigits is the random XOR in base 2).
inline uint32_t scrambleBits(uint32_t v, Randomization r, uint32_t seed) {
  switch (r) {
    case Randomization::None: return v;
    case Randomization::PermuteDigits: return randomXorScramble(v, seed);
    case Randomization::FastOwen: return fastOwenScramble(v, seed);
    case Randomization::Owen: return owenScramble(v, seed);
  }
  return v;
}

}  // namespace pathlab
