#include "render/checkpoint.h"

#include <cstring>
#include <fstream>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/hash.h"

#ifndef PATHLAB_VERSION
#define PATHLAB_VERSION "unknown"
#endif

namespace pathlab {

namespace {

constexpr char Magic[] = "PATHLAB-CHECKPOINT\n";
constexpr uint32_t ByteOrderMarker = 0x01020304;

class Writer {
 public:
  template <typename T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes_.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  void putString(const std::string& s) {
    put(uint32_t(s.size()));
    bytes_ += s;
  }
  void putRaw(const std::string& s) { bytes_ += s; }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

class Reader {
 public:
  Reader(const std::string& bytes, const std::string& path) : bytes_(bytes), path_(path) {}
  template <typename T>
  T get() {
    T v;
    std::memcpy(&v, take(sizeof(T)), sizeof(T));
    return v;
  }
  std::string getString() { return getRaw(get<uint32_t>()); }
  std::string getRaw(uint64_t n) {
    const char* p = take(n);
    return std::string(p, size_t(n));
  }
  size_t offset() const { return pos_; }

 private:
  const char* take(uint64_t n) {
    if (n > bytes_.size() - pos_)
      throw InputError("checkpoint '" + path_ + "' is truncated or damaged");
    const char* p = bytes_.data() + pos_;
    pos_ += size_t(n);
    return p;
  }
  const std::string& bytes_;
  const std::string& path_;
  size_t pos_ = 0;
};

uint64_t hashBytes(const char* data, size_t n) {
  return murmurHash64A(reinterpret_cast<const unsigned char*>(data), n, 0x70a7b1ab);
}

}  // namespace

void writeCheckpoint(const std::string& path, const CheckpointIdentity& id, const Film& film,
                     const RenderStats& stats, const std::string& integratorState) {
  Writer w;
  w.putRaw(Magic);
  w.put(CheckpointVersion);
  w.put(ByteOrderMarker);
  w.put(id.sceneHash);
  w.put(id.seed);
  w.put(int32_t(id.spp));
  w.put(int32_t(id.resolution.x));
  w.put(int32_t(id.resolution.y));
  for (int v : {id.pixelBounds.pMin.x, id.pixelBounds.pMin.y, id.pixelBounds.pMax.x,
                id.pixelBounds.pMax.y})
    w.put(int32_t(v));
  w.putString(id.integrator);
  w.putString(id.sampler);
  w.putString(PATHLAB_VERSION);
  w.put(int32_t(stats.sppDone));
  w.put(stats.cameraSamples);
  w.put(stats.rays);
  w.put(stats.nanSamples);
  w.put(stats.negativeSamples);
  w.put(stats.renderSeconds);
  std::string state = film.state();
  w.put(uint64_t(state.size()));
  w.putRaw(state);
  w.put(uint64_t(integratorState.size()));
  w.putRaw(integratorState);
  w.put(hashBytes(w.bytes().data(), w.bytes().size()));
  writeFileAtomic(path, w.bytes());
}

RenderStats readCheckpoint(const std::string& path, const CheckpointIdentity& expected,
                           Film& film, std::string* integratorState) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot open checkpoint '" + path + "': " + std::strerror(errno));
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string bytes = ss.str();
  const std::string where = "checkpoint '" + path + "'";
  const size_t magicLen = sizeof(Magic) - 1;
  if (bytes.size() < magicLen || bytes.compare(0, magicLen, Magic) != 0)
    throw InputError(where + " is not a pathlab checkpoint");
  Reader r(bytes, path);
  r.getRaw(magicLen);
  uint32_t version = r.get<uint32_t>();
  uint32_t order = r.get<uint32_t>();
  if (order != ByteOrderMarker)
    throw InputError(where + " was written on a machine of the other byte order");
  if (version != CheckpointVersion)
    throw InputError(where + " has format version " + std::to_string(version) +
                     "; this pathlab reads version " + std::to_string(CheckpointVersion));
  // The trailing hash covers everything: check it before trusting any field.
  if (bytes.size() < magicLen + 16)
    throw InputError(where + " is truncated or damaged");
  uint64_t stored;
  std::memcpy(&stored, bytes.data() + bytes.size() - 8, 8);
  if (stored != hashBytes(bytes.data(), bytes.size() - 8))
    throw InputError(where + " is truncated or damaged (checksum mismatch)");

  CheckpointIdentity id;
  id.sceneHash = r.get<uint64_t>();
  id.seed = r.get<uint64_t>();
  id.spp = r.get<int32_t>();
  id.resolution.x = r.get<int32_t>();
  id.resolution.y = r.get<int32_t>();
  id.pixelBounds.pMin.x = r.get<int32_t>();
  id.pixelBounds.pMin.y = r.get<int32_t>();
  id.pixelBounds.pMax.x = r.get<int32_t>();
  id.pixelBounds.pMax.y = r.get<int32_t>();
  id.integrator = r.getString();
  id.sampler = r.getString();
  std::string program = r.getString();

  auto refuse = [&](const std::string& what) {
    throw InputError(where + " belongs to a different render: " + what +
                     "; delete it or render without --resume");
  };
  if (program != PATHLAB_VERSION)
    refuse("written by pathlab " + program + ", this is " + PATHLAB_VERSION);
  if (id.integrator != expected.integrator)
    refuse("integrator \"" + id.integrator + "\", not \"" + expected.integrator + "\"");
  if (id.sampler != expected.sampler)
    refuse("sampler \"" + id.sampler + "\", not \"" + expected.sampler + "\"");
  if (id.seed != expected.seed)
    refuse("seed " + std::to_string(id.seed) + ", not " + std::to_string(expected.seed));
  if (id.spp != expected.spp)
    refuse(std::to_string(id.spp) + " spp, not " + std::to_string(expected.spp));
  if (id.resolution.x != expected.resolution.x || id.resolution.y != expected.resolution.y ||
      id.pixelBounds.pMin.x != expected.pixelBounds.pMin.x ||
      id.pixelBounds.pMin.y != expected.pixelBounds.pMin.y ||
      id.pixelBounds.pMax.x != expected.pixelBounds.pMax.x ||
      id.pixelBounds.pMax.y != expected.pixelBounds.pMax.y)
    refuse("resolution " + std::to_string(id.resolution.x) + "x" +
           std::to_string(id.resolution.y) + " or crop window differ");
  if (id.sceneHash != expected.sceneHash)
    refuse("the scene files or the options that change the image differ");

  RenderStats stats;
  stats.sppDone = r.get<int32_t>();
  stats.cameraSamples = r.get<uint64_t>();
  stats.rays = r.get<uint64_t>();
  stats.nanSamples = r.get<uint64_t>();
  stats.negativeSamples = r.get<uint64_t>();
  stats.renderSeconds = r.get<double>();
  uint64_t stateSize = r.get<uint64_t>();
  std::string state = r.getRaw(stateSize);
  *integratorState = r.getRaw(r.get<uint64_t>());
  try {
    film.setState(state);
  } catch (const InputError& e) {
    throw InputError(where + ": " + e.what());
  }
  return stats;
}

}  // namespace pathlab
