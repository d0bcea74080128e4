// Base for samplers whose value in each dimension is a function of (current sample, dimension)
// alone (Halton): get1D/get2D just walk the dimension counter. Derived classes
// provide `float sampleDimension(int dim) const` and set `dimension_` in startPixelSample.
#pragma once

#include <memory>

#include "sampling/sampler.h"

namespace pathlab {

template <typename Derived>
class DimensionWiseSampler : public Sampler {
 public:
  float get1D() override { return self().sampleDimension(dimension_++); }
  Point2f get2D() override {
    float x = self().sampleDimension(dimension_);
    float y = self().sampleDimension(dimension_ + 1);
    dimension_ += 2;
    return {x, y};
  }
  std::unique_ptr<Sampler> clone() const override { return std::make_unique<Derived>(self()); }

 protected:
  int dimension_ = 0;

 private:
  const Derived& self() const { return static_cast<const Derived&>(*this); }
};

}  // namespace pathlab
