#include "integrators/merge_radius.h"

#include <algorithm>
#include <vector>

#include "film/film.h"
#include "render/scene.h"

namespace pathlab {

std::optional<float> medianPixelFootprint(const Scene& scene, int gridSize) {
  const Bounds2i bounds = scene.film->pixelBounds();
  const int w = bounds.width(), h = bounds.height();
  const int nx = std::min(gridSize, w), ny = std::min(gridSize, h);
  auto ray = [&](float x, float y) {
    CameraSample cs;
    cs.pFilm = {x, y};
    cs.pLens = {0.5f, 0.5f};
    return scene.camera->generateRay(cs);
  };
  std::vector<float> footprints;
  footprints.reserve(size_t(nx) * ny);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      // Pixel centres of a regular grid over the film (cell centres, so the edges are avoided).
      float x = bounds.pMin.x + std::floor((i + 0.5f) * w / nx) + 0.5f;
      float y = bounds.pMin.y + std::floor((j + 0.5f) * h / ny) + 0.5f;
      std::optional<CameraRay> r = ray(x, y), rx = ray(x + 1, y), ry = ray(x, y + 1);
      if (!r || !rx || !ry) continue;
      SurfaceInteraction si;
      if (!scene.intersect(r->ray, &si)) continue;
      float t = si.t;
      float fp = 0.5f * (distance(r->ray(t), rx->ray(t)) + distance(r->ray(t), ry->ray(t)));
      if (fp > 0 && std::isfinite(fp)) footprints.push_back(fp);
    }
  if (footprints.empty()) return std::nullopt;
  auto mid = footprints.begin() + footprints.size() / 2;
  std::nth_element(footprints.begin(), mid, footprints.end());
  return *mid;
}

}  // namespace pathlab
