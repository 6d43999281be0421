#include "lampyris/run/checkpoint.h"

#include <cstdint>
#include <cstring>

#include "lampyris/core/text.h"
#include "lampyris/run/mpi_world.h"

namespace lampyris::app {

namespace {
// 3: with the pass totals; 4 (and image 2): a checksum closes the file; 5: the passes' batches
// (4 is still read: its passes have none, so the noise stays the passes' spread); image 3: the
// camera samples per pixel; image 4: the passes' batches (3 is still read, as passes without
// batches); numbers 1: a stage's path classes (writeNumbersCheckpoint).
constexpr char kMagic[8] = {'L', 'M', 'P', 'Y', 'C', 'K', 'P', '5'};
constexpr char kMagic4[8] = {'L', 'M', 'P', 'Y', 'C', 'K', 'P', '4'};
constexpr char kImageMagic[8] = {'L', 'M', 'P', 'Y', 'I', 'M', 'G', '4'};
constexpr char kImageMagic3[8] = {'L', 'M', 'P', 'Y', 'I', 'M', 'G', '3'};
constexpr char kNumbersMagic[8] = {'L', 'M', 'P', 'Y', 'N', 'U', 'M', '1'};

template <typename T>
void put(std::string& out, const T& v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}
template <typename T>
void putVector(std::string& out, const std::vector<T>& v) {
  put(out, uint64_t(v.size()));
  out.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}

// The last 8 bytes are the fingerprint of all before them: a damaged file (a flipped byte on a
// disk, a partial copy) is refused instead of resuming from wrong tallies.
void appendChecksum(std::string& out) {
  const uint64_t sum = fingerprint(out);
  out.append(reinterpret_cast<const char*>(&sum), sizeof sum);
}
bool checksumHolds(const std::string& bytes) {
  if (bytes.size() < 8) return false;
  uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + bytes.size() - 8, 8);
  return stored == fingerprint(std::string_view(bytes).substr(0, bytes.size() - 8));
}
Error damaged(const std::string& path) {
  return Error{path, 0, 0,
               "checkpoint damaged: its checksum does not match its contents, expected an intact file (remove it to "
               "start over)"};
}

class Reader {
 public:
  Reader(const std::string& data, const std::string& path) : d_(data), path_(path) {}
  template <typename T>
  bool get(T& v) {
    if (pos_ + sizeof v > d_.size()) return false;
    std::memcpy(&v, d_.data() + pos_, sizeof v);
    pos_ += sizeof v;
    return true;
  }
  // A vector of `expected` values (any number when SIZE_MAX; or, with `orEmpty`, none).
  template <typename T>
  bool getVector(std::vector<T>& v, size_t expected, bool orEmpty = false) {
    uint64_t n = 0;
    if (!get(n) || (expected != SIZE_MAX && n != expected && !(orEmpty && n == 0)) || n > d_.size() / sizeof(T) ||
        pos_ + n * sizeof(T) > d_.size())
      return false;
    v.resize(n);
    if (n > 0) std::memcpy(v.data(), d_.data() + pos_, n * sizeof(T));
    pos_ += n * sizeof(T);
    return true;
  }
  // What is wrong at the current byte.
  [[nodiscard]] Error error(const std::string& what) const {
    return Error{path_, 0, 0, "byte " + std::to_string(pos_) + ": " + what};
  }
  // Past the 8-byte signature, or false when the bytes do not start with it.
  bool skipSignature(const char (&magic)[8]) {
    if (d_.size() < sizeof magic || std::memcmp(d_.data(), magic, sizeof magic) != 0) return false;
    pos_ = sizeof magic;
    return true;
  }

 private:
  const std::string& d_;
  const std::string& path_;
  size_t pos_ = 0;
};
// An image-style key (scene, seed, photons per pass, size, name) after a signature.
void putImageKey(std::string& out, const ImageCheckpointKey& key) {
  put(out, key.sceneHash);
  put(out, key.seed);
  put(out, int64_t(key.photonsPerPass));
  put(out, uint64_t(key.pixels));
  put(out, fingerprint(key.image));
}

// Reads an image-style key and refuses another one; `what` names the checkpoint ("image").
Status checkImageKey(Reader& r, const std::string& path, const ImageCheckpointKey& key, const std::string& what,
                     const std::string& settings);

}  // namespace

uint64_t fingerprint(std::string_view text) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

Status writeCheckpoint(const std::string& path, const CheckpointKey& key, const FarFieldAccumulator::State& far,
                       const EnergyBalance& e) {
  std::string out(kMagic, sizeof kMagic);
  put(out, key.sceneHash);
  put(out, key.seed);
  put(out, int64_t(key.photonsPerPass));
  put(out, uint64_t(key.bins));
  put(out, int64_t(far.passes));
  for (double v : {e.emitted, e.escaped, e.escapedInGrid, e.absorbed, e.bounceLimit, e.leaked}) put(out, v);
  put(out, int64_t(e.segments));
  for (const auto* v : {&far.sumX, &far.sumY, &far.sumZ, &far.sumYY}) putVector(out, *v);
  for (double v : far.totals.sum) put(out, v);
  for (const auto& row : far.totals.products)
    for (double v : row) put(out, v);
  putVector(out, far.sumQ);
  for (const auto& row : far.totalsQ)
    for (double v : row) put(out, v);
  for (long v : {far.photons, far.batches, far.batchedPasses}) put(out, int64_t(v));
  appendChecksum(out);
  return writeFileAtomically(path, out);
}

Result<Checkpoint> readCheckpoint(const std::string& path, const CheckpointKey& key) {
  auto data = readWholeFile(path);
  if (!data) return Error{path, 0, 0, "--resume: no checkpoint to resume from (" + data.error().message + ")"};
  return parseCheckpoint(*data, path, key);
}

Result<Checkpoint> parseCheckpoint(const std::string& bytes, const std::string& path, const CheckpointKey& key) {
  Reader r(bytes, path);
  const bool version4 = r.skipSignature(kMagic4);
  if (!version4 && !r.skipSignature(kMagic))
    return Error{path, 0, 0, "byte 0: found no Lampyris checkpoint signature of this version, expected LMPYCKP5"};
  if (!checksumHolds(bytes)) return damaged(path);
  CheckpointKey k;
  int64_t ppp = 0, passes = 0;
  uint64_t bins = 0;
  if (!r.get(k.sceneHash) || !r.get(k.seed) || !r.get(ppp) || !r.get(bins) || !r.get(passes))
    return r.error("checkpoint truncated in its header");
  if (k.sceneHash != key.sceneHash)
    return Error{path, 0, 0, "checkpoint is of another version of the scene file, expected the same scene to resume"};
  if (k.seed != key.seed || ppp != key.photonsPerPass || bins != key.bins)
    return Error{path, 0, 0,
                 "checkpoint has other settings (seed, photons per pass or grid), expected the same to resume"};
  Checkpoint cp;
  cp.far.passes = passes;
  EnergyBalance& e = cp.energy;
  int64_t segments = 0;
  for (double* v : {&e.emitted, &e.escaped, &e.escapedInGrid, &e.absorbed, &e.bounceLimit, &e.leaked})
    if (!r.get(*v)) return r.error("checkpoint truncated");
  if (!r.get(segments)) return r.error("checkpoint truncated");
  e.segments = long(segments);
  for (auto* v : {&cp.far.sumX, &cp.far.sumY, &cp.far.sumZ, &cp.far.sumYY})
    if (!r.getVector(*v, bins)) return r.error("checkpoint truncated or of another grid");
  for (double& v : cp.far.totals.sum)
    if (!r.get(v)) return r.error("checkpoint truncated in its pass totals");
  for (auto& row : cp.far.totals.products)
    for (double& v : row)
      if (!r.get(v)) return r.error("checkpoint truncated in its pass totals");
  if (version4) return cp;
  if (!r.getVector(cp.far.sumQ, bins, true)) return r.error("checkpoint truncated in its batches");
  for (auto& row : cp.far.totalsQ)
    for (double& v : row)
      if (!r.get(v)) return r.error("checkpoint truncated in its batches");
  for (long* v : {&cp.far.photons, &cp.far.batches, &cp.far.batchedPasses}) {
    int64_t n = 0;
    if (!r.get(n)) return r.error("checkpoint truncated in its batches");
    *v = long(n);
  }
  return cp;
}

Status writeImageCheckpoint(const std::string& path, const ImageCheckpointKey& key, const ImageTallies& t) {
  std::string out(kImageMagic, sizeof kImageMagic);
  putImageKey(out, key);
  put(out, int64_t(t.passes));
  put(out, int64_t(t.photons));
  for (double v : {t.sumI.X, t.sumI.Y, t.sumI.Z, t.sumII.X, t.sumII.Y, t.sumII.Z}) put(out, v);
  for (const auto* v : {&t.sumX, &t.sumY, &t.sumZ, &t.sumYY}) putVector(out, *v);
  putVector(out, t.samplesPerPixel);
  putVector(out, t.sumQ);
  put(out, t.sumQI);
  for (long v : {t.batchPhotons, t.batches, t.batchedPasses}) put(out, int64_t(v));
  appendChecksum(out);
  return writeFileAtomically(path, out);
}

Result<ImageTallies> parseImageCheckpoint(const std::string& bytes, const std::string& path,
                                          const ImageCheckpointKey& key) {
  Reader r(bytes, path);
  const bool version3 = r.skipSignature(kImageMagic3);
  if (!version3 && !r.skipSignature(kImageMagic))
    return Error{path, 0, 0, "byte 0: found no Lampyris image checkpoint signature of this version, expected LMPYIMG4"};
  if (!checksumHolds(bytes)) return damaged(path);
  LAMPYRIS_TRY(checkImageKey(r, path, key, "image", "seed, photons per pass, pixels or image"));
  int64_t passes = 0, photons = 0;
  if (!r.get(passes) || !r.get(photons)) return r.error("image checkpoint truncated in its header");
  const size_t pixels = key.pixels;
  ImageTallies t;
  t.passes = long(passes);
  t.photons = long(photons);
  for (double* v : {&t.sumI.X, &t.sumI.Y, &t.sumI.Z, &t.sumII.X, &t.sumII.Y, &t.sumII.Z})
    if (!r.get(*v)) return r.error("image checkpoint truncated");
  for (auto* v : {&t.sumX, &t.sumY, &t.sumZ, &t.sumYY})
    if (!r.getVector(*v, pixels)) return r.error("image checkpoint truncated or of another size");
  if (!r.getVector(t.samplesPerPixel, pixels, true)) return r.error("image checkpoint truncated or of another size");
  if (version3) return t;
  if (!r.getVector(t.sumQ, pixels, true) || !r.get(t.sumQI))
    return r.error("image checkpoint truncated in its batches");
  for (long* v : {&t.batchPhotons, &t.batches, &t.batchedPasses}) {
    int64_t n = 0;
    if (!r.get(n)) return r.error("image checkpoint truncated in its batches");
    *v = long(n);
  }
  return t;
}

namespace {

Status checkImageKey(Reader& r, const std::string& path, const ImageCheckpointKey& key, const std::string& what,
                     const std::string& settings) {
  uint64_t hash = 0, seed = 0, pixels = 0, image = 0;
  int64_t ppp = 0;
  if (!r.get(hash) || !r.get(seed) || !r.get(ppp) || !r.get(pixels) || !r.get(image))
    return r.error(what + " checkpoint truncated in its header");
  if (hash != key.sceneHash)
    return Error{path, 0, 0,
                 what + " checkpoint is of another version of the scene file, expected the same scene to resume"};
  if (seed != key.seed || ppp != key.photonsPerPass || pixels != key.pixels || image != fingerprint(key.image))
    return Error{path, 0, 0, what + " checkpoint has other settings (" + settings + "), expected the same to resume"};
  return {};
}

}  // namespace

Status writeNumbersCheckpoint(const std::string& path, const ImageCheckpointKey& key, const std::vector<double>& v) {
  std::string out(kNumbersMagic, sizeof kNumbersMagic);
  putImageKey(out, key);
  putVector(out, v);
  appendChecksum(out);
  return writeFileAtomically(path, out);
}

Result<std::vector<double>> parseNumbersCheckpoint(const std::string& bytes, const std::string& path,
                                                   const ImageCheckpointKey& key) {
  Reader r(bytes, path);
  if (!r.skipSignature(kNumbersMagic))
    return Error{path, 0, 0, "byte 0: found no Lampyris tally checkpoint signature of this version, expected LMPYNUM1"};
  if (!checksumHolds(bytes)) return damaged(path);
  LAMPYRIS_TRY(checkImageKey(r, path, key, "tally", "seed, photons per pass or detectors"));
  std::vector<double> v;
  if (!r.getVector(v, SIZE_MAX)) return r.error("tally checkpoint truncated");
  return v;
}

Result<std::string> readBytesOnRoot(const std::string& path, const MpiWorld& world) {
  std::string payload;
  if (world.isRoot()) {
    auto bytes = readWholeFile(path);
    payload = bytes ? "1" + *bytes : "0--resume: no checkpoint to resume from (" + bytes.error().message + ")";
  }
  payload = world.broadcast(payload);
  if (payload.empty() || payload[0] != '1')
    return Error{path, 0, 0, payload.empty() ? "--resume: no checkpoint" : payload.substr(1)};
  return payload.substr(1);
}

Result<Checkpoint> readCheckpointOnRoot(const std::string& path, const CheckpointKey& key, const MpiWorld& world) {
  auto bytes = readBytesOnRoot(path, world);
  if (!bytes) return bytes.error();
  return parseCheckpoint(*bytes, path, key);
}

}  // namespace lampyris::app
