// readRayFile: recognises the format from the content and hands over to its reader; the
// per-ray checks and the flux bookkeeping every format shares.
#include "lampyris/photometry/ray_file.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "lampyris/core/text.h"
#include "ray_reader.h"

namespace lampyris {
namespace rayfile {

Error BinaryView::truncated(size_t offset, size_t need, const std::string& what) const {
  const size_t left = offset <= bytes_.size() ? bytes_.size() - offset : 0;
  return error(offset, "found the end of the file (" + std::to_string(left) + " bytes left), expected " + what + " (" +
                           std::to_string(need) + " bytes)");
}

std::string hexBytes(std::string_view bytes) {
  std::string out;
  char buf[4];
  for (size_t i = 0; i < bytes.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%02x", static_cast<unsigned char>(bytes[i]));
    if (i) out += ' ';
    out += buf;
  }
  return out;
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::string checkRay(Ray& ray, bool hasWavelength, size_t index, RayTally& tally) {
  if (!isFinite(ray.positionMm)) return "found position " + ray.positionMm.toString() + ", expected finite coordinates";
  if (!isFinite(ray.direction))
    return "found direction " + ray.direction.toString() + ", expected finite direction cosines";
  const double len = length(ray.direction);
  if (!(len > 1e-6)) return "found direction " + ray.direction.toString() + ", expected a non-zero direction vector";
  if (std::abs(len - 1) > 1e-4 && tally.renormalised++ == 0) tally.firstRenormalised = index;
  ray.direction = ray.direction / len;
  if (!std::isfinite(ray.flux) || ray.flux < 0) return "found flux " + num(ray.flux) + ", expected a finite flux >= 0";
  if (ray.flux == 0 && tally.zeroFlux++ == 0) tally.firstZeroFlux = index;
  if (hasWavelength) {
    if (!std::isfinite(ray.wavelengthNm) || ray.wavelengthNm <= 0)
      return "found wavelength " + num(ray.wavelengthNm) + " nm, expected a positive wavelength";
    if ((ray.wavelengthNm < 360 || ray.wavelengthNm > 830) && tally.outsideVisible++ == 0)
      tally.firstOutsideVisible = index;
  }
  return {};
}

void finishRaySet(RaySet& set, const RayTally& tally) {
  double sum = 0;
  for (const Ray& r : set.rays) sum += r.flux;
  set.rayFluxSum = sum;
  const std::string unit = set.fluxUnit();
  if (tally.renormalised)
    set.warnings.push_back(std::to_string(tally.renormalised) +
                           " rays have direction vectors whose length is not 1 (first: ray " +
                           std::to_string(tally.firstRenormalised + 1) + "); they were normalised");
  if (tally.zeroFlux)
    set.warnings.push_back(std::to_string(tally.zeroFlux) + " rays carry zero flux (first: ray " +
                           std::to_string(tally.firstZeroFlux + 1) + ")");
  if (tally.outsideVisible) {
    const Ray& r = set.rays[tally.firstOutsideVisible];
    set.warnings.push_back(std::to_string(tally.outsideVisible) +
                           " rays have wavelengths outside 360-830 nm (first: ray " +
                           std::to_string(tally.firstOutsideVisible + 1) + ", " + num(r.wavelengthNm) +
                           " nm); they carry no luminous flux");
  }
  if (!(set.totalFlux > 0)) {
    set.warnings.push_back("the header states no total flux; the total is taken as the sum of the rays, " + num(sum) +
                           " " + unit);
    set.totalFlux = sum;
  } else if (std::abs(sum - set.totalFlux) > 1e-3 * set.totalFlux) {
    set.warnings.push_back("the rays' fluxes sum to " + num(sum) + " " + unit + " but the header states " +
                           num(set.totalFlux) + " " + unit + " (ratio " + num(sum / set.totalFlux) +
                           "): the ray fluxes are relative weights; scale them by totalFlux / rayFluxSum");
  }
}

Status readRayRecords(const BinaryView& file, const RayRecords& records, const RayDecoder& decode, RaySet& set) {
  set.rays.resize(records.count);
  RayTally tally;
  for (size_t i = 0; i < records.count; ++i) {
    const size_t at = records.first + i * records.stride;
    Ray& r = set.rays[i];
    decode(RayRecord(file, at), r);
    if (std::string bad = checkRay(r, records.hasWavelength, i, tally); !bad.empty())
      return file.error(at, "ray " + std::to_string(i + 1) + ": " + bad + std::string(records.errorNote));
  }
  finishRaySet(set, tally);
  return {};
}

Status addTextRay(const std::string& path, int line, Ray ray, bool hasWavelength, RaySet& set, RayTally& tally) {
  if (std::string bad = checkRay(ray, hasWavelength, set.rays.size(), tally); !bad.empty())
    return makeError(path, line, "ray " + std::to_string(set.rays.size() + 1) + ": " + bad);
  set.rays.push_back(ray);
  return {};
}

int parseRow(std::string_view line, double* out, int max) {
  int n = 0;
  const char* p = line.data();
  const char* end = p + line.size();
  auto isSep = [](char c) { return c == ' ' || c == '\t' || c == ',' || c == ';' || c == '\r' || c == '\n'; };
  while (true) {
    while (p < end && isSep(*p)) ++p;
    if (p == end) return n;
    if (*p == '+') ++p;
    double v = 0;
    const auto [next, ec] = std::from_chars(p, end, v);
    if (ec != std::errc() || (next < end && !isSep(*next))) return -1;
    if (n < max) out[n] = v;
    ++n;
    p = next;
  }
}

double mmPerUnit(std::string_view name) {
  const std::string u = toLower(name);
  if (u == "mm" || u == "millimeter" || u == "millimeters" || u == "millimetre" || u == "millimetres") return 1;
  if (u == "cm" || u == "centimeter" || u == "centimeters" || u == "centimetre" || u == "centimetres") return 10;
  if (u == "m" || u == "meter" || u == "meters" || u == "metre" || u == "metres") return 1000;
  if (u == "in" || u == "inch" || u == "inches") return 25.4;
  if (u == "ft" || u == "foot" || u == "feet") return 304.8;
  if (u == "um" || u == "micron" || u == "microns" || u == "micrometer" || u == "micrometers") return 1e-3;
  if (u == "nm" || u == "nanometer" || u == "nanometers") return 1e-6;
  return 0;
}

namespace {

bool startsWith(std::string_view s, std::string_view prefix) { return s.substr(0, prefix.size()) == prefix; }

// Text: no NUL and no control bytes other than tab, CR, LF, form feed and EOF (0x1A) in the
// first 4 kB. Every binary layout read here has zero bytes in its first few words.
bool looksLikeText(std::string_view b) {
  const std::string_view head = b.substr(0, 4096);
  return std::none_of(head.begin(), head.end(), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return u < 0x20 && u != '\t' && u != '\n' && u != '\r' && u != '\f' && u != 0x1a;
  });
}

// A text row of 7 or 8 numbers whose 4th-6th make a direction: a ray.
bool hasRayRow(std::string_view text) {
  int lines = 0;
  for (std::string_view line : splitLines(text.substr(0, 8192))) {
    if (++lines > 40) break;
    double v[8];
    const int n = parseRow(line, v, 8);
    if ((n == 7 || n == 8) && (v[3] != 0 || v[4] != 0 || v[5] != 0)) return true;
  }
  return false;
}

}  // namespace
}  // namespace rayfile

bool looksLikeRayFile(const std::string& path) {
  using namespace rayfile;
  auto content = readWholeFile(path);
  if (!content) return false;
  const std::string_view b = *content;
  if (startsWith(b, "TM25") || startsWith(b, "LTRF")) return true;
  if (looksLikeText(b)) return b.substr(0, 4096).find("lt_startofdata") != std::string_view::npos || hasRayRow(b);
  int32_t code = 0;
  if (b.size() >= 4) std::memcpy(&code, b.data(), 4);
  return code == 1010 || (b.size() >= 28 && (b.size() - 28) % 32 == 0);
}

std::string RaySet::toString() const {
  return "RaySet{" + format + ", " + std::to_string(rays.size()) + " rays, total " + rayfile::num(totalFlux) + " " +
         fluxUnit() + (hasWavelengths ? ", per-ray wavelengths" : "") + (spectrum ? ", spectrum" : "") + ", " +
         std::to_string(warnings.size()) + " warnings}";
}

Result<RaySet> readRayFile(const std::string& path) {
  using namespace rayfile;
  LAMPYRIS_ASSIGN_OR_RETURN(auto content, readWholeFile(path));
  const std::string_view bytes = content;
  const BinaryView view(path, bytes);
  if (bytes.empty()) return Error{path, 0, 0, "found an empty file, expected a ray file"};
  if (startsWith(bytes, "TM25")) return readTm25(view);
  if (startsWith(bytes, "LTRF")) return readLightToolsBinary(view);
  if (looksLikeText(bytes)) {
    if (bytes.substr(0, 4096).find("lt_rdf_version") != std::string_view::npos ||
        bytes.substr(0, 4096).find("lt_startofdata") != std::string_view::npos)
      return readLightToolsText(path, bytes);
    return readRayTable(path, bytes);
  }
  if (view.has(0, 4) && view.at<int32_t>(0) == 1010) return readZemaxBinary(view);
  if (bytes.size() >= 28 && (bytes.size() - 28) % 32 == 0) return readSpeosBinary(view);
  return view.error(0,
                    "found " + hexBytes(bytes.substr(0, 8)) +
                        ", expected a ray file: IES TM-25 ('TM25'), LightTools ('LTRF' or lt_rdf_version text), "
                        "Zemax (format code 1010), Speos .ray (28-byte header and 32-byte rays) or a text ray table");
}

}  // namespace lampyris
