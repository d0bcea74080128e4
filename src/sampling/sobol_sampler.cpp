#include "sampling/sobol_sampler.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "sampling/binary_scrambling.h"
#include "core/hash.h"
#include "sampling/sobol.h"

namespace pathlab {

namespace {

// The 2m-bit vector of the first m digits of dimensions 0 and 1 at index a: x_0's digits in
// the high half, x_1's in the low half (each most significant digit first).
uint64_t leadingDigits(uint64_t a, int m, const SobolNibbleTable& dimension1) {
  if (m == 0) return 0;
  uint64_t x = reverseBits32(uint32_t(a)) >> (32 - m);  // sobolBits(a, 0)
  uint64_t y = dimension1.bits(a) >> (32 - m);          // sobolBits(a, 1)
  return (x << m) | y;
}

int log2Ceil(int v) {
  int m = 0;
  while ((int64_t(1) << m) < v) ++m;
  return m;
}

}  // namespace

SobolPixelIndexer::SobolPixelIndexer(int log2Scale)
    : m_(log2Scale), dimension1_(sobolNibbleTable(1, false)) {
  if (m_ < 0 || m_ > 16) throw std::invalid_argument("SobolPixelIndexer: resolution above 65536");
  // Gauss-Jordan over GF(2) on (image, preimage) pairs: start from the 2m unit index vectors and
  // their images; the first m digits of the two dimensions depend linearly on the index, and on
  // its 2m low bits bijectively (the first 2^2m points of a (0,2)-sequence form a (0,2m,2)-net).
  const int n = 2 * m_;
  std::pair<uint64_t, uint64_t> rows[64];  // (image, preimage)
  for (int i = 0; i < n; ++i)
    rows[i] = {leadingDigits(uint64_t(1) << i, m_, dimension1_), uint64_t(1) << i};
  for (int j = 0; j < n; ++j) {
    int pivot = j;
    while (pivot < n && !((rows[pivot].first >> j) & 1)) ++pivot;
    if (pivot == n) throw std::logic_error("Sobol dimensions 0-1 are not a (0,2)-sequence");
    std::swap(rows[j], rows[pivot]);
    for (int r = 0; r < n; ++r)
      if (r != j && ((rows[r].first >> j) & 1)) {
        rows[r].first ^= rows[j].first;
        rows[r].second ^= rows[j].second;
      }
  }
  // Row j now maps unit vector j to its preimage; tabulate the linear inverse by nibbles.
  for (int q = 0; q < 8; ++q)
    for (int x = 0; x < 16; ++x) {
      uint64_t pre = 0;
      for (int b = 0; b < 4; ++b)
        if (((x >> b) & 1) && 4 * q + b < n) pre ^= rows[4 * q + b].second;
      inverseNibbles_[q][x] = pre;
    }
}

uint64_t SobolPixelIndexer::index(Point2i p, uint64_t sampleIndex) const {
  if (m_ == 0) return sampleIndex;
  const uint64_t high = sampleIndex << (2 * m_);
  // Digits the high bits already contribute, to be cancelled by the low bits.
  uint64_t wanted = ((uint64_t(uint32_t(p.x)) << m_) | uint64_t(uint32_t(p.y))) ^
                    leadingDigits(high, m_, dimension1_);
  uint64_t low = 0;
  for (int q = 0; wanted != 0; wanted >>= 4, ++q) low ^= inverseNibbles_[q][wanted & 15];
  return high | low;
}

SobolSampler::SobolSampler(int samplesPerPixel, Point2i fullResolution,
                           Randomization randomization, uint64_t seed)
    : samplesPerPixel_(samplesPerPixel),
      randomization_(randomization),
      seed_(seed),
      seedKey_(mixBits(seed ^ 0x5eed5eed5eed5eedull)),
      indexer_(log2Ceil(std::max({fullResolution.x, fullResolution.y, 1}))),
      tables_(sobolNibbleTables(sobolValuesReversed(randomization))),
      reversed_(sobolValuesReversed(randomization)) {
  auto keys = std::make_shared<std::vector<uint32_t>>(size_t(SobolDimensions));
  for (int d = 0; d < SobolDimensions; ++d)
    (*keys)[size_t(d)] = uint32_t(hashCombine(seedKey_, uint64_t(d)));
  dimensionKeys_ = std::move(keys);
  keys_ = dimensionKeys_->data();
}

void SobolSampler::startPixelSample(Point2i pixel, int sampleIndex, int dim) {
  if (!havePixel_ || pixel.x != pixel_.x || pixel.y != pixel_.y) {
    havePixel_ = true;
    pixel_ = pixel;
    pixelKey_ = hashValues(pixel, seed_);
    offsetKeys_[0] = uint32_t(hashCombine(pixelKey_, 0));
    offsetKeys_[1] = uint32_t(hashCombine(pixelKey_, 1));
  }
  sampleIndex_ = sampleIndex;
  dimension_ = dim;
  // Pixels outside [0, 2^m) (never produced by the film) wrap, so the result stays defined.
  const int mask = (1 << indexer_.log2Scale()) - 1;
  sobolIndex_ = indexer_.index({pixel.x & mask, pixel.y & mask}, uint64_t(sampleIndex));
  nibbles_ = SobolNibbleIndex(sobolIndex_);
}

// Dimension dim in [2, SobolDimensions): Sobol' dimension dim at the pixel sample's index.
inline float SobolSampler::tableDimension(int dim) const {
  return scrambledUnitFloatOfTableValue(nibbles_.bits(tables_[dim]), randomization_, keys_[dim]);
}

float SobolSampler::sampleDimension(int dim) const {
  if (dim >= 2 && dim < SobolDimensions) return tableDimension(dim);
  if (dim < 2) {
    // The first m digits select the pixel; the rest, shifted up, is the offset within it (for a
    // reversed value, shifted down).
    uint32_t x = nibbles_.bits(tables_[dim]);
    x = reversed_ ? x >> indexer_.log2Scale() : x << indexer_.log2Scale();
    // pbrt-v4 leaves the offsets unrandomized, so every pixel's offsets are a linear image of
    // the same net and over the image they pile up in a few cells at coarse resolution. A
    // scramble keyed by the pixel removes that cross-pixel pattern; being nested (or a digital
    // shift) per coordinate it keeps each pixel's offsets a (0,2)-sequence and keeps the joint
    // stratification of the pixel's points with the other dimensions.
    return scrambledUnitFloatOfTableValue(x, randomization_, offsetKeys_[dim]);
  }
  return uniformFloatFromHash(
      hashCombine(hashCombine(pixelKey_, uint64_t(sampleIndex_)), uint64_t(dim)));
}

float SobolSampler::get1D() {
  const int dim = dimension_++;
  return dim >= 2 && dim < SobolDimensions ? tableDimension(dim) : sampleDimension(dim);
}

Point2f SobolSampler::get2D() {
  const int dim = dimension_;
  dimension_ += 2;
  if (dim >= 2 && dim + 1 < SobolDimensions) return {tableDimension(dim), tableDimension(dim + 1)};
  return {sampleDimension(dim), sampleDimension(dim + 1)};
}

}  // namespace pathlab
