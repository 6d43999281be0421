#pragma once
// Private to the ray-file readers: a bounds-aware view of a binary file, the per-ray checks
// every format shares, and one entry point per format (ray_file.cpp dispatches to them).
#include <bit>
#include <cstdint>
#include <cstring>
#include <functional>
#include <string>
#include <string_view>

#include "lampyris/core/error.h"
#include "lampyris/photometry/ray_file.h"

namespace lampyris::rayfile {

// Every binary format read here is little-endian; so is every host we build for.
static_assert(std::endian::native == std::endian::little, "ray readers assume a little-endian host");

// A file's bytes with its name, for offset-precise messages: "file: byte N: found X, expected Y".
class BinaryView final {
 public:
  BinaryView(const std::string& path, std::string_view bytes) : path_(path), bytes_(bytes) {}
  [[nodiscard]] size_t size() const { return bytes_.size(); }
  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] bool has(size_t offset, size_t n) const {
    return offset <= bytes_.size() && n <= bytes_.size() - offset;
  }
  // Unchecked read: the caller has established has(offset, sizeof(T)).
  template <typename T>
  [[nodiscard]] T at(size_t offset) const {
    T v;
    std::memcpy(&v, bytes_.data() + offset, sizeof(T));
    return v;
  }
  [[nodiscard]] std::string_view slice(size_t offset, size_t n) const { return bytes_.substr(offset, n); }
  [[nodiscard]] Error error(size_t offset, const std::string& message) const {
    return Error{path_, 0, 0, "byte " + std::to_string(offset) + ": " + message};
  }
  // "byte N: found the end of the file (k bytes left), expected <what> (n bytes)".
  [[nodiscard]] Error truncated(size_t offset, size_t need, const std::string& what) const;

 private:
  std::string path_;
  std::string_view bytes_;  // the caller keeps the bytes alive
};

// Hex dump of a few bytes for messages: "4c 54 52 46".
std::string hexBytes(std::string_view bytes);
// Formats a number compactly for messages and header fields (up to 9 significant digits).
std::string num(double v);

// Tallies of the per-ray conditions that are worth a warning but not a refusal.
struct RayTally {
  size_t renormalised = 0;  // direction length off 1 by more than 1e-4
  size_t zeroFlux = 0;
  size_t outsideVisible = 0;  // wavelength outside 360–830 nm
  size_t firstRenormalised = 0, firstZeroFlux = 0, firstOutsideVisible = 0;
};

// Checks one ray and brings it to the RaySet conventions (unit direction). Returns an empty
// string when the ray is usable, else "found X, expected Y" for the caller to locate.
std::string checkRay(Ray& ray, bool hasWavelength, size_t index, RayTally& tally);

// Sums the fluxes and turns the tallies and the stated-versus-summed flux into warnings.
void finishRaySet(RaySet& set, const RayTally& tally);

// One fixed-size ray record of a binary file, read as float32 items.
class RayRecord final {
 public:
  RayRecord(const BinaryView& file, size_t offset) : file_(file), offset_(offset) {}
  // The k-th float32 of the record; the caller has checked that the file holds the record.
  [[nodiscard]] double item(size_t k) const { return double(file_.at<float>(offset_ + 4 * k)); }

 private:
  const BinaryView& file_;
  size_t offset_;
};

// Where a binary file's ray records are and how a bad one is reported.
struct RayRecords {
  size_t first = 0;   // byte offset of the first record
  size_t stride = 0;  // bytes per record
  size_t count = 0;   // the file holds them all: the format's reader has checked its size
  bool hasWavelength = false;
  std::string_view errorNote;  // appended to a bad ray's message
};

// A format's decoding of one record into a ray (positions in mm, wavelength in nm).
using RayDecoder = std::function<void(const RayRecord&, Ray&)>;

// The record loop every binary format shares: decodes the records into set.rays, checks each
// (checkRay; a bad one fails as "byte N: ray i: ..."), then finishes the set (finishRaySet).
Status readRayRecords(const BinaryView& file, const RayRecords& records, const RayDecoder& decode, RaySet& set);

// The same for one ray of a text format, read on line `line` of `path`: checks it (a bad one
// fails as "path:line: ray i: ...") and appends it to set.rays.
Status addTextRay(const std::string& path, int line, Ray ray, bool hasWavelength, RaySet& set, RayTally& tally);

// Parses the numbers of one text row (separated by blanks, tabs, commas or semicolons) into
// out[0..max). Returns how many there are (stops counting past max), or -1 when a field is
// not a number.
int parseRow(std::string_view line, double* out, int max);

// Millimetres per unit, or 0 for an unknown unit.
double mmPerUnit(std::string_view unitName);

Result<RaySet> readTm25(const BinaryView& file);
Result<RaySet> readLightToolsBinary(const BinaryView& file);
Result<RaySet> readLightToolsText(const std::string& path, std::string_view text);
Result<RaySet> readZemaxBinary(const BinaryView& file);
Result<RaySet> readRayTable(const std::string& path, std::string_view text);
Result<RaySet> readSpeosBinary(const BinaryView& file);

}  // namespace lampyris::rayfile
