// lampyris.Scene: load once, edit, run again.
#include <pybind11/stl.h>

#include "api_result.h"
#include "bindings.h"
#include "conversions.h"
#include "views.h"

namespace lampyris::python {

namespace {

using ScenePtr = std::shared_ptr<ApiScene>;

template <typename View>
NamedViews<View> views(const ScenePtr& s, std::vector<std::string> (*names)(Scene&)) {
  return NamedViews<View>{s, names};
}

std::vector<std::string> sourceNames(Scene& s) {
  std::vector<std::string> out;
  for (const auto& x : s.sources) out.push_back(x.name);
  return out;
}
std::vector<std::string> materialNames(Scene& s) {
  std::vector<std::string> out;
  for (const auto& x : s.materials) out.push_back(x->name);
  return out;
}
std::vector<std::string> partNames(Scene& s) {
  std::vector<std::string> out;
  for (const auto& x : s.parts) out.push_back(x.name);
  return out;
}

py::object intensityDetector(const ScenePtr& s) {
  const auto& d = s->scene().intensity;
  if (!d) return py::none();
  auto axis = [](const GridAxis& a) { return py::make_tuple(a.start, a.stop, a.step); };
  return py::dict(py::arg("h_deg") = axis(d->grid.h), py::arg("v_deg") = axis(d->grid.v),
                  py::arg("convention") = toString(d->grid.convention));
}

py::object regulationBlock(const ScenePtr& s) {
  const auto& r = s->scene().regulation;
  if (!r) return py::none();
  return py::dict(py::arg("standard") = r->standard, py::arg("function") = r->function,
                  py::arg("category") = r->category, py::arg("color") = r->color, py::arg("mounting") = r->mounting,
                  py::arg("outboard") = r->outboard, py::arg("marked_d") = r->markedD);
}

// images: True (every image), False (none) or a list of names.
std::optional<std::vector<std::string>> imageNames(const py::object& images) {
  if (py::isinstance<py::bool_>(images)) {
    if (images.cast<bool>()) return std::nullopt;
    return std::vector<std::string>{};
  }
  if (py::isinstance<py::str>(images)) return std::vector<std::string>{images.cast<std::string>()};
  return images.cast<std::vector<std::string>>();
}

std::shared_ptr<ApiResult> run(const ScenePtr& s, std::optional<double> maxSeconds, std::optional<double> targetNoise,
                               std::optional<uint64_t> seed, int threads, py::object progress, bool stopWhenDecided,
                               const py::object& images) {
  if (!progress.is_none() && !PyCallable_Check(progress.ptr()))
    throw py::type_error("progress: expected None or a callable taking a Progress");
  return s->run(
      RunArgs{maxSeconds, targetNoise, seed, threads, stopWhenDecided, std::move(progress), imageNames(images)});
}

const char* kRunDoc =
    "Traces the scene as it is now and returns a Result (no file is written: Result.save does that).\n"
    "max_seconds, target_noise, seed: override the scene's trace settings (None: the scene's).\n"
    "threads: 0 uses every core. progress: None or a callable given a Progress after every pass.\n"
    "stop_when_decided: stop as soon as every regulation verdict is decided, as `evaluate` does.\n"
    "images: True (every image of the scene), False (the far field only) or a list of image names; an image\n"
    "traced apart from the others is another sample of it (its random stream follows its place in the list).\n"
    "Ctrl-C stops after the current pass and raises lampyris.Interrupted (its .result holds what was traced).\n"
    "The GIL is released while tracing.";

}  // namespace

void bindScene(py::module_& m) {
  py::class_<ApiScene, ScenePtr> scene(
      m, "Scene", "A scene file loaded once (STEP import, materials, LEDs), edited and run again without re-import.");
  addOptimize(scene);
  scene
      .def_static("load", &ApiScene::load, py::arg("path"),
                  "Reads a scene file; raises lampyris.InputError('file:line:col: ...').")
      .def_property_readonly("path", &ApiScene::path)
      .def_property_readonly("load_seconds", &ApiScene::loadSeconds, "Seconds the load took (with the CAD import).")
      .def_property_readonly("sources", [](const ScenePtr& s) { return views<SourceView>(s, &sourceNames); })
      .def_property_readonly("materials", [](const ScenePtr& s) { return views<MaterialView>(s, &materialNames); })
      .def_property_readonly("parts", [](const ScenePtr& s) { return views<PartView>(s, &partNames); })
      .def_property_readonly("trace",
                             [](const ScenePtr& s) {
                               (void)s->scene();
                               return TraceView{s};
                             })
      .def_property_readonly("intensity", &intensityDetector, "The far-field detector's grid (None without one).")
      .def_property_readonly(
          "images",
          [](const ScenePtr& s) {
            std::vector<std::string> names;
            for (const auto& i : s->scene().images) names.push_back(i.name);
            return names;
          },
          "Names of the image detectors.")
      .def_property_readonly("regulation", &regulationBlock, "The scene's regulation: block (None without one).")
      .def_property_readonly("total_flux_lm", [](const ScenePtr& s) { return s->scene().totalFluxLm(); })
      .def_property_readonly("edits", &ApiScene::edits,
                             "What was changed since the load, as run.json lists it (scene_edits).")
      .def("run", &run, py::arg("max_seconds") = py::none(), py::arg("target_noise") = py::none(),
           py::arg("seed") = py::none(), py::arg("threads") = 0, py::arg("progress") = py::none(),
           py::arg("stop_when_decided") = false, py::arg("images") = true, kRunDoc)
      .def("__repr__", [](const ScenePtr& s) {
        const Scene& sc = s->scene();
        return "Scene('" + s->path() + "', " + std::to_string(sc.parts.size()) + " parts, " +
               std::to_string(sc.materials.size()) + " materials, " + std::to_string(sc.sources.size()) + " sources)";
      });
}

}  // namespace lampyris::python
