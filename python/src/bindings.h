#pragma once
// The module's parts, each binding one group of classes (module.cpp calls them in order).
#include <pybind11/pybind11.h>

#include <memory>

namespace lampyris::python {

namespace py = pybind11;

void bindErrors(py::module_& m);     // errors.cpp
void bindSources(py::module_& m);    // bind_sources.cpp: Source, Sources, Trace
void bindMaterials(py::module_& m);  // bind_materials.cpp: Material, Materials, Part, Parts
void bindReceivers(py::module_& m);  // bind_receivers.cpp: Illuminance
void bindResults(py::module_& m);    // bind_results.cpp: Result, Intensity, Image, Timing, Progress
void bindVerdicts(py::module_& m);   // bind_verdicts.cpp: Verdicts and their points
void bindLamp(py::module_& m);       // bind_lamp.cpp: LampVerdicts, FunctionVerdicts, RatioVerdict
void bindScene(py::module_& m);      // bind_scene.cpp: Scene
class ApiScene;
void addOptimize(py::class_<ApiScene, std::shared_ptr<ApiScene>>& scene);  // bind_optimize.cpp: Scene.optimize

}  // namespace lampyris::python
