// sources: a list of LEDs {name, type: led, position, axis, emitter_mm, flux_lm, distribution,
// spectrum}, suns (below) and emitting surfaces (load_surface_source.cpp).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <filesystem>

#include "lampyris/core/cie.h"
#include "lampyris/photometry/ray_file.h"
#include "loader_detail.h"

namespace lampyris::detail {

namespace {
// One set for the three kinds, so that a stray second kind is reported as not used.
const YamlKeys kDistributionKeys{"ies", "ldt", "rayfile"};
}  // namespace

Result<Spectrum> loadSourceSpectrum(LoadState& s, const YAML::Node& n, std::string& text, double& wattsPerLm) {
  LAMPYRIS_ASSIGN_OR_RETURN(auto m,
                            YamlMap::from(n, s.ctx, "'spectrum'", {"peak_nm", "fwhm_nm", "blackbody_k", "file"}));
  Spectrum out;
  char buf[128];
  if (m.has("peak_nm")) {
    LAMPYRIS_ASSIGN_OR_RETURN(const double peak, m.positive("peak_nm"));
    LAMPYRIS_ASSIGN_OR_RETURN(const double fwhm, m.positive("fwhm_nm"));
    if (peak < kCieMinNm || peak > kCieMaxNm)
      return s.ctx.error(m.node("peak_nm"),
                         "found peak_nm " + std::to_string(peak) + ", expected a visible wavelength in 360–830 nm");
    out = Spectrum::gaussian(peak, fwhm);
    wattsPerLm = wattsPerLumen(out);
    std::snprintf(buf, sizeof buf, "peak %.1f nm, fwhm %.1f nm", peak, fwhm);
  } else if (m.has("blackbody_k")) {
    LAMPYRIS_ASSIGN_OR_RETURN(const double k, m.positive("blackbody_k"));
    out = Spectrum::blackbody(k);
    wattsPerLm = blackbodyWattsPerLumen(k);
    std::snprintf(buf, sizeof buf, "blackbody %.0f K", k);
  } else if (m.has("file")) {
    LAMPYRIS_ASSIGN_OR_RETURN(const std::string file, m.string("file"));
    LAMPYRIS_ASSIGN_OR_RETURN(const std::string path, existingFile(s, m.node("file"), file));
    LAMPYRIS_ASSIGN_OR_RETURN(out, readSpectrumFile(path, Spectrum::Outside::Zero));
    wattsPerLm = wattsPerLumen(out);
    std::snprintf(buf, sizeof buf, "file %s", file.c_str());
  } else {
    return s.ctx.error(n, "found a spectrum without peak_nm, blackbody_k or file, expected one of them");
  }
  m.finish();
  if (!(spectrumToXYZ(out).Y > 0))
    return s.ctx.error(n, "found a spectrum with no visible light, expected some power in 360–830 nm");
  text = buf;
  return out;
}

Result<std::shared_ptr<const EmissionProfile>> loadDistribution(LoadState& s, const YAML::Node& n, bool frontOnly) {
  if (n.IsScalar()) {
    if (n.Scalar() == "lambertian") return makeLambertianProfile();
    return s.ctx.error(
        n, "found distribution '" + n.Scalar() + "', expected lambertian, {ies: FILE}, {ldt: FILE} or {rayfile: FILE}");
  }
  LAMPYRIS_ASSIGN_OR_RETURN(auto m, YamlMap::from(n, s.ctx, "'distribution'", kDistributionKeys));
  LAMPYRIS_ASSIGN_OR_RETURN(auto profile, loadTableDistribution(s, m, frontOnly));
  m.finish();
  return profile;
}

namespace {

// The relative spectral power of rays that carry their own wavelengths: their flux per 1 nm
// bin, so the camera pass's spectral nodes and the plan see the source's spectrum.
Spectrum spectrumOfRays(const RaySet& set) {
  double lo = INFINITY, hi = -INFINITY;
  for (const Ray& r : set.rays) {
    lo = std::min(lo, r.wavelengthNm);
    hi = std::max(hi, r.wavelengthNm);
  }
  lo = std::floor(lo) - 1;
  hi = std::ceil(hi) + 1;
  std::vector<double> nm, power(size_t(hi - lo) + 1, 0.0);
  for (const Ray& r : set.rays) power[size_t(std::lround(r.wavelengthNm - lo))] += std::max(0.0, r.flux);
  for (size_t i = 0; i < power.size(); ++i) nm.push_back(lo + double(i));
  return Spectrum(std::move(nm), std::move(power));
}

// {rayfile: FILE}: the rays as measured, in the source's frame (x, y = the die, z = axis).
Result<std::shared_ptr<const RaySource>> loadRaySource(LoadState& s, const YAML::Node& n, Source& src,
                                                       std::optional<double>& fileLumens) {
  LAMPYRIS_ASSIGN_OR_RETURN(auto m, YamlMap::from(n, s.ctx, "'distribution'", kDistributionKeys));
  LAMPYRIS_ASSIGN_OR_RETURN(const std::string file, m.string("rayfile"));
  LAMPYRIS_ASSIGN_OR_RETURN(const std::string path, existingFile(s, m.node("rayfile"), file));
  m.finish();
  LAMPYRIS_ASSIGN_OR_RETURN(const RaySet set, readRayFile(path));
  if (set.rays.empty()) return s.ctx.error(n, "found no rays in " + path);
  auto rs = std::make_shared<RaySource>();
  std::vector<double> weights;
  double yWeighted = 0, total = 0;
  for (const Ray& r : set.rays) {
    rs->positionMm.push_back(r.positionMm);
    rs->direction.push_back(r.direction);
    weights.push_back(std::max(0.0, r.flux));
    total += std::max(0.0, r.flux);
    if (set.hasWavelengths) {
      rs->nm.push_back(r.wavelengthNm);
      yWeighted += std::max(0.0, r.flux) * photopicV(r.wavelengthNm);
    }
  }
  if (!(total > 0)) return s.ctx.error(n, "found rays with no positive flux in " + path);
  rs->pick = Distribution1D(weights);
  rs->meanYbar = set.hasWavelengths ? yWeighted / total : 1.0;
  if (set.hasWavelengths && !(rs->meanYbar > 0))
    return s.ctx.error(n, "found ray wavelengths outside the visible range in " + path);
  // The file's luminous flux: stated in lumens, or its rays' watts weighted by V(λ)·683.
  if (set.statedLumens)
    fileLumens = *set.statedLumens;
  else if (!set.fluxIsRadiometric)
    fileLumens = set.totalFlux;
  else if (set.hasWavelengths)
    fileLumens = 683.0 * yWeighted * (set.totalFlux / total);
  if (set.spectrum)
    src.spectrum = *set.spectrum;
  else if (set.hasWavelengths)
    src.spectrum = spectrumOfRays(set);
  rs->description = "rayfile " + std::filesystem::path(file).filename().string() + " (" + set.format + ", " +
                    std::to_string(set.rays.size()) + " rays)";
  return std::shared_ptr<const RaySource>(rs);
}

// The die: position, axis, up and emitter_mm.
Status loadPlacement(LoadState& s, YamlMap& m, Source& src) {
  LAMPYRIS_ASSIGN_OR_RETURN(const Vec3d pos, m.vec3("position"));
  LAMPYRIS_ASSIGN_OR_RETURN(const Vec3d axis, m.vec3("axis"));
  if (!(length(axis) > 0))
    return s.ctx.error(m.node("axis"), "source '" + src.name + "': found a zero axis, expected a direction");
  LAMPYRIS_ASSIGN_OR_RETURN(const Vec3d up, m.vec3("up", anyPerpendicular(axis)));  // extension: orientation of the die
  src.position = pos * s.unitMm;
  if (!isFinite(src.position))
    return s.ctx.error(m.node("position"),
                       "source '" + src.name +
                           "': found a position that is not finite in millimetres, expected coordinates within range");
  src.frame = Frame::fromZY(axis, up);
  if (m.has("emitter_mm")) {
    LAMPYRIS_ASSIGN_OR_RETURN(const auto e, m.numbers("emitter_mm", 2));
    if (e[0] < 0 || e[1] < 0)
      return s.ctx.error(m.node("emitter_mm"),
                         "source '" + src.name + "': found a negative emitter size, expected [w, h] ≥ 0 mm");
    src.emitterWidthMm = e[0];
    src.emitterHeightMm = e[1];
  }
  return {};
}

// distribution and flux_lm: a table or ray file may state the flux itself.
Status loadEmission(LoadState& s, YamlMap& m, Source& src) {
  const YAML::Node& n = m.self();
  if (!m.has("distribution")) return s.ctx.error(n, "source '" + src.name + "': missing key 'distribution'");
  const YAML::Node dist = m.node("distribution");
  std::optional<double> fileLumens;
  if (dist.IsMap() && dist["rayfile"]) {
    LAMPYRIS_ASSIGN_OR_RETURN(src.rays, loadRaySource(s, dist, src, fileLumens));
    if (!fileLumens && !m.has("flux_lm"))
      return s.ctx.error(n, "source '" + src.name + "': the ray file states no luminous flux, expected flux_lm");
  } else {
    LAMPYRIS_ASSIGN_OR_RETURN(src.profile, loadDistribution(s, dist));
    // flux_lm may be left out for a table: the table's own integral (absolute photometry).
    if (const auto* table = dynamic_cast<const TabulatedProfile*>(src.profile.get())) fileLumens = table->integral();
  }
  if (m.has("flux_lm") || !fileLumens) {
    LAMPYRIS_ASSIGN_OR_RETURN(src.fluxLm, m.number("flux_lm"));
    if (!(src.fluxLm > 0))
      return s.ctx.error(m.node("flux_lm"), "source '" + src.name + "': found flux_lm " + m.node("flux_lm").Scalar() +
                                                ", expected a positive luminous flux");
  } else {
    src.fluxLm = *fileLumens;
  }
  return {};
}

// Extension: the sun {name, type: sun, direction, illuminance_lx,
// angular_diameter_deg, spectrum}; the spectrum defaults to a 5778 K blackbody.
Result<Source> loadSun(LoadState& s, YamlMap& m, Source src) {
  SunParameters sun;
  const std::string who = "source '" + src.name + "': ";
  LAMPYRIS_ASSIGN_OR_RETURN(const Vec3d dir, m.vec3("direction"));
  if (!(length(dir) > 0))
    return s.ctx.error(m.node("direction"),
                       who + "found a zero direction, expected the direction the sunlight travels");
  sun.direction = normalize(dir);
  LAMPYRIS_ASSIGN_OR_RETURN(sun.illuminanceLx, m.number("illuminance_lx"));
  if (!(sun.illuminanceLx > 0))
    return s.ctx.error(m.node("illuminance_lx"), who + "found illuminance_lx " + m.node("illuminance_lx").Scalar() +
                                                     ", expected a positive illuminance at normal incidence");
  LAMPYRIS_ASSIGN_OR_RETURN(sun.angularDiameterDeg, m.number("angular_diameter_deg", sun.angularDiameterDeg));
  if (!(sun.angularDiameterDeg > 0 && sun.angularDiameterDeg <= 10))
    return s.ctx.error(m.node("angular_diameter_deg"), who + "found angular_diameter_deg " +
                                                           m.node("angular_diameter_deg").Scalar() +
                                                           ", expected an angle in (0, 10] degrees");
  if (m.has("spectrum")) {
    LAMPYRIS_ASSIGN_OR_RETURN(src.spectrum,
                              loadSourceSpectrum(s, m.node("spectrum"), src.spectrumText, src.wattsPerLumen));
  } else {
    src.spectrum = Spectrum::blackbody(5778);
    src.wattsPerLumen = blackbodyWattsPerLumen(5778);
    src.spectrumText = "blackbody 5778 K (the sun's default)";
  }
  src.frame = Frame::fromZ(sun.direction);
  src.sun = sun;
  m.finish();
  return src;
}

Result<Source> loadSource(LoadState& s, const YAML::Node& n, size_t index) {
  if (n.IsMap() && n["type"] && n["type"].IsScalar() && n["type"].Scalar() == "surface") {
    LAMPYRIS_ASSIGN_OR_RETURN(
        auto m, YamlMap::from(n, s.ctx, "a surface source",
                              {"name", "type", "shape", "luminance_cd_m2", "flux_lm", "distribution", "spectrum"}));
    Source src;
    LAMPYRIS_ASSIGN_OR_RETURN(src.name, m.string("name", "source " + std::to_string(index + 1)));
    m.ignore("type");  // "surface"
    return loadSurfaceSource(s, m, std::move(src));
  }
  if (n.IsMap() && n["type"] && n["type"].IsScalar() && n["type"].Scalar() == "sun") {
    LAMPYRIS_ASSIGN_OR_RETURN(
        auto m, YamlMap::from(n, s.ctx, "a sun source",
                              {"name", "type", "direction", "illuminance_lx", "angular_diameter_deg", "spectrum"}));
    Source src;
    LAMPYRIS_ASSIGN_OR_RETURN(src.name, m.string("name", "source " + std::to_string(index + 1)));
    LAMPYRIS_ASSIGN_OR_RETURN(const std::string type, m.string("type"));  // read: "sun"
    (void)type;
    return loadSun(s, m, std::move(src));
  }
  LAMPYRIS_ASSIGN_OR_RETURN(auto m, YamlMap::from(n, s.ctx, "a source",
                                                  {"name", "type", "position", "axis", "up", "emitter_mm", "flux_lm",
                                                   "distribution", "spectrum", "package_mm", "package_reflectance"}));
  Source src;
  LAMPYRIS_ASSIGN_OR_RETURN(src.name, m.string("name", "source " + std::to_string(index + 1)));
  LAMPYRIS_ASSIGN_OR_RETURN(const std::string type, m.string("type", "led"));
  if (type != "led")
    return s.ctx.error(m.node("type"),
                       "source '" + src.name + "': found type '" + type + "', expected led, sun or surface");
  LAMPYRIS_TRY(loadPlacement(s, m, src));
  LAMPYRIS_TRY(loadEmission(s, m, src));
  // A ray file with wavelengths or its own spectrum needs no spectrum key.
  const bool spectrumFromFile = src.rays && (!src.rays->nm.empty() || !src.spectrum.values().empty());
  if (m.has("spectrum") || !spectrumFromFile) {
    if (!m.has("spectrum")) return s.ctx.error(n, "source '" + src.name + "': missing key 'spectrum'");
    LAMPYRIS_ASSIGN_OR_RETURN(src.spectrum,
                              loadSourceSpectrum(s, m.node("spectrum"), src.spectrumText, src.wattsPerLumen));
  } else {
    src.spectrumText = src.rays->nm.empty() ? "the ray file's spectrum" : "the ray file's wavelengths";
    src.wattsPerLumen = src.rays->nm.empty() ? wattsPerLumen(src.spectrum) : 1 / (kLumensPerWatt * src.rays->meanYbar);
  }
  LAMPYRIS_TRY(loadLedPackage(s, m, src));
  m.finish();
  return src;
}

}  // namespace

Status loadSources(LoadState& s, const YAML::Node& node) {
  if (!node.IsSequence() || node.size() == 0)
    return s.ctx.error(node, "found 'sources' that is not a non-empty list, expected a list of sources");
  for (size_t i = 0; i < node.size(); ++i) {
    LAMPYRIS_ASSIGN_OR_RETURN(auto src, loadSource(s, node[i], i));
    s.scene.sources.push_back(std::move(src));
  }
  return {};
}

}  // namespace lampyris::detail
