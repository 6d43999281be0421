// Study (issue 30): lampyris optimize against a grid search over the same parameters, on the
// faceted stop lamp started from collimating cups (data/lamps/faceted-stop/optimize.yaml: one
// spread for every facet, tied across the three cups; least_flux against UN R148 S1); and the
// time of one evaluation of that lamp: the first (every cup meshed, the BVH built), after a
// flux-only change (nothing re-meshed or rebuilt) and after a change to one cup (that cup
// re-meshed, the BVH rebuilt). Times are measured in this run; the grid and the optimiser use the
// same evaluator (same seed, same per-evaluation noise).
// Run: bench_optimize [GRID_STEPS (10)]; bench_optimize at H V: one design's least flux at the
// scene's own target noise (as the optimiser's best is reported), to compare the grid's best alike.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "lampyris/run/optimizer.h"
#include "lampyris/yaml/yaml_reader.h"

using namespace lampyris;
using namespace lampyris::app;

namespace {

const std::string kScene = std::string(LAMPYRIS_SOURCE_DIR) + "/data/lamps/faceted-stop/optimize.yaml";

void evaluationTimes(const DesignParameters& params, const OptimizeSpec& spec) {
  RunOptions run;
  run.scenePath = kScene;
  DesignEvaluator evaluator(kScene, spec, run, 1e-3, 1e3);
  const EvaluationLimits limits{spec.targetNoise, spec.maxSeconds};
  std::vector<double> x = {24, 14, 15};
  const DesignScore first = evaluator.evaluate(params.apply(x), limits);
  x[2] = 16.5;  // the fluxes only
  const DesignScore flux = evaluator.evaluate(params.apply(x), limits);
  YAML::Node oneCup = params.apply(x);
  oneCup["geometry"][0]["spread_deg"][0] = "30";  // Cup1 alone
  const DesignScore part = evaluator.evaluate(oneCup, limits);
  std::printf("evaluation times (per_evaluation target noise %.3g, %d passes max by time %.0f s):\n", spec.targetNoise,
              0, spec.maxSeconds);
  std::printf("  first (3 cups meshed, BVH built):       %6.2f s, %ld passes, %s\n", first.seconds, first.passes,
              regulation::toString(first.verdict).c_str());
  std::printf("  flux only (nothing re-meshed, BVH kept): %6.2f s, %ld passes, BVH rebuilt: %s (ratio %.2f)\n",
              flux.seconds, flux.passes, flux.bvhRebuilt ? "yes" : "no", flux.seconds / first.seconds);
  std::printf("  one cup changed (one cup re-meshed):     %6.2f s, %ld passes, BVH rebuilt: %s (ratio %.2f)\n",
              part.seconds, part.passes, part.bvhRebuilt ? "yes" : "no", part.seconds / first.seconds);
}

// The grid's best: least_flux over steps × steps spreads across the ranges, the flux analytic.
void gridSearch(const DesignParameters& params, const OptimizeSpec& spec, int steps, const OptimizeOutcome& opt) {
  RunOptions run;
  run.scenePath = kScene;
  DesignEvaluator evaluator(kScene, spec, run, 1.0 / 15, 60.0 / 15);
  const EvaluationLimits limits{spec.targetNoise, spec.maxSeconds};
  double best = INFINITY, seconds = 0;
  std::vector<double> bestX;
  const auto& p = params.parameters();
  for (int i = 0; i < steps; ++i)
    for (int j = 0; j < steps; ++j) {
      std::vector<double> x = params.start();
      x[0] = p[0].low + (p[0].high - p[0].low) * i / (steps - 1);
      x[1] = p[1].low + (p[1].high - p[1].low) * j / (steps - 1);
      const DesignScore d = evaluator.evaluate(params.apply(x), limits);
      seconds += d.seconds;
      if (d.verdict == regulation::Verdict::Pass && d.objective < best) best = d.objective, bestX = x;
    }
  const DesignScore& o = opt.evaluations[size_t(opt.best)].score;
  std::printf("grid %dx%d: best %.2f lm at spread [%.1f, %.1f] in %d evaluations, %.0f s\n", steps, steps, best,
              bestX.empty() ? NAN : bestX[0], bestX.empty() ? NAN : bestX[1], steps * steps, seconds);
  std::printf(
      "optimiser (%s): best %.2f lm at spread [%.1f, %.1f] in %zu evaluations (%.2f of the grid's); "
      "best / grid = %.3f; at the run's target noise %.2f lm (%s)\n",
      spec.method.c_str(), o.objective, opt.evaluations[size_t(opt.best)].x[0], opt.evaluations[size_t(opt.best)].x[1],
      opt.evaluations.size(), double(opt.evaluations.size()) / (steps * steps), o.objective / best,
      opt.bestFinal.objective, regulation::toString(opt.bestFinal.verdict).c_str());
}

}  // namespace

// The least passing flux of spread [h, v] at the scene's trace target noise.
void leastFluxAt(const DesignParameters& params, const Scene& scene, double h, double v) {
  RunOptions run;
  run.scenePath = kScene;
  DesignEvaluator evaluator(kScene, *scene.optimize, run, 1.0 / 15, 60.0 / 15);
  std::vector<double> x = params.start();
  x[0] = h;
  x[1] = v;
  const DesignScore d = evaluator.evaluate(params.apply(x), {scene.trace.targetNoise, scene.trace.maxSeconds});
  std::printf("spread [%g, %g] at target noise %g: %.2f ± %.2f lm, %s (%.1f s)\n", h, v, scene.trace.targetNoise,
              d.objective, d.sigma, regulation::toString(d.verdict).c_str(), d.seconds);
}

int main(int argc, char** argv) {
  const bool at = argc == 4 && std::string(argv[1]) == "at";
  const int steps = argc > 1 && !at ? std::atoi(argv[1]) : 10;
  auto scene = loadScene(kScene);
  auto root = parseYamlFile(kScene);
  if (!scene || !root || !scene->optimize) {
    std::fprintf(stderr, "cannot load %s\n", kScene.c_str());
    return 2;
  }
  auto params = DesignParameters::resolve(*root, *scene->optimize, kScene);
  if (!params) {
    std::fprintf(stderr, "%s\n", params.error().toString().c_str());
    return 2;
  }
  if (at) {
    leastFluxAt(*params, *scene, std::atof(argv[2]), std::atof(argv[3]));
    return 0;
  }
  evaluationTimes(*params, *scene->optimize);
  OptimizeOptions options;
  options.run.scenePath = kScene;
  auto opt = optimizeScene(options);
  if (!opt || opt->best < 0) {
    std::fprintf(stderr, "the optimiser found no design\n");
    return 1;
  }
  gridSearch(*params, *scene->optimize, steps, *opt);
  return 0;
}
