// Zemax/OpticStudio source ray files.
//
// Binary (.dat/.sdf; the OpticStudio "Binary Source File" layout as implemented in
// TM25RaySetTools' ZemaxBinary.h and ansys/optical-automation), little-endian, 208-byte
// header: format code 1010, ray count (uint32), 100-char description, source flux, ray-set
// flux, wavelength [µm] (0 = composite), inclination and azimuth ranges, dimension unit
// (0 m, 1 in, 2 cm, 3 ft, 4 mm), location, rotation, scale, 4 unused floats, ray format
// (0 flux only, 2 spectral), flux type (0 W, 1 lm; spectral files are always W), 2 reserved.
// Rays: x y z l m n flux, then λ [µm] for the spectral format, float32.
//
// Text ray tables: rows of x y z l m n flux [wavelength] (Zemax column order), after optional
// header rows. The text carries no unit: positions are taken as mm and flux as W.
#include <cmath>

#include "lampyris/core/text.h"
#include "ray_reader.h"

namespace lampyris::rayfile {
namespace {

constexpr size_t kZemaxHeaderBytes = 208;

double zemaxUnitMm(uint32_t code) {
  static constexpr double mm[5] = {1000, 25.4, 10, 304.8, 1};
  return code < 5 ? mm[code] : 0;
}

Status checkZemaxHeader(const BinaryView& f) {
  const auto format = f.at<int32_t>(192);
  if (format != 0 && format != 2)
    return f.error(192, "found ray format type " + std::to_string(format) + ", expected 0 (flux only) or 2 (spectral)");
  const auto fluxType = f.at<int32_t>(196);
  if (fluxType != 0 && fluxType != 1)
    return f.error(196, "found flux type " + std::to_string(fluxType) + ", expected 0 (W) or 1 (lm)");
  if (const auto unit = f.at<uint32_t>(136); zemaxUnitMm(unit) == 0)
    return f.error(136, "found dimension unit code " + std::to_string(unit) +
                            ", expected 0 (m), 1 (in), 2 (cm), 3 (ft) or 4 (mm)");
  const uint64_t count = f.at<uint32_t>(4);
  const size_t stride = format == 2 ? 32 : 28;
  const uint64_t expected = kZemaxHeaderBytes + count * stride;
  if (f.size() < expected)
    return f.error(kZemaxHeaderBytes, "found " + std::to_string(f.size() - kZemaxHeaderBytes) +
                                          " bytes of ray data, expected " + std::to_string(count) + " rays of " +
                                          std::to_string(stride) + " bytes (" + std::to_string(count * stride) +
                                          " bytes): the file is truncated");
  if (f.size() > expected)
    return f.error(size_t(expected), "found " + std::to_string(f.size() - expected) + " bytes after the " +
                                         std::to_string(count) +
                                         " rays the header declares, expected the end of the file");
  if (count == 0) return f.error(4, "found ray count 0, expected at least one ray");
  return {};
}

std::string description(const BinaryView& f) {
  std::string d(f.slice(8, 100));
  d = d.substr(0, d.find('\0'));
  return std::string(trim(d));
}

// Zemax-style text tables start with a row of numbers padded with zeros. The OpticStudio text
// layout is not documented in the sources used here; in the files seen the row holds the ray
// count and the ray format code of the binary header (0 flux only, 2 spectral). It is
// checked against the data, and a mismatch is reported, not refused.
void checkHeaderRow(double count, double format, RaySet& set) {
  const bool countMatches = count == double(set.rays.size());
  const bool formatMatches = format == (set.hasWavelengths ? 2 : 0);
  if (countMatches && formatMatches) {
    set.header.emplace_back("header row", "ray count " + num(count) + ", ray format " + num(format) +
                                              (format == 2 ? " (spectral)" : " (flux only)"));
    return;
  }
  set.warnings.push_back("the header row's first two numbers (" + num(count) + ", " + num(format) +
                         ") are not the ray count (" + std::to_string(set.rays.size()) + ") and ray format code (" +
                         (set.hasWavelengths ? "2" : "0") + ") of the data; the row is not interpreted");
}

}  // namespace

Result<RaySet> readZemaxBinary(const BinaryView& f) {
  if (!f.has(0, kZemaxHeaderBytes)) return f.truncated(0, kZemaxHeaderBytes, "the Zemax source file header");
  LAMPYRIS_TRY(checkZemaxHeader(f));
  const bool spectral = f.at<int32_t>(192) == 2;
  const int32_t fluxType = f.at<int32_t>(196);
  const uint32_t unit = f.at<uint32_t>(136);
  const double sourceFlux = double(f.at<float>(108)), raySetFlux = double(f.at<float>(112));
  const double wavelengthUm = double(f.at<float>(116));

  RaySet set;
  set.format = std::string("Zemax binary (") + (spectral ? "spectral" : "flux only") + ")";
  set.hasWavelengths = spectral;
  set.fluxIsRadiometric = spectral || fluxType == 0;
  if (spectral && fluxType == 1)
    set.warnings.push_back("flux type 1 (lm) with the spectral format, which is always in W; read as W");
  // OpticStudio uses the ray-set flux as the total the rays represent.
  set.totalFlux = raySetFlux;
  (set.fluxIsRadiometric ? set.statedWatts : set.statedLumens) = raySetFlux;
  if (!spectral && std::isfinite(wavelengthUm) && wavelengthUm > 0) set.singleWavelengthNm = wavelengthUm * 1000;
  static constexpr const char* unitNames[5] = {"m", "in", "cm", "ft", "mm"};
  set.header = {{"format code", std::to_string(f.at<int32_t>(0))},
                {"ray count", std::to_string(f.at<uint32_t>(4))},
                {"description", description(f)},
                {"source flux", num(sourceFlux)},
                {"ray set flux", num(raySetFlux)},
                {"wavelength [um]", num(wavelengthUm)},
                {"dimension unit", unitNames[unit]},
                {"ray format", spectral ? "2 (spectral)" : "0 (flux only)"},
                {"flux type", fluxType == 0 ? "0 (W)" : "1 (lm)"}};
  if (std::abs(sourceFlux - raySetFlux) > 1e-6 * std::abs(raySetFlux))
    set.warnings.push_back("source flux " + num(sourceFlux) + " differs from the ray set flux " + num(raySetFlux) +
                           "; the ray set flux is the total");

  const uint32_t count = f.at<uint32_t>(4);
  const size_t stride = spectral ? 32 : 28;
  const double scale = zemaxUnitMm(unit);
  LAMPYRIS_TRY(readRayRecords(
      f, {kZemaxHeaderBytes, stride, count, spectral},
      [&](const RayRecord& rec, Ray& r) {
        r.positionMm = Vec3d{rec.item(0), rec.item(1), rec.item(2)} * scale;
        r.direction = {rec.item(3), rec.item(4), rec.item(5)};
        r.flux = rec.item(6);
        r.wavelengthNm = spectral ? rec.item(7) * 1000 : 0.0;
      },
      set));
  return set;
}

Result<RaySet> readRayTable(const std::string& path, std::string_view text) {
  RaySet set;
  set.format = "text ray table (Zemax column order)";
  set.fluxIsRadiometric = true;
  const std::vector<std::string_view> lines = splitLines(text);
  set.rays.reserve(lines.size());
  int columns = 0;
  double wavelengthScale = 1;
  bool headerRow = false;
  double headerCount = 0, headerFormat = 0;
  RayTally tally;
  for (size_t i = 0; i < lines.size(); ++i) {
    const std::string_view line = trim(lines[i]);
    const int lineNo = int(i) + 1;
    if (line.empty() || line[0] == '#' || line[0] == '!') continue;
    double v[8];
    const int n = parseRow(line, v, 8);
    // Rows before the first ray that are not rays (text, another column count, or a row
    // without a direction, as Zemax-style header rows padded with zeros are) are header rows.
    const bool rayShaped = (n == 7 || n == 8) && !(v[3] == 0 && v[4] == 0 && v[5] == 0);
    if (columns == 0 && !rayShaped) {
      if (set.header.size() >= 20)
        return makeError(
            path, lineNo,
            "found 20 lines without a ray, expected rows of 7 or 8 numbers (x y z l m n flux [wavelength])");
      set.header.emplace_back("header line " + std::to_string(lineNo), std::string(line));
      if (n >= 2 && !headerRow) {
        headerRow = true;
        headerCount = v[0];
        headerFormat = v[1];
      } else {
        set.warnings.push_back("line " + std::to_string(lineNo) + " '" + std::string(line) +
                               "' is taken as a header and not interpreted");
      }
      continue;
    }
    if (columns == 0) {
      columns = n;
      set.hasWavelengths = n == 8;
      wavelengthScale = n == 8 && v[7] < 10 ? 1000 : 1;  // µm (the Zemax unit) when below 10
    }
    if (n != columns)
      return makeError(path, lineNo,
                       "found " +
                           (n < 0 ? "'" + std::string(line.substr(0, 60)) + "'" : std::to_string(n) + " numbers") +
                           ", expected a ray of " + std::to_string(columns) + " numbers like the first ray");
    const Ray r{{v[0], v[1], v[2]}, {v[3], v[4], v[5]}, v[6], set.hasWavelengths ? v[7] * wavelengthScale : 0.0};
    LAMPYRIS_TRY(addTextRay(path, lineNo, r, set.hasWavelengths, set, tally));
  }
  if (set.rays.empty())
    return makeError(path, 0, "found no ray rows, expected rows of 7 or 8 numbers (x y z l m n flux [wavelength])");
  set.header.emplace_back("wavelength unit", set.hasWavelengths ? (wavelengthScale == 1000 ? "um" : "nm") : "none");
  if (headerRow) checkHeaderRow(headerCount, headerFormat, set);
  set.warnings.push_back("the text states no units: positions taken as mm, flux as W");
  finishRaySet(set, tally);
  return set;
}

}  // namespace lampyris::rayfile
