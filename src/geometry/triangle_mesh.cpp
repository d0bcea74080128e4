#include "geometry/triangle_mesh.h"

#include <cmath>

namespace pathlab {

void TriangleMesh::transform(const Transform& t) {
  for (auto& q : p) q = t.applyPoint(q);
  for (auto& m : n) {
    m = t.applyNormal(m);
    float l = length(m);
    if (l > 0 && std::isfinite(l)) {
      m = m / l;
      continue;
    }
    // The length under- or overflowed in float (tiny or huge components, the file's own scale):
    // again in double, and a normal that is still zero or not finite is marked invalid.
    double d = std::sqrt(double(m.x) * m.x + double(m.y) * m.y + double(m.z) * m.z);
    m = d > 0 && std::isfinite(d) ? Normal3f(float(m.x / d), float(m.y / d), float(m.z / d))
                                  : Normal3f(0, 0, 0);
  }
  transformSwapsHandedness = t.swapsHandedness();
}

}  // namespace pathlab
