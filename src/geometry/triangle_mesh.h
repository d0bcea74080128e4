// A triangle mesh in world (render) space, shared by Embree (geometry/embree_scene.h), the
// per-triangle Shape used for area lights (geometry/triangle.h), and shading.
#pragma once

#include <vector>

#include "core/transform.h"
#include "core/vecmath.h"

namespace pathlab {

struct TriangleMesh {
  std::vector<Point3f> p;    // vertex positions, world space
  std::vector<Normal3f> n;   // per-vertex shading normals (empty if none), world space
  std::vector<Point2f> uv;   // per-vertex uv (empty if none)
  std::vector<int> indices;  // 3 per triangle
  // pbrt-v4 orientation rule: the geometric normal is cross(p1-p0, p2-p0), flipped if
  // reverseOrientation XOR transformSwapsHandedness; if shading normals exist, the geometric
  // normal is flipped to their hemisphere instead (pbrt-v4 Triangle::InteractionFromIntersection),
  // and ReverseOrientation has already negated them (meshFromShape, as pbrt-v4's TriangleMesh).
  bool reverseOrientation = false;
  bool transformSwapsHandedness = false;

  int triangleCount() const { return int(indices.size() / 3); }
  // Applies `renderFromObject` to positions and normals (normals re-normalized).
  void transform(const Transform& renderFromObject);
};

}  // namespace pathlab
