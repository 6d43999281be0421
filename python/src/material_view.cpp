#include "material_view.h"

#include <algorithm>
#include <map>

#include "conversions.h"
#include "errors.h"

namespace lampyris::python {

namespace {

// Where each key lives in a Material.
Spectrum* spectrumField(Material& m, const std::string& key) {
  if (key == "reflectance") return &m.parameters.reflectance;
  if (key == "ior") return &m.ior;
  if (key == "absorption_per_mm") return &m.medium.absorptionPerMm;
  return nullptr;
}

double* numberField(Material& m, const std::string& key) {
  MaterialParameters& p = m.parameters;
  if (key == "A") return &p.A;
  if (key == "B") return &p.B;
  if (key == "g") return &p.g;
  if (key == "specular") return &p.specular;
  if (key == "alpha") return &p.alpha;
  if (key == "scattering_per_mm") return &m.medium.scatteringPerMm;
  if (key == "medium_g") return &m.medium.g;
  return nullptr;
}

void requireKey(const Material& m, const std::string& key) {
  const auto& keys = materialKeys(m.type);
  if (std::find(keys.begin(), keys.end(), key) != keys.end()) return;
  std::string list;
  for (const auto& k : keys) list += (list.empty() ? "" : ", ") + k;
  throw py::attribute_error(
      "material '" + m.name + "' (" + m.type + ") has no parameter '" + key + "', expected " +
      (keys.empty() ? std::string("none: its BSDF is its file's or it absorbs") : "one of " + list));
}

// What an edit may change, to put back when the new parameters are refused.
struct Saved {
  MaterialParameters parameters;
  Spectrum ior;
  Medium medium;
};

void assign(Material& m, const std::string& key, const py::handle& value) {
  const std::string what = "material '" + m.name + "' " + key;
  if (key == "transmittance") {
    if (value.is_none())
      m.parameters.transmittance.reset();
    else
      m.parameters.transmittance = spectrumFromPython(value, what);
  } else if (Spectrum* s = spectrumField(m, key)) {
    *s = spectrumFromPython(value, what);
  } else if (double* d = numberField(m, key)) {
    const Spectrum v = spectrumFromPython(value, what);
    if (!v.isConstant()) raiseInputError("found " + what + " as a spectrum, expected a number");
    *d = v(550);
  }
}

}  // namespace

const std::vector<std::string>& materialKeys(const std::string& type) {
  static const std::map<std::string, std::vector<std::string>> keys = {
      {"lambert", {"reflectance", "transmittance"}},
      {"mirror", {"reflectance"}},
      {"abg", {"A", "B", "g", "specular"}},
      {"ggx", {"alpha", "reflectance"}},
      {"dielectric", {"ior", "alpha", "absorption_per_mm", "scattering_per_mm", "medium_g"}}};
  static const std::vector<std::string> none;
  auto it = keys.find(type);
  return it == keys.end() ? none : it->second;
}

py::object materialParameter(ApiScene& scene, size_t index, const std::string& key) {
  Material& m = *scene.scene().materials[index];
  requireKey(m, key);
  if (key == "transmittance")
    return m.parameters.transmittance ? spectrumToPython(*m.parameters.transmittance) : py::none();
  if (Spectrum* s = spectrumField(m, key)) return spectrumToPython(*s);
  return py::float_(*numberField(m, key));
}

void setMaterialParameters(ApiScene& scene, size_t index, const py::dict& values) {
  Material& m = *scene.scene().materials[index];
  for (const auto& [key, value] : values) requireKey(m, key.cast<std::string>());
  const Saved saved{m.parameters, m.ior, m.medium};
  try {
    for (const auto& [key, value] : values) assign(m, key.cast<std::string>(), value);
    throwIfError(rebuildMaterialBsdf(m));
  } catch (...) {
    m.parameters = saved.parameters;
    m.ior = saved.ior;
    m.medium = saved.medium;
    throw;
  }
  for (const auto& [key, value] : values)
    scene.recordEdit("materials." + m.name + "." + key.cast<std::string>(), value.is_none() ? "none" : editText(value));
}

}  // namespace lampyris::python
