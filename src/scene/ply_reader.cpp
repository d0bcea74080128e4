#include "scene/ply_reader.h"

#include <bit>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstring>
#include <sstream>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/error.h"
#include "scene/tokenizer.h"

namespace pathlab {

namespace {

enum class PlyType : uint8_t { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };
enum class PlyFormat { Ascii, BinaryLittleEndian, BinaryBigEndian };

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::Float32;  // the item type for lists
  bool isList = false;
  PlyType countType = PlyType::UInt8;
};

struct PlyElement {
  std::string name;
  uint64_t count = 0;
  std::vector<PlyProperty> props;
};

int sizeOf(PlyType t) {
  switch (t) {
    case PlyType::Int8: case PlyType::UInt8: return 1;
    case PlyType::Int16: case PlyType::UInt16: return 2;
    case PlyType::Int32: case PlyType::UInt32: case PlyType::Float32: return 4;
    case PlyType::Float64: return 8;
  }
  return 1;
}

bool isIntegerType(PlyType t) { return t != PlyType::Float32 && t != PlyType::Float64; }

bool parseType(const std::string& s, PlyType* t) {
  static const std::pair<const char*, PlyType> names[] = {
      {"char", PlyType::Int8},     {"int8", PlyType::Int8},       {"uchar", PlyType::UInt8},
      {"uint8", PlyType::UInt8},   {"short", PlyType::Int16},     {"int16", PlyType::Int16},
      {"ushort", PlyType::UInt16}, {"uint16", PlyType::UInt16},   {"int", PlyType::Int32},
      {"int32", PlyType::Int32},   {"uint", PlyType::UInt32},     {"uint32", PlyType::UInt32},
      {"float", PlyType::Float32}, {"float32", PlyType::Float32}, {"double", PlyType::Float64},
      {"float64", PlyType::Float64}};
  for (const auto& [n, type] : names)
    if (s == n) {
      *t = type;
      return true;
    }
  return false;
}

// Decodes the values of the file body, in either encoding, with bounds checks on every read.
class BodyReader {
 public:
  BodyReader(std::string_view data, size_t start, PlyFormat format, const std::string& name)
      : p_(data.data() + start), end_(data.data() + data.size()), format_(format), name_(name) {}

  size_t remaining() const { return size_t(end_ - p_); }
  void setContext(const std::string* element, uint64_t index) {
    element_ = element;
    index_ = index;
  }

  double read(PlyType t) {
    if (format_ == PlyFormat::Ascii) return readAscii(t);
    int size = sizeOf(t);
    if (remaining() < size_t(size)) truncated();
    unsigned char b[8];
    std::memcpy(b, p_, size);
    p_ += size;
    bool fileIsLittle = format_ == PlyFormat::BinaryLittleEndian;
    if (fileIsLittle != (std::endian::native == std::endian::little))
      for (int i = 0; i < size / 2; ++i) std::swap(b[i], b[size - 1 - i]);
    switch (t) {
      case PlyType::Int8: return double(int8_t(b[0]));
      case PlyType::UInt8: return double(b[0]);
      case PlyType::Int16: { int16_t v; std::memcpy(&v, b, 2); return v; }
      case PlyType::UInt16: { uint16_t v; std::memcpy(&v, b, 2); return v; }
      case PlyType::Int32: { int32_t v; std::memcpy(&v, b, 4); return v; }
      case PlyType::UInt32: { uint32_t v; std::memcpy(&v, b, 4); return v; }
      case PlyType::Float32: { float v; std::memcpy(&v, b, 4); return v; }
      case PlyType::Float64: { double v; std::memcpy(&v, b, 8); return v; }
    }
    return 0;
  }

  // A list length: a non-negative integer the rest of the file can hold.
  uint64_t readCount(PlyType countType, PlyType itemType) {
    double c = read(countType);
    if (!(c >= 0) || c != std::floor(c)) fail("invalid list length " + std::to_string(c));
    size_t minItemBytes = format_ == PlyFormat::Ascii ? 1 : size_t(sizeOf(itemType));
    if (c > double(remaining() / minItemBytes)) truncated();
    return uint64_t(c);
  }

  // Binary only: `count` values of type t (Int32 or UInt32), widened, without read()'s dispatch
  // per value: the triangle lists that make up most of a big mesh.
  void readInt32s(PlyType t, int count, int64_t* out) {
    size_t bytes = 4 * size_t(count);
    if (remaining() < bytes) truncated();
    bool swap =
        (format_ == PlyFormat::BinaryLittleEndian) != (std::endian::native == std::endian::little);
    for (int i = 0; i < count; ++i) {
      uint32_t u;
      std::memcpy(&u, p_ + 4 * i, 4);
      if (swap) u = __builtin_bswap32(u);
      out[i] = t == PlyType::Int32 ? int64_t(int32_t(u)) : int64_t(u);
    }
    p_ += bytes;
  }
  bool binary() const { return format_ != PlyFormat::Ascii; }

  [[noreturn]] void fail(const std::string& message) const {
    std::string where = element_ ? *element_ + " " + std::to_string(index_) + ": " : "";
    throw InputError(SourceLoc{name_}, where + message);
  }
  [[noreturn]] void truncated() const { fail("unexpected end of file (truncated?)"); }

 private:
  double readAscii(PlyType t) {
    while (p_ < end_ && (*p_ == ' ' || *p_ == '\t' || *p_ == '\n' || *p_ == '\r')) ++p_;
    if (p_ == end_) truncated();
    const char* s = p_;
    if (*s == '+') ++s;
    double v = 0;
    auto [ptr, ec] = std::from_chars(s, end_, v);
    if (ec != std::errc() || ptr == s ||
        (ptr < end_ && !(*ptr == ' ' || *ptr == '\t' || *ptr == '\n' || *ptr == '\r'))) {
      const char* e = p_;
      while (e < end_ && e - p_ < 20 && !std::isspace((unsigned char)*e)) ++e;
      fail("malformed number '" + std::string(p_, e) + "'");
    }
    if (isIntegerType(t) && v != std::floor(v))
      fail("expected an integer, got " + std::string(p_, ptr));
    p_ = ptr;
    return v;
  }

  const char* p_;
  const char* end_;
  PlyFormat format_;
  const std::string& name_;
  const std::string* element_ = nullptr;
  uint64_t index_ = 0;
};

struct PlyHeader {
  PlyFormat format = PlyFormat::Ascii;
  std::vector<PlyElement> elements;
  size_t bodyStart = 0;
};

PlyHeader parseHeader(std::string_view data, const std::string& name) {
  auto fail = [&](int line, const std::string& m) -> void {
    throw InputError(SourceLoc{name, line, 1}, m);
  };
  PlyHeader h;
  size_t pos = 0;
  int lineNo = 0;
  bool haveFormat = false;
  while (true) {
    ++lineNo;
    if (pos >= data.size()) fail(lineNo, "PLY header has no end_header line");
    size_t eol = data.find('\n', pos);
    if (eol == std::string_view::npos) eol = data.size();
    std::string line(data.substr(pos, eol - pos));
    pos = eol + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream in(line);
    std::string word;
    in >> word;
    if (lineNo == 1) {
      if (word != "ply" || (in >> word)) fail(1, "not a PLY file (first line is not \"ply\")");
      continue;
    }
    if (word.empty() || word == "comment" || word == "obj_info") continue;
    if (word == "end_header") break;
    if (word == "format") {
      std::string f, version;
      in >> f >> version;
      if (f == "ascii") h.format = PlyFormat::Ascii;
      else if (f == "binary_little_endian") h.format = PlyFormat::BinaryLittleEndian;
      else if (f == "binary_big_endian") h.format = PlyFormat::BinaryBigEndian;
      else fail(lineNo, "unknown PLY format \"" + f + "\"");
      haveFormat = true;
    } else if (word == "element") {
      PlyElement e;
      std::string count;
      in >> e.name >> count;
      auto [ptr, ec] = std::from_chars(count.data(), count.data() + count.size(), e.count);
      if (e.name.empty() || count.empty() || ec != std::errc() ||
          ptr != count.data() + count.size())
        fail(lineNo, "malformed element line \"" + line + "\"");
      h.elements.push_back(std::move(e));
    } else if (word == "property") {
      if (h.elements.empty()) fail(lineNo, "property before any element");
      PlyProperty prop;
      std::string t1;
      in >> t1;
      if (t1 == "list") {
        std::string ct, it;
        in >> ct >> it >> prop.name;
        prop.isList = true;
        if (!parseType(ct, &prop.countType) || !isIntegerType(prop.countType) ||
            !parseType(it, &prop.type))
          fail(lineNo, "bad list property \"" + line + "\"");
      } else if (!parseType(t1, &prop.type)) {
        fail(lineNo, "unknown property type \"" + t1 + "\"");
      } else {
        in >> prop.name;
      }
      if (prop.name.empty()) fail(lineNo, "property without a name");
      h.elements.back().props.push_back(std::move(prop));
    } else {
      fail(lineNo, "unexpected PLY header line \"" + line + "\"");
    }
  }
  if (!haveFormat) fail(lineNo, "PLY header has no format line");
  h.bodyStart = std::min(pos, data.size());
  return h;
}

std::string formatIndex(double idx) {
  if (std::isfinite(idx) && std::abs(idx) < 1e18 && idx == std::floor(idx))
    return std::to_string(int64_t(idx));
  std::ostringstream s;
  s << idx;
  return s.str();
}

int slotOf(const std::string& n) {  // 0-2 position, 3-5 normal, 6-7 uv, -1 other
  static const std::pair<const char*, int> slots[] = {
      {"x", 0},         {"y", 1},         {"z", 2},         {"nx", 3},
      {"ny", 4},        {"nz", 5},        {"u", 6},         {"v", 7},
      {"s", 6},         {"t", 7},         {"texture_u", 6}, {"texture_v", 7},
      {"texture_s", 6}, {"texture_t", 7}};
  for (const auto& [name, slot] : slots)
    if (n == name) return slot;
  return -1;
}

}  // namespace

PlyMesh parsePly(std::string_view data, const std::string& name) {
  PlyHeader h = parseHeader(data, name);
  BodyReader in(data, h.bodyStart, h.format, name);

  // Refuse counts the file cannot hold before allocating for them: every element takes at least
  // its fixed-size properties (binary) or one byte per property (ASCII).
  uint64_t vertexCount = 0;
  bool haveVertexElement = false;
  for (const PlyElement& e : h.elements) {
    if (e.name == "vertex") {
      // Face indices are checked against this count, so it must be the number of positions read:
      // one vertex element, with x, y and z (found by fuzzing: a vertex element without
      // properties let faces index vertices that were never stored).
      if (haveVertexElement) throw InputError(SourceLoc{name}, "more than one vertex element");
      bool has[3] = {};
      for (const PlyProperty& p : e.props)
        if (!p.isList && slotOf(p.name) >= 0 && slotOf(p.name) < 3) has[slotOf(p.name)] = true;
      if (!has[0] || !has[1] || !has[2])
        throw InputError(SourceLoc{name}, "vertex element lacks x, y or z");
      haveVertexElement = true;
      vertexCount = e.count;
    }
    uint64_t minBytes = 0;
    for (const PlyProperty& p : e.props)
      minBytes += h.format == PlyFormat::Ascii ? 1 : sizeOf(p.isList ? p.countType : p.type);
    if (minBytes > 0 && e.count > in.remaining() / minBytes)
      throw InputError(SourceLoc{name}, "the file is too small for its " +
                                            std::to_string(e.count) + " " + e.name +
                                            " elements (truncated?)");
  }
  if (vertexCount > uint64_t(INT32_MAX))
    throw InputError(SourceLoc{name}, "too many vertices for 32-bit indices");

  PlyMesh mesh;
  bool warnedPolygon = false;
  int64_t shortFaces = 0;  // fewer than 3 vertices: skipped, counted as degenerate
  std::vector<int> face;
  for (const PlyElement& e : h.elements) {
    if (e.props.empty()) continue;  // nothing stored, nothing to read
    const bool isVertex = e.name == "vertex", isFace = e.name == "face";
    std::vector<int> slots(e.props.size(), -1);
    int faceList = -1;
    bool have[8] = {};
    for (size_t i = 0; i < e.props.size(); ++i) {
      const PlyProperty& p = e.props[i];
      if (isVertex && !p.isList) {
        slots[i] = slotOf(p.name);
        if (slots[i] >= 0) have[slots[i]] = true;
      }
      if (isFace && p.isList && (p.name == "vertex_indices" || p.name == "vertex_index"))
        faceList = int(i);
    }
    bool hasNormals = have[3] && have[4] && have[5], hasUV = have[6] && have[7];
    if (isVertex) {  // x, y and z were checked above
      mesh.p.resize(e.count);
      if (hasNormals) mesh.n.resize(e.count);
      if (hasUV) mesh.uv.resize(e.count);
    }
    if (isFace) mesh.indices.reserve(mesh.indices.size() + 3 * e.count);

    for (uint64_t k = 0; k < e.count; ++k) {
      in.setContext(&e.name, k);
      float v[8] = {};
      for (size_t i = 0; i < e.props.size(); ++i) {
        const PlyProperty& p = e.props[i];
        if (!p.isList) {
          double x = in.read(p.type);
          // Casting a double beyond float range is undefined; such values are rejected below.
          if (slots[i] >= 0) v[slots[i]] = std::abs(x) <= FLT_MAX ? float(x) : Infinity;
          continue;
        }
        uint64_t n = in.readCount(p.countType, p.type);
        if (int(i) != faceList) {
          for (uint64_t j = 0; j < n; ++j) in.read(p.type);
          continue;
        }
        // Out-of-range indices become -1, and repairMesh drops the triangles using them.
        if (n == 3 && in.binary() && (p.type == PlyType::Int32 || p.type == PlyType::UInt32)) {
          int64_t t[3];
          in.readInt32s(p.type, 3, t);
          for (int64_t idx : t)
            mesh.indices.push_back(idx >= 0 && idx < int64_t(vertexCount) ? int(idx) : -1);
          continue;
        }
        face.clear();
        for (uint64_t j = 0; j < n; ++j) {
          double idx = in.read(p.type);
          if (idx != std::floor(idx))  // NaN too
            in.fail("vertex index " + formatIndex(idx) + " is not an integer");
          face.push_back(idx >= 0 && idx < double(vertexCount) ? int(idx) : -1);
        }
        if (face.size() < 3) {
          ++shortFaces;
          continue;
        }
        if (face.size() > 4 && !warnedPolygon) {
          warning(SourceLoc{name}, "face " + std::to_string(k) + " has " +
                                       std::to_string(face.size()) +
                                       " vertices; polygons are fan-triangulated");
          warnedPolygon = true;
        }
        // Fan around the first vertex: for a quad (0,1,2),(0,2,3), as pbrt-v4's PLY reader.
        for (size_t j = 1; j + 1 < face.size(); ++j) {
          mesh.indices.push_back(face[0]);
          mesh.indices.push_back(face[j]);
          mesh.indices.push_back(face[j + 1]);
        }
      }
      if (isVertex) {  // non-finite values are repairMesh's business
        mesh.p[k] = {v[0], v[1], v[2]};
        if (hasNormals) mesh.n[k] = {v[3], v[4], v[5]};
        if (hasUV) mesh.uv[k] = {v[6], v[7]};
      }
    }
    in.setContext(nullptr, 0);
  }
  mesh.repairs = repairMesh(mesh.p, mesh.n, mesh.uv, mesh.indices, 3);
  mesh.repairs.degenerateFaces += shortFaces;
  return mesh;
}

namespace {

// A read-only private mapping of a whole file: no copy into a buffer that would first have to be
// zeroed (for big meshes, page faults and copies cost more than decoding).
class MappedFile {
 public:
  explicit MappedFile(const std::string& path) {
    int fd = ::open(path.c_str(), O_RDONLY);
    if (fd < 0) return;
    struct stat st;
    if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0) {
      void* p = ::mmap(nullptr, size_t(st.st_size), PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
      if (p != MAP_FAILED) {
        data_ = static_cast<const char*>(p);
        size_ = size_t(st.st_size);
      }
    }
    ::close(fd);
  }
  ~MappedFile() {
    if (data_) ::munmap(const_cast<char*>(data_), size_);
  }
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  bool ok() const { return data_ != nullptr; }
  std::string_view view() const { return {data_, size_}; }

 private:
  const char* data_ = nullptr;
  size_t size_ = 0;
};

}  // namespace

PlyMesh readPly(const std::string& path) {
  MappedFile mapped(path);
  if (mapped.ok()) return parsePly(mapped.view(), path);
  // Empty, missing or unmappable: the buffered reader gives the right error (or reads it anyway).
  std::string bytes = readWholeFile(path, "PLY file");
  return parsePly(bytes, path);
}

}  // namespace pathlab
