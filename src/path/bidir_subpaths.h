// The steps every bidirectional estimator (BDPT, VCM and its photon-mapping modes) takes per
// sample, shared so that the estimators differ only in which techniques they combine: tracing a
// light subpath with the sample layout of path/bidir_sample_layout.h, and evaluating the
// connection techniques (s, t) between a camera and a light subpath (path/connection.h).
#pragma once

#include "path/bidir_sample_layout.h"
#include "path/connection.h"
#include "path/random_walk.h"

namespace pathlab {

// Where a light subpath's vertex numbers come from: pixel sample (pixel, index) from dimension
// layout.bdptLightBase(maxDepth) on; without `reposition` (a direct Li call that knows no pixel
// sample) they simply follow the sampler's current dimension.
struct LightSubpathSource {
  bool reposition = true;
  Point2i pixel;
  int index = 0;
};

// Traces a light subpath: `start` holds its first numbers (dimensions 4-10, drawn with the
// camera's). With a thin `lens` every crossing of the lens is reported to onCrossing (the t = 0
// technique).
template <class OnCrossing>
void traceLightSubpath(const Scene& scene, Sampler& sampler, const LightSubpathSource& source,
                       const BidirSampleLayout& layout, int maxDepth,
                       const LightStartNumbers& start, RandomWalk& walk, ScratchBuffer& scratch,
                       PathCounters& counters, const CameraEndpoint* lens,
                       OnCrossing&& onCrossing) {
  if (source.reposition)
    sampler.startPixelSample(source.pixel, source.index, layout.bdptLightBase(maxDepth));
  walk.startLight(scene, start.uChoice, start.uPos, start.uDir);
  if (walk.size() > 0) {
    walk.vertices()[0].uConnect[0] = start.uLens.x;
    walk.vertices()[0].uConnect[1] = start.uLens.y;
  }
  LensCrossing crossing;
  while (walk.alive()) {
    walk.extend(scene, drawLightVertex(sampler, layout), scratch, counters, lens,
                lens ? &crossing : nullptr);
    if (crossing.hit) onCrossing(crossing);
  }
}

// Every connection technique (s, t) with t >= tMin and depth s + t - 2 <= maxDepth between the
// camera subpath (nCamera vertices) and the light subpath (nLight): s = 0, s = 1 (next-event
// estimation, which samples its own light point and so runs even when the light subpath could
// not start: the other techniques' weights count on it), inner connections and, with tMin = 1,
// t = 1 (light tracing). Calls add(s, t, contribution) for each.
template <class Add>
void connectSubpaths(const ConnectionContext& ctx, const PathVertex* light, int nLight,
                     const PathVertex* camera, int nCamera, int maxDepth, int tMin,
                     PathCounters& counters, Add&& add) {
  for (int t = tMin; t <= std::max(nCamera, 1); ++t)
    for (int s = 0; s <= std::max(nLight, 1); ++s) {
      int depth = s + t - 2;
      if (depth < 0 || depth > maxDepth || (s == 0 && t == 1)) continue;
      if (s > nLight && !(s == 1 && t >= 2)) continue;
      if (s == 0) add(s, t, connectEmitter(ctx, camera, t));
      else if (t == 1) add(s, t, connectCamera(ctx, light, s, counters));
      else if (s == 1) add(s, t, connectLight(ctx, camera, t, counters));
      else add(s, t, connectVertices(ctx, light, s, camera, t, counters));
    }
}

}  // namespace pathlab
