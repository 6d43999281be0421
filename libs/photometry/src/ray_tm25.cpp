// IES TM-25-13 binary ray files. Layout (section numbers of TM-25-13 4.7), little-endian:
//   4.7.1 file header, 256 bytes: "TM25", version (2013), creation method (0 simulated,
//         1 measured), luminous flux [lm] and radiant flux [W] (float, NaN = not given),
//         ray count (uint64), date (28 chars), start position, spectral data identifier
//         (0 none, 1 single wavelength, 2 per-ray wavelength, 3 one spectral table for all
//         rays, 4 per-ray spectrum index), single / min / max wavelength [nm], number of
//         spectral tables, number of additional ray items, size of the text block; reserved.
//   4.7.2 known-data flags, 8 int32: position, direction (both 1), radiant flux, wavelength,
//         luminous flux, Stokes, tristimulus, spectrum index.
//   4.7.3 nine UTF-32 texts of 1000 characters: name, manufacturer, ... data reference.
//   4.7.4 spectral tables (count, then wavelength/weight float pairs), padded to 32 bytes.
//   4.7.5 one 512-byte UTF-32 name per additional item; 4.7.6 the text block.
//   Rays: float32 items in the order x y z kx ky kz [Φe] [λ] [Φv] [S1 S2 S3 ex ey ez]
//         [X Z] [spectrum index] [additional...]; positions in mm.
// The layout follows TM-25-13 as implemented by TM25RaySetTools (Unlicense, J. Muschaweck).
#include <cmath>

#include "ray_reader.h"

namespace lampyris::rayfile {
namespace {

constexpr size_t kFlagsOffset = 256, kTextOffset = 288, kTextBytes = 4000, kTablesOffset = 36288;
constexpr const char* kTextNames[9] = {
    "name",   "manufacturer",           "model creator",          "ray file creator", "equipment",
    "camera", "light source operation", "additional information", "data reference"};

// UTF-32LE (NUL-terminated within `bytes`) to UTF-8.
std::string utf32ToUtf8(std::string_view bytes) {
  std::string out;
  for (size_t i = 0; i + 4 <= bytes.size(); i += 4) {
    uint32_t c;
    std::memcpy(&c, bytes.data() + i, 4);
    if (c == 0) break;
    if (c < 0x80) {
      out += char(c);
    } else if (c < 0x800) {
      out += char(0xC0 | (c >> 6));
      out += char(0x80 | (c & 0x3F));
    } else if (c < 0x10000) {
      out += char(0xE0 | (c >> 12));
      out += char(0x80 | ((c >> 6) & 0x3F));
      out += char(0x80 | (c & 0x3F));
    } else if (c < 0x110000) {
      out += char(0xF0 | (c >> 18));
      out += char(0x80 | ((c >> 12) & 0x3F));
      out += char(0x80 | ((c >> 6) & 0x3F));
      out += char(0x80 | (c & 0x3F));
    } else {
      out += '?';
    }
  }
  return out;
}

struct Flags {
  bool radiant = false, wavelength = false, luminous = false, stokes = false, tristimulus = false,
       spectrumIndex = false;
};

// Ray layout derived from the flags: item count and the column of each item we use.
struct Columns {
  size_t count = 6;
  int radiant = -1, wavelength = -1, luminous = -1;
};

Columns columnsFor(const Flags& f, int32_t extraItems) {
  Columns c;
  if (f.radiant) c.radiant = int(c.count++);
  if (f.wavelength) c.wavelength = int(c.count++);
  if (f.luminous) c.luminous = int(c.count++);
  if (f.stokes) c.count += 6;
  if (f.tristimulus) c.count += 2;
  if (f.spectrumIndex) c.count += 1;
  c.count += size_t(extraItems);
  return c;
}

// A header flux: finite and >= 0, or NaN for "not given".
bool validFlux(float v) { return std::isnan(v) || (std::isfinite(v) && v >= 0); }

// 4.7.2: eight flags, each 0 or 1, with the consistency rules of the standard.
Result<Flags> readFlags(const BinaryView& f, int32_t spectrumType) {
  static constexpr const char* names[8] = {"position",      "direction", "radiant flux", "wavelength",
                                           "luminous flux", "Stokes",    "tristimulus",  "spectrum index"};
  int32_t v[8];
  for (size_t i = 0; i < 8; ++i) {
    const size_t off = kFlagsOffset + 4 * i;
    v[i] = f.at<int32_t>(off);
    if (v[i] != 0 && v[i] != 1)
      return f.error(
          off, "found " + std::string(names[i]) + " flag " + std::to_string(v[i]) + ", expected 0 or 1 (TM-25 4.7.2)");
  }
  if (v[0] != 1)
    return f.error(kFlagsOffset, "found position flag 0, expected 1 (TM-25 4.7.2.1: rays always have positions)");
  if (v[1] != 1) return f.error(kFlagsOffset + 4, "found direction flag 0, expected 1 (TM-25 4.7.2.2)");
  Flags fl{v[2] == 1, v[3] == 1, v[4] == 1, v[5] == 1, v[6] == 1, v[7] == 1};
  if (!fl.radiant && !fl.luminous)
    return f.error(kFlagsOffset + 8,
                   "found neither the radiant nor the luminous flux flag set, expected at least one (TM-25 4.7.2.3/5)");
  if (spectrumType == 2 && !fl.wavelength)
    return f.error(kFlagsOffset + 12, "found wavelength flag 0 with spectral data identifier 2, expected 1");
  if (fl.spectrumIndex != (spectrumType == 4))
    return f.error(kFlagsOffset + 28, "found spectrum index flag " + std::to_string(v[7]) +
                                          " with spectral data identifier " + std::to_string(spectrumType) +
                                          ", expected the flag set exactly when the identifier is 4");
  return fl;
}

// 4.7.4: `count` tables, padded to a multiple of 32 bytes. Returns the offset after them.
Result<size_t> readSpectralTables(const BinaryView& f, int32_t count, std::vector<Spectrum>& tables) {
  size_t off = kTablesOffset;
  for (int32_t t = 0; t < count; ++t) {
    const std::string which = "spectral table " + std::to_string(t + 1);
    if (!f.has(off, 4)) return f.truncated(off, 4, "the sample count of " + which);
    const int32_t n = f.at<int32_t>(off);
    if (n <= 0)
      return f.error(off, "found " + std::to_string(n) + " samples in " + which + ", expected a positive count");
    off += 4;
    if (!f.has(off, size_t(n) * 8))
      return f.truncated(off, size_t(n) * 8, std::to_string(n) + " wavelength/weight pairs of " + which);
    std::vector<double> nm(static_cast<size_t>(n)), w(static_cast<size_t>(n));
    for (size_t i = 0; i < size_t(n); ++i, off += 8) {
      nm[i] = double(f.at<float>(off));
      w[i] = double(f.at<float>(off + 4));
      if (!(nm[i] > 0) || !std::isfinite(nm[i]))
        return f.error(off, "found wavelength " + num(nm[i]) + " nm in " + which + ", expected a positive wavelength");
      if (i > 0 && !(nm[i] > nm[i - 1]))
        return f.error(off, "found wavelength " + num(nm[i]) + " nm after " + num(nm[i - 1]) + " nm in " + which +
                                ", expected increasing wavelengths");
      if (!(w[i] >= 0) || !std::isfinite(w[i]))
        return f.error(off + 4, "found weight " + num(w[i]) + " in " + which + ", expected a finite weight >= 0");
    }
    tables.emplace_back(std::move(nm), std::move(w), Spectrum::Outside::Zero);
  }
  const size_t used = off - kTablesOffset;
  if (used % 32) off += 32 - used % 32;
  if (off > f.size()) return f.truncated(f.size(), off - f.size(), "the padding after the spectral tables");
  return off;
}

void addHeaderFields(RaySet& set, const BinaryView& f) {
  auto add = [&set](std::string k, std::string v) { set.header.emplace_back(std::move(k), std::move(v)); };
  add("file version", std::to_string(f.at<int32_t>(4)));
  const int32_t method = f.at<int32_t>(8);
  add("creation method", std::to_string(method) + (method == 0   ? " (simulated)"
                                                   : method == 1 ? " (measured)"
                                                                 : " (unknown)"));
  add("luminous flux [lm]", num(double(f.at<float>(12))));
  add("radiant flux [W]", num(double(f.at<float>(16))));
  add("ray count", std::to_string(f.at<uint64_t>(20)));
  std::string date(f.slice(28, 28));
  date = date.substr(0, date.find('\0'));
  add("date", date);
  add("start position", std::to_string(f.at<int32_t>(56)));
  static constexpr const char* kinds[5] = {"none", "single wavelength", "per-ray wavelength",
                                           "one spectral table for all rays", "per-ray spectrum index"};
  const int32_t st = f.at<int32_t>(60);
  add("spectral data", std::to_string(st) + " (" + kinds[st] + ")");
  add("single wavelength [nm]", num(double(f.at<float>(64))));
  add("wavelength range [nm]", num(double(f.at<float>(68))) + " - " + num(double(f.at<float>(72))));
  add("spectral tables", std::to_string(f.at<int32_t>(76)));
  add("additional ray items", std::to_string(f.at<int32_t>(80)));
  for (size_t i = 0; i < 9; ++i) {
    const std::string text = utf32ToUtf8(f.slice(kTextOffset + i * kTextBytes, kTextBytes));
    if (!text.empty()) add(kTextNames[i], text);
  }
}

// The rays: exactly count × items float32 values must follow the header blocks.
Status readRays(const BinaryView& f, size_t off, uint64_t count, const Columns& c, RaySet& set) {
  const size_t stride = 4 * c.count;
  const size_t expected = size_t(count) * stride;
  if (f.size() - off < expected)
    return f.error(off, "found " + std::to_string(f.size() - off) + " bytes of ray data, expected " +
                            std::to_string(count) + " rays of " + std::to_string(c.count) + " float items (" +
                            std::to_string(expected) + " bytes): the file is truncated");
  if (f.size() - off > expected)
    return f.error(off + expected, "found " + std::to_string(f.size() - off - expected) + " bytes after the " +
                                       std::to_string(count) +
                                       " rays the header declares, expected the end of the file");
  const int fluxCol = c.luminous >= 0 ? c.luminous : c.radiant;
  return readRayRecords(
      f, {off, stride, size_t(count), c.wavelength >= 0},
      [&](const RayRecord& rec, Ray& r) {
        r.positionMm = {rec.item(0), rec.item(1), rec.item(2)};
        r.direction = {rec.item(3), rec.item(4), rec.item(5)};
        r.flux = rec.item(size_t(fluxCol));
        r.wavelengthNm = c.wavelength >= 0 ? rec.item(size_t(c.wavelength)) : 0.0;
      },
      set);
}

// 4.7.1 checks, each with its own message; the fixed blocks' size has been checked.
Status checkFileHeader(const BinaryView& f) {
  if (const int32_t v = f.at<int32_t>(4); v != 2013)
    return f.error(4, "found file version " + std::to_string(v) + ", expected 2013 (TM-25-13)");
  if (!validFlux(f.at<float>(12)))
    return f.error(12, "found luminous flux " + num(double(f.at<float>(12))) + ", expected a flux >= 0 or NaN");
  if (!validFlux(f.at<float>(16)))
    return f.error(16, "found radiant flux " + num(double(f.at<float>(16))) + ", expected a flux >= 0 or NaN");
  const int32_t st = f.at<int32_t>(60);
  if (st < 0 || st > 4)
    return f.error(60, "found spectral data identifier " + std::to_string(st) + ", expected 0 to 4");
  if (st == 1 && !(f.at<float>(64) > 0))
    return f.error(64, "found single wavelength " + num(double(f.at<float>(64))) +
                           " with spectral data identifier 1, expected a positive wavelength");
  const int32_t tables = f.at<int32_t>(76);
  if (tables < 0) return f.error(76, "found " + std::to_string(tables) + " spectral tables, expected a count >= 0");
  if ((st == 3 || st == 4) && tables == 0)
    return f.error(
        76, "found no spectral table with spectral data identifier " + std::to_string(st) + ", expected at least one");
  if (const int32_t extra = f.at<int32_t>(80); extra < 0 || extra > 1000)
    return f.error(80, "found " + std::to_string(extra) + " additional ray items, expected 0 to 1000");
  if (const int32_t text = f.at<int32_t>(84); text < 0 || text % 4)
    return f.error(84,
                   "found text block size " + std::to_string(text) + ", expected a multiple of 4 bytes >= 0 (UTF-32)");
  return {};
}

}  // namespace

Result<RaySet> readTm25(const BinaryView& f) {
  if (!f.has(0, kTablesOffset))
    return f.truncated(0, kTablesOffset, "the TM-25 header, flag and description blocks (4.7.1-4.7.3)");
  LAMPYRIS_TRY(checkFileHeader(f));
  const int32_t spectrumType = f.at<int32_t>(60);
  if (spectrumType == 4)
    return f.error(
        60,
        "found spectral data identifier 4 (a spectrum per ray), expected 0 to 3: per-ray spectra are not supported");
  LAMPYRIS_ASSIGN_OR_RETURN(auto flags, readFlags(f, spectrumType));

  RaySet set;
  set.format = "IES TM-25-13";
  addHeaderFields(set, f);
  const auto lumens = f.at<float>(12), watts = f.at<float>(16);
  if (!std::isnan(lumens)) set.statedLumens = double(lumens);
  if (!std::isnan(watts)) set.statedWatts = double(watts);
  // The project works in lumens; a file with luminous flux per ray is read in lm.
  set.fluxIsRadiometric = !flags.luminous;
  set.totalFlux = set.fluxIsRadiometric ? set.statedWatts.value_or(0) : set.statedLumens.value_or(0);
  set.hasWavelengths = flags.wavelength;
  if (spectrumType == 1) set.singleWavelengthNm = double(f.at<float>(64));
  if (const int32_t m = f.at<int32_t>(8); m != 0 && m != 1)
    set.warnings.push_back("creation method " + std::to_string(m) + " is neither 0 (simulated) nor 1 (measured)");

  std::vector<Spectrum> tables;
  LAMPYRIS_ASSIGN_OR_RETURN(auto off, readSpectralTables(f, f.at<int32_t>(76), tables));
  if (spectrumType == 3) set.spectrum = tables.front();
  if (tables.size() > 1)
    set.warnings.push_back(std::to_string(tables.size()) + " spectral tables; only the first is used");

  const int32_t extra = f.at<int32_t>(80), textBytes = f.at<int32_t>(84);
  size_t at = off + size_t(extra) * 512;
  if (at > f.size())
    return f.truncated(off, size_t(extra) * 512,
                       "the names of the " + std::to_string(extra) + " additional ray items (4.7.5)");
  for (int32_t i = 0; i < extra; ++i)
    set.header.emplace_back("additional item " + std::to_string(i + 1),
                            utf32ToUtf8(f.slice(off + size_t(i) * 512, 512)));
  if (!f.has(at, size_t(textBytes))) return f.truncated(at, size_t(textBytes), "the additional text block (4.7.6)");
  if (textBytes > 0) set.header.emplace_back("additional text", utf32ToUtf8(f.slice(at, size_t(textBytes))));
  at += size_t(textBytes);

  const uint64_t count = f.at<uint64_t>(20);
  if (count == 0) return f.error(20, "found ray count 0, expected at least one ray");
  if (count > (uint64_t(1) << 40))  // keeps count × item size from overflowing below
    return f.error(20, "found ray count " + std::to_string(count) + ", expected at most 2^40 rays");
  LAMPYRIS_TRY(readRays(f, at, count, columnsFor(flags, extra), set));
  return set;
}

}  // namespace lampyris::rayfile
