// LightTools ray data, binary and ASCII.
//
// Binary ('LTRF', as documented by LightTools and implemented in TM25RaySetTools'
// LightToolsBinary.cpp), little-endian: "LTRF", major version (2; 3 adds polarisation),
// minor version, data type (0 radiometric W, 1 photometric lm), far field (0: rays have a
// start point), colour info (0 none, 1 tristimulus, 2 wavelength), length unit (0 system,
// 1 mm, 2 cm, 3 m, 4 in, 5 ft, 6 µm, 7 nm), data origin x y z, total flux; then rays of
// x y z kx ky kz flux [λ nm] as float32, and the 7 bytes "LTRFEND". There is no ray count:
// the file's size must be whole rays plus the end marker.
//
// ASCII (lt_rdf_version 2.0): '#' comments, "key: value" lines up to lt_startofdata, rows of
// x y z kx ky kz flux [λ nm], then lt_endofdata.
#include <cmath>

#include "lampyris/core/text.h"
#include "ray_reader.h"

namespace lampyris::rayfile {
namespace {

constexpr size_t kLtHeaderBytes = 44;
constexpr std::string_view kLtEnd = "LTRFEND";

// Length unit codes of the binary header.
double ltUnitMm(uint32_t code) {
  static constexpr double mm[8] = {1, 1, 10, 1000, 25.4, 304.8, 1e-3, 1e-6};
  return code < 8 ? mm[code] : 0;
}

Status checkLtBinaryHeader(const BinaryView& f) {
  const auto major = f.at<uint32_t>(4);
  if (major == 3)
    return f.error(
        4, "found major version 3 (polarisation data), expected 2: polarised LightTools ray files are not supported");
  if (major != 2) return f.error(4, "found major version " + std::to_string(major) + ", expected 2");
  if (const auto type = f.at<uint32_t>(12); type > 1)
    return f.error(12, "found data type " + std::to_string(type) + ", expected 0 (radiometric) or 1 (photometric)");
  if (const auto far = f.at<uint32_t>(16); far != 0)
    return f.error(16, "found far-field flag " + std::to_string(far) +
                           ", expected 0: rays without start points are not supported");
  const auto color = f.at<uint32_t>(20);
  if (color == 1)
    return f.error(20,
                   "found colour info 1 (tristimulus values), expected 0 (none) or 2 (wavelength): tristimulus rays "
                   "are not supported");
  if (color != 0 && color != 2) return f.error(20, "found colour info " + std::to_string(color) + ", expected 0 or 2");
  if (const auto unit = f.at<uint32_t>(24); ltUnitMm(unit) == 0)
    return f.error(24, "found length unit code " + std::to_string(unit) + ", expected 0 to 7");
  return {};
}

}  // namespace

Result<RaySet> readLightToolsBinary(const BinaryView& f) {
  if (!f.has(0, kLtHeaderBytes)) return f.truncated(0, kLtHeaderBytes, "the LightTools ray file header");
  LAMPYRIS_TRY(checkLtBinaryHeader(f));
  RaySet set;
  set.format = "LightTools binary " + std::to_string(f.at<uint32_t>(4)) + "." + std::to_string(f.at<uint32_t>(8));
  set.fluxIsRadiometric = f.at<uint32_t>(12) == 0;
  set.hasWavelengths = f.at<uint32_t>(20) == 2;
  const uint32_t unit = f.at<uint32_t>(24);
  const double scale = ltUnitMm(unit);
  const Vec3d origin{double(f.at<float>(28)), double(f.at<float>(32)), double(f.at<float>(36))};
  set.totalFlux = double(f.at<float>(40));
  (set.fluxIsRadiometric ? set.statedWatts : set.statedLumens) = set.totalFlux;
  static constexpr const char* unitNames[8] = {"system", "mm", "cm", "m", "in", "ft", "um", "nm"};
  set.header = {{"data type", set.fluxIsRadiometric ? "radiometric (W)" : "photometric (lm)"},
                {"colour info", set.hasWavelengths ? "wavelength" : "none"},
                {"length unit", unitNames[unit]},
                {"data origin", origin.toString()},
                {"total flux", num(set.totalFlux) + " " + set.fluxUnit()}};
  if (unit == 0)
    set.warnings.push_back("length unit 'system' (the LightTools model's unit) is not known here; taken as mm");
  if (origin != Vec3d{})
    set.warnings.push_back("data origin " + origin.toString() + " is not applied; positions are as stored");

  const size_t stride = set.hasWavelengths ? 32 : 28;
  const size_t body = f.size() - kLtHeaderBytes;
  const size_t count = body >= kLtEnd.size() ? (body - kLtEnd.size()) / stride : 0;
  const size_t endAt = kLtHeaderBytes + count * stride;
  if (body < kLtEnd.size() || endAt + kLtEnd.size() != f.size() || f.slice(endAt, kLtEnd.size()) != kLtEnd) {
    const size_t whole = body / stride, partial = body % stride;
    const size_t at = kLtHeaderBytes + whole * stride;
    return f.error(
        at, "found " + std::to_string(whole) + " whole " + std::to_string(stride) + "-byte rays and then " +
                std::to_string(partial) + " bytes (" + hexBytes(f.slice(at, 8)) +
                "), expected whole rays followed by the 7-byte end marker 'LTRFEND': the file is truncated or garbled");
  }
  if (count == 0) return f.error(kLtHeaderBytes, "found no rays, expected at least one before 'LTRFEND'");
  const bool wavelength = set.hasWavelengths;
  LAMPYRIS_TRY(readRayRecords(
      f, {kLtHeaderBytes, stride, count, wavelength},
      [&](const RayRecord& rec, Ray& r) {
        r.positionMm = Vec3d{rec.item(0), rec.item(1), rec.item(2)} * scale;
        r.direction = {rec.item(3), rec.item(4), rec.item(5)};
        r.flux = rec.item(6);
        r.wavelengthNm = wavelength ? rec.item(7) : 0.0;
      },
      set));
  return set;
}

namespace {

struct LtTextHeader {
  double scaleMm = 0;
  bool radiometric = false, wavelength = false;
  double flux = 0;
  int dataLine = 0;  // the line after lt_startofdata (1-based)
};

Error textError(const std::string& path, int line, const std::string& message) {
  return makeError(path, line, message);
}

// Reads "key: value" lines up to lt_startofdata into the header and the RaySet's fields.
Result<LtTextHeader> readLtTextHeader(const std::string& path, const std::vector<std::string_view>& lines,
                                      RaySet& set) {
  LtTextHeader h;
  std::vector<std::string> unknown;
  bool sawType = false, sawUnits = false;
  for (size_t i = 0; i < lines.size(); ++i) {
    const std::string_view line = trim(lines[i]);
    const int lineNo = int(i) + 1;
    if (line.empty() || line[0] == '#') continue;
    if (line == "lt_startofdata") {
      if (!sawType)
        return textError(path, lineNo, "found lt_startofdata before lt_datatype, expected the flux type first");
      if (!sawUnits)
        return textError(path, lineNo, "found lt_startofdata before lt_length_units, expected the length unit first");
      h.dataLine = lineNo + 1;
      if (!unknown.empty()) {
        std::string list;
        for (const auto& u : unknown) list += (list.empty() ? "" : ", ") + u;
        set.warnings.push_back("header keys not interpreted: " + list);
      }
      return h;
    }
    const size_t colon = line.find(':');
    if (colon == std::string_view::npos)
      return textError(path, lineNo, "found '" + std::string(line) + "', expected 'key: value' or lt_startofdata");
    const std::string key(trim(line.substr(0, colon)));
    const std::string value(trim(line.substr(colon + 1)));
    set.header.emplace_back(key, value);
    if (key == "lt_rdf_version") {
      if (value != "2.0") set.warnings.push_back("lt_rdf_version " + value + " (read as 2.0)");
    } else if (key == "lt_datatype") {
      sawType = true;
      if (value == "luminous_flux")
        h.radiometric = false;
      else if (value == "radiant_power" || value == "radiant_flux")
        h.radiometric = true;
      else
        return textError(path, lineNo, "found lt_datatype '" + value + "', expected luminous_flux or radiant_power");
    } else if (key == "lt_far_field_data") {
      if (value != "no")
        return textError(
            path, lineNo,
            "found lt_far_field_data '" + value + "', expected 'no': far-field ray data are not supported");
    } else if (key == "lt_color_info") {
      if (value == "wavelength")
        h.wavelength = true;
      else if (value != "none")
        return textError(path, lineNo, "found lt_color_info '" + value + "', expected none or wavelength");
    } else if (key == "lt_length_units") {
      sawUnits = true;
      h.scaleMm = mmPerUnit(value);
      if (h.scaleMm == 0)
        return textError(
            path, lineNo,
            "found lt_length_units '" + value + "', expected millimeters, centimeters, meters, inches or feet");
    } else if (key == "lt_radiant_flux") {
      const auto v = parseDouble(value);
      if (!v || !(*v >= 0))
        return textError(path, lineNo, "found lt_radiant_flux '" + value + "', expected a flux >= 0");
      h.flux = *v;
    } else if (key == "lt_data_origin") {
      double o[3];
      if (parseRow(value, o, 3) != 3)
        return textError(path, lineNo, "found lt_data_origin '" + value + "', expected three numbers");
      if (o[0] != 0 || o[1] != 0 || o[2] != 0)
        set.warnings.push_back("data origin " + value + " is not applied; positions are as stored");
    } else if (key != "dataname") {
      unknown.push_back(key + " (line " + std::to_string(lineNo) + ")");
    }
  }
  return textError(path, int(lines.size()), "found the end of the file, expected lt_startofdata");
}

}  // namespace

Result<RaySet> readLightToolsText(const std::string& path, std::string_view text) {
  RaySet set;
  const std::vector<std::string_view> lines = splitLines(text);
  LAMPYRIS_ASSIGN_OR_RETURN(auto h, readLtTextHeader(path, lines, set));
  set.format = "LightTools ASCII 2.0";
  set.fluxIsRadiometric = h.radiometric;
  set.hasWavelengths = h.wavelength;
  set.totalFlux = h.flux;
  (set.fluxIsRadiometric ? set.statedWatts : set.statedLumens) = h.flux;
  const int columns = h.wavelength ? 8 : 7;
  set.rays.reserve(lines.size());
  RayTally tally;
  for (size_t i = size_t(h.dataLine - 1); i < lines.size(); ++i) {
    const std::string_view line = trim(lines[i]);
    const int lineNo = int(i) + 1;
    if (line.empty()) continue;
    if (line == "lt_endofdata") {
      if (set.rays.empty())
        return textError(path, lineNo, "found lt_endofdata right after lt_startofdata, expected at least one ray");
      finishRaySet(set, tally);
      return set;
    }
    double v[8];
    const int n = parseRow(line, v, 8);
    if (n != columns)
      return textError(path, lineNo,
                       "found " +
                           (n < 0 ? "'" + std::string(line.substr(0, 60)) + "'" : std::to_string(n) + " numbers") +
                           ", expected a ray of " + std::to_string(columns) + " numbers (x y z kx ky kz flux" +
                           (h.wavelength ? " wavelength)" : ")") + " or lt_endofdata");
    const Ray r{Vec3d{v[0], v[1], v[2]} * h.scaleMm, {v[3], v[4], v[5]}, v[6], h.wavelength ? v[7] : 0.0};
    LAMPYRIS_TRY(addTextRay(path, lineNo, r, h.wavelength, set, tally));
  }
  return textError(path, int(lines.size()),
                   "found the end of the file after " + std::to_string(set.rays.size()) +
                       " rays, expected lt_endofdata: the file is truncated");
}

}  // namespace lampyris::rayfile
