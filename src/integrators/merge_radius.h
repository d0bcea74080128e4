// The default initial merging radius of vertex merging and photon mapping (vcm, bpm, ppm).
//
// SmallVCM takes a fraction (0.003) of the scene's bounding-sphere radius. That ties the radius
// to whatever geometry the file holds, seen or not: Bitterli's classroom carries a large exterior
// whose bounding sphere has a radius of ~157 m, so r_1 = 0.47 m, merges gather light through
// walls and behind furniture, and the image is 3% too bright (measured: docs/vcm.md). The
// blur a merge adds is what matters, and the image resolves it in pixels: so the default here is
// a multiple of the world-space size of one pixel at the first surface the camera sees — the
// median over a grid of pixels, which ignores both the sky (misses) and a few near or far
// outliers. It does not depend on geometry out of view, shrinks as the resolution grows (the
// blur stays about a pixel wide whatever the film size) and scales with the scene's units.
#pragma once

#include <optional>

namespace pathlab {

class Scene;

// The median distance between the points where the rays through neighbouring pixel centres
// (one pixel apart in x and in y, averaged) meet the first ray's hit distance, over a regular
// grid of at most `gridSize` x `gridSize` pixels of the film. Works for any camera: rays from
// one point (perspective: distance x angle) and parallel rays (orthographic: their offset) alike.
// nullopt when no grid ray hits anything.
std::optional<float> medianPixelFootprint(const Scene& scene, int gridSize = 32);

}  // namespace pathlab
