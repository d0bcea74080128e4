#include "scene/ply_reader.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>

#include "core/error.h"

namespace pathlab {
namespace {

enum class Encoding { Ascii, LittleEndian, BigEndian };

const char* formatName(Encoding e) {
  return e == Encoding::Ascii ? "ascii" : e == Encoding::LittleEndian ? "binary_little_endian"
                                                                       : "binary_big_endian";
}

// Writes PLY bodies value by value in any of the three encodings.
class PlyWriter {
 public:
  explicit PlyWriter(Encoding e) : enc_(e) {}
  template <typename T>
  PlyWriter& put(T v) {
    if (enc_ == Encoding::Ascii) {
      std::ostringstream s;
      s << +v << ' ';
      body_ += s.str();
    } else {
      char b[sizeof(T)];
      std::memcpy(b, &v, sizeof(T));
      if (enc_ == Encoding::BigEndian) std::reverse(b, b + sizeof(T));  // the host is little-endian
      body_.append(b, sizeof(T));
    }
    return *this;
  }
  PlyWriter& endl() {
    if (enc_ == Encoding::Ascii) body_ += '\n';
    return *this;
  }
  std::string file(const std::string& headerBody) const {
    return std::string("ply\nformat ") + formatName(enc_) + " 1.0\ncomment test\n" + headerBody +
           "end_header\n" + body_;
  }

 private:
  Encoding enc_;
  std::string body_;
};

std::string errorOf(const std::string& bytes) {
  try {
    parsePly(bytes, "m.ply");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A unit square as a quad plus a triangle, with shuffled and extra properties of mixed types.
std::string squareFile(Encoding e) {
  const std::string header =
      "element vertex 4\n"
      "property float y\nproperty float x\nproperty double z\n"
      "property list uchar int junk\n"
      "property float nx\nproperty float ny\nproperty float nz\n"
      "property uchar confidence\nproperty float s\nproperty float t\n"
      "element face 2\n"
      "property int flags\nproperty list uchar uint vertex_indices\n"
      "element edge 1\nproperty int a\nproperty int b\n";
  PlyWriter w(e);
  float xy[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (int i = 0; i < 4; ++i) {
    w.put(xy[i][1]).put(xy[i][0]).put(double(i));
    w.put(uint8_t(2)).put(int32_t(7)).put(int32_t(8));
    w.put(0.f).put(0.f).put(1.f).put(uint8_t(255)).put(xy[i][0]).put(xy[i][1]).endl();
  }
  w.put(int32_t(0)).put(uint8_t(4)).put(uint32_t(0)).put(uint32_t(1)).put(uint32_t(2)).put(uint32_t(3)).endl();
  w.put(int32_t(0)).put(uint8_t(3)).put(uint32_t(0)).put(uint32_t(2)).put(uint32_t(3)).endl();
  w.put(int32_t(0)).put(int32_t(1)).endl();
  return w.file(header);
}

class PlyEncodings : public testing::TestWithParam<Encoding> {};

TEST_P(PlyEncodings, ReadsPositionsNormalsUVsAndSplitsQuads) {
  PlyMesh m = parsePly(squareFile(GetParam()), "m.ply");
  ASSERT_EQ(m.p.size(), 4u);
  EXPECT_EQ(m.p[2], Point3f(1, 1, 2));
  EXPECT_EQ(m.p[3], Point3f(0, 1, 3));
  ASSERT_EQ(m.n.size(), 4u);
  EXPECT_EQ(m.n[1], Normal3f(0, 0, 1));
  ASSERT_EQ(m.uv.size(), 4u);
  EXPECT_EQ(m.uv[1], Point2f(1, 0));
  EXPECT_EQ(m.indices, (std::vector<int>{0, 1, 2, 0, 2, 3, 0, 2, 3}));
}

TEST_P(PlyEncodings, TruncatedBodyIsAnError) {
  std::string f = squareFile(GetParam());
  // At least 3 bytes, so that ASCII loses more than its trailing " \n".
  for (size_t cut : {3, 9, 20, 40}) {
    std::string msg = errorOf(f.substr(0, f.size() - cut));
    EXPECT_EQ(msg.rfind("m.ply: ", 0), 0u) << msg;
    EXPECT_TRUE(msg.find("end of file") != std::string::npos ||
                msg.find("too small") != std::string::npos)
        << msg;
  }
}

// Out-of-range indices used to refuse the file; now the triangles using them are dropped
// (scene/mesh_repair.h), per triangle: of a quad split in two, only the half with the bad index.
TEST_P(PlyEncodings, OutOfRangeIndicesDropTheTrianglesUsingThem) {
  PlyWriter w(GetParam());
  for (int i = 0; i < 4; ++i) w.put(float(i & 1)).put(float(i >> 1)).put(0.f).endl();
  w.put(uint8_t(3)).put(int32_t(0)).put(int32_t(1)).put(int32_t(2)).endl();
  w.put(uint8_t(3)).put(int32_t(0)).put(int32_t(4)).put(int32_t(2)).endl();
  w.put(uint8_t(3)).put(int32_t(0)).put(int32_t(-1)).put(int32_t(2)).endl();
  w.put(uint8_t(4)).put(int32_t(0)).put(int32_t(1)).put(int32_t(3)).put(int32_t(7)).endl();
  std::string f = w.file("element vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                         "element face 4\nproperty list uchar int vertex_index\n");
  PlyMesh m = parsePly(f, "m.ply");
  EXPECT_EQ(m.indices, (std::vector<int>{0, 1, 2, 0, 1, 3}));
  EXPECT_EQ(m.repairs.facesOutOfRange, 3);
  EXPECT_EQ(m.repairs.facesKept, 2);
}

// Real exported meshes carry NaN normals and uvs (issue 14): the file is read, the attributes
// are marked invalid, faces with non-finite positions or no area are dropped, and the counts
// are returned for the one warning the scene builder prints.
TEST_P(PlyEncodings, NonFiniteAttributesAndDegenerateFacesAreRepaired) {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = Infinity;
  PlyWriter w(GetParam());
  // x y z nx ny nz u v; vertex 4 collinear with 0 and 1, vertex 5 has a NaN position.
  const float v[6][8] = {{0, 0, 0, 0, 0, 1, 0, 0},     {1, 0, 0, nan, nan, nan, 1, 0},
                         {1, 1, 0, 0, 0, 0, 1, 1},     {0, 1, 0, 0, 0, 1, nan, 1},
                         {2, 0, 0, 0, inf, 1, 0, -inf}, {nan, 0, 0, 0, 0, 1, 0, 0}};
  for (const auto& r : v) {
    for (float x : r) w.put(x);
    w.endl();
  }
  auto face = [&](std::initializer_list<int32_t> idx) {
    w.put(uint8_t(idx.size()));
    for (int32_t i : idx) w.put(i);
    w.endl();
  };
  face({0, 1, 2});     // kept
  face({0, 2, 3});     // kept
  face({0, 1, 4});     // collinear: degenerate
  face({1, 1, 2});     // repeated vertex: degenerate
  face({0, 5, 2});     // non-finite position
  face({0, 2, 5, 3});  // quad: (0 2 5) dropped, (0 5 3) dropped
  face({0, 1});        // fewer than 3 vertices: degenerate
  face({});
  std::string f = w.file(
      "element vertex 6\nproperty float x\nproperty float y\nproperty float z\n"
      "property float nx\nproperty float ny\nproperty float nz\nproperty float u\nproperty float v\n"
      "element face 8\nproperty list uchar int vertex_indices\n");
  setWarningsQuiet(true);
  int before = warningCount();
  PlyMesh m = parsePly(f, "m.ply");
  EXPECT_EQ(warningCount(), before) << "the reader itself warns of nothing here";
  setWarningsQuiet(false);
  EXPECT_EQ(m.indices, (std::vector<int>{0, 1, 2, 0, 2, 3}));
  const MeshRepairCounts& c = m.repairs;
  EXPECT_EQ(c.nonFiniteNormals, 2);  // vertices 1 and 4
  EXPECT_EQ(c.zeroNormals, 1);       // vertex 2
  EXPECT_EQ(c.nonFiniteUVs, 2);      // vertices 3 and 4
  EXPECT_EQ(c.nonFinitePositions, 1);
  EXPECT_EQ(c.facesWithNonFinitePositions, 3);
  EXPECT_EQ(c.degenerateFaces, 4);
  EXPECT_EQ(c.facesOutOfRange, 0);
  EXPECT_EQ(c.facesKept, 2);
  EXPECT_TRUE(isInvalidNormal(m.n[1]) && isInvalidNormal(m.n[2]) && isInvalidNormal(m.n[4]));
  EXPECT_EQ(m.n[0], Normal3f(0, 0, 1));
  EXPECT_TRUE(isInvalidUV(m.uv[3]) && isInvalidUV(m.uv[4]) && !isInvalidUV(m.uv[2]));
  EXPECT_EQ(m.p[5], m.p[0]);
  EXPECT_EQ(meshRepairMessage(c),
            "2 vertices with non-finite normals and 1 with a zero-length normal (they use their "
            "faces' geometric normal), 2 vertices with non-finite uvs (faces using them take the "
            "default uv parameterization), 1 vertex with a non-finite position (3 faces using it "
            "dropped), 4 degenerate faces dropped");
}

TEST_P(PlyEncodings, AFileWhoseFacesAreAllDroppedStillParses) {
  PlyWriter w(GetParam());
  for (int i = 0; i < 3; ++i) w.put(float(i)).put(0.f).put(0.f).endl();
  w.put(uint8_t(3)).put(int32_t(0)).put(int32_t(1)).put(int32_t(2)).endl();
  std::string f = w.file("element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                         "element face 1\nproperty list uchar int vertex_indices\n");
  PlyMesh m = parsePly(f, "m.ply");
  EXPECT_TRUE(m.indices.empty());
  EXPECT_TRUE(m.repairs.nothingLeft());
  EXPECT_EQ(meshRepairMessage(m.repairs),
            "1 degenerate face dropped; no faces are left: the shape is skipped");
}

TEST_P(PlyEncodings, PolygonsAreFanTriangulatedWithAWarning) {
  PlyWriter w(GetParam());
  for (int i = 0; i < 5; ++i) w.put(int16_t(i)).put(int16_t(i * i)).put(int16_t(0)).endl();
  w.put(int32_t(5));
  for (int i = 0; i < 5; ++i) w.put(int32_t(i));
  w.endl();
  std::string f = w.file("element vertex 5\nproperty short x\nproperty short y\nproperty short z\n"
                         "element face 1\nproperty list int int vertex_indices\n");
  setWarningsQuiet(true);
  int before = warningCount();
  PlyMesh m = parsePly(f, "m.ply");
  EXPECT_EQ(warningCount() - before, 1);
  setWarningsQuiet(false);
  EXPECT_EQ(m.p[3], Point3f(3, 9, 0));
  EXPECT_EQ(m.indices, (std::vector<int>{0, 1, 2, 0, 2, 3, 0, 3, 4}));
  EXPECT_TRUE(m.n.empty());
  EXPECT_TRUE(m.uv.empty());
}

TEST_P(PlyEncodings, ElementCountsTheFileCannotHoldAreRejected) {
  PlyWriter w(GetParam());
  w.put(0.f).put(0.f).put(0.f).endl();
  std::string f = w.file("element vertex 4000000000000\nproperty float x\nproperty float y\n"
                         "property float z\n");
  EXPECT_NE(errorOf(f).find("too small for its 4000000000000 vertex elements"), std::string::npos)
      << errorOf(f);
  // A list claiming 4 billion entries in a tiny file.
  PlyWriter l(GetParam());
  for (int i = 0; i < 3; ++i) l.put(0.f).put(0.f).put(0.f).endl();
  l.put(uint32_t(4000000000u)).put(int32_t(0)).endl();
  std::string g = l.file("element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                         "element face 1\nproperty list uint int vertex_indices\n");
  EXPECT_NE(errorOf(g).find("face 0: unexpected end of file"), std::string::npos) << errorOf(g);
}

INSTANTIATE_TEST_SUITE_P(All, PlyEncodings,
                         testing::Values(Encoding::Ascii, Encoding::LittleEndian,
                                         Encoding::BigEndian));

TEST(PlyReader, MalformedHeaders) {
  EXPECT_NE(errorOf("plx\n").find("not a PLY file"), std::string::npos);
  EXPECT_NE(errorOf("ply\nformat ascii 1.0\nelement vertex 1\n").find("no end_header"),
            std::string::npos);
  EXPECT_NE(errorOf("ply\nformat utf16 1.0\nend_header\n").find("unknown PLY format"),
            std::string::npos);
  EXPECT_NE(errorOf("ply\nformat ascii 1.0\nproperty float x\nend_header\n").find("before any element"),
            std::string::npos);
  EXPECT_NE(errorOf("ply\nformat ascii 1.0\nelement vertex 1\nproperty half x\nend_header\n")
                .find("unknown property type"),
            std::string::npos);
  EXPECT_NE(errorOf("ply\nformat ascii 1.0\nelement vertex -3\nend_header\n").find("malformed element"),
            std::string::npos);
  EXPECT_NE(errorOf("ply\nelement vertex 1\nend_header\n").find("no format"), std::string::npos);
  EXPECT_NE(errorOf("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n1\n")
                .find("lacks x, y or z"),
            std::string::npos);
  EXPECT_NE(errorOf("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                    "property float z\nend_header\n1 2 3x\n")
                .find("malformed number"),
            std::string::npos);
  // A non-finite position is data to repair, not a broken file (issue 14); an index that is no
  // integer is.
  EXPECT_EQ(errorOf("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                    "property float z\nend_header\n1 nan 3\n"),
            "");
  EXPECT_EQ(errorOf("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                    "property float z\nelement face 1\nproperty list uchar float vertex_indices\n"
                    "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1.5 2\n"),
            "m.ply: face 0: vertex index 1.5 is not an integer");
}

TEST(PlyReader, CrLfHeaderAndTextureNames) {
  std::string f =
      "ply\r\nformat ascii 1.0\r\nelement vertex 3\r\nproperty int x\r\nproperty int y\r\n"
      "property int z\r\nproperty float texture_u\r\nproperty float texture_v\r\n"
      "element face 1\r\nproperty list uchar int vertex_indices\r\nend_header\r\n"
      "0 0 0 0 0\r\n1 0 0 1 0\r\n0 1 0 0 1\r\n3 0 1 2\r\n";
  PlyMesh m = parsePly(f, "m.ply");
  EXPECT_EQ(m.p[1], Point3f(1, 0, 0));
  EXPECT_EQ(m.uv[2], Point2f(0, 1));
  EXPECT_EQ(m.indices.size(), 3u);
}

class TempDir {
 public:
  TempDir() {
    path_ = std::filesystem::temp_directory_path() /
            ("pathlab_ply_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::string file(const std::string& name, const std::string& contents) const {
    std::string p = (path_ / name).string();
    std::ofstream(p, std::ios::binary) << contents;
    return p;
  }

 private:
  std::filesystem::path path_;
};

TEST(PlyReader, ReadsFilesAndReportsMissingOnes) {
  TempDir dir;
  std::string path = dir.file("square.ply", squareFile(Encoding::LittleEndian));
  EXPECT_EQ(readPly(path).indices.size(), 9u);
  try {
    readPly(path + ".missing");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("square.ply.missing"), std::string::npos);
  }
}

TEST(PlyReader, AMillionBinaryTrianglesInWellUnderASecond) {
  const int nv = 500000, nf = 1000000;
  std::string body;
  body.reserve(size_t(nv) * 12 + size_t(nf) * 13);
  std::mt19937 rng(7);
  auto putRaw = [&](const void* p, size_t n) { body.append(static_cast<const char*>(p), n); };
  for (int i = 0; i < nv; ++i) {
    float v[3] = {float(i % 1000), float(i / 1000), float(rng() % 100)};
    putRaw(v, 12);
  }
  for (int i = 0; i < nf; ++i) {
    uint8_t three = 3;
    int32_t idx[3] = {int32_t(rng() % nv), int32_t(rng() % nv), int32_t(rng() % nv)};
    putRaw(&three, 1);
    putRaw(idx, 12);
  }
  std::string file = "ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string(nv) +
                     "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
                     std::to_string(nf) + "\nproperty list uchar int vertex_indices\nend_header\n" +
                     body;
  TempDir dir;
  std::string path = dir.file("big.ply", file);
  auto t0 = std::chrono::steady_clock::now();
  PlyMesh m = readPly(path);
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(m.p.size(), size_t(nv));
  // Random indices repeat a vertex in a few triangles (and may make one collinear): dropped.
  EXPECT_EQ(m.repairs.facesDropped(), m.repairs.degenerateFaces);
  EXPECT_LT(m.repairs.degenerateFaces, 100);
  EXPECT_EQ(m.indices.size(), size_t(3 * (nf - m.repairs.degenerateFaces)));
  EXPECT_LT(seconds, 1.0) << "reading 1M triangles took " << seconds << " s";
  std::printf("[   INFO   ] readPly: %d triangles, %d vertices in %.3f s\n", nf, nv, seconds);
}

TEST(PlyReader, RandomMutationsParseOrThrowInputError) {
  std::mt19937 rng(1234);
  setWarningsQuiet(true);
  for (Encoding e : {Encoding::Ascii, Encoding::LittleEndian, Encoding::BigEndian}) {
    const std::string base = squareFile(e);
    for (int iter = 0; iter < 3000; ++iter) {
      std::string f = base;
      int edits = 1 + int(rng() % 4);
      for (int k = 0; k < edits; ++k) {
        size_t at = rng() % f.size();
        switch (rng() % 4) {
          case 0: f[at] = char(rng()); break;
          case 1: f.erase(at, 1 + rng() % 8); break;
          case 2: f.insert(at, 1, char(rng())); break;
          case 3: f.resize(at); break;
        }
        if (f.empty()) f = "p";
      }
      try {
        PlyMesh m = parsePly(f, "fuzz.ply");
        for (int idx : m.indices) ASSERT_TRUE(idx >= 0 && size_t(idx) < m.p.size());
      } catch (const InputError&) {
      }
    }
  }
  setWarningsQuiet(false);
}

}  // namespace
}  // namespace pathlab
