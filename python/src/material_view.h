#pragma once
// The parameters of a scene's material, read and edited from Python by the scene file's key
// names. An edit goes through rebuildMaterialBsdf (libs/scene), the factory the loader uses,
// so it obeys the loader's bounds; a refused edit leaves the material as it was.
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "api_scene.h"

namespace lampyris::python {

namespace py = pybind11;

// The editable keys of a material type ("mirror" → reflectance); none for absorber, measured
// and fitted.
const std::vector<std::string>& materialKeys(const std::string& type);

py::object materialParameter(ApiScene& scene, size_t material, const std::string& key);
// Sets several keys at once (checked together: reflectance + transmittance ≤ 1), rebuilds the
// BSDF and records the edits; raises InputError (nothing changed) or AttributeError.
void setMaterialParameters(ApiScene& scene, size_t material, const py::dict& values);

}  // namespace lampyris::python
