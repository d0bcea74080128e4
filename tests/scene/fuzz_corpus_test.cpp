// The fuzzing seed corpus (fuzz/corpus/) and every crash reproducer the fuzzers found
// (fuzz/regressions/) run in the normal test suite, without libFuzzer: each input either parses
// or raises InputError with a location. A reproducer that crashes again fails here (and under
// `make test-asan` also for memory errors and UB), not only in `make fuzz`.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "scene/ply_reader.h"
#include "scene/scene_description.h"

namespace fs = std::filesystem;

namespace pathlab {
namespace {

std::vector<fs::path> inputs(const std::string& kind) {
  std::vector<fs::path> files;
  for (const char* dir : {"corpus", "regressions"}) {
    fs::path d = fs::path(PATHLAB_SOURCE_DIR) / "fuzz" / dir / kind;
    if (fs::is_directory(d))
      for (const auto& e : fs::directory_iterator(d))
        if (e.is_regular_file()) files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string bytesOf(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(FuzzCorpus, SceneInputsParseOrRaiseLocatedInputError) {
  std::vector<fs::path> files = inputs("pbrt");
  ASSERT_GE(files.size(), 5u) << "the seed corpus is missing";
  setWarningsQuiet(true);
  for (const fs::path& f : files) {
    SCOPED_TRACE(f.string());
    try {
      // As in the fuzz target: parsed as if from a directory that does not exist.
      parseSceneString(bytesOf(f), "/nonexistent-pathlab-fuzz/input.pbrt");
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("/nonexistent-pathlab-fuzz/", 0), 0u) << e.what();
    }
  }
  setWarningsQuiet(false);
}

TEST(FuzzCorpus, PlyInputsGiveValidMeshesOrInputError) {
  std::vector<fs::path> files = inputs("ply");
  ASSERT_GE(files.size(), 4u) << "the seed corpus is missing";
  setWarningsQuiet(true);
  int parsed = 0;
  for (const fs::path& f : files) {
    SCOPED_TRACE(f.string());
    try {
      PlyMesh m = parsePly(bytesOf(f), "input.ply");
      ++parsed;
      EXPECT_EQ(m.indices.size() % 3, 0u);
      for (int i : m.indices) ASSERT_TRUE(i >= 0 && size_t(i) < m.p.size()) << i;
      EXPECT_TRUE(m.n.empty() || m.n.size() == m.p.size());
      EXPECT_TRUE(m.uv.empty() || m.uv.size() == m.p.size());
      // Repaired (scene/mesh_repair.h): finite, with (0, 0, 0) and NaN uvs as invalid markers.
      for (const Point3f& q : m.p) EXPECT_TRUE(isFinite(q));
      for (const Normal3f& n : m.n) EXPECT_TRUE(isFinite(n));
      for (const Point2f& t : m.uv)
        EXPECT_TRUE(isInvalidUV(t) || (std::isfinite(t.x) && std::isfinite(t.y)));
      EXPECT_EQ(m.repairs.facesKept, int64_t(m.indices.size() / 3));
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("input.ply", 0), 0u) << e.what();
    }
  }
  setWarningsQuiet(false);
  EXPECT_GE(parsed, 4);  // the seeds themselves are valid meshes
}

}  // namespace
}  // namespace pathlab
