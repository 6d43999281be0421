// materials: name → {type: absorber | lambert | mirror | dielectric | ...}
#include <cmath>

#include "lampyris/bsdf/fit.h"
#include "lampyris/bsdf/measured.h"
#include "loader_detail.h"

namespace lampyris::detail {

namespace {

// The spectrum named by the mapping's `file` key (relative to the scene), held at its end values.
Result<Spectrum> spectrumFromFileKey(LoadState& s, YamlMap& m) {
  auto file = m.string("file");
  if (!file) return file.error();
  auto path = existingFile(s, m.node("file"), *file);
  if (!path) return path.error();
  return readSpectrumFile(*path, Spectrum::Outside::Clamp);
}

// ior: a number, {cauchy: [A, B]} with n = A + B/λ² (λ in µm, B in µm²; a B above 1 is read as
// nm², the other common form), or {file: ior.csv} (wavelength, n).
Result<Spectrum> loadIor(LoadState& s, const YAML::Node& n) {
  if (n.IsScalar()) {
    auto v = yamlNumber(n, s.ctx, "'ior'");
    if (!v) return v.error();
    if (!(*v >= 1.0)) return s.ctx.error(n, "found ior " + n.Scalar() + ", expected a refractive index ≥ 1");
    return Spectrum::constant(*v);
  }
  auto m = YamlMap::from(n, s.ctx, "'ior'");
  if (!m) return m.error();
  Spectrum out;
  if (m->has("cauchy")) {
    auto ab = m->numbers("cauchy", 2);
    if (!ab) return ab.error();
    const double A = (*ab)[0], B = (*ab)[1];
    const double bUm2 = B > 1 ? B * 1e-6 : B;
    std::vector<double> nm, v;
    for (double l = 360; l <= 830; l += 1) { nm.push_back(l); v.push_back(A + bUm2 / ((l * 1e-3) * (l * 1e-3))); }
    out = Spectrum(nm, v, Spectrum::Outside::Clamp);
  } else if (m->has("file")) {
    auto spec = spectrumFromFileKey(s, *m);
    if (!spec) return spec.error();
    out = *spec;
  } else {
    return s.ctx.error(n, "found an ior mapping without 'cauchy' or 'file', expected a number, {cauchy: [A, B]} or {file: ...}");
  }
  m->finish();
  for (double v : out.values())
    if (!(v >= 1.0)) return s.ctx.error(n, "found a refractive index " + std::to_string(v) + " below 1, expected n ≥ 1");
  return out;
}

// internal_transmittance: {file | value, thickness_mm} → absorption coefficient per mm by
// Beer–Lambert, α(λ) = −ln T(λ) / thickness.
Result<Spectrum> loadInternalTransmittance(LoadState& s, const YAML::Node& n) {
  auto m = YamlMap::from(n, s.ctx, "'internal_transmittance'");
  if (!m) return m.error();
  auto thickness = m->positive("thickness_mm");
  if (!thickness) return thickness.error();
  Spectrum t;
  if (m->has("file")) {
    auto spec = spectrumFromFileKey(s, *m);
    if (!spec) return spec.error();
    if (spec->maxValue() > 1 + 1e-9)
      return s.ctx.error(m->node("file"), "found internal transmittance up to " + std::to_string(spec->maxValue()) + ", expected values in [0, 1]");
    t = *spec;
  } else {
    auto v = m->number("value");
    if (!v) return v.error();
    if (!(*v > 0 && *v <= 1)) return s.ctx.error(m->node("value"), "found internal transmittance " + std::to_string(*v) + ", expected a value in (0, 1]");
    t = Spectrum::constant(*v);
  }
  m->finish();
  std::vector<double> nm = t.wavelengths(), alpha;
  if (nm.size() <= 1) return Spectrum::constant(-std::log(t(550)) / *thickness);
  for (double l : nm) alpha.push_back(-std::log(std::max(t(l), 1e-300)) / *thickness);
  return Spectrum(nm, alpha, Spectrum::Outside::Clamp);
}

Status loadMedium(LoadState& s, const YAML::Node& n, Medium& medium) {
  auto m = YamlMap::from(n, s.ctx, "'medium'");
  if (!m) return m.error();
  auto sc = m->nonNegative("scattering_per_mm", 0.0);
  auto ab = m->nonNegative("absorption_per_mm", 0.0);
  auto g = m->number("g", 0.0);
  if (!sc) return sc.error();
  if (!ab) return ab.error();
  if (!g) return g.error();
  if (!(*g > -1 && *g < 1)) return s.ctx.error(m->node("g"), "found g = " + std::to_string(*g) + ", expected an anisotropy in (−1, 1)");
  medium.scatteringPerMm = *sc;
  medium.g = *g;
  if (*ab > 0) {
    // Adds to the Beer–Lambert absorption of internal_transmittance.
    const Spectrum& a = medium.absorptionPerMm;
    std::vector<double> nm = a.wavelengths(), v;
    if (nm.size() <= 1) medium.absorptionPerMm = Spectrum::constant(a(550) + *ab);
    else { for (double l : nm) v.push_back(a(l) + *ab); medium.absorptionPerMm = Spectrum(nm, v, Spectrum::Outside::Clamp); }
  }
  m->finish();
  return {};
}

Result<std::unique_ptr<Material>> loadMaterial(LoadState& s, const std::string& name, const YAML::Node& node) {
  auto m = YamlMap::from(node, s.ctx, "material '" + name + "'");
  if (!m) return m.error();
  auto type = m->string("type");
  if (!type) return type.error();
  auto mat = std::make_unique<Material>();
  mat->name = name;
  mat->type = *type;
  if (*type == "absorber") {
  } else if (*type == "lambert") {
    // reflectance, and optionally transmittance (a diffuser): f = ρ/π on the front, τ/π through.
    if (!m->has("reflectance") && !m->has("transmittance")) return s.ctx.error(node, "material '" + name + "': missing key 'reflectance'");
    auto r = factorSpectrum(s, m->has("reflectance") ? m->node("reflectance") : YAML::Node(0), "'reflectance'", true);
    if (!r) return r.error();
    if (m->has("transmittance")) {
      auto t = factorSpectrum(s, m->node("transmittance"), "'transmittance'", true);
      if (!t) return t.error();
      mat->parameters.transmittance = *t;
    }
    mat->parameters.reflectance = *r;
  } else if (*type == "mirror") {
    if (!m->has("reflectance")) return s.ctx.error(node, "material '" + name + "': missing key 'reflectance'");
    auto r = factorSpectrum(s, m->node("reflectance"), "'reflectance'", true);
    if (!r) return r.error();
    mat->parameters.reflectance = *r;
  } else if (*type == "abg") {
    auto A = m->nonNegative("A"), B = m->positive("B"), g = m->nonNegative("g"), spec = m->nonNegative("specular", 0.0);
    for (auto* v : {&A, &B, &g, &spec}) if (!*v) return v->error();
    mat->parameters.A = *A; mat->parameters.B = *B; mat->parameters.g = *g; mat->parameters.specular = *spec;
  } else if (*type == "ggx") {
    auto alpha = m->positive("alpha");
    if (!alpha) return alpha.error();
    if (!m->has("reflectance")) return s.ctx.error(node, "material '" + name + "': missing key 'reflectance'");
    auto r = factorSpectrum(s, m->node("reflectance"), "'reflectance'", true);
    if (!r) return r.error();
    mat->parameters.alpha = *alpha;
    mat->parameters.reflectance = *r;
  } else if (*type == "measured" || *type == "fitted") {
    auto file = m->string("file");
    if (!file) return file.error();
    auto path = existingFile(s, m->node("file"), *file);
    if (!path) return path.error();
    auto b = *type == "measured" ? loadMeasuredBsdf(*path) : loadFittedBsdf(*path);
    if (!b) return b.error();
    mat->bsdf = std::move(*b);
  } else if (*type == "dielectric") {
    if (!m->has("ior")) return s.ctx.error(node, "material '" + name + "': missing key 'ior'");
    auto ior = loadIor(s, m->node("ior"));
    if (!ior) return ior.error();
    mat->isDielectric = true;
    mat->ior = *ior;
    auto alpha = m->nonNegative("alpha", 0.0);  // extension: a rough (frosted) interface, GGX
    if (!alpha) return alpha.error();
    mat->parameters.alpha = *alpha;
    if (m->has("internal_transmittance")) {
      auto a = loadInternalTransmittance(s, m->node("internal_transmittance"));
      if (!a) return a.error();
      mat->medium.absorptionPerMm = *a;
    }
    if (m->has("medium")) LAMPYRIS_TRY(loadMedium(s, m->node("medium"), mat->medium));
  } else {
    return s.ctx.error(m->node("type"), "material '" + name + "': found type '" + *type +
                                            "', expected absorber, lambert, mirror, dielectric, abg, ggx, measured or fitted");
  }
  m->finish();
  // The physical bounds that span keys (reflectance + transmittance ≤ 1, ...) are checked there.
  if (Status built = rebuildMaterialBsdf(*mat); !built) return s.ctx.error(node, built.error().message);
  return mat;
}

}  // namespace

Status loadMaterials(LoadState& s, const YAML::Node& node) {
  auto m = YamlMap::from(node, s.ctx, "'materials'");
  if (!m) return m.error();
  for (const auto& kv : node) {
    const std::string name = kv.first.Scalar();
    auto mat = loadMaterial(s, name, m->node(name));
    if (!mat) return mat.error();
    s.materialIndex[name] = uint32_t(s.scene.materials.size());
    s.scene.materials.push_back(std::move(*mat));
  }
  m->finish();
  return {};
}

}  // namespace lampyris::detail
