#pragma once
// A Result's receiver figures as Python values (bind_receivers.cpp), for Result's properties.
#include <pybind11/pybind11.h>

#include <memory>
#include <optional>

#include "api_result.h"

namespace lampyris::python {

namespace py = pybind11;

// {receiver name: Illuminance}, in the scene's order.
py::dict illuminanceOf(const std::shared_ptr<ApiResult>& r);
// None without detectors.part_irradiance; else {parts: {name: {absorbed_w, ...}}, patch_mm, ...}.
py::object partIrradianceOf(const std::shared_ptr<ApiResult>& r);
// {"far_field", a receiver's name or "image:<name>": {total_lm (images: total_mean_luminance_cd_m2),
// top: [...], ...}} for the detectors that kept classes.
py::dict pathClassesByDetector(const std::shared_ptr<ApiResult>& r);
// One detector's classes as a dict (as run.json's "path_classes"), None without them.
py::object pathClassesOf(const std::optional<PathClassReport>& report);

}  // namespace lampyris::python
