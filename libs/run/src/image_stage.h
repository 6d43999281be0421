#pragma once
// The run's images, one after another, each with its share of the time left. With `functions:`
// in the scene, each image is rendered once per function, named <image>_<function>, with the
// sources at that function's fluxes (its LEDs lit as the function lights them, the others off).
#include <functional>
#include <optional>
#include <utility>
#include <vector>

#include "lampyris/run/run_pipeline.h"

namespace lampyris::app {

struct ImageJob {
  ImageDetector image;             // the scene's, renamed for a function
  size_t sceneImage = 0;           // its index in Scene::images (its random streams' salt)
  std::optional<size_t> function;  // the function it shows; none: every source at its flux_lm
};
std::vector<ImageJob> imageJobs(const Scene& scene);

// While it lives, the scene's sources are at a function's fluxes (flux_lm, or a sun's
// illuminance, times the function's factor); put back when it goes. No function: no change.
class FunctionFluxes {
 public:
  FunctionFluxes(Scene& scene, std::optional<size_t> function);
  ~FunctionFluxes();
  FunctionFluxes(const FunctionFluxes&) = delete;
  FunctionFluxes& operator=(const FunctionFluxes&) = delete;

 private:
  Scene& scene_;
  std::vector<std::pair<double, double>> saved_;  // per source: flux_lm, sun illuminance
};

Status traceImages(RunOutcome& r, const RunOptions& o, const std::vector<ImageJob>& jobs, const EmbreeScene& embree,
                   uint64_t sceneHash, const std::function<double()>& secondsLeft,
                   const std::function<bool()>& stopRequested);

}  // namespace lampyris::app
