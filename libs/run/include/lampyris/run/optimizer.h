#pragma once
// `lampyris optimize` (DESIGN.md §8) as a function: a look over the whole space first (the
// start and Halton points, 2n + 1 designs, at most a quarter of the evaluations), then NLopt (BOBYQA, COBYLA or
// Nelder–Mead, within the ranges) from the best of them, over the `vary` parameters. Each design
// is traced with the same seed (common random numbers) and scored by its goal
// (design_evaluation.h). A design counts as better than the best so far only beyond their noise
// (z·√(σ₁² + σ₂²)); within it, both are traced again at half the noise and the lower mean wins.
// With least_flux the varied fluxes are not searched: far fields are linear in flux, so each
// geometry's least passing flux comes from its one trace. The best design is traced again at the
// run's own target noise before it is reported.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "lampyris/run/design_evaluation.h"
#include "lampyris/run/design_parameters.h"

namespace lampyris::app {

struct OptimizeEvaluation {
  std::vector<double> x;  // one per parameter (the fluxes at their start under least_flux)
  DesignScore score;
  bool retrace = false;  // traced again at half the noise to settle a comparison
};

struct OptimizeOutcome {
  OptimizeSpec spec;    // the scene's optimize: block
  bool judged = false;  // the scene has a regulation or functions: a best design passes or not
  std::vector<DesignParameter> parameters;
  std::vector<OptimizeEvaluation> evaluations;
  long best = -1;             // index into evaluations
  std::vector<double> bestX;  // the best design's parameters (least_flux: its fluxes scaled)
  DesignScore bestFinal;      // the best design at the run's target noise
  std::string stoppedBy;      // "evaluations", "converged", "interrupted", "no_parameters"
  std::string bestSceneText;  // the best design's scene file
  // The best design's run at the run's target noise (least_flux: its far fields and fluxes
  // scaled by the least passing factor), for its result files.
  std::shared_ptr<RunOutcome> bestRun;
};

struct OptimizeOptions {
  // threads, seed, the final evaluation's target noise and time; with `resume`, the evaluations of
  // outDir/optimize.json are replayed (not traced) and the search goes on from them.
  RunOptions run;
  std::function<void(const OptimizeOutcome& soFar)> progress;  // after every evaluation
};

// The optimisation of the scene at options.run.scenePath (its `optimize:` block).
Result<OptimizeOutcome> optimizeScene(const OptimizeOptions& options);

// The scene file with `x` in it (the parameters' keys replaced), as text.
std::string designText(const DesignParameters& parameters, const std::vector<double>& x);

}  // namespace lampyris::app
