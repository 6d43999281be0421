#pragma once
// The Python Scene: a loaded scene kept in memory with its Embree BVH between runs. Edits
// (sources, materials, trace settings, parts) change it in place; a run re-builds only what
// an edit made stale: the BVH after a part moved or changed material, nothing else (sources
// and materials are read afresh by every run's tracer). Each run reports the work it did
// since the previous one (RunTiming), so a caller can see that nothing was re-imported.
#include <pybind11/pybind11.h>

#include <map>
#include <memory>
#include <optional>
#include <string>

#include "lampyris/run/run_pipeline.h"
#include "lampyris/scene/scene.h"
#include "lampyris/trace/path/embree_scene.h"

namespace lampyris::python {

namespace py = pybind11;

// Work a run did beyond tracing, since the previous run of the same Scene (the first run
// counts the load).
struct RunTiming {
  long imports = 0;  // scene file reads with their CAD import
  double importSeconds = 0;
  long bvhBuilds = 0;  // Embree BVH builds
  double bvhSeconds = 0;
  double traceSeconds = 0;  // the run itself: far field and images
};

struct RunArgs {
  std::optional<double> maxSeconds, targetNoise;
  std::optional<uint64_t> seed;
  int threads = 0;  // 0: every core
  bool stopWhenDecided = false;
  py::object progress;  // None or a callable taking a Progress
  // The images to trace, by name (none: every image of the scene). Their random streams are
  // salted by their place in this list, so one image traced alone is another sample of it.
  std::optional<std::vector<std::string>> images;
};

class ApiResult;

class ApiScene final {
 public:
  static std::shared_ptr<ApiScene> load(const std::string& path);

  // The scene for reading and editing; raises while a run holds it (from a progress callback).
  Scene& scene();
  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] double loadSeconds() const { return loadSeconds_; }

  // Edits call these: the edit is listed in run.json ("scene_edits", the last value per key);
  // a geometry edit makes the BVH stale.
  void recordEdit(const std::string& key, const std::string& value);
  void geometryEdited() { bvhStale_ = true; }
  [[nodiscard]] std::vector<std::string> edits() const;

  std::shared_ptr<ApiResult> run(const RunArgs& args);

 private:
  app::RunOptions optionsFor(const RunArgs& args) const;
  void buildBvhIfStale();

  std::string path_;
  Scene scene_;
  bool running_ = false;
  std::unique_ptr<EmbreeScene> embree_;
  bool bvhStale_ = true;
  double loadSeconds_ = 0;
  RunTiming pending_;  // work done since the last run
  std::map<std::string, std::string> edits_;
};

}  // namespace lampyris::python
