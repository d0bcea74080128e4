// BDPT's O(1) recursive MIS weights (Georgiev et al. 2012, path/connection.h) against the brute
// force of path/mis_reference.h, on random paths sampled by the real walks and connections in
// scenes with every kind of vertex: area lights (quads and spheres), point, spot, distant and
// infinite lights, diffuse, rough and smooth conductors and dielectrics (specular chains),
// interpolated shading normals, pinhole and thin-lens cameras. For every non-zero technique
// contribution:
//  - the fast weight equals the brute-force weight to 1e-4 relative;
//  - rebuilding the subpaths of every other split of the same path and evaluating the fast
//    weight of each technique that can sample it, the weights add up to 1 (to 1e-4).
// Both for the power, balance and "none" heuristics.
#include <gtest/gtest.h>

#include <cmath>

#include "bdpt_test_util.h"
#include "path/mis_reference.h"

namespace pathlab {
namespace {

const char* kCameraPinhole = R"(
LookAt 0 1 3.4   0 0.9 0   0 1 0
Camera "perspective" "float fov" [ 50 ]
)";
const char* kCameraThinLens = R"(
LookAt 0 1 3.4   0 0.9 0   0 1 0
Camera "perspective" "float fov" [ 50 ] "float lensradius" [ 0.5 ] "float focaldistance" [ 3 ]
)";

const char* kFilmAndWorld = R"(
Film "rgb" "integer xresolution" [ 16 ] "integer yresolution" [ 16 ]
Sampler "independent" "integer pixelsamples" [ 1 ]
WorldBegin
)";

// An open box (floor, back and left wall, ceiling) with interpolated normals on the floor.
const char* kBox = R"(
Material "diffuse" "rgb reflectance" [ 0.7 0.7 0.7 ]
Shape "trianglemesh"
  "point3 P" [ -1 0 -1   1 0 -1   1 0 1   -1 0 1 ]
  "normal N" [ 0.2 1 0   -0.1 1 0.1   0 1 -0.2   0.1 1 0.1 ]
  "integer indices" [ 0 2 1  0 3 2 ]
Shape "trianglemesh"
  "point3 P" [ -1 2 -1   -1 2 1   1 2 1   1 2 -1   -1 0 -1   -1 2 -1   1 2 -1   1 0 -1 ]
  "integer indices" [ 0 2 1  0 3 2   4 6 5  4 7 6 ]
Material "diffuse" "rgb reflectance" [ 0.6 0.2 0.1 ]
Shape "trianglemesh" "point3 P" [ -1 0 -1  -1 0 1  -1 2 1  -1 2 -1 ] "integer indices" [ 0 1 2  0 2 3 ]
)";

const char* kAreaLights = R"(
AttributeBegin
  AreaLightSource "diffuse" "rgb L" [ 4 4 3 ]
  Material "diffuse" "rgb reflectance" [ 0 0 0 ]
  Shape "trianglemesh" "point3 P" [ -0.5 1.99 -0.5  0.5 1.99 -0.5  0.5 1.99 0.5  -0.5 1.99 0.5 ]
    "integer indices" [ 0 1 2  0 2 3 ]
AttributeEnd
AttributeBegin
  Translate 0.6 1.4 -0.5
  AreaLightSource "diffuse" "rgb L" [ 2 3 5 ] "bool twosided" [ true ]
  Material "diffuse" "rgb reflectance" [ 0.3 0.3 0.3 ]
  Shape "sphere" "float radius" [ 0.15 ]
AttributeEnd
)";

const char* kGlossy = R"(
AttributeBegin
  Translate -0.3 0.4 0
  Material "conductor" "rgb eta" [ 0.2 0.9 1.1 ] "rgb k" [ 3.9 2.4 2.1 ] "float roughness" [ 0.2 ]
  Shape "sphere" "float radius" [ 0.4 ]
AttributeEnd
AttributeBegin
  Translate 0.5 0.3 0.3
  Material "dielectric" "float eta" [ 1.5 ] "float roughness" [ 0.3 ]
  Shape "sphere" "float radius" [ 0.3 ]
AttributeEnd
AttributeBegin
  Translate 0 0.8 -0.6
  Material "conductor" "float roughness" [ 0.03 ] "bool remaproughness" [ false ]
    "rgb reflectance" [ 0.9 0.8 0.7 ]
  Shape "sphere" "float radius" [ 0.35 ]
AttributeEnd
)";

const char* kSpecular = R"(
AttributeBegin
  Translate 0.3 0.45 0.2
  Material "dielectric" "float eta" [ 1.5 ]
  Shape "sphere" "float radius" [ 0.45 ]
AttributeEnd
AttributeBegin
  Translate -0.5 0.3 -0.3
  Material "conductor" "float roughness" [ 0 ] "rgb reflectance" [ 0.9 0.9 0.9 ]
  Shape "sphere" "float radius" [ 0.3 ]
AttributeEnd
)";

const char* kDeltaLights = R"(
LightSource "point" "point3 from" [ 0.3 1.6 0.4 ] "rgb I" [ 2 2 2 ]
LightSource "spot" "point3 from" [ -0.5 1.8 0.8 ] "point3 to" [ 0 0 0 ] "float coneangle" [ 30 ]
  "rgb I" [ 3 2 1 ]
LightSource "distant" "point3 from" [ 1 3 2 ] "point3 to" [ 0 0 0 ] "rgb L" [ 0.5 0.5 0.6 ]
)";

const char* kInfinite = R"(
LightSource "infinite" "rgb L" [ 0.3 0.4 0.5 ]
)";

struct MisScene {
  const char* name;
  std::string text;
};

std::vector<MisScene> misScenes() {
  std::string film = kFilmAndWorld;
  return {
      {"diffuse+area", std::string(kCameraPinhole) + film + kBox + kAreaLights},
      {"glossy+area", std::string(kCameraPinhole) + film + kBox + kAreaLights + kGlossy},
      {"specular+area", std::string(kCameraPinhole) + film + kBox + kAreaLights + kSpecular},
      {"delta lights", std::string(kCameraPinhole) + film + kBox + kDeltaLights + kGlossy +
                           kSpecular},
      {"infinite+thinlens", std::string(kCameraThinLens) + film + kBox + kInfinite + kGlossy},
      {"thinlens+all", std::string(kCameraThinLens) + film + kBox + kAreaLights + kDeltaLights +
                           kGlossy + kSpecular},
  };
}

struct MisCheckCounts {
  int checked = 0, lensCrossings = 0;
  int bySplit[3] = {0, 0, 0};  // s = 0, s = 1 / t = 1, inner
};

void checkScene(const MisScene& ms, MisHeuristic h, MisCheckCounts* counts) {
  test::BuiltScene b = test::buildTestScene(ms.text);
  ScratchBuffer scratch;
  const int maxDepth = 5;
  for (int i = 0; i < 8000; ++i) {
    Point2i pixel{i % 16, (i / 16) % 16};
    test::sampleTechniques(b, h, maxDepth, pixel, i / 256, 7, scratch,
                           [&](const test::SampledTechnique& st) {
      if (!(st.c.misWeight > 0)) return;
      int k = int(st.path.size()) - 1;
      ASSERT_EQ(k, st.s + st.t - 1);
      double ref = referenceMisWeight(*b.scene, *b.camera, st.path.data(), k, st.s, h);
      EXPECT_NEAR(st.c.misWeight, ref, 1e-4 * std::max(ref, 1e-30))
          << ms.name << " s=" << st.s << " t=" << st.t;
      std::vector<double> pdfs(k + 2);
      referenceTechniquePdfs(*b.scene, *b.camera, st.path.data(), k, pdfs.data());
      double sum = 0;
      for (int s2 = 0; s2 <= k + 1; ++s2)
        if (pdfs[s2] > 0) sum += test::replayedWeight(b, h, st.path, s2);
      EXPECT_NEAR(sum, 1.0, 1e-4) << ms.name << " s=" << st.s << " t=" << st.t << " k=" << k;
      ++counts->checked;
      if (st.t == 0) ++counts->lensCrossings;
      counts->bySplit[st.s == 0 ? 0 : (st.s == 1 || st.t == 1) ? 1 : 2]++;
    });
  }
}

TEST(BdptMis, FastWeightsMatchBruteForceAndSumToOne) {
  for (MisHeuristic h : {MisHeuristic::Power, MisHeuristic::Balance, MisHeuristic::None}) {
    MisCheckCounts counts;
    for (const MisScene& ms : misScenes()) {
      MisCheckCounts sceneCounts;
      checkScene(ms, h, &sceneCounts);
      // Every scene must exercise every kind of technique, or the test proves little.
      EXPECT_GT(sceneCounts.bySplit[0] + sceneCounts.bySplit[1], 50) << ms.name;
      EXPECT_GT(sceneCounts.bySplit[2], 50) << ms.name;
      counts.checked += sceneCounts.checked;
      counts.lensCrossings += sceneCounts.lensCrossings;
    }
    EXPECT_GT(counts.checked, 20000);
    EXPECT_GT(counts.lensCrossings, 50);  // t = 0 techniques were among them
  }
}

// The weights are not degenerate: on the glossy scene each class of technique (s = 0, t = 1,
// s = 1, inner connections) dominates (weight > 1/2) on some of the paths it samples and not on
// others. (Guards against a test that passes because the weights collapsed to 0 or 1.)
TEST(BdptMis, EachClassOfTechniqueDominatesSomewhere) {
  test::BuiltScene b = test::buildTestScene(misScenes()[1].text);
  ScratchBuffer scratch;
  int above[4] = {0, 0, 0, 0}, below[4] = {0, 0, 0, 0};
  for (int i = 0; i < 4000; ++i)
    test::sampleTechniques(b, MisHeuristic::Power, 5, {i % 16, i / 16 % 16}, i / 256, 3, scratch,
                           [&](const test::SampledTechnique& st) {
      int cls = st.s == 0 ? 0 : st.t == 1 ? 1 : st.s == 1 ? 2 : 3;
      (st.c.misWeight > 0.5f ? above : below)[cls]++;
    });
  for (int cls = 0; cls < 4; ++cls) {
    int n = above[cls] + below[cls];
    EXPECT_GT(above[cls], n / 100) << "class " << cls;
    EXPECT_GT(below[cls], n / 100) << "class " << cls;
  }
}

// ---- Vertex connection and merging (Georgiev et al. 2012) ----
//
// With merging on, the connection weights count the merging techniques too (vm) and every vertex
// carries dVM. For every non-zero connection contribution sampled with VCM's settings:
//  - its fast weight equals the brute force with merging (referenceVcmWeight) to 1e-4;
//  - the fast weights of all connection and merging techniques of the path, from replayed
//    subpaths, sum to 1 (1e-4);
//  - each merge's fast weight equals the brute force, both from replayed subpaths and with the
//    real walks' vertex on one side (so the walks' dVM recursion is what is tested).
// Also with connections off (bidirectional photon mapping: only merges compete).
struct VcmCheckCounts {
  int connections = 0, merges = 0, realWalkMerges = 0;
};

void checkVcmScene(const MisScene& ms, const MisSettings& mis, double eta, bool connections,
                   VcmCheckCounts* counts) {
  test::BuiltScene b = test::buildTestScene(ms.text);
  ScratchBuffer scratch;
  const int maxDepth = 5;
  const MisHeuristic h = mis.h;
  const double tol = 1e-4;
  for (int i = 0; i < 3000; ++i) {
    Point2i pixel{i % 16, (i / 16) % 16};
    test::sampleTechniques(b, mis, maxDepth, pixel, i / 256, 11, scratch,
                           [&](const test::SampledTechnique& st) {
      if (st.c.L.isBlack()) return;
      const std::vector<PathVertex>& x = st.path;
      const int k = int(x.size()) - 1;
      std::vector<double> pdfs(k + 2), mergePdfs(k + 1);
      referenceVcmTechniquePdfs(*b.scene, *b.camera, x.data(), k, eta, connections, pdfs.data(),
                                mergePdfs.data());
      if (connections && st.c.misWeight > 0) {
        double ref = referenceVcmWeight(*b.scene, *b.camera, x.data(), k, eta, true, false, st.s, h);
        EXPECT_NEAR(st.c.misWeight, ref, tol * std::max(ref, 1e-30))
            << ms.name << " s=" << st.s << " t=" << st.t;
        ++counts->connections;
      }
      double sum = 0;
      for (int s2 = 0; s2 <= k + 1; ++s2)
        if (pdfs[s2] > 0) sum += test::replayedWeight(b, mis, x, s2);
      for (int v = 1; v <= k - 1; ++v) {
        if (!(mergePdfs[v] > 0)) continue;
        double ref = referenceVcmWeight(*b.scene, *b.camera, x.data(), k, eta, connections, true, v, h);
        float fast = test::replayedMergeWeight(b, mis, x, v);
        EXPECT_NEAR(fast, ref, tol * std::max(ref, 1e-30)) << ms.name << " merge at x" << v;
        sum += fast;
        ++counts->merges;
        // The same merge with the real walk's vertex on the side it came from.
        const bool fromLight = st.t == 0 || v <= st.s - 1;
        std::vector<PathVertex> light, cam, unused;
        float real;
        if (fromLight) {
          test::replaySplit(b, mis, x, v, &unused, &cam);
          real = vertexMergeWeight(mis, cam.back(), x[v].wPrev, x[v].dVCM, x[v].dVM);
        } else {
          test::replaySplit(b, mis, x, v + 1, &light, &unused);
          real = vertexMergeWeight(mis, x[v], light.back().wPrev, light.back().dVCM,
                                   light.back().dVM);
        }
        EXPECT_NEAR(real, ref, tol * std::max(ref, 1e-30))
            << ms.name << " merge at x" << v << " with the " << (fromLight ? "light" : "camera")
            << " walk's vertex, s=" << st.s << " t=" << st.t;
        ++counts->realWalkMerges;
      }
      // Paths no merge can sample and connections are off: nothing to sum.
      bool anyTechnique = false;
      for (double p : pdfs) anyTechnique |= p > 0;
      for (double p : mergePdfs) anyTechnique |= p > 0;
      if (anyTechnique) {
        EXPECT_NEAR(sum, 1.0, tol) << ms.name << " s=" << st.s << " t=" << st.t;
      }
    });
  }
}

TEST(VcmMis, FastWeightsWithMergingMatchBruteForceAndSumToOne) {
  // eta = n_VM pi r^2 of order 1, so that merges and connections share the weight.
  const float radius = 0.05f;
  const double lightPaths = 256;
  const double eta = 3.14159265358979 * radius * radius * lightPaths;
  for (MisHeuristic h : {MisHeuristic::Power, MisHeuristic::Balance, MisHeuristic::None}) {
    for (bool connections : {true, false}) {
      MisSettings mis = MisSettings::vcm(h, radius, lightPaths, connections, true);
      VcmCheckCounts counts;
      for (const MisScene& ms : misScenes()) checkVcmScene(ms, mis, eta, connections, &counts);
      if (connections) {
        EXPECT_GT(counts.connections, 5000);
      }
      EXPECT_GT(counts.merges, 5000);
      EXPECT_GT(counts.realWalkMerges, 5000);
    }
  }
}

// Merging is not a formality: on the scene with a glass sphere (caustics, paths through specular
// chains) and a wide kernel (eta ~ 32) merges take more than half the weight on some paths and
// less on others. (With eta ~ 2 as in the test above the largest merge weight seen is ~0.5:
// connections win almost everywhere in these small diffuse-lit scenes, as they should.)
TEST(VcmMis, MergesDominateSomewhereButNotEverywhere) {
  test::BuiltScene b = test::buildTestScene(misScenes()[2].text);
  ScratchBuffer scratch;
  const MisSettings mis = MisSettings::vcm(MisHeuristic::Power, 0.2f, 256, true, true);
  int mergeAbove = 0, mergeBelow = 0;
  for (int i = 0; i < 2000; ++i)
    test::sampleTechniques(b, mis, 5, {i % 16, i / 16 % 16}, i / 256, 5, scratch,
                           [&](const test::SampledTechnique& st) {
      const int k = int(st.path.size()) - 1;
      for (int v = 1; v <= k - 1; ++v) {
        if (!mergeable(st.path[v])) continue;
        (test::replayedMergeWeight(b, mis, st.path, v) > 0.5f ? mergeAbove : mergeBelow)++;
      }
    });
  EXPECT_GT(mergeAbove, (mergeAbove + mergeBelow) / 100);
  EXPECT_GT(mergeBelow, (mergeAbove + mergeBelow) / 100);
}

}  // namespace
}  // namespace pathlab
