// Reads triangle meshes from PLY files (Greg Turk's polygon file format, as pbrt-v4's "plymesh"
// uses it): ASCII, binary_little_endian and binary_big_endian.
//
// Vertex properties x y z (required), nx ny nz, and texture coordinates as u v, s t, texture_u
// texture_v or texture_s texture_t are read from any scalar type in any order; other properties
// (lists too) and other elements are skipped. Faces come from the list "vertex_indices" (or
// "vertex_index"): triangles as they are, quads split into two triangles, larger polygons fan-
// triangulated with a warning. Malformed files (bad header, truncation, an element count the file
// cannot hold, a vertex index that is not an integer) throw InputError naming the file and, where
// there is one, the element. Bad data in a well-formed file is repaired by repairMesh
// (scene/mesh_repair.h: non-finite or zero normals and non-finite uvs marked, faces with
// non-finite positions, out-of-range indices or no area dropped, faces of fewer than 3 vertices
// counted as degenerate) and counted in PlyMesh::repairs for the caller to report once.
//
// The whole file is mapped into memory and decoded in one pass without streams.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/vecmath.h"
#include "scene/mesh_repair.h"

namespace pathlab {

struct PlyMesh {
  std::vector<Point3f> p;
  std::vector<Normal3f> n;   // empty if the file has no normals; (0, 0, 0) marks an invalid one
  std::vector<Point2f> uv;   // empty if the file has no texture coordinates; NaN marks invalid
  std::vector<int> indices;  // triangles, 3 per triangle, each index in range
  MeshRepairCounts repairs;  // what repairMesh changed (not yet reported)
};

PlyMesh readPly(const std::string& path);
// The same from bytes in memory; `name` is used in messages.
PlyMesh parsePly(std::string_view bytes, const std::string& name);

}  // namespace pathlab
