// EULUMDAT reader and writer (layout in eulumdat.h).
#include "lampyris/photometry/eulumdat.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "lampyris/core/text.h"
#include "photometry_text.h"

namespace lampyris {

namespace {

constexpr int kHeaderLines = 26, kLinesPerLampSet = 6, kDirectRatios = 10;

// Number of C-planes stored for a symmetry code, and the 0-based index of the first one.
struct StoredPlanes {
  long first, count;
};
StoredPlanes storedPlanes(long isym, long mc) {
  switch (isym) {
    case 1:
      return {0, 1};
    case 2:
      return {0, mc / 2 + 1};
    case 3:
      return {3 * mc / 4, mc / 2 + 1};
    case 4:
      return {0, mc / 4 + 1};
    default:
      return {0, mc};
  }
}

// Line-addressed access with messages that name the line and the field.
class Lines {
 public:
  Lines(std::vector<std::string_view> lines, std::string name, std::vector<std::string>& warnings)
      : lines_(std::move(lines)), name_(std::move(name)), warnings_(warnings) {}
  [[nodiscard]] size_t size() const { return lines_.size(); }
  [[nodiscard]] Error error(int n, const std::string& message) const { return makeError(name_, n, message); }
  [[nodiscard]] std::string text(int n) const { return std::string(trim(lines_[size_t(n - 1)])); }
  Status number(int n, const std::string& what, double& out) {
    std::string s = text(n);
    auto v = parseDouble(s);
    if (!v && std::count(s.begin(), s.end(), ',') == 1 && s.find('.') == std::string::npos) {
      std::replace(s.begin(), s.end(), ',', '.');
      v = parseDouble(s);
      if (v && !commaNoted_) {
        warnings_.push_back("line " + std::to_string(n) + ": decimal comma read as a decimal point");
        commaNoted_ = true;
      }
    }
    if (!v || !std::isfinite(*v))
      return makeError(name_, n, "found '" + text(n) + "', expected " + what + " (a number)");
    out = *v;
    return {};
  }
  Status integer(int n, const std::string& what, long lo, long hi, long& out) {
    double v = 0;
    LAMPYRIS_TRY(number(n, what, v));
    if (!(v == std::floor(v) && v >= double(lo) && v <= double(hi)))
      return makeError(name_, n,
                       "found " + text(n) + ", expected " + what + ": an integer from " + std::to_string(lo) + " to " +
                           std::to_string(hi));
    out = long(v);
    return {};
  }

 private:
  std::vector<std::string_view> lines_;
  std::string name_;
  std::vector<std::string>& warnings_;
  bool commaNoted_ = false;
};

struct Counts {
  long ityp = 0, isym = 0, mc = 0, ng = 0, sets = 0;
};

Result<Counts> readCounts(Lines& in, const std::string& name) {
  Counts c;
  if (in.size() < size_t(kHeaderLines))
    return makeError(name, int(in.size()),
                     "found end of file after " + std::to_string(in.size()) +
                         " lines, expected at least the 26 header lines of an EULUMDAT file");
  LAMPYRIS_TRY(in.integer(2, "the type indicator Ityp", 0, 3, c.ityp));
  LAMPYRIS_TRY(in.integer(3, "the symmetry indicator Isym", 0, 4, c.isym));
  LAMPYRIS_TRY(in.integer(4, "the number of C-planes Mc", 1, 3600, c.mc));
  LAMPYRIS_TRY(in.integer(6, "the number of intensities per C-plane Ng", 2, 3600, c.ng));
  LAMPYRIS_TRY(in.integer(26, "the number of lamp sets", 1, 50, c.sets));
  const long divisor = c.isym == 2 ? 2 : (c.isym == 3 || c.isym == 4) ? 4 : 1;
  if (c.mc % divisor != 0)
    return makeError(name, 4,
                     "found Mc = " + std::to_string(c.mc) + ", expected a multiple of " + std::to_string(divisor) +
                         " for Isym " + std::to_string(c.isym));
  return c;
}

std::string lineBudget(const Counts& c, long planes) {
  return "26 header + 6 x " + std::to_string(c.sets) + " lamp sets + 10 direct ratios + " + std::to_string(c.mc) +
         " C-angles + " + std::to_string(c.ng) + " gamma angles + " + std::to_string(planes) + " x " +
         std::to_string(c.ng) + " intensities for Isym " + std::to_string(c.isym);
}

Status readAngleList(Lines& in, int firstLine, long n, const char* what, std::vector<double>& out) {
  out.resize(size_t(n));
  for (long i = 0; i < n; ++i) {
    const int line = firstLine + int(i);
    LAMPYRIS_TRY(in.number(line, std::string(what) + " " + std::to_string(i + 1), out[size_t(i)]));
    if (i > 0 && !(out[size_t(i)] > out[size_t(i) - 1]))
      return in.error(line, "found " + std::string(what) + " " + in.text(line) + " after " + in.text(line - 1) +
                                ", expected increasing angles");
  }
  return {};
}

// Where each part of the file starts (1-based lines), from the counts.
struct Layout {
  int lampLine = 0, drLine = 0, cLine = 0, gLine = 0, iLine = 0;
  long lines = 0;  // the whole file
};

Layout layoutOf(const Counts& c, const StoredPlanes& planes) {
  Layout l;
  l.lampLine = kHeaderLines + 1;
  l.drLine = l.lampLine + kLinesPerLampSet * int(c.sets);
  l.cLine = l.drLine + kDirectRatios;
  l.gLine = l.cLine + int(c.mc);
  l.iLine = l.gLine + int(c.ng);
  l.lines = l.iLine - 1 + planes.count * c.ng;
  return l;
}

// Header numbers and lamp sets: the first set's flux (lm), the LOR (%) and the conversion factor.
struct LampData {
  double flux = 0, lorPercent = 0, conversion = 1;
};

Result<LampData> readLampData(Lines& in, const Counts& c, const Layout& l, std::vector<std::string>& warnings) {
  LampData d;
  double dff = 0;
  LAMPYRIS_TRY(in.number(22, "the downward flux fraction DFF (%)", dff));
  LAMPYRIS_TRY(in.number(23, "the light output ratio LORL (%)", d.lorPercent));
  LAMPYRIS_TRY(in.number(24, "the conversion factor for luminous intensities", d.conversion));
  LAMPYRIS_TRY(in.number(l.lampLine + 2, "the total luminous flux of lamp set 1 (lm)", d.flux));
  if (!(d.flux > 0))
    return in.error(l.lampLine + 2, "found " + in.text(l.lampLine + 2) + ", expected a positive lamp flux (lm)");
  if (!(d.lorPercent >= 0 && d.lorPercent <= 100))
    warnings.push_back("line 23: light output ratio " + in.text(23) + " % is outside 0-100");
  if (!(d.conversion > 0)) {
    warnings.push_back("line 24: conversion factor " + in.text(24) + " is not positive; 1 used");
    d.conversion = 1;
  }
  if (c.sets > 1) warnings.push_back(std::to_string(c.sets) + " lamp sets; intensities scaled to set 1's flux");
  for (int s = 0; s < c.sets; ++s) {
    double v = 0;
    LAMPYRIS_TRY(in.number(l.lampLine + 6 * s + 2, "the flux of lamp set " + std::to_string(s + 1), v));
    LAMPYRIS_TRY(in.number(l.lampLine + 6 * s + 5, "the wattage of lamp set " + std::to_string(s + 1), v));
  }
  for (int i = 0; i < kDirectRatios; ++i) {
    double dr = 0;
    LAMPYRIS_TRY(in.number(l.drLine + i, "direct ratio " + std::to_string(i + 1) + " of 10", dr));
  }
  return d;
}

// The stored planes' intensities in cd (`scale` from cd/klm) and their C-angles, turned so that
// the angles increase.
Status readIntensities(Lines& in, const Counts& c, const Layout& l, const StoredPlanes& planes,
                       const std::vector<double>& cAngles, double scale, PhotometricTable& t) {
  const size_t ng = size_t(c.ng);
  t.candela.resize(size_t(planes.count) * ng);
  double quantum = 0;
  for (long p = 0; p < planes.count; ++p)
    for (long g = 0; g < c.ng; ++g) {
      const int line = l.iLine + int(p * c.ng + g);
      double v = 0;
      LAMPYRIS_TRY(in.number(line, "an intensity (cd/klm)", v));
      if (v < 0) return in.error(line, "found " + in.text(line) + ", expected an intensity >= 0");
      if (v != 0) quantum = std::max(quantum, decimalQuantum(in.text(line)));
      t.candela[size_t(p) * ng + size_t(g)] = v * scale;
    }
  t.candelaQuantum = quantum * scale;
  for (long p = 0; p < planes.count; ++p) t.horizontalDeg.push_back(cAngles[size_t((planes.first + p) % c.mc)]);
  if (c.isym == 3) {
    // Stored C270 … 0 … C90: mirror each plane through C ↦ 180 − C (giving 270 … 180 … 90) and
    // take them in reverse so the angles increase from 90 to 270.
    std::vector<double> h, cd;
    for (long p = planes.count - 1; p >= 0; --p) {
      h.push_back(std::fmod(540 - t.horizontalDeg[size_t(p)], 360));
      cd.insert(cd.end(), t.candela.begin() + p * c.ng, t.candela.begin() + (p + 1) * c.ng);
    }
    t.horizontalDeg = h;
    t.candela = cd;
  }
  if (c.isym == 1) t.horizontalDeg = {0};
  return {};
}

void addKeywords(const Lines& in, int lampLine, PhotometricTable& t) {
  const char* names[] = {"COMPANY", "ITYP",   "ISYM",      "MC",     "DC",       "NG",
                         "DG",      "REPORT", "LUMINAIRE", "LUMCAT", "FILENAME", "DATE"};
  for (int i = 0; i < 12; ++i) t.keywords.emplace_back(names[i], in.text(i + 1));
  t.keywords.emplace_back("DFF_PERCENT", in.text(22));
  t.keywords.emplace_back("LORL_PERCENT", in.text(23));
  t.keywords.emplace_back("CONVERSION_FACTOR", in.text(24));
  t.keywords.emplace_back("TILT_DEG", in.text(25));
  t.keywords.emplace_back("LAMPS", in.text(lampLine) + " x " + in.text(lampLine + 1) + ", " + in.text(lampLine + 2) +
                                       " lm, " + in.text(lampLine + 5) + " W");
}

}  // namespace

Result<PhotometricTable> parseEulumdat(const std::string& rawText, const std::string& name) {
  PhotometricTable t;
  t.type = PhotometricType::C;
  t.format = "EULUMDAT";
  const std::string text = cleanText(rawText, t.warnings);
  std::vector<std::string_view> raw = splitLines(text);
  while (!raw.empty() && trim(raw.back()).empty()) raw.pop_back();
  if (raw.empty()) return makeError(name, 1, "found an empty file, expected an EULUMDAT header");
  Lines in(raw, name, t.warnings);
  LAMPYRIS_ASSIGN_OR_RETURN(const Counts c, readCounts(in, name));
  const StoredPlanes planes = storedPlanes(c.isym, c.mc);
  const Layout l = layoutOf(c, planes);
  if (long(in.size()) < l.lines)
    return makeError(name, int(in.size()),
                     "found end of file after " + std::to_string(in.size()) + " lines, expected " +
                         std::to_string(l.lines) + " lines (" + lineBudget(c, planes.count) + ")");
  if (long(in.size()) > l.lines)
    return makeError(name, int(l.lines + 1),
                     "found '" + in.text(int(l.lines + 1)) + "', expected end of file after " +
                         std::to_string(l.lines) + " lines (" + lineBudget(c, planes.count) + ")");
  LAMPYRIS_ASSIGN_OR_RETURN(const LampData lamp, readLampData(in, c, l, t.warnings));
  std::vector<double> cAngles, gAngles;
  LAMPYRIS_TRY(readAngleList(in, l.cLine, c.mc, "C-angle", cAngles));
  LAMPYRIS_TRY(readAngleList(in, l.gLine, c.ng, "gamma angle", gAngles));
  if (cAngles.front() != 0 || cAngles.back() >= 360)
    return makeError(name, l.cLine,
                     "found C-angles from " + formatShortest(cAngles.front()) + " to " +
                         formatShortest(cAngles.back()) + ", expected them to start at 0 and stay below 360");
  t.verticalDeg = gAngles;
  LAMPYRIS_TRY(readIntensities(in, c, l, planes, cAngles, (lamp.flux / 1000.0) * lamp.conversion, t));  // cd/klm → cd
  t.statedLumens = lamp.flux;
  t.lightOutputRatio = lamp.lorPercent / 100.0;
  addKeywords(in, l.lampLine, t);
  if (const std::string shape = checkTableShape(t); !shape.empty())
    return makeError(name, l.cLine, shape + " (C-planes kept by Isym " + std::to_string(c.isym) + ")");
  return t;
}

Result<PhotometricTable> readEulumdat(const std::string& path) {
  LAMPYRIS_ASSIGN_OR_RETURN(auto text, readWholeFile(path));
  return parseEulumdat(text, path);
}

namespace {

// Every C-angle of the full circle implied by the table's symmetry, and the symmetry code.
Result<std::pair<std::vector<double>, long>> fullCircle(const PhotometricTable& t) {
  const std::vector<double>& h = t.horizontalDeg;
  std::vector<double> full;
  long isym = 0;
  auto add = [&](double a) {
    a = std::fmod(a + 720.0, 360.0);
    full.push_back(a);
  };
  switch (t.symmetry()) {
    case HorizontalSymmetry::Rotational:
      isym = 1;
      for (int i = 0; i < 24; ++i) full.push_back(15.0 * i);
      break;
    case HorizontalSymmetry::Quadrant:
      isym = 4;
      for (double a : h) {
        add(a);
        add(180 - a);
        add(180 + a);
        add(360 - a);
      }
      break;
    case HorizontalSymmetry::PlaneC0C180:
      isym = 2;
      for (double a : h) {
        add(a);
        add(360 - a);
      }
      break;
    case HorizontalSymmetry::PlaneC90C270:
      isym = 3;
      for (double a : h) {
        add(a);
        add(180 - a);
      }
      break;
    default:
      if (h.back() == 360 && t.candela.size() >= 2 * t.verticalDeg.size()) {
        const size_t nv = t.verticalDeg.size();
        if (!std::equal(t.candela.begin(), t.candela.begin() + long(nv), t.candela.end() - long(nv)))
          return Error{
              "", 0, 0,
              "found a 360 deg plane that differs from the 0 deg plane, expected them equal (EULUMDAT stores C < 360)"};
      }
      for (double a : h)
        if (a < 360) full.push_back(a);
  }
  std::sort(full.begin(), full.end());
  full.erase(std::unique(full.begin(), full.end()), full.end());
  return std::pair{full, isym};
}

std::string stepOf(const std::vector<double>& a) {
  if (a.size() < 2) return "0";
  const double d = a[1] - a[0];
  for (size_t i = 1; i < a.size(); ++i)
    if (std::abs((a[i] - a[i - 1]) - d) > 1e-9) return "0";
  return formatShortest(d);
}

// Fraction of the table's flux below the horizontal (γ < 90°).
double downwardFraction(const PhotometricTable& t) {
  const double total = t.integratedLumens();
  if (!(total > 0) || t.verticalDeg.back() <= 90) return 1;
  if (t.verticalDeg.front() >= 90) return 0;
  // Bilinear interpolation is linear along γ, so a node at 90° changes nothing; cut there.
  PhotometricTable down = t;
  down.verticalDeg.clear();
  down.candela.clear();
  for (double v : t.verticalDeg)
    if (v < 90) down.verticalDeg.push_back(v);
  down.verticalDeg.push_back(90);
  for (double h : t.horizontalDeg)
    for (double v : down.verticalDeg) down.candela.push_back(t.intensityAt(h, v));
  return down.integratedLumens() / total;
}

}  // namespace

Result<std::string> writeEulumdat(const PhotometricTable& t, const EulumdatWriteOptions& o) {
  if (t.type != PhotometricType::C)
    return Error{"", 0, 0,
                 "found a type " + toString(t.type) + " table, expected type C (EULUMDAT holds C-gamma tables only)"};
  if (const std::string shape = checkTableShape(t); !shape.empty()) return Error{"", 0, 0, shape};
  LAMPYRIS_ASSIGN_OR_RETURN(auto circle, fullCircle(t));
  const auto& [full, isym] = circle;
  const long mc = long(full.size());
  const StoredPlanes planes = storedPlanes(isym, mc);
  // The stored planes must be exactly the table's planes (Isym 3: mirrored, see eulumdat.h).
  std::vector<double> stored;
  for (long p = 0; p < planes.count; ++p) stored.push_back(full[size_t((planes.first + p) % mc)]);
  if (isym == 3) {
    for (double& a : stored) a = std::fmod(180 - a + 360, 360);
    std::reverse(stored.begin(), stored.end());
  }
  if (isym != 1 &&
      stored != std::vector<double>(t.horizontalDeg.begin(), t.horizontalDeg.begin() + long(stored.size())))
    return Error{"", 0, 0,
                 "found horizontal angles that do not fill the C-planes of Isym " + std::to_string(isym) +
                     " evenly, expected the same number of planes in each quadrant"};
  const double flux = t.statedLumens > 0 ? t.statedLumens : 1000.0;
  const double lor =
      o.lightOutputRatio >= 0 ? o.lightOutputRatio : (t.lightOutputRatio >= 0 ? t.lightOutputRatio : 1.0);
  std::string out;
  auto line = [&](const std::string& s) { out += s + "\r\n"; };
  line(o.company);
  line(isym == 1 ? "1" : "3");
  line(std::to_string(isym));
  line(std::to_string(mc));
  line(stepOf(full));
  line(std::to_string(t.verticalDeg.size()));
  line(stepOf(t.verticalDeg));
  line("Lampyris");
  line(o.luminaireName);
  line("");
  line("lampyris.ldt");
  line(o.date);
  for (int i = 13; i <= 21; ++i) line("0");  // luminaire and luminous-area dimensions unknown
  line(formatShortest(100 * downwardFraction(t)));
  line(formatShortest(100 * lor));
  line("1");  // conversion factor
  line("0");  // tilt during measurement
  line("1");  // one lamp set
  line("1");
  line("Lampyris source");
  line(formatShortest(flux));
  line("");
  line("");
  line("0");
  for (int i = 0; i < kDirectRatios; ++i) line("0");  // direct ratios not computed
  for (double a : full) line(formatShortest(a));
  for (double v : t.verticalDeg) line(formatShortest(v));
  const double scale = flux / 1000.0;
  for (long p = 0; p < planes.count; ++p) {
    const size_t ih = isym == 3 ? size_t(planes.count - 1 - p) : size_t(p);
    for (size_t iv = 0; iv < t.verticalDeg.size(); ++iv) line(formatShortest(t.candela[t.index(ih, iv)] / scale));
  }
  return out;
}

}  // namespace lampyris
