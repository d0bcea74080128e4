// A triangle mesh in world (render) space, shared by Embree (geometry/embree_scene.h), the
// per-triangle Shape used for area lights (geometry/triangle.h), and shading.
#pragma once

#include <vector>

#include "core/transform.h"
#include "core/vecmath.h"

namespace pathlab {

struct TriangleMesh {
  std::vector<Point3f> p;    // vertex positions, world space
  // Per-vertex shading normals (empty if none), world space. (0, 0, 0) marks an invalid one
  // (scene/mesh_repair.h): at that vertex each face uses its oriented geometric normal instead.
  std::vector<Normal3f> n;
  // Per-vertex uv (empty if none). NaN marks an invalid one (scene/mesh_repair.h): a face using
  // it has the default uv (0,0), (1,0), (1,1).
  std::vector<Point2f> uv;
  std::vector<int> indices;  // 3 per triangle
  // pbrt-v4 orientation rule: the geometric normal is cross(p1-p0, p2-p0), flipped if
  // reverseOrientation XOR transformSwapsHandedness; if shading normals exist, the geometric
  // normal is flipped to their hemisphere instead (pbrt-v4 Triangle::InteractionFromIntersection),
  // and ReverseOrientation has already negated them (meshFromShape, as pbrt-v4's TriangleMesh).
  bool reverseOrientation = false;
  bool transformSwapsHandedness = false;

  int triangleCount() const { return int(indices.size() / 3); }
  // Applies `renderFromObject` to positions and normals (normals re-normalized; one that the
  // transform takes to zero or to infinity becomes (0, 0, 0), invalid).
  void transform(const Transform& renderFromObject);
};

}  // namespace pathlab
