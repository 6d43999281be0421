#pragma once
// One design of `lampyris optimize` (DESIGN.md §8) traced and scored: the scene from the edited
// YAML (generated parts that did not change come from the loader's cache), the BVH kept when the
// geometry is the same (a flux or material change re-traces without rebuilding), one trace with
// the optimiser's seed (common random numbers: two designs differ by the design, not the noise),
// and the goal's objective (minimised) with its standard error.
#include <yaml-cpp/yaml.h>

#include <memory>
#include <optional>
#include <string>

#include "lampyris/regulation/governing.h"
#include "lampyris/run/run_pipeline.h"
#include "lampyris/scene/optimize_spec.h"
#include "lampyris/trace/path/embree_scene.h"

namespace lampyris::app {

struct DesignScore {
  double objective = INFINITY, sigma = 0;  // minimised; least_flux: lm; most_margin: −margin; most_uniform: −U
  regulation::Verdict verdict = regulation::Verdict::Undecided;
  std::optional<regulation::Governing> governing;  // at the design's fluxes (least_flux: scaled)
  double fluxScale = 1;                            // least_flux: the factor on every LED's flux
  double totalFluxLm = 0;                          // every LED's flux, scaled
  double uniformity = NAN, uniformitySigma = NAN;  // most_uniform
  double seconds = 0;                              // load, BVH and trace
  bool bvhRebuilt = false;
  long passes = 0;
  std::string failure;  // a design that does not load or trace: why (objective infinite)
};

struct EvaluationLimits {
  double targetNoise = 0.02, maxSeconds = 10;
};

class DesignEvaluator {
 public:
  // `base`: the run options every evaluation starts from (threads, seed); `fluxRange`: least_flux's
  // bounds on the scale (from the varied fluxes' ranges).
  DesignEvaluator(std::string scenePath, OptimizeSpec spec, RunOptions base, double minScale = 0,
                  double maxScale = INFINITY);
  ~DesignEvaluator();
  // Scores `design` (the scene file's YAML with the parameters in it). A design that does not
  // load, trace or check is a score with an infinite objective and its `failure`, not an error.
  DesignScore evaluate(const YAML::Node& design, const EvaluationLimits& limits);
  // The last evaluation's run, for writing the best design's files (null before the first).
  std::unique_ptr<RunOutcome> takeLastOutcome() { return std::move(last_); }

 private:
  Result<DesignScore> score(Scene scene, const EvaluationLimits& limits);
  std::string scenePath_;
  OptimizeSpec spec_;
  RunOptions base_;
  double minScale_, maxScale_;
  std::unique_ptr<EmbreeScene> embree_;
  uint64_t geometryHash_ = 0;
  std::unique_ptr<RunOutcome> last_;
};

// A hash of what the BVH holds (every part's vertices, normals, triangles and materials).
uint64_t geometryHash(const Scene& scene);

}  // namespace lampyris::app
