// Helpers for the BDPT tests: building a scene from text with its camera end point, sampling
// random bidirectional paths with the real walks and connections, assembling the complete path
// x_0 .. x_k of a technique, and rebuilding the subpaths' MIS quantities for any split of a path.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "path/bidir_sample_layout.h"
#include "path/connection.h"
#include "path/light_endpoint.h"
#include "path/mis_recursion.h"
#include "path/random_walk.h"
#include "path/vertex_merging.h"
#include "render/scene_builder.h"
#include "sampling/independent_sampler.h"
#include "scene/scene_description.h"

namespace pathlab::test {

struct BuiltScene {
  std::unique_ptr<Scene> scene;
  std::unique_ptr<CameraEndpoint> camera;
};

inline BuiltScene buildTestScene(const std::string& text) {
  BuiltScene b;
  SceneDescription desc = parseSceneString(text, "test.pbrt");
  b.scene = buildScene(desc, RenderOptions{});
  b.camera = std::make_unique<CameraEndpoint>(*b.scene->camera);
  return b;
}

// One technique's result with the complete path it sampled.
struct SampledTechnique {
  int s = 0, t = 0;
  TechniqueContribution c;
  std::vector<PathVertex> path;  // x_0 (light) .. x_k (camera)
};

// A light vertex for x_0 of a path whose camera subpath ended on it (s = 0).
inline PathVertex asLightVertex(const Scene& scene, const PathVertex& v) {
  PathVertex x = v;
  x.type = VertexType::Light;
  if (v.atInfinity) {
    x.light = scene.infiniteLights.front();
  }
  x.delta = isDeltaLight(x.light->type());
  return x;
}

// Samples one camera sample's subpaths like BdptIntegrator::trace and reports every technique
// with a non-zero contribution, with its complete path.
inline void sampleTechniques(const BuiltScene& b, const MisSettings& h, int maxDepth, Point2i pixel,
                             int index, uint64_t seed, ScratchBuffer& scratch,
                             const std::function<void(const SampledTechnique&)>& report) {
  const Scene& scene = *b.scene;
  IndependentSampler sampler(1, seed);
  sampler.startPixelSample(pixel, index, 0);
  CameraSample cs;
  Point2f u = sampler.getPixel2D();
  // Film positions reach a pixel beyond the pixel (as a wide filter does), so border pixels
  // produce camera rays outside the film.
  cs.pFilm = {pixel.x + 3 * u.x - 1, pixel.y + 3 * u.y - 1};
  cs.pLens = sampler.get2D();
  auto cr = scene.camera->generateRay(cs);
  if (!cr) return;
  const int maxCamera = maxDepth + 2, maxLight = maxDepth + 1;
  std::vector<PathVertex> cam(maxCamera), light(maxLight);
  RandomWalk cw(cam.data(), {maxCamera, 1, h}), lw(light.data(), {maxLight, 1, h});
  PathCounters counters;
  const BidirSampleLayout layout{b.camera->thinLens()};
  LightStartNumbers start = drawLightStart(sampler, layout);
  cw.startCamera(*b.camera, cr->ray);
  while (cw.alive()) cw.extend(scene, drawCameraVertex(sampler), scratch, counters);
  sampler.startPixelSample(pixel, index, layout.bdptLightBase(maxDepth));
  lw.startLight(scene, start.uChoice, start.uPos, start.uDir);
  if (lw.size() > 0) {
    light[0].uConnect[0] = start.uLens.x;
    light[0].uConnect[1] = start.uLens.y;
  }
  const ConnectionContext ctx{scene, *b.camera, h};
  const CameraEndpoint* lens = b.camera->thinLens() ? b.camera.get() : nullptr;
  LensCrossing crossing;
  while (lw.alive()) {
    lw.extend(scene, drawLightVertex(sampler, layout), scratch, counters, lens, &crossing);
    if (crossing.hit) {
      SampledTechnique st;
      st.s = crossing.s;
      st.t = 0;
      st.c = lensCrossingContribution(ctx, crossing);
      if (!st.c.L.isBlack()) {
        st.path.assign(light.begin(), light.begin() + (crossing.s - 1));
        st.path.push_back(lensVertex(*b.camera, crossing));
        report(st);
      }
    }
  }
  for (int t = 1; t <= cw.size(); ++t)
    for (int s = 0; s <= lw.size(); ++s) {
      int depth = s + t - 2;
      if (depth < 0 || depth > maxDepth || (s == 0 && t == 1)) continue;
      SampledTechnique st;
      st.s = s;
      st.t = t;
      PathVertex sampled;
      if (s == 0) st.c = connectEmitter(ctx, cam.data(), t);
      else if (t == 1) st.c = connectCamera(ctx, light.data(), s, counters, &sampled);
      else if (s == 1) st.c = connectLight(ctx, cam.data(), t, counters, &sampled);
      else st.c = connectVertices(ctx, light.data(), s, cam.data(), t, counters);
      if (st.c.L.isBlack()) continue;
      if (s == 0) {
        for (int i = t - 1; i >= 0; --i) st.path.push_back(cam[i]);
        st.path[0] = asLightVertex(scene, st.path[0]);
      } else if (s == 1 && t >= 2) {
        st.path.push_back(sampled);
        for (int i = t - 1; i >= 0; --i) st.path.push_back(cam[i]);
      } else {
        st.path.assign(light.begin(), light.begin() + s);
        if (t == 1) st.path.push_back(sampled);
        else
          for (int i = t - 1; i >= 0; --i) st.path.push_back(cam[i]);
      }
      report(st);
    }
  scratch.reset();
}

// The MIS quantities the walks store, rebuilt for the split (s, t = k + 1 - s) of the complete
// path x (x[0] a Light vertex): light subpath x_0 .. x_{s-1} (for t = 0 its last vertex is the
// lens), camera subpath x_k .. x_s. Densities are evaluated (BSDF::pdf) instead of sampled.
inline void replaySplit(const BuiltScene& b, const MisSettings& h,
                        const std::vector<PathVertex>& x, int s, std::vector<PathVertex>* lightOut,
                        std::vector<PathVertex>* cameraOut) {
  const Scene& scene = *b.scene;
  const CameraEndpoint& camera = *b.camera;
  const int k = int(x.size()) - 1, t = k + 1 - s;
  auto dir = [&](int i, int j) { return segmentDirection(x[i], x[j]); };
  auto d2 = [&](int i, int j) {
    return x[i].atInfinity || x[j].atInfinity ? 1.f : distanceSquared(x[i].p, x[j].p);
  };
  lightOut->clear();
  cameraOut->clear();
  if (s >= 1) {
    const Light& light = *x[0].light;
    LightEndpointPdfs pdfs = lightEndpointPdfs(scene, light, x[0], x[1]);
    PathVertex y0 = x[0];
    y0.dVCM = light.type() == LightType::Area ? misPow(h.h, 1 / pdfs.emitPos) : 0.f;
    y0.dVC = 0;
    lightOut->push_back(y0);
    float cos0 = light.type() == LightType::Area ? absDot(x[0].ng, dir(0, 1)) : 1.f;
    MisQuantities pending = misAtStart(h, 1, pdfs.emission(), cos0, !y0.delta);
    for (int i = 1; i <= s - 1; ++i) {
      PathVertex v = x[i];
      v.wPrev = dir(i, i - 1);
      bool isLens = i == k;  // t = 0
      float directPdf = i == 1 ? (isLens ? pdfs.emitPos : pdfs.direct) : 1.f;
      MisQuantities m = misAtHit(h, pending, directPdf, d2(i - 1, i), absDot(v.ng, dir(i - 1, i)));
      v.dVCM = m.dVCM;
      v.dVC = m.dVC;
      v.dVM = m.dVM;
      if (i < s - 1) {
        Vec3f wNext = dir(i, i + 1);
        float pf = v.delta ? 1.f : v.bsdf.pdf(v.wPrev, wNext, TransportMode::Importance);
        float pr = v.delta ? 1.f : v.bsdf.pdf(wNext, v.wPrev, TransportMode::Radiance);
        pending = misAfterScatter(h, v, v.delta, absDot(v.ng, wNext), pf, pr);
      }
      lightOut->push_back(v);
    }
  }
  if (t >= 1) {
    PathVertex z0 = camera.vertex(Ray{x[k].p, dir(k, k - 1)});
    cameraOut->push_back(z0);
    float pdfDir = camera.pdfDir(x[k].p, dir(k, k - 1));
    MisQuantities pending =
        pdfDir > 0 ? misAtStart(h, camera.lensPdf(), camera.lensPdf() * pdfDir,
                                absDot(camera.lensNormal(), dir(k, k - 1)), camera.thinLens())
                   : MisQuantities{0, 0};  // beyond the film: camera-side techniques only
    for (int j = 1; j <= t - 1; ++j) {
      int i = k - j;
      PathVertex v = x[i];
      v.wPrev = dir(i, i + 1);
      if (v.atInfinity) {
        v.dVCM = pending.dVCM;
        v.dVC = pending.dVC;
        v.dVM = pending.dVM;
      } else {
        MisQuantities m = misAtHit(h, pending, 1, d2(i + 1, i), absDot(v.ng, dir(i + 1, i)));
        v.dVCM = m.dVCM;
        v.dVC = m.dVC;
        v.dVM = m.dVM;
      }
      if (j < t - 1) {
        Vec3f wNext = dir(i, i - 1);
        float pf = v.delta ? 1.f : v.bsdf.pdf(v.wPrev, wNext, TransportMode::Radiance);
        float pr = v.delta ? 1.f : v.bsdf.pdf(wNext, v.wPrev, TransportMode::Importance);
        pending = misAfterScatter(h, v, v.delta, absDot(v.ng, wNext), pf, pr);
      }
      cameraOut->push_back(v);
    }
  }
}

// The fast MIS weight of technique s for the complete path x, from replayed subpaths.
inline float replayedWeight(const BuiltScene& b, const MisSettings& h,
                            const std::vector<PathVertex>& x, int s) {
  const int k = int(x.size()) - 1, t = k + 1 - s;
  std::vector<PathVertex> light, cam;
  replaySplit(b, h, x, s, &light, &cam);
  const ConnectionContext ctx{*b.scene, *b.camera, h};
  if (s == 0) return emitterHitWeight(ctx, cam.data(), t, *x[0].light);
  if (t == 0) return lensHitWeight(ctx, light.back());
  if (t == 1) return cameraSampleWeight(ctx, light.data(), s, b.camera->vertex(Ray{x[k].p, {0, 0, 1}}));
  if (s == 1) return lightSampleWeight(ctx, cam.data(), t, x[0]);
  return vertexConnectionWeight(ctx, light.data(), s, cam.data(), t);
}

// The fast MIS weight of the merge at vertex x_i (1 <= i <= k - 1) of the complete path x, from
// replayed subpaths: light subpath x_0 .. x_i, camera subpath x_k .. x_i.
inline float replayedMergeWeight(const BuiltScene& b, const MisSettings& h,
                                 const std::vector<PathVertex>& x, int i) {
  std::vector<PathVertex> light, cam, unused;
  replaySplit(b, h, x, i + 1, &light, &unused);
  replaySplit(b, h, x, i, &unused, &cam);
  const PathVertex& y = light.back();
  return vertexMergeWeight(h, cam.back(), y.wPrev, y.dVCM, y.dVM);
}

}  // namespace pathlab::test
