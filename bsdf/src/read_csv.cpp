// CSV tables: the scene file's (docs/scene-file.md, `materials`) and the goniometric in-plane spectral CSV.
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

#include "lampyris/bsdf/measured.h"
#include "reader_util.h"
#include "scatter_grid.h"

namespace lampyris {

namespace detail {

void appendBlockPoints(const ScatterBlock& b, std::vector<MeasuredPoint>* points) {
  ScatterBlock copy = b;
  copy.planeSymmetric = false;  // only the measured columns
  const ScatterGrid g = expandBlock(copy);
  const double thetaO = b.thetaIDeg * std::numbers::pi / 180;
  const size_t na = b.azimuthDeg.size();
  for (size_t i = 0; i < b.polarDeg.size(); ++i)
    for (size_t j = 0; j < na; ++j) {
      if (b.frame == GridFrame::Specular && b.polarDeg[i] == 0 && j > 0) continue;  // the pole, once
      const double p = b.polarDeg[i] * std::numbers::pi / 180, a = b.azimuthDeg[j] * std::numbers::pi / 180;
      const Vec3d w = gridDirection(g, thetaO, p, a);
      if (!onScatterSide(g, w)) continue;
      const double thetaS = std::acos(std::clamp(w.z, -1.0, 1.0)) * 180 / std::numbers::pi;
      double phiS = std::atan2(w.y, w.x) * 180 / std::numbers::pi;
      if (phiS < 0) phiS += 360;
      points->push_back({b.thetaIDeg, thetaS, phiS, b.values[i * na + j], b.nm});
    }
}

}  // namespace detail

namespace {

double key(double v) { return std::round(v * 1e6) / 1e6; }

struct CsvRow {
  double thetaI, phiI, thetaS, phiS, value, nm;
  int line;
};

// Groups rows of one (wavelength, incidence, side) into a grid block; every θs × φs pair must
// be present exactly once.
Result<ScatterBlock> gridOf(const std::vector<CsvRow>& rows, const std::string& file) {
  ScatterBlock b;
  b.thetaIDeg = rows.front().thetaI;
  b.nm = rows.front().nm;
  b.transmission = rows.front().thetaS > 90;
  b.frame = GridFrame::Normal;
  b.line = rows.front().line;
  std::set<double> polar, azimuth;
  std::map<std::pair<double, double>, const CsvRow*> cells;
  for (const auto& r : rows) {
    const double p = key(b.transmission ? 180 - r.thetaS : r.thetaS);
    double a = std::fmod(r.phiS - r.phiI, 360.0);
    if (a < 0) a += 360;
    a = key(a);
    if (key(a) == 360) a = 0;
    polar.insert(p);
    azimuth.insert(a);
    if (!cells.emplace(std::make_pair(p, a), &r).second)
      return makeError(file, r.line,
                       "found a second value at theta_s " + std::to_string(r.thetaS) + "°, phi_s " +
                           std::to_string(r.phiS) + "° for theta_i " + std::to_string(r.thetaI) +
                           "°, expected one per direction");
  }
  b.polarDeg.assign(polar.begin(), polar.end());
  b.azimuthDeg.assign(azimuth.begin(), azimuth.end());
  if (b.polarDeg.size() < 2)
    return makeError(file, b.line,
                     "found 1 theta_s at theta_i " + std::to_string(b.thetaIDeg) + "°, expected at least 2");
  for (double p : b.polarDeg)
    for (double a : b.azimuthDeg) {
      const auto it = cells.find({p, a});
      if (it == cells.end())
        return makeError(file, rows.back().line,
                         "found " + std::to_string(rows.size()) + " values at theta_i " + std::to_string(b.thetaIDeg) +
                             "°, expected the full grid of " + std::to_string(polar.size()) + " theta_s × " +
                             std::to_string(azimuth.size()) + " phi_s (missing theta_s " +
                             std::to_string(b.transmission ? 180 - p : p) + "°, phi_s " + std::to_string(a) +
                             "° relative to phi_i)");
      b.values.push_back(it->second->value);
    }
  b.planeSymmetric = b.azimuthDeg.back() <= 180 + 1e-9;
  return b;
}

}  // namespace

Result<MeasuredTable> readBsdfCsv(const std::string& path) {
  LAMPYRIS_ASSIGN_OR_RETURN(auto text, readWholeFile(path));
  const auto lines = splitLines(text);
  size_t li = 0;
  while (li < lines.size() && trim(lines[li]).empty()) ++li;
  if (li == lines.size())
    return makeError(
        path, 1,
        "found an empty file, expected the header theta_i_deg,phi_i_deg,theta_s_deg,phi_s_deg,value[,wavelength_nm]");
  std::vector<std::string> header;
  for (auto h : splitAny(lines[li], ",", false)) header.push_back(toLower(trim(h)));
  const std::vector<std::string> expected{"theta_i_deg", "phi_i_deg", "theta_s_deg", "phi_s_deg", "value"};
  const bool spectral = header.size() == 6 && header[5] == "wavelength_nm";
  if (!(header.size() == 5 || spectral) || !std::equal(expected.begin(), expected.end(), header.begin()))
    return makeError(path, int(li) + 1,
                     "found header " + detail::quoted(trim(lines[li])) +
                         ", expected theta_i_deg,phi_i_deg,theta_s_deg,phi_s_deg,value[,wavelength_nm]");
  const size_t columns = header.size();

  std::map<std::tuple<double, double, bool>, std::vector<CsvRow>> groups;  // (nm, θi, transmitted)
  for (++li; li < lines.size(); ++li) {
    const auto line = trim(lines[li]);
    if (line.empty() || line.front() == '#') continue;
    const int ln = int(li) + 1;
    const auto fields = splitAny(line, ",", false);
    if (fields.size() != columns)
      return makeError(path, ln,
                       "found " + std::to_string(fields.size()) + " fields, expected " + std::to_string(columns));
    double v[6] = {0, 0, 0, 0, 0, 0};
    const char* names[6] = {"theta_i_deg", "phi_i_deg", "theta_s_deg", "phi_s_deg", "value", "wavelength_nm"};
    for (size_t c = 0; c < columns; ++c) {
      LAMPYRIS_ASSIGN_OR_RETURN(auto x, c == 4 ? detail::bsdfValue(fields[c], path, ln)
                                               : detail::finiteNumber(fields[c], path, ln, names[c]));
      v[c] = x;
    }
    LAMPYRIS_TRY(detail::angleInRange(v[0], 0, 89.999, path, ln, "theta_i_deg"));
    LAMPYRIS_TRY(detail::angleInRange(v[1], -360, 360, path, ln, "phi_i_deg"));
    LAMPYRIS_TRY(detail::angleInRange(v[2], 0, 180, path, ln, "theta_s_deg"));
    LAMPYRIS_TRY(detail::angleInRange(v[3], -360, 360, path, ln, "phi_s_deg"));
    if (spectral && !(v[5] > 0))
      return makeError(path, ln, "found wavelength_nm " + std::string(trim(fields[5])) + ", expected a wavelength > 0");
    if (v[2] == 90) continue;  // grazing: no projected area, no information
    const CsvRow row{v[0], v[1], v[2], v[3], v[4], spectral ? v[5] : 0.0, ln};
    groups[{row.nm, key(row.thetaI), row.thetaS > 90}].push_back(row);
  }
  if (groups.empty()) return makeError(path, int(lines.size()), "found no data rows, expected at least one incidence");
  MeasuredTable t;
  t.file = path;
  t.format = "csv";
  t.notes.push_back("contract CSV: BSDF in 1/sr, azimuths relative to phi_i, no TIS normalisation");
  for (const auto& [k, rows] : groups) {
    LAMPYRIS_ASSIGN_OR_RETURN(auto b, gridOf(rows, path));
    detail::appendBlockPoints(b, &t.points);
    t.blocks.push_back(std::move(b));
  }
  return t;
}

namespace {

// One incidence of a goniometric CSV: the signed measure angles and, per angle, a value per
// wavelength (BSDF, 1/sr); `line` is where it starts.
struct Profile {
  std::vector<double> measure;
  std::vector<std::vector<double>> values;
  int line = 0;
};

// The wavelength columns of "Incident_angle,Measure_angle, 390nm , ...".
Result<std::vector<double>> goniometricWavelengths(const std::string& path, std::string_view headerLine) {
  const auto header = splitAny(headerLine, ",", false);
  if (header.size() < 3 || toLower(trim(header[0])) != "incident_angle" || toLower(trim(header[1])) != "measure_angle")
    return makeError(
        path, 1,
        "found header " + detail::quoted(trim(headerLine)) + ", expected Incident_angle,Measure_angle,<nm>nm,...");
  std::vector<double> nms;
  for (size_t c = 2; c < header.size(); ++c) {
    std::string h = toLower(trim(header[c]));
    if (h.size() > 2 && h.substr(h.size() - 2) == "nm") h = std::string(trim(h.substr(0, h.size() - 2)));
    const auto nm = parseDouble(h);
    if (!nm || !(*nm > 0))
      return makeError(path, 1,
                       "found column " + detail::quoted(trim(header[c])) + ", expected a wavelength like '550nm'");
    nms.push_back(*nm);
  }
  return nms;
}

// The data rows, grouped by incidence.
Result<std::map<double, Profile>> goniometricProfiles(const std::string& path,
                                                      const std::vector<std::string_view>& lines, size_t fields) {
  std::map<double, Profile> profiles;
  for (size_t li = 1; li < lines.size(); ++li) {
    const auto line = trim(lines[li]);
    if (line.empty()) continue;
    const int ln = int(li) + 1;
    const auto f = splitAny(line, ",", false);
    if (f.size() != fields)
      return makeError(path, ln, "found " + std::to_string(f.size()) + " fields, expected " + std::to_string(fields));
    LAMPYRIS_ASSIGN_OR_RETURN(const double inc, detail::finiteNumber(f[0], path, ln, "Incident_angle"));
    LAMPYRIS_ASSIGN_OR_RETURN(const double m, detail::finiteNumber(f[1], path, ln, "Measure_angle"));
    LAMPYRIS_TRY(detail::angleInRange(inc, 0, 89.999, path, ln, "Incident_angle"));
    LAMPYRIS_TRY(detail::angleInRange(m, -90, 90, path, ln, "Measure_angle"));
    Profile& p = profiles[inc];
    if (p.line == 0) p.line = ln;
    if (!p.measure.empty() && !(m > p.measure.back()))
      return makeError(path, ln,
                       "found Measure_angle " + std::to_string(m) + " after " + std::to_string(p.measure.back()) +
                           ", expected increasing angles per incidence");
    p.measure.push_back(m);
    std::vector<double> row;
    for (size_t c = 2; c < f.size(); ++c) {
      LAMPYRIS_ASSIGN_OR_RETURN(const double v, detail::bsdfValue(f[c], path, ln));
      row.push_back(v / std::numbers::pi);  // reflectance factor → BSDF in 1/sr
    }
    p.values.push_back(std::move(row));
  }
  if (profiles.empty())
    return makeError(path, int(lines.size()), "found no data rows, expected at least one incidence");
  return profiles;
}

// Zeros flanked by non-zero values (the source arm's shadow) replaced by interpolation along
// the profile; `measured[k]` is false where a value was filled. Returns how many were.
size_t fillShadow(const std::vector<double>& measure, std::vector<double>& v, std::vector<bool>& measured) {
  measured.assign(v.size(), true);
  size_t filled = 0;
  for (size_t k = 0; k < v.size(); ++k) {
    if (v[k] > 0) continue;
    size_t lo = k, hi = k;
    while (lo > 0 && !(v[lo] > 0)) --lo;
    while (hi + 1 < v.size() && !(v[hi] > 0)) ++hi;
    if (!(v[lo] > 0) || !(v[hi] > 0)) continue;  // a zero at an end is a real zero
    const double s = (measure[k] - measure[lo]) / (measure[hi] - measure[lo]);
    v[k] = v[lo] * (1 - s) + v[hi] * s;
    measured[k] = false;
    ++filled;
  }
  return filled;
}

// The hemisphere about the specular direction from the two in-plane sides of one profile `v`.
ScatterBlock specularBlock(double inc, const Profile& p, const std::vector<double>& v, double nm) {
  auto profileAt = [&](double m, bool* inside) {
    *inside = m >= p.measure.front() && m <= p.measure.back();
    if (!*inside) return 0.0;
    const auto it = std::lower_bound(p.measure.begin(), p.measure.end(), m);
    const size_t hi = std::min(size_t(it - p.measure.begin()), p.measure.size() - 1);
    if (hi == 0 || p.measure[hi] == m) return v[hi];
    const double s = (m - p.measure[hi - 1]) / (p.measure[hi] - p.measure[hi - 1]);
    return v[hi - 1] * (1 - s) + v[hi] * s;
  };
  ScatterBlock b;
  b.thetaIDeg = inc;
  b.nm = nm;
  b.frame = GridFrame::Specular;
  b.azimuthDeg = {0, 180};
  b.planeSymmetric = true;
  b.line = p.line;
  std::set<double> radii;
  for (double m : p.measure) radii.insert(key(std::abs(m - inc)));
  for (double r : radii) {
    bool in0, in1;
    double toNormal = profileAt(inc - r, &in0), toGrazing = profileAt(inc + r, &in1);
    if (!in0) toNormal = toGrazing;
    if (!in1) toGrazing = toNormal;
    b.polarDeg.push_back(r);
    b.values.push_back(toNormal);
    b.values.push_back(toGrazing);
  }
  return b;
}

}  // namespace

// The goniometric in-plane CSV: "Incident_angle,Measure_angle, 390nm , ...". A measure angle
// is signed: positive on the specular side (φs = 180°), negative on the incidence side. The
// values are read as reflectance factors (the BRDF relative to the ideal white diffuser,
// π·f): their diffuse plateau of 0.96 would otherwise reflect three times what it receives.
// The full hemisphere is built around the specular direction (a Specular grid with azimuths
// 0° and 180°, the two in-plane sides, blended linearly in between), as Ansys' 2-D BRDF
// converter does. Zeros flanked by non-zero values are the shadow of the source arm near
// retro-reflection: they are filled by interpolation along the profile, with a warning.
Result<MeasuredTable> readGoniometricCsv(const std::string& path) {
  LAMPYRIS_ASSIGN_OR_RETURN(const std::string text, readWholeFile(path));
  const auto lines = splitLines(text);
  if (lines.empty())
    return makeError(path, 1, "found an empty file, expected the header Incident_angle,Measure_angle,<nm>nm,...");
  LAMPYRIS_ASSIGN_OR_RETURN(const std::vector<double> nms, goniometricWavelengths(path, lines[0]));
  LAMPYRIS_ASSIGN_OR_RETURN(const auto profiles, goniometricProfiles(path, lines, nms.size() + 2));
  MeasuredTable t;
  t.file = path;
  t.format = "goniometric-csv";
  t.notes.push_back(
      "in-plane goniometric CSV: values read as reflectance factors (π·BRDF); hemisphere built about the specular "
      "direction from the two in-plane sides");
  for (const auto& [inc, p] : profiles) {
    if (p.measure.size() < 3)
      return makeError(path, p.line,
                       "found " + std::to_string(p.measure.size()) + " angles at incidence " + std::to_string(inc) +
                           "°, expected at least 3");
    for (size_t c = 0; c < nms.size(); ++c) {
      // The profile at this wavelength, gaps filled.
      std::vector<double> v(p.measure.size());
      for (size_t k = 0; k < v.size(); ++k) v[k] = p.values[k][c];
      std::vector<bool> measured;
      const size_t filled = fillShadow(p.measure, v, measured);
      if (filled > 0 && c == 0) {
        std::ostringstream w;
        w << path << ": incidence " << inc << "°: " << filled
          << " zero value(s) inside the profile taken as the source arm's shadow and filled by interpolation";
        t.warnings.push_back(w.str());
      }
      const ScatterBlock b = specularBlock(inc, p, v, nms.size() > 1 ? nms[c] : 0.0);
      t.blocks.push_back(b);
      for (size_t k = 0; k < v.size(); ++k)
        if (measured[k]) t.points.push_back({inc, std::abs(p.measure[k]), p.measure[k] >= 0 ? 180.0 : 0.0, v[k], b.nm});
    }
  }
  return t;
}

}  // namespace lampyris
