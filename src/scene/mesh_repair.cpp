#include "scene/mesh_repair.h"

#include <limits>

namespace pathlab {

namespace {

struct Vec3d64 {
  double x, y, z;
};

inline Vec3d64 minus(const Point3f& a, const Point3f& b) {
  return {double(a.x) - b.x, double(a.y) - b.y, double(a.z) - b.z};
}

// Whether cross(a, b) is zero, in double from float positions: only edges parallel to within
// double rounding (far below float resolution) give 0, never merely short ones (in float the
// cross product of edges shorter than ~1e-19 underflows to 0, and a mesh that small in object
// space may be scaled up by its transform).
inline bool crossIsZero(const Vec3d64& a, const Vec3d64& b) {
  return a.y * b.z == a.z * b.y && a.z * b.x == a.x * b.z && a.x * b.y == a.y * b.x;
}

enum class FaceDefect { None, OutOfRange, NonFinitePosition, Degenerate };

FaceDefect triangleDefect(const std::vector<Point3f>& p, const int* v, bool checkFinite) {
  const int64_t nv = int64_t(p.size());
  for (int k = 0; k < 3; ++k)
    if (v[k] < 0 || v[k] >= nv) return FaceDefect::OutOfRange;
  const Point3f &p0 = p[v[0]], &p1 = p[v[1]], &p2 = p[v[2]];
  if (checkFinite && !(isFinite(p0) && isFinite(p1) && isFinite(p2)))
    return FaceDefect::NonFinitePosition;
  if (v[0] == v[1] || v[1] == v[2] || v[2] == v[0]) return FaceDefect::Degenerate;
  if (crossIsZero(minus(p1, p0), minus(p2, p0))) return FaceDefect::Degenerate;
  return FaceDefect::None;
}

// A bilinear patch has zero area exactly when its four corners lie on one line.
FaceDefect patchDefect(const std::vector<Point3f>& p, const int* v, bool checkFinite) {
  const int64_t nv = int64_t(p.size());
  for (int k = 0; k < 4; ++k)
    if (v[k] < 0 || v[k] >= nv) return FaceDefect::OutOfRange;
  if (checkFinite)
    for (int k = 0; k < 4; ++k)
      if (!isFinite(p[v[k]])) return FaceDefect::NonFinitePosition;
  Vec3d64 e1 = minus(p[v[1]], p[v[0]]), e2 = minus(p[v[2]], p[v[0]]),
          e3 = minus(p[v[3]], p[v[0]]);
  if (crossIsZero(e1, e2) && crossIsZero(e1, e3) && crossIsZero(e2, e3))
    return FaceDefect::Degenerate;
  return FaceDefect::None;
}

std::string counted(int64_t n, const std::string& one, const std::string& many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

}  // namespace

MeshRepairCounts repairMesh(std::vector<Point3f>& p, std::vector<Normal3f>& n,
                            std::vector<Point2f>& uv, std::vector<int>& indices,
                            int verticesPerFace) {
  MeshRepairCounts c;
  c.verticesPerFace = verticesPerFace;
  for (const Point3f& q : p) c.nonFinitePositions += !isFinite(q);
  if (n.size() == p.size())
    for (Normal3f& m : n) {
      if (!isFinite(m)) {
        m = Normal3f(0, 0, 0);
        ++c.nonFiniteNormals;
      } else if (isInvalidNormal(m)) {
        ++c.zeroNormals;
      }
    }
  if (uv.size() == p.size()) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (Point2f& t : uv)
      if (!(std::isfinite(t.x) && std::isfinite(t.y))) {
        t = Point2f(nan, nan);
        ++c.nonFiniteUVs;
      }
  }

  // Faces, compacted in place.
  const size_t k = size_t(verticesPerFace), faces = indices.size() / k;
  const bool checkFinite = c.nonFinitePositions > 0;
  size_t kept = 0;
  for (size_t f = 0; f < faces; ++f) {
    const int* v = &indices[k * f];
    FaceDefect d = verticesPerFace == 3 ? triangleDefect(p, v, checkFinite)
                                        : patchDefect(p, v, checkFinite);
    switch (d) {
      case FaceDefect::None:
        if (kept != f)
          for (size_t j = 0; j < k; ++j) indices[k * kept + j] = v[j];
        ++kept;
        break;
      case FaceDefect::OutOfRange: ++c.facesOutOfRange; break;
      case FaceDefect::NonFinitePosition: ++c.facesWithNonFinitePositions; break;
      case FaceDefect::Degenerate: ++c.degenerateFaces; break;
    }
  }
  indices.resize(k * kept);
  c.facesKept = int64_t(kept);

  if (checkFinite) {
    Point3f fill = kept > 0 ? p[indices[0]] : Point3f(0, 0, 0);
    for (Point3f& q : p)
      if (!isFinite(q)) q = fill;
  }
  return c;
}

std::string meshRepairMessage(const MeshRepairCounts& c) {
  const bool patches = c.verticesPerFace == 4;
  const std::string face = patches ? "patch" : "face", faces = patches ? "patches" : "faces";
  // "1 vertex with a non-finite normal", "3 vertices with non-finite normals"
  auto vertices = [](int64_t n, const std::string& what) {
    return n == 1 ? "1 vertex with a " + what : std::to_string(n) + " vertices with " + what + "s";
  };
  auto with = [](int64_t n, const std::string& what) {
    return std::to_string(n) + " with " + (n == 1 ? "a " + what : what + "s");
  };
  std::vector<std::string> parts;
  if (c.nonFiniteNormals || c.zeroNormals) {
    std::string s = c.nonFiniteNormals && c.zeroNormals
                        ? vertices(c.nonFiniteNormals, "non-finite normal") + " and " +
                              with(c.zeroNormals, "zero-length normal")
                    : c.nonFiniteNormals ? vertices(c.nonFiniteNormals, "non-finite normal")
                                         : vertices(c.zeroNormals, "zero-length normal");
    bool one = c.nonFiniteNormals + c.zeroNormals == 1;
    parts.push_back(s + (one ? " (it uses its " : " (they use their ") + faces +
                    "' geometric normal)");
  }
  if (c.nonFiniteUVs)
    parts.push_back(vertices(c.nonFiniteUVs, "non-finite uv") + " (" + faces + " using " +
                    (c.nonFiniteUVs == 1 ? "it" : "them") +
                    " take the default uv parameterization)");
  if (c.nonFinitePositions)
    parts.push_back(vertices(c.nonFinitePositions, "non-finite position") + " (" +
                    counted(c.facesWithNonFinitePositions, face, faces) + " using " +
                    (c.nonFinitePositions == 1 ? "it" : "them") + " dropped)");
  if (c.facesOutOfRange)
    parts.push_back(counted(c.facesOutOfRange, face, faces) +
                    " with out-of-range vertex indices dropped");
  if (c.degenerateFaces)
    parts.push_back(counted(c.degenerateFaces, "degenerate " + face, "degenerate " + faces) +
                    " dropped");
  std::string msg;
  for (size_t i = 0; i < parts.size(); ++i) msg += (i ? ", " : "") + parts[i];
  if (c.nothingLeft()) msg += "; no " + faces + " are left: the shape is skipped";
  return msg;
}

void warnMeshRepairs(const SourceLoc& loc, const std::string& prefix, const MeshRepairCounts& c) {
  if (c.any()) warning(loc, prefix + meshRepairMessage(c));
}

}  // namespace pathlab
