// libFuzzer target: bytes -> parsePly (ASCII and binary PLY). Either an InputError or a mesh the
// renderer can use without further checks (parsePly repairs bad data, scene/mesh_repair.h): a
// multiple of 3 indices, each naming an existing vertex, positions finite, normals/uvs either
// absent or one per vertex, normals finite ((0, 0, 0) marks an invalid one), uvs finite or both
// NaN (the invalid marker), and repair counts that add up. Anything else is a bug.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "core/error.h"
#include "scene/ply_reader.h"

namespace {
[[noreturn]] void broken(const char* what) {
  std::fprintf(stderr, "parsePly returned an invalid mesh: %s\n", what);
  std::abort();
}
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  pathlab::setWarningsQuiet(true);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string_view bytes(reinterpret_cast<const char*>(data), size);
  try {
    pathlab::PlyMesh m = pathlab::parsePly(bytes, "input.ply");
    if (m.indices.size() % 3 != 0) broken("index count not a multiple of 3");
    for (int i : m.indices)
      if (i < 0 || size_t(i) >= m.p.size()) broken("vertex index out of range");
    if (!m.n.empty() && m.n.size() != m.p.size()) broken("normal count differs from vertex count");
    if (!m.uv.empty() && m.uv.size() != m.p.size()) broken("uv count differs from vertex count");
    for (const auto& p : m.p)
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        broken("non-finite position");
    for (const auto& n : m.n)
      if (!std::isfinite(n.x) || !std::isfinite(n.y) || !std::isfinite(n.z))
        broken("non-finite normal");
    for (const auto& t : m.uv)
      if (!(std::isfinite(t.x) && std::isfinite(t.y)) && !(std::isnan(t.x) && std::isnan(t.y)))
        broken("non-finite uv that is not the invalid marker");
    if (m.repairs.facesKept != int64_t(m.indices.size() / 3)) broken("facesKept miscounted");
  } catch (const pathlab::InputError&) {
  }
  return 0;
}
