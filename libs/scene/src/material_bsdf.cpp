// The one factory of the analytic materials: parameters → checked → BSDF. The loader fills the
// parameters from the scene file and calls it; the Python API calls it again after an edit.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string_view>

#include "lampyris/core/text.h"

#include "lampyris/bsdf/models.h"
#include "lampyris/scene/scene.h"

namespace lampyris {

namespace {

double smallest(const Spectrum& s) {
  if (s.isConstant()) return s(550);
  return *std::min_element(s.values().begin(), s.values().end());
}

// A reflectance or transmittance: every value in [0, 1].
Status checkFactor(const Material& m, const Spectrum& s, const char* key) {
  const double lo = smallest(s), hi = s.isConstant() ? s(550) : s.maxValue();
  if (lo < 0 || hi > 1 + 1e-9 || !std::isfinite(lo) || !std::isfinite(hi))
    return Error{"", 0, 0,
                 "material '" + m.name + "': found " + key + " " +
                     (s.isConstant() ? toShortString(hi) : "from " + toShortString(lo) + " to " + toShortString(hi)) +
                     ", expected a value in [0, 1]"};
  return {};
}

Status checkAtLeast(const Material& m, double v, double lo, bool strictly, const char* key, const char* expected) {
  if (std::isfinite(v) && (strictly ? v > lo : v >= lo)) return {};
  return Error{"", 0, 0, "material '" + m.name + "': found " + key + " " + toShortString(v) + ", expected " + expected};
}

Status checkDielectric(const Material& m) {
  const double n = smallest(m.ior);
  if (!(n >= 1))
    return Error{"", 0, 0,
                 "material '" + m.name + "': found ior " + toShortString(n) + ", expected a refractive index ≥ 1"};
  LAMPYRIS_TRY(checkAtLeast(m, m.parameters.alpha, 0, false, "alpha", "a roughness ≥ 0 (0: smooth)"));
  LAMPYRIS_TRY(
      checkAtLeast(m, smallest(m.medium.absorptionPerMm), 0, false, "absorption_per_mm", "a coefficient ≥ 0 per mm"));
  LAMPYRIS_TRY(checkAtLeast(m, m.medium.scatteringPerMm, 0, false, "scattering_per_mm", "a coefficient ≥ 0 per mm"));
  if (!(m.medium.g > -1 && m.medium.g < 1))
    return Error{"", 0, 0,
                 "material '" + m.name + "': found medium g " + toShortString(m.medium.g) +
                     ", expected an anisotropy in (−1, 1)"};
  return {};
}

Result<std::unique_ptr<Bsdf>> lambert(const Material& m) {
  const MaterialParameters& p = m.parameters;
  LAMPYRIS_TRY(checkFactor(m, p.reflectance, "reflectance"));
  if (!p.transmittance) return makeLambertReflection(p.reflectance);
  LAMPYRIS_TRY(checkFactor(m, *p.transmittance, "transmittance"));
  if (p.reflectance.maxValue() + p.transmittance->maxValue() > 1 + 1e-9)
    return Error{
        "", 0, 0,
        "material '" + m.name + "': reflectance + transmittance exceed 1, expected an energy-conserving diffuser"};
  std::vector<std::pair<double, std::unique_ptr<Bsdf>>> parts;
  parts.emplace_back(1.0, makeLambertReflection(p.reflectance));
  parts.emplace_back(1.0, makeLambertTransmission(*p.transmittance));
  return makeMixture(std::move(parts));
}

Result<std::unique_ptr<Bsdf>> abg(const Material& m) {
  const MaterialParameters& p = m.parameters;
  LAMPYRIS_TRY(checkAtLeast(m, p.A, 0, false, "A", "a number ≥ 0"));
  LAMPYRIS_TRY(checkAtLeast(m, p.B, 0, true, "B", "a number > 0"));
  LAMPYRIS_TRY(checkAtLeast(m, p.g, 0, false, "g", "a number ≥ 0"));
  if (!(p.specular >= 0 && p.specular <= 1))
    return Error{
        "", 0, 0,
        "material '" + m.name + "': found specular " + toShortString(p.specular) + ", expected a fraction in [0, 1]"};
  return makeAbg(p.A, p.B, p.g, p.specular);
}

Result<std::unique_ptr<Bsdf>> mirror(const Material& m) {
  LAMPYRIS_TRY(checkFactor(m, m.parameters.reflectance, "reflectance"));
  return makeMirror(m.parameters.reflectance);
}

Result<std::unique_ptr<Bsdf>> ggx(const Material& m) {
  const MaterialParameters& p = m.parameters;
  LAMPYRIS_TRY(checkAtLeast(m, p.alpha, 0, true, "alpha", "a roughness > 0"));
  LAMPYRIS_TRY(checkFactor(m, p.reflectance, "reflectance"));
  return makeGgxConductor(p.alpha, p.reflectance);
}

Result<std::unique_ptr<Bsdf>> dielectric(const Material& m) {
  LAMPYRIS_TRY(checkDielectric(m));
  const double alpha = m.parameters.alpha;
  return alpha > 0 ? makeRoughDielectric(alpha, m.ior) : makeSmoothDielectric(m.ior);
}

// The registry of analytic types: the scene file's `type:` → the builder that checks the
// parameters and makes the BSDF. A new analytic type is one builder and one row.
struct AnalyticType {
  std::string_view name;
  Result<std::unique_ptr<Bsdf>> (*build)(const Material&);
};

constexpr AnalyticType kAnalyticTypes[] = {
    {"lambert", &lambert}, {"abg", &abg}, {"mirror", &mirror}, {"ggx", &ggx}, {"dielectric", &dielectric},
};

// The BSDF of an analytic type; null (no error) for a type built elsewhere.
Result<std::unique_ptr<Bsdf>> bsdfOf(const Material& m) {
  for (const AnalyticType& t : kAnalyticTypes)
    if (m.type == t.name) return t.build(m);
  return std::unique_ptr<Bsdf>();
}

}  // namespace

Status rebuildMaterialBsdf(Material& material) {
  LAMPYRIS_ASSIGN_OR_RETURN(auto bsdf, bsdfOf(material));
  if (bsdf) material.bsdf = std::move(bsdf);
  return {};
}

}  // namespace lampyris
