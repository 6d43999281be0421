// Scene.optimize: `lampyris optimize` from Python (DESIGN.md §7, §8) on the scene's file and its
// `optimize:` block, returning what optimize.json holds (a dict) and, with `out`, writing every
// file the command writes. Ctrl-C stops after the current pass: the dict then says
// stopped_by "interrupted" and holds the finished evaluations.
#include <pybind11/stl.h>

#include "api_scene.h"
#include "bindings.h"
#include "errors.h"
#include "lampyris/run/optimize_output.h"
#include "python_callbacks.h"

namespace lampyris::python {

namespace {

py::dict optimize(const std::shared_ptr<ApiScene>& s, std::optional<std::string> out, std::optional<uint64_t> seed,
                  int threads, std::optional<double> maxSeconds, std::optional<double> targetNoise) {
  const Scene& scene = s->scene();
  if (!scene.optimize) raiseInputError(s->path() + ": found no 'optimize:' block, expected one saying what to vary");
  app::OptimizeOptions options;
  options.run.scenePath = s->path();
  options.run.outDir = out.value_or("");
  options.run.seed = seed;
  if (threads > 0) options.run.threads = threads;
  options.run.maxSeconds = maxSeconds;
  options.run.targetNoise = targetNoise;
  PythonCallbacks callbacks{py::none()};
  options.run.interrupted = callbacks.interrupted();
  Result<app::OptimizeOutcome> outcome = Error{};
  {
    py::gil_scoped_release release;
    outcome = app::optimizeScene(options);
  }
  const app::OptimizeOutcome& o = valueOrRaise(std::move(outcome));
  if (out) throwIfError(app::writeOptimizeFiles(*out, o, *scene.optimize, options.run));
  const std::string json = app::optimizeJson(o, *scene.optimize, s->path());
  return py::module_::import("json").attr("loads")(json).cast<py::dict>();
}

}  // namespace

void addOptimize(py::class_<ApiScene, std::shared_ptr<ApiScene>>& scene) {
  scene.def(
      "optimize", &optimize, py::arg("out") = py::none(), py::arg("seed") = py::none(), py::arg("threads") = 0,
      py::arg("max_seconds") = py::none(), py::arg("target_noise") = py::none(),
      "Runs the scene file's optimize: block (its edits in this Scene are not part of it) as `lampyris optimize`\n"
      "does and returns optimize.json as a dict; out: a folder for every file the command writes.");
}

}  // namespace lampyris::python
