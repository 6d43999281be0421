// sources: a list of LEDs {name, type: led, position, axis, emitter_mm, flux_lm, distribution,
// spectrum}.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <filesystem>

#include "lampyris/core/cie.h"
#include "lampyris/photometry/ray_file.h"
#include "loader_detail.h"

namespace lampyris::detail {

namespace {

Result<Spectrum> loadSourceSpectrum(LoadState& s, const YAML::Node& n, std::string& text) {
  auto m = YamlMap::from(n, s.ctx, "'spectrum'");
  if (!m) return m.error();
  Spectrum out;
  char buf[128];
  if (m->has("peak_nm")) {
    auto peak = m->positive("peak_nm");
    if (!peak) return peak.error();
    auto fwhm = m->positive("fwhm_nm");
    if (!fwhm) return fwhm.error();
    if (*peak < kCieMinNm || *peak > kCieMaxNm) return s.ctx.error(m->node("peak_nm"), "found peak_nm " + std::to_string(*peak) + ", expected a visible wavelength in 360–830 nm");
    out = Spectrum::gaussian(*peak, *fwhm);
    std::snprintf(buf, sizeof buf, "peak %.1f nm, fwhm %.1f nm", *peak, *fwhm);
  } else if (m->has("blackbody_k")) {
    auto k = m->positive("blackbody_k");
    if (!k) return k.error();
    out = Spectrum::blackbody(*k);
    std::snprintf(buf, sizeof buf, "blackbody %.0f K", *k);
  } else if (m->has("file")) {
    auto file = m->string("file");
    if (!file) return file.error();
    auto path = existingFile(s, m->node("file"), *file);
    if (!path) return path.error();
    auto spec = readSpectrumFile(*path, Spectrum::Outside::Zero);
    if (!spec) return spec.error();
    out = *spec;
    std::snprintf(buf, sizeof buf, "file %s", file->c_str());
  } else {
    return s.ctx.error(n, "found a spectrum without peak_nm, blackbody_k or file, expected one of them");
  }
  m->finish();
  if (!(spectrumToXYZ(out).Y > 0)) return s.ctx.error(n, "found a spectrum with no visible light, expected some power in 360–830 nm");
  text = buf;
  return out;
}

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
  auto m = YamlMap::from(n, s.ctx, "'distribution'");
  if (!m) return m.error();
  auto file = m->string("rayfile");
  if (!file) return file.error();
  auto path = existingFile(s, m->node("rayfile"), *file);
  if (!path) return path.error();
  m->finish();
  auto set = readRayFile(*path);
  if (!set) return set.error();
  if (set->rays.empty()) return s.ctx.error(n, "found no rays in " + *path);
  auto rs = std::make_shared<RaySource>();
  std::vector<double> weights;
  double yWeighted = 0, total = 0;
  for (const Ray& r : set->rays) {
    rs->positionMm.push_back(r.positionMm);
    rs->direction.push_back(r.direction);
    weights.push_back(std::max(0.0, r.flux));
    total += std::max(0.0, r.flux);
    if (set->hasWavelengths) {
      rs->nm.push_back(r.wavelengthNm);
      yWeighted += std::max(0.0, r.flux) * photopicV(r.wavelengthNm);
    }
  }
  if (!(total > 0)) return s.ctx.error(n, "found rays with no positive flux in " + *path);
  rs->pick = Distribution1D(weights);
  rs->meanYbar = set->hasWavelengths ? yWeighted / total : 1.0;
  if (set->hasWavelengths && !(rs->meanYbar > 0)) return s.ctx.error(n, "found ray wavelengths outside the visible range in " + *path);
  // The file's luminous flux: stated in lumens, or its rays' watts weighted by V(λ)·683.
  if (set->statedLumens) fileLumens = *set->statedLumens;
  else if (!set->fluxIsRadiometric) fileLumens = set->totalFlux;
  else if (set->hasWavelengths) fileLumens = 683.0 * yWeighted * (set->totalFlux / total);
  if (set->spectrum) src.spectrum = *set->spectrum;
  else if (set->hasWavelengths) src.spectrum = spectrumOfRays(*set);
  rs->description = "rayfile " + std::filesystem::path(*file).filename().string() + " (" + set->format + ", " +
                    std::to_string(set->rays.size()) + " rays)";
  return std::shared_ptr<const RaySource>(rs);
}

Result<std::shared_ptr<const EmissionProfile>> loadDistribution(LoadState& s, const YAML::Node& n) {
  if (n.IsScalar()) {
    if (n.Scalar() == "lambertian") return makeLambertianProfile();
    return s.ctx.error(n, "found distribution '" + n.Scalar() + "', expected lambertian, {ies: FILE}, {ldt: FILE} or {rayfile: FILE}");
  }
  auto m = YamlMap::from(n, s.ctx, "'distribution'");
  if (!m) return m.error();
  auto profile = loadTableDistribution(s, *m);
  if (!profile) return profile.error();
  m->finish();
  return profile;
}

Result<Source> loadSource(LoadState& s, const YAML::Node& n, size_t index) {
  auto m = YamlMap::from(n, s.ctx, "a source");
  if (!m) return m.error();
  Source src;
  auto name = m->string("name", "source " + std::to_string(index + 1));
  if (!name) return name.error();
  src.name = *name;
  auto type = m->string("type", "led");
  if (!type) return type.error();
  if (*type != "led") return s.ctx.error(m->node("type"), "source '" + src.name + "': found type '" + *type + "', expected led");
  auto pos = m->vec3("position");
  if (!pos) return pos.error();
  auto axis = m->vec3("axis");
  if (!axis) return axis.error();
  if (!(length(*axis) > 0)) return s.ctx.error(m->node("axis"), "source '" + src.name + "': found a zero axis, expected a direction");
  auto up = m->vec3("up", anyPerpendicular(*axis));  // extension: orientation of the die
  if (!up) return up.error();
  src.position = *pos * s.unitMm;
  if (!isFinite(src.position)) return s.ctx.error(m->node("position"), "source '" + src.name + "': found a position that is not finite in millimetres, expected coordinates within range");
  src.frame = Frame::fromZY(*axis, *up);
  if (m->has("emitter_mm")) {
    auto e = m->numbers("emitter_mm", 2);
    if (!e) return e.error();
    if ((*e)[0] < 0 || (*e)[1] < 0) return s.ctx.error(m->node("emitter_mm"), "source '" + src.name + "': found a negative emitter size, expected [w, h] ≥ 0 mm");
    src.emitterWidthMm = (*e)[0];
    src.emitterHeightMm = (*e)[1];
  }
  if (!m->has("distribution")) return s.ctx.error(n, "source '" + src.name + "': missing key 'distribution'");
  const YAML::Node dist = m->node("distribution");
  std::optional<double> fileLumens;
  if (dist.IsMap() && dist["rayfile"]) {
    auto rays = loadRaySource(s, dist, src, fileLumens);
    if (!rays) return rays.error();
    src.rays = *rays;
    if (!fileLumens && !m->has("flux_lm"))
      return s.ctx.error(n, "source '" + src.name + "': the ray file states no luminous flux, expected flux_lm");
  } else {
    auto profile = loadDistribution(s, dist);
    if (!profile) return profile.error();
    src.profile = *profile;
    // flux_lm may be left out for a table: the table's own integral (absolute photometry).
    if (const auto* table = dynamic_cast<const TabulatedProfile*>(src.profile.get())) fileLumens = table->integral();
  }
  if (m->has("flux_lm") || !fileLumens) {
    auto flux = m->number("flux_lm");
    if (!flux) return flux.error();
    if (!(*flux > 0)) return s.ctx.error(m->node("flux_lm"), "source '" + src.name + "': found flux_lm " + m->node("flux_lm").Scalar() + ", expected a positive luminous flux");
    src.fluxLm = *flux;
  } else {
    src.fluxLm = *fileLumens;
  }
  // A ray file with wavelengths or its own spectrum needs no spectrum key.
  const bool spectrumFromFile = src.rays && (!src.rays->nm.empty() || !src.spectrum.values().empty());
  if (m->has("spectrum") || !spectrumFromFile) {
    if (!m->has("spectrum")) return s.ctx.error(n, "source '" + src.name + "': missing key 'spectrum'");
    auto spectrum = loadSourceSpectrum(s, m->node("spectrum"), src.spectrumText);
    if (!spectrum) return spectrum.error();
    src.spectrum = *spectrum;
  } else {
    src.spectrumText = src.rays->nm.empty() ? "the ray file's spectrum" : "the ray file's wavelengths";
  }
  m->finish();
  return src;
}

}  // namespace

Status loadSources(LoadState& s, const YAML::Node& node) {
  if (!node.IsSequence() || node.size() == 0) return s.ctx.error(node, "found 'sources' that is not a non-empty list, expected a list of sources");
  for (size_t i = 0; i < node.size(); ++i) {
    auto src = loadSource(s, node[i], i);
    if (!src) return src.error();
    s.scene.sources.push_back(std::move(*src));
  }
  return {};
}

}  // namespace lampyris::detail
