// The closed box the command-line tests render: a diffuse box of side 2 (reflectance 0.7 0.6 0.5)
// lit by a 0.8 x 0.8 area light (L = 6) 1 cm under its ceiling, seen from z = -3.2 with a 45
// degree perspective camera. `options` (Film, Sampler, PixelFilter, Integrator lines) go before
// WorldBegin, `objects` after the box. With `lightFacingDown` false the light faces the ceiling
// (its light reaches the room only after a bounce there: strong indirect light, and a known
// light leak for photon mapping at large radii); true faces it into the room.
#pragma once

#include <string>

namespace pathlab::test {

inline std::string closedBoxScene(const std::string& options, const std::string& objects = "",
                                  bool lightFacingDown = false) {
  return std::string(R"(LookAt 0 0 -3.2  0 0 0  0 1 0
Camera "perspective" "float fov" [ 45 ]
)") + options + R"(
WorldBegin
AttributeBegin
  AreaLightSource "diffuse" "rgb L" [ 6 6 6 ]
  Shape "trianglemesh" "point3 P" [ -0.4 0.99 -0.4  0.4 0.99 -0.4  0.4 0.99 0.4  -0.4 0.99 0.4 ]
    "integer indices" )" + (lightFacingDown ? "[ 0 1 2  0 2 3 ]" : "[ 0 2 1  0 3 2 ]") + R"(
AttributeEnd
Material "diffuse" "rgb reflectance" [ 0.7 0.6 0.5 ]
Shape "trianglemesh" "point3 P" [ -1 -1 -1  1 -1 -1  1 -1 1  -1 -1 1  -1 1 -1  1 1 -1  1 1 1  -1 1 1 ]
  "integer indices" [ 0 1 2  0 2 3  4 6 5  4 7 6  3 2 6  3 6 7  0 3 7  0 7 4  1 5 6  1 6 2 ]
)" + objects;
}

}  // namespace pathlab::test
