// The small self-contained scenes on which every integrator must estimate the same image
// (bdpt_agreement_test.cpp, vcm_test.cpp): a box open towards the camera with an area light and
// diffuse, glossy or specular objects, delta lights, a thin lens, an environment.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "render_test_util.h"

namespace pathlab::test::agreement {

inline const char* kFilm = R"(
Film "rgb" "integer xresolution" [ 32 ] "integer yresolution" [ 32 ]
Sampler "independent" "integer pixelsamples" [ 8 ]
PixelFilter "box"
WorldBegin
)";
inline const char* kPinhole = R"(
LookAt 0 1 3.2   0 0.9 0   0 1 0
Camera "perspective" "float fov" [ 45 ]
)";
inline const char* kThinLens = R"(
LookAt 0 1 3.2   0 0.9 0   0 1 0
Camera "perspective" "float fov" [ 45 ] "float lensradius" [ 0.15 ] "float focaldistance" [ 3 ]
)";
// A box open towards the camera; the floor has interpolated normals (shading-normal
// correction of light paths).
inline const char* kBox = R"(
Material "diffuse" "rgb reflectance" [ 0.7 0.7 0.7 ]
Shape "trianglemesh" "point3 P" [ -1 0 -1   1 0 -1   1 0 1   -1 0 1 ]
  "normal N" [ 0.15 1 0   -0.1 1 0.1   0 1 -0.15   0.1 1 0.1 ]
  "integer indices" [ 0 2 1  0 3 2 ]
Shape "trianglemesh"
  "point3 P" [ -1 2 -1   -1 2 1   1 2 1   1 2 -1   -1 0 -1   -1 2 -1   1 2 -1   1 0 -1 ]
  "integer indices" [ 0 2 1  0 3 2   4 6 5  4 7 6 ]
AttributeBegin
  Material "diffuse" "rgb reflectance" [ 0.6 0.1 0.1 ]
  Shape "trianglemesh" "point3 P" [ -1 0 -1  -1 0 1  -1 2 1  -1 2 -1 ] "integer indices" [ 0 1 2  0 2 3 ]
AttributeEnd
AttributeBegin
  Material "diffuse" "rgb reflectance" [ 0.1 0.5 0.1 ]
  Shape "trianglemesh" "point3 P" [ 1 0 -1  1 2 -1  1 2 1  1 0 1 ] "integer indices" [ 0 1 2  0 2 3 ]
AttributeEnd
)";
inline const char* kAreaLight = R"(
AttributeBegin
  AreaLightSource "diffuse" "rgb L" [ 4 4 3 ]
  Material "diffuse" "rgb reflectance" [ 0 0 0 ]
  Shape "trianglemesh" "point3 P" [ -0.5 1.99 -0.5  0.5 1.99 -0.5  0.5 1.99 0.5  -0.5 1.99 0.5 ]
    "integer indices" [ 0 1 2  0 2 3 ]
AttributeEnd
)";
inline const char* kDiffuseObjects = R"(
AttributeBegin
  Translate -0.3 0.35 -0.2
  Material "diffuse" "rgb reflectance" [ 0.5 0.5 0.8 ]
  Shape "sphere" "float radius" [ 0.35 ]
AttributeEnd
)";
inline const char* kGlossyObjects = R"(
AttributeBegin
  Translate -0.35 0.4 -0.1
  Material "conductor" "rgb eta" [ 0.2 0.9 1.1 ] "rgb k" [ 3.9 2.4 2.1 ] "float roughness" [ 0.2 ]
  Shape "sphere" "float radius" [ 0.4 ]
AttributeEnd
AttributeBegin
  Translate 0.45 0.3 0.3
  Material "dielectric" "float eta" [ 1.5 ] "float roughness" [ 0.3 ]
  Shape "sphere" "float radius" [ 0.3 ]
AttributeEnd
)";
inline const char* kGlassSphere = R"(
AttributeBegin
  Translate 0.1 0.45 0.1
  Material "dielectric" "float eta" [ 1.5 ]
  Shape "sphere" "float radius" [ 0.45 ]
AttributeEnd
)";
// Outside the view: a point light in view is a bright dot for light tracing and BDPT (the s = 1,
// t = 1 technique splats it, as in pbrt-v4) that no camera ray can hit, so the path tracer
// cannot render it.
inline const char* kPointLight = R"(
LightSource "point" "point3 from" [ 0.3 1.95 0.95 ] "rgb I" [ 2 2 1.6 ]
)";
inline const char* kSpotLight = R"(
LightSource "spot" "point3 from" [ -0.4 1.9 0.6 ] "point3 to" [ 0.2 0 -0.3 ]
  "float coneangle" [ 35 ] "float conedelta" [ 8 ] "rgb I" [ 6 5 4 ]
)";
inline const char* kEnvironment = R"(
LightSource "infinite" "rgb L" [ 0.6 0.7 0.9 ]
)";

struct AgreementScene {
  const char* name;
  std::string text;
  bool lightTracerCanSeeEverything;
};

inline std::vector<AgreementScene> scenes() {
  std::string pin = std::string(kPinhole) + kFilm + kBox;
  return {
      {"diffuse box", pin + kAreaLight + kDiffuseObjects, true},
      {"glossy box", pin + kAreaLight + kGlossyObjects, true},
      {"glass sphere", pin + kAreaLight + kGlassSphere, false},
      {"point light", pin + kPointLight + kDiffuseObjects + kGlossyObjects, true},
      {"spot light", pin + kSpotLight + kDiffuseObjects, true},
      {"thin lens", std::string(kThinLens) + kFilm + kBox + kAreaLight + kDiffuseObjects +
                        kGlossyObjects, true},
      {"environment", pin + kEnvironment + kDiffuseObjects, true},
  };
}

// K renders with different seeds (maxdepth 4), as block statistics; `set` are --set overrides.
inline BlockStats renderK(const std::string& text, const std::string& integrator, int K,
                          const std::vector<std::pair<std::string, std::string>>& set = {}) {
  std::vector<Image> renders;
  for (int k = 0; k < K; ++k) {
    RenderOptions opt;
    opt.integrator = integrator;
    opt.set = set;
    opt.maxDepth = 4;
    opt.seed = uint64_t(7919 * k + 3);
    renders.push_back(renderText(text, opt).image);
  }
  return blockStats(renders, 8);
}

// Every block and channel of a and b agree within 6 standard errors of the difference (see
// bdpt_agreement_test.cpp for the false-alarm rate); returns the comparisons made and the mean
// relative standard error.
inline int compare(const BlockStats& a, const BlockStats& b, const std::string& what,
            double* meanRelErr) {
  int compared = 0;
  double rel = 0;
  for (size_t i = 0; i < a.mean.size(); ++i) {
    double se = std::sqrt(a.stdErr[i] * a.stdErr[i] + b.stdErr[i] * b.stdErr[i]);
    double diff = std::abs(a.mean[i] - b.mean[i]);
    EXPECT_LE(diff, 6 * se + 1e-7) << what << " block " << i / 3 << " channel " << i % 3 << ": "
                                   << a.mean[i] << " vs " << b.mean[i] << " (se " << se << ")";
    if (a.mean[i] > 0) rel += se / a.mean[i];
    ++compared;
  }
  *meanRelErr = rel / compared;
  return compared;
}

}  // namespace pathlab::test::agreement
