// describeRayFile: a summary of a ray file for `lampyris info`.
#include <algorithm>
#include <cmath>

#include "lampyris/core/cie.h"
#include "lampyris/core/vec.h"
#include "lampyris/photometry/ray_file.h"
#include "ray_json.h"
#include "ray_reader.h"

namespace lampyris {
namespace {

using rayfile::num;

struct RayStats {
  Bounds3d bounds;
  Vec3d meanDirection;                                     // flux-weighted, normalised
  double minNm = INFINITY, maxNm = -INFINITY, meanNm = 0;  // flux-weighted mean
};

RayStats statistics(const RaySet& set) {
  RayStats s;
  Vec3d dir;
  double wsum = 0;
  for (const Ray& r : set.rays) {
    s.bounds.extend(r.positionMm);
    dir += r.direction * r.flux;
    if (set.hasWavelengths) {
      s.minNm = std::min(s.minNm, r.wavelengthNm);
      s.maxNm = std::max(s.maxNm, r.wavelengthNm);
      s.meanNm += r.wavelengthNm * r.flux;
      wsum += r.flux;
    }
  }
  if (wsum > 0) s.meanNm /= wsum;
  s.meanDirection = length(dir) > 0 ? normalize(dir) : dir;
  return s;
}

std::string wavelengthSummary(const RaySet& set, const RayStats& s) {
  if (set.hasWavelengths)
    return "per ray, " + num(s.minNm) + "-" + num(s.maxNm) + " nm (flux-weighted mean " + num(s.meanNm) + " nm)";
  if (set.singleWavelengthNm > 0) return "one for all rays, " + num(set.singleWavelengthNm) + " nm";
  return "none";
}

std::string spectrumSummary(const Spectrum& sp) {
  size_t peak = 0;
  for (size_t i = 0; i < sp.values().size(); ++i)
    if (sp.values()[i] > sp.values()[peak]) peak = i;
  const XYZ c = spectrumToXYZ(sp);
  return std::to_string(sp.wavelengths().size()) + " samples, " + num(sp.minNm()) + "-" + num(sp.maxNm()) +
         " nm, peak at " + num(sp.wavelengths()[peak]) + " nm, chromaticity x " + num(c.x()) + " y " + num(c.y());
}

std::string describeText(const std::string& path, const RaySet& set, const RayStats& s) {
  std::vector<std::pair<std::string, std::string>> rows = {
      {"file", path},
      {"format", set.format},
      {"rays", std::to_string(set.rays.size())},
      {"total flux", num(set.totalFlux) + " " + set.fluxUnit() + " (as stated)"},
      {"sum of ray fluxes", num(set.rayFluxSum) + " " + set.fluxUnit()}};
  if (set.statedLumens) rows.emplace_back("stated luminous flux", num(*set.statedLumens) + " lm");
  if (set.statedWatts) rows.emplace_back("stated radiant flux", num(*set.statedWatts) + " W");
  rows.emplace_back("wavelengths", wavelengthSummary(set, s));
  if (set.spectrum) rows.emplace_back("spectrum", spectrumSummary(*set.spectrum));
  rows.emplace_back("positions [mm]", s.bounds.lo.toString() + " to " + s.bounds.hi.toString());
  rows.emplace_back("mean direction", s.meanDirection.toString() + " (flux-weighted)");
  for (const auto& [k, v] : set.header) rows.emplace_back("header: " + k, v);
  for (const auto& w : set.warnings) rows.emplace_back("warning", w);
  return rayfile::alignedTable(rows);
}

std::string jsonVec(const Vec3d& v) {
  using rayfile::jsonNumber;
  return "[" + jsonNumber(v.x) + ", " + jsonNumber(v.y) + ", " + jsonNumber(v.z) + "]";
}

std::string describeJson(const std::string& path, const RaySet& set, const RayStats& s) {
  using rayfile::jsonNumber;
  std::string o = "{\n";
  auto field = [&o](const std::string& k, const std::string& v) { o += "  " + jsonEscape(k) + ": " + v + ",\n"; };
  field("file", jsonEscape(path));
  field("kind", jsonEscape("ray file"));
  field("format", jsonEscape(set.format));
  field("rays", std::to_string(set.rays.size()));
  field("flux_unit", jsonEscape(set.fluxUnit()));
  field("total_flux", jsonNumber(set.totalFlux));
  field("ray_flux_sum", jsonNumber(set.rayFluxSum));
  field("stated_lm", set.statedLumens ? jsonNumber(*set.statedLumens) : "null");
  field("stated_W", set.statedWatts ? jsonNumber(*set.statedWatts) : "null");
  field("per_ray_wavelengths", set.hasWavelengths ? "true" : "false");
  if (set.hasWavelengths) field("wavelength_range_nm", "[" + jsonNumber(s.minNm) + ", " + jsonNumber(s.maxNm) + "]");
  field("single_wavelength_nm", set.singleWavelengthNm > 0 ? jsonNumber(set.singleWavelengthNm) : "null");
  if (set.spectrum) {
    const XYZ c = spectrumToXYZ(*set.spectrum);
    field("spectrum", "{\"samples\": " + std::to_string(set.spectrum->wavelengths().size()) + ", \"range_nm\": [" +
                          jsonNumber(set.spectrum->minNm()) + ", " + jsonNumber(set.spectrum->maxNm()) +
                          "], \"x\": " + jsonNumber(c.x()) + ", \"y\": " + jsonNumber(c.y()) + "}");
  }
  field("bounds_mm", "[" + jsonVec(s.bounds.lo) + ", " + jsonVec(s.bounds.hi) + "]");
  field("mean_direction", jsonVec(s.meanDirection));
  std::string header = "{";
  for (size_t i = 0; i < set.header.size(); ++i)
    header += (i ? ", " : "") + jsonEscape(set.header[i].first) + ": " + jsonEscape(set.header[i].second);
  field("header", header + "}");
  std::string warnings = "[";
  for (size_t i = 0; i < set.warnings.size(); ++i) warnings += (i ? ", " : "") + jsonEscape(set.warnings[i]);
  o += "  \"warnings\": " + warnings + "]\n}\n";
  return o;
}

}  // namespace

Result<std::string> describeRayFile(const std::string& path, bool json) {
  LAMPYRIS_ASSIGN_OR_RETURN(auto set, readRayFile(path));
  const RayStats s = statistics(set);
  return json ? describeJson(path, set, s) : describeText(path, set, s);
}

}  // namespace lampyris
