#include "tessellation_cache.h"

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "lampyris/core/text.h"

namespace lampyris::cad::detail {

namespace {

constexpr std::string_view kMagic = "LAMPYRIS-CAD-CACHE-1\n";

// Two FNV-1a streams with different offsets: 128 bits, plenty for a cache key.
std::string contentHash(std::string_view data) {
  uint64_t a = 0xcbf29ce484222325ull, b = 0x84222325cbf29ce4ull;
  for (unsigned char c : data) {
    a = (a ^ c) * 0x100000001b3ull;
    b = (b ^ c ^ 0x5a) * 0x100000001b3ull;
  }
  char buf[40];
  std::snprintf(buf, sizeof buf, "%016llx%016llx", static_cast<unsigned long long>(a),
                static_cast<unsigned long long>(b));
  return buf;
}

class Writer {
 public:
  template <typename T>
  void pod(const T& v) {
    out_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void str(const std::string& s) {
    pod(uint64_t(s.size()));
    out_ += s;
  }
  template <typename T>
  void vec(const std::vector<T>& v) {
    pod(uint64_t(v.size()));
    if (!v.empty()) out_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void optRgb(const std::optional<Rgb8>& c) {
    pod(uint8_t(c.has_value()));
    if (c) pod(*c);
  }
  void optStr(const std::optional<std::string>& s) {
    pod(uint8_t(s.has_value()));
    if (s) str(*s);
  }
  std::string& data() { return out_; }

 private:
  std::string out_;
};

class Reader {
 public:
  explicit Reader(std::string_view in) : in_(in) {}
  template <typename T>
  bool pod(T& v) {
    if (in_.size() - pos_ < sizeof v) return false;
    std::memcpy(&v, in_.data() + pos_, sizeof v);
    pos_ += sizeof v;
    return true;
  }
  bool str(std::string& s) {
    uint64_t n = 0;
    if (!pod(n) || in_.size() - pos_ < n) return false;
    s.assign(in_.substr(pos_, n));
    pos_ += n;
    return true;
  }
  template <typename T>
  bool vec(std::vector<T>& v) {
    uint64_t n = 0;
    if (!pod(n) || (in_.size() - pos_) / sizeof(T) < n) return false;
    v.resize(n);
    if (n) std::memcpy(v.data(), in_.data() + pos_, n * sizeof(T));
    pos_ += n * sizeof(T);
    return true;
  }
  bool optRgb(std::optional<Rgb8>& c) {
    uint8_t has = 0;
    if (!pod(has)) return false;
    if (has) {
      Rgb8 v{};
      if (!pod(v)) return false;
      c = v;
    }
    return true;
  }
  bool optStr(std::optional<std::string>& s) {
    uint8_t has = 0;
    if (!pod(has)) return false;
    if (has) {
      std::string v;
      if (!str(v)) return false;
      s = v;
    }
    return true;
  }
  [[nodiscard]] bool atEnd() const { return pos_ == in_.size(); }

 private:
  std::string_view in_;
  size_t pos_ = 0;
};

struct FaceRecord {  // Face without its strings, for the byte copy
  uint32_t firstTriangle, triangleCount;
};

void writePart(Writer& w, const Part& p) {
  w.str(p.name);
  w.str(p.path);
  w.optRgb(p.color);
  w.optStr(p.layer);
  w.vec(p.positions);
  w.vec(p.normals);
  w.vec(p.triangles);
  w.vec(p.weld);
  w.pod(uint8_t(p.isSolid));
  w.pod(p.checks);
  w.pod(uint64_t(p.faces.size()));
  for (const Face& f : p.faces) {
    w.str(f.name);
    w.optRgb(f.color);
    w.optStr(f.layer);
    w.pod(FaceRecord{f.firstTriangle, f.triangleCount});
  }
}

bool readPart(Reader& r, Part& p) {
  uint8_t solid = 0;
  uint64_t faces = 0;
  if (!(r.str(p.name) && r.str(p.path) && r.optRgb(p.color) && r.optStr(p.layer) && r.vec(p.positions) &&
        r.vec(p.normals) && r.vec(p.triangles) && r.vec(p.weld) && r.pod(solid) && r.pod(p.checks) && r.pod(faces)))
    return false;
  p.isSolid = solid != 0;
  if (faces > p.triangles.size()) return false;
  p.faces.resize(faces);
  for (Face& f : p.faces) {
    FaceRecord rec{};
    if (!(r.str(f.name) && r.optRgb(f.color) && r.optStr(f.layer) && r.pod(rec))) return false;
    f.firstTriangle = rec.firstTriangle;
    f.triangleCount = rec.triangleCount;
  }
  return true;
}

std::string externalPath(const std::string& stepPath, const std::string& name) {
  const std::filesystem::path p(name);
  return p.is_absolute() ? name : (std::filesystem::path(stepPath).parent_path() / p).string();
}

std::string externalHash(const std::string& stepPath, const std::string& name) {
  auto text = readWholeFile(externalPath(stepPath, name));
  return text ? contentHash(*text) : "missing";
}

}  // namespace

std::string defaultCacheDir() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return std::string(xdg) + "/lampyris";
  if (const char* home = std::getenv("HOME"); home && *home) return std::string(home) + "/.cache/lampyris";
  return "";
}

TessellationCache::TessellationCache(const ImportOptions& options)
    : dir_(options.cacheDir.empty() ? defaultCacheDir() : options.cacheDir) {
  std::ostringstream key;
  key.precision(17);
  key << "chordal=" << options.tessellation.chordalMm << ";angular=" << options.tessellation.angularDeg
      << ";scale=" << options.unitScale;
  settingsKey_ = key.str();
}

std::string TessellationCache::entryPath(std::string_view content) const {
  if (dir_.empty()) return "";
  return dir_ + "/" + contentHash(std::string(content) + "\n" + settingsKey_) + ".mesh";
}

std::optional<Model> TessellationCache::load(const std::string& path, std::string_view content) const {
  const std::string entry = entryPath(content);
  if (entry.empty()) return std::nullopt;
  std::error_code ec;
  if (!std::filesystem::exists(entry, ec)) return std::nullopt;
  auto bytes = readWholeFile(entry);
  if (!bytes || bytes->compare(0, kMagic.size(), kMagic) != 0) return std::nullopt;
  Reader r(std::string_view(*bytes).substr(kMagic.size()));
  std::string settings;
  if (!r.str(settings) || settings != settingsKey_) return std::nullopt;
  Model m;
  uint64_t externals = 0, warnings = 0, parts = 0;
  if (!r.pod(externals)) return std::nullopt;
  for (uint64_t i = 0; i < externals; ++i) {
    std::string name, hash;
    if (!r.str(name) || !r.str(hash) || externalHash(path, name) != hash) return std::nullopt;
    m.externalFiles.push_back(name);
  }
  if (!r.str(m.sourceUnit) || !r.pod(warnings)) return std::nullopt;
  m.warnings.resize(warnings);
  for (std::string& w : m.warnings)
    if (!r.str(w)) return std::nullopt;
  if (!r.pod(parts)) return std::nullopt;
  for (uint64_t i = 0; i < parts; ++i) {
    Part p;
    if (!readPart(r, p)) return std::nullopt;
    m.parts.push_back(std::move(p));
  }
  if (!r.atEnd()) return std::nullopt;
  m.fromCache = true;
  return m;
}

Status TessellationCache::store(const std::string& path, std::string_view content, const Model& model) const {
  const std::string entry = entryPath(content);
  if (entry.empty()) return {};
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) return Error{dir_, 0, 0, "cannot create the cache directory: " + ec.message()};
  Writer w;
  w.data() = std::string(kMagic);
  w.str(settingsKey_);
  w.pod(uint64_t(model.externalFiles.size()));
  for (const std::string& name : model.externalFiles) {
    w.str(name);
    w.str(externalHash(path, name));
  }
  w.str(model.sourceUnit);
  w.pod(uint64_t(model.warnings.size()));
  for (const std::string& s : model.warnings) w.str(s);
  w.pod(uint64_t(model.parts.size()));
  for (const Part& p : model.parts) writePart(w, p);
  return writeFileAtomically(entry, w.data());
}

}  // namespace lampyris::cad::detail
