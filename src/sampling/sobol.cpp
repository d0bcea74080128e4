#include "sampling/sobol.h"

#include <boost/random/detail/sobol_table.hpp>
#include <vector>

namespace pathlab {

namespace {

using JoeKuoTable = boost::random::detail::qrng_tables::sobol;
static_assert(JoeKuoTable::max_dimension == unsigned(SobolDimensions),
              "SobolDimensions must match the Boost copy of the Joe-Kuo table");
static_assert(SobolDimensions >= 1024, "issue #3 asks for at least 1024 Sobol dimensions");

int degreeOf(uint32_t polynomial) {
  int d = -1;
  for (; polynomial; polynomial >>= 1) ++d;
  return d;
}

// Direction numbers m_1..m_64 of one dimension (Bratley & Fox 1988, Joe & Kuo 2008 §2): the
// polynomial x^s + a_1 x^(s-1) + ... + a_(s-1) x + 1 gives, for k > s,
//   m_k = 2 a_1 m_(k-1) ^ 4 a_2 m_(k-2) ^ ... ^ 2^(s-1) a_(s-1) m_(k-s+1) ^ 2^s m_(k-s) ^ m_(k-s).
// m_k < 2^k, so 64-bit integers hold them exactly up to k = 64. The column of index bit k-1 is
// v_k = m_k / 2^k, kept to 32 binary digits (truncation, no rounding, as a digital net needs).
void fillDimension(int dim, uint32_t* columns) {
  uint64_t m[SobolIndexBits + 1];
  if (dim == 0) {
    for (int k = 1; k <= SobolIndexBits; ++k) m[k] = 1;  // van der Corput: identity matrix
  } else {
    uint32_t poly = JoeKuoTable::polynomial(size_t(dim - 1));
    int s = degreeOf(poly);
    for (int k = 1; k <= s; ++k) m[k] = JoeKuoTable::minit(size_t(dim - 1), size_t(k - 1));
    for (int k = s + 1; k <= SobolIndexBits; ++k) {
      uint64_t v = m[k - s] ^ (m[k - s] << s);
      for (int i = 1; i < s; ++i)
        if ((poly >> (s - i)) & 1u) v ^= m[k - i] << i;  // a_i is bit s-i of the polynomial
      m[k] = v;
    }
  }
  for (int k = 1; k <= SobolIndexBits; ++k)
    columns[k - 1] = k <= 32 ? uint32_t(m[k] << (32 - k)) : uint32_t(m[k] >> (k - 32));
}

}  // namespace

const uint32_t* sobolMatrices() {
  static const std::vector<uint32_t> matrices = [] {
    std::vector<uint32_t> c(size_t(SobolDimensions) * SobolIndexBits);
    for (int d = 0; d < SobolDimensions; ++d) fillDimension(d, &c[size_t(d) * SobolIndexBits]);
    return c;
  }();
  return matrices.data();
}

uint32_t owenScrambleFloatDigits(uint32_t v, uint32_t seed) {
  return owenScrambleLeadingDigits(v, seed, 24);
}

SobolNibbleTable sobolNibbleTable(int dim, bool reversed) {
  SobolNibbleTable t;
  const uint32_t* columns = sobolMatrices() + size_t(dim) * SobolIndexBits;
  for (int q = 0; q < 16; ++q) {
    uint32_t c[4];
    for (int b = 0; b < 4; ++b)
      c[b] = reversed ? reverseBits32(columns[4 * q + b]) : columns[4 * q + b];
    // entry[x] = entry[x without its highest bit] ^ the column of that bit.
    t.entry[q][0] = 0;
    for (int x = 1; x < 16; ++x) {
      int high = x >= 8 ? 3 : x >= 4 ? 2 : x >= 2 ? 1 : 0;
      t.entry[q][x] = t.entry[q][x ^ (1 << high)] ^ c[high];
    }
  }
  return t;
}

const SobolNibbleTable* sobolNibbleTables(bool reversed) {
  auto build = [](bool rev) {
    std::vector<SobolNibbleTable> t(static_cast<size_t>(SobolDimensions));
    for (int d = 0; d < SobolDimensions; ++d) t[size_t(d)] = sobolNibbleTable(d, rev);
    return t;
  };
  if (reversed) {
    static const std::vector<SobolNibbleTable> tables = build(true);
    return tables.data();
  }
  static const std::vector<SobolNibbleTable> tables = build(false);
  return tables.data();
}

}  // namespace pathlab
