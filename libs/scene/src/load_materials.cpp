// materials: name → {type: absorber | lambert | mirror | dielectric | ...}
#include <algorithm>
#include <cmath>
#include <iterator>
#include <string_view>

#include "lampyris/bsdf/fit.h"
#include "lampyris/bsdf/measured.h"
#include "loader_detail.h"

namespace lampyris::detail {

namespace {

// The spectrum named by the mapping's `file` key (relative to the scene), held at its end values.
Result<Spectrum> spectrumFromFileKey(LoadState& s, YamlMap& m) {
  LAMPYRIS_ASSIGN_OR_RETURN(const std::string file, m.string("file"));
  LAMPYRIS_ASSIGN_OR_RETURN(const std::string path, existingFile(s, m.node("file"), file));
  return readSpectrumFile(path, Spectrum::Outside::Clamp);
}

// ior: a number, {cauchy: [A, B]} with n = A + B/λ² (λ in µm, B in µm²; a B above 1 is read as
// nm², the other common form), or {file: ior.csv} (wavelength, n).
Result<Spectrum> loadIor(LoadState& s, const YAML::Node& n) {
  if (n.IsScalar()) {
    LAMPYRIS_ASSIGN_OR_RETURN(const double v, yamlNumber(n, s.ctx, "'ior'"));
    if (!(v >= 1.0)) return s.ctx.error(n, "found ior " + n.Scalar() + ", expected a refractive index ≥ 1");
    return Spectrum::constant(v);
  }
  LAMPYRIS_ASSIGN_OR_RETURN(auto m, YamlMap::from(n, s.ctx, "'ior'", {"cauchy", "file"}));
  Spectrum out;
  if (m.has("cauchy")) {
    LAMPYRIS_ASSIGN_OR_RETURN(const auto ab, m.numbers("cauchy", 2));
    const double A = ab[0], B = ab[1];
    const double bUm2 = B > 1 ? B * 1e-6 : B;
    std::vector<double> nm, v;
    for (double l = 360; l <= 830; l += 1) {
      nm.push_back(l);
      v.push_back(A + bUm2 / ((l * 1e-3) * (l * 1e-3)));
    }
    out = Spectrum(nm, v, Spectrum::Outside::Clamp);
  } else if (m.has("file")) {
    LAMPYRIS_ASSIGN_OR_RETURN(out, spectrumFromFileKey(s, m));
  } else {
    return s.ctx.error(
        n, "found an ior mapping without 'cauchy' or 'file', expected a number, {cauchy: [A, B]} or {file: ...}");
  }
  m.finish();
  for (double v : out.values())
    if (!(v >= 1.0))
      return s.ctx.error(n, "found a refractive index " + std::to_string(v) + " below 1, expected n ≥ 1");
  return out;
}

// internal_transmittance: {file | value, thickness_mm} → absorption coefficient per mm by
// Beer–Lambert, α(λ) = −ln T(λ) / thickness.
Result<Spectrum> loadInternalTransmittance(LoadState& s, const YAML::Node& n) {
  LAMPYRIS_ASSIGN_OR_RETURN(auto m,
                            YamlMap::from(n, s.ctx, "'internal_transmittance'", {"file", "value", "thickness_mm"}));
  LAMPYRIS_ASSIGN_OR_RETURN(const double thickness, m.positive("thickness_mm"));
  Spectrum t;
  if (m.has("file")) {
    LAMPYRIS_ASSIGN_OR_RETURN(t, spectrumFromFileKey(s, m));
    if (t.maxValue() > 1 + 1e-9)
      return s.ctx.error(m.node("file"), "found internal transmittance up to " + std::to_string(t.maxValue()) +
                                             ", expected values in [0, 1]");
  } else {
    LAMPYRIS_ASSIGN_OR_RETURN(const double v, m.number("value"));
    if (!(v > 0 && v <= 1))
      return s.ctx.error(m.node("value"),
                         "found internal transmittance " + std::to_string(v) + ", expected a value in (0, 1]");
    t = Spectrum::constant(v);
  }
  m.finish();
  std::vector<double> nm = t.wavelengths(), alpha;
  if (nm.size() <= 1) return Spectrum::constant(-std::log(t(550)) / thickness);
  for (double l : nm) alpha.push_back(-std::log(std::max(t(l), 1e-300)) / thickness);
  return Spectrum(nm, alpha, Spectrum::Outside::Clamp);
}

Status loadMedium(LoadState& s, const YAML::Node& n, Medium& medium) {
  LAMPYRIS_ASSIGN_OR_RETURN(auto m,
                            YamlMap::from(n, s.ctx, "'medium'", {"scattering_per_mm", "absorption_per_mm", "g"}));
  LAMPYRIS_ASSIGN_OR_RETURN(const double sc, m.nonNegative("scattering_per_mm", 0.0));
  LAMPYRIS_ASSIGN_OR_RETURN(const double ab, m.nonNegative("absorption_per_mm", 0.0));
  LAMPYRIS_ASSIGN_OR_RETURN(const double g, m.number("g", 0.0));
  if (!(g > -1 && g < 1))
    return s.ctx.error(m.node("g"), "found g = " + std::to_string(g) + ", expected an anisotropy in (−1, 1)");
  medium.scatteringPerMm = sc;
  medium.g = g;
  if (ab > 0) {
    // Adds to the Beer–Lambert absorption of internal_transmittance.
    const Spectrum& a = medium.absorptionPerMm;
    std::vector<double> nm = a.wavelengths(), v;
    if (nm.size() <= 1)
      medium.absorptionPerMm = Spectrum::constant(a(550) + ab);
    else {
      for (double l : nm) v.push_back(a(l) + ab);
      medium.absorptionPerMm = Spectrum(nm, v, Spectrum::Outside::Clamp);
    }
  }
  m.finish();
  return {};
}

// A reflectance (or transmittance) that the type requires.
Result<Spectrum> requiredFactor(LoadState& s, YamlMap& m, const std::string& material, const char* key) {
  if (!m.has(key)) return s.ctx.error(m.self(), "material '" + material + "': missing key '" + key + "'");
  return factorSpectrum(s, m.node(key), std::string("'") + key + "'", true);
}

// lambert: reflectance, and optionally transmittance (a diffuser): f = ρ/π on the front, τ/π through.
Status lambertParameters(LoadState& s, YamlMap& m, const std::string& name, MaterialParameters& p) {
  if (!m.has("reflectance") && !m.has("transmittance"))
    return s.ctx.error(m.self(), "material '" + name + "': missing key 'reflectance'");
  LAMPYRIS_ASSIGN_OR_RETURN(
      p.reflectance,
      factorSpectrum(s, m.has("reflectance") ? m.node("reflectance") : YAML::Node(0), "'reflectance'", true));
  if (m.has("transmittance")) {
    LAMPYRIS_ASSIGN_OR_RETURN(p.transmittance, factorSpectrum(s, m.node("transmittance"), "'transmittance'", true));
  }
  return {};
}

Status abgParameters(YamlMap& m, MaterialParameters& p) {
  LAMPYRIS_ASSIGN_OR_RETURN(p.A, m.nonNegative("A"));
  LAMPYRIS_ASSIGN_OR_RETURN(p.B, m.positive("B"));
  LAMPYRIS_ASSIGN_OR_RETURN(p.g, m.nonNegative("g"));
  LAMPYRIS_ASSIGN_OR_RETURN(p.specular, m.nonNegative("specular", 0.0));
  return {};
}

// dielectric: ior, optional roughness, Beer–Lambert absorption and a scattering medium inside.
Status loadDielectric(LoadState& s, YamlMap& m, Material& mat) {
  if (!m.has("ior")) return s.ctx.error(m.self(), "material '" + mat.name + "': missing key 'ior'");
  LAMPYRIS_ASSIGN_OR_RETURN(mat.ior, loadIor(s, m.node("ior")));
  mat.isDielectric = true;
  // Extension: alpha > 0, a rough (frosted) interface (GGX); the BSDF is built by rebuildMaterialBsdf.
  LAMPYRIS_ASSIGN_OR_RETURN(mat.parameters.alpha, m.nonNegative("alpha", 0.0));
  if (m.has("internal_transmittance")) {
    LAMPYRIS_ASSIGN_OR_RETURN(mat.medium.absorptionPerMm,
                              loadInternalTransmittance(s, m.node("internal_transmittance")));
  }
  if (m.has("medium")) LAMPYRIS_TRY(loadMedium(s, m.node("medium"), mat.medium));
  return {};
}

Status readAbsorber(LoadState&, YamlMap&, Material&) { return {}; }

Status readLambert(LoadState& s, YamlMap& m, Material& mat) {
  return lambertParameters(s, m, mat.name, mat.parameters);
}

Status readMirror(LoadState& s, YamlMap& m, Material& mat) {
  LAMPYRIS_ASSIGN_OR_RETURN(mat.parameters.reflectance, requiredFactor(s, m, mat.name, "reflectance"));
  return {};
}

Status readAbg(LoadState&, YamlMap& m, Material& mat) { return abgParameters(m, mat.parameters); }

Status readGgx(LoadState& s, YamlMap& m, Material& mat) {
  LAMPYRIS_ASSIGN_OR_RETURN(mat.parameters.alpha, m.positive("alpha"));
  LAMPYRIS_ASSIGN_OR_RETURN(mat.parameters.reflectance, requiredFactor(s, m, mat.name, "reflectance"));
  return {};
}

// measured and fitted: the BSDF is the file's (a measured table or a .fit.yaml).
Status readBsdfFile(LoadState& s, YamlMap& m, Material& mat) {
  LAMPYRIS_ASSIGN_OR_RETURN(const std::string file, m.string("file"));
  LAMPYRIS_ASSIGN_OR_RETURN(const std::string path, existingFile(s, m.node("file"), file));
  LAMPYRIS_ASSIGN_OR_RETURN(mat.bsdf, mat.type == "measured" ? loadMeasuredBsdf(path) : loadFittedBsdf(path));
  return {};
}

// The registry of material types: the scene file's `type:` → the reader of the type's keys
// (rebuildMaterialBsdf then builds the analytic types' BSDFs), in the order the unknown-type
// error lists them. A new type is one reader and one row.
struct MaterialType {
  std::string_view name;
  Status (*read)(LoadState&, YamlMap&, Material&);
};

constexpr MaterialType kMaterialTypes[] = {
    {"absorber", &readAbsorber},     {"lambert", &readLambert}, {"mirror", &readMirror},
    {"dielectric", &loadDielectric}, {"abg", &readAbg},         {"ggx", &readGgx},
    {"measured", &readBsdfFile},     {"fitted", &readBsdfFile},
};

// "absorber, lambert, ..., measured or fitted".
std::string materialTypeList() {
  std::string list;
  const size_t n = std::size(kMaterialTypes);
  for (size_t i = 0; i < n; ++i)
    list += (i == 0 ? "" : i + 1 == n ? " or " : ", ") + std::string(kMaterialTypes[i].name);
  return list;
}

// Every key of every material type: finish() refuses the ones the type does not use.
const YamlKeys kMaterialKeys{"type",     "reflectance", "transmittance",          "ior",   "alpha", "A", "B", "g",
                             "specular", "file",        "internal_transmittance", "medium"};

Result<std::unique_ptr<Material>> loadMaterial(LoadState& s, const std::string& name, const YAML::Node& node) {
  LAMPYRIS_ASSIGN_OR_RETURN(auto m, YamlMap::from(node, s.ctx, "material '" + name + "'", kMaterialKeys));
  LAMPYRIS_ASSIGN_OR_RETURN(const std::string type, m.string("type"));
  auto mat = std::make_unique<Material>();
  mat->name = name;
  mat->type = type;
  const auto* kind = std::find_if(std::begin(kMaterialTypes), std::end(kMaterialTypes),
                                  [&](const MaterialType& t) { return t.name == type; });
  if (kind == std::end(kMaterialTypes))
    return s.ctx.error(m.node("type"),
                       "material '" + name + "': found type '" + type + "', expected " + materialTypeList());
  LAMPYRIS_TRY(kind->read(s, m, *mat));
  m.finish();
  // The physical bounds that span keys (reflectance + transmittance ≤ 1, ...) are checked there.
  if (Status built = rebuildMaterialBsdf(*mat); !built) return s.ctx.error(node, built.error().message);
  return mat;
}

}  // namespace

Status loadMaterials(LoadState& s, const YAML::Node& node) {
  LAMPYRIS_TRY(yamlDictionary(node, s.ctx, "'materials'"));
  for (const auto& kv : node) {
    const std::string name = kv.first.Scalar();
    LAMPYRIS_ASSIGN_OR_RETURN(auto mat, loadMaterial(s, name, kv.second));
    s.materialIndex[name] = uint32_t(s.scene.materials.size());
    s.scene.materials.push_back(std::move(mat));
  }
  return {};
}

}  // namespace lampyris::detail
