// Tolerant mesh loading (issue 14): the arrays of a "trianglemesh", "plymesh" or "bilinearmesh"
// as they come from the scene or the PLY file are repaired here, in one pass over each array,
// instead of refusing the scene for one bad vertex attribute (real exported meshes carry NaN
// normals and uvs; pbrt-v4 renders them). The rules, per attribute:
//
//   normal non-finite or (0, 0, 0)  the vertex uses, in each face, that face's oriented geometric
//                                   normal: stored as (0, 0, 0), which the hit code tests for
//                                   (isInvalidNormal below; geometry/triangle.cpp orientedNormals,
//                                   geometry/bilinear_patch_mesh.cpp)
//   uv non-finite                   each face using the vertex takes the default parameterization
//                                   ((0,0), (1,0), (1,1) for a triangle, the patch's (u, v) for a
//                                   bilinear patch): stored as (NaN, NaN) (isInvalidUV below)
//   position non-finite             the faces using the vertex are dropped; the position is then
//                                   overwritten with the first vertex of a kept face, so no array
//                                   holds a non-finite value and no bounds grow
//   vertex index out of range       the face is dropped
//   degenerate face                 dropped: for triangles a repeated vertex index or zero area
//                                   (collinear vertices, tested exactly in double); for bilinear
//                                   patches zero area only (all four corners on one line: a patch
//                                   with one collapsed edge is a triangle and stays)
//
// A dropped face is counted once, under the first rule of the last three it breaks, in that
// order. Faces are triangles after the PLY reader's splitting of quads and polygons (a quad
// counts as two), or bilinear patches. The counts become one warning per shape (meshRepairMessage),
// and a mesh left with no faces is skipped with that warning, not refused. Files and parameter
// lists that are themselves broken (truncated, unparsable, counts that do not fit) stay errors;
// that is the readers' business, not this file's.
//
// Only core is used, so the PLY reader (scene), the scene builder (render) and the bilinear patch
// mesh (geometry) share it, and the fuzz build (core + scene) compiles it.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/vecmath.h"

namespace pathlab {

struct MeshRepairCounts {
  int verticesPerFace = 3;            // 3: triangles, 4: bilinear patches (for the message)
  int64_t nonFiniteNormals = 0;       // vertices; normal set to (0, 0, 0)
  int64_t zeroNormals = 0;            // vertices whose normal was (0, 0, 0) already
  int64_t nonFiniteUVs = 0;           // vertices; uv set to (NaN, NaN)
  int64_t nonFinitePositions = 0;     // vertices; no kept face uses them
  int64_t facesWithNonFinitePositions = 0;  // dropped
  int64_t facesOutOfRange = 0;        // dropped: a vertex index < 0 or >= the vertex count
  int64_t degenerateFaces = 0;        // dropped (the PLY reader adds faces of < 3 vertices)
  int64_t facesKept = 0;

  int64_t facesDropped() const {
    return facesWithNonFinitePositions + facesOutOfRange + degenerateFaces;
  }
  bool any() const {
    return nonFiniteNormals || zeroNormals || nonFiniteUVs || nonFinitePositions ||
           facesDropped();
  }
  // Faces were dropped and none is left: the shape is skipped.
  bool nothingLeft() const { return facesKept == 0 && facesDropped() > 0; }
};

// The markers the repair leaves for the hit code.
inline bool isInvalidNormal(const Normal3f& n) { return n.x == 0 && n.y == 0 && n.z == 0; }
inline bool isInvalidUV(const Point2f& uv) { return std::isnan(uv.x); }

// Repairs the mesh in place by the rules above. `n` and `uv` are empty or one per vertex (the
// callers drop mismatched arrays first); `indices` holds verticesPerFace (3 or 4) per face, a
// trailing partial face is left to the caller to refuse. Kept faces keep their order.
MeshRepairCounts repairMesh(std::vector<Point3f>& p, std::vector<Normal3f>& n,
                            std::vector<Point2f>& uv, std::vector<int>& indices,
                            int verticesPerFace);

// What was repaired, as one clause list, e.g. "241 vertices with non-finite normals (they use
// their faces' geometric normal), 3 degenerate faces dropped"; "" if nothing was.
std::string meshRepairMessage(const MeshRepairCounts& c);

// warning(loc, prefix + meshRepairMessage(c)) if anything was repaired, e.g. with the prefix
// "plymesh: models/Mesh025.ply: ".
void warnMeshRepairs(const SourceLoc& loc, const std::string& prefix, const MeshRepairCounts& c);

}  // namespace pathlab
