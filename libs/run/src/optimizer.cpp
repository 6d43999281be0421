// The optimiser's loop (optimizer.h).
#include "lampyris/run/optimizer.h"

#include <nlopt.h>

#include <algorithm>
#include <cmath>

#include "lampyris/core/statistics.h"
#include "lampyris/run/optimize_output.h"
#include "lampyris/yaml/yaml_reader.h"

namespace lampyris::app {

namespace {

constexpr double kComparisonZ = 1.96;  // two designs differ at 95 % confidence
constexpr double kInitialStep = 0.15;  // of each normalised range

// What the NLopt callback sees: the search's state.
struct Search {
  const OptimizeSpec* spec = nullptr;
  const DesignParameters* parameters = nullptr;
  DesignEvaluator* evaluator = nullptr;
  const OptimizeOptions* options = nullptr;
  std::vector<size_t> searched;  // the parameters NLopt moves (least_flux: not the fluxes)
  OptimizeOutcome* out = nullptr;
  std::vector<OptimizeEvaluation> resumed;  // from an interrupted run's optimize.json
  size_t replayed = 0;                      // resumed evaluations used so far
  bool interrupted = false;
  nlopt_opt opt = nullptr;
};

std::vector<double> fullX(const Search& s, const double* normalised) {
  std::vector<double> x = s.parameters->start();
  for (size_t k = 0; k < s.searched.size(); ++k) {
    const DesignParameter& p = s.parameters->parameters()[s.searched[k]];
    x[s.searched[k]] = p.low + normalised[k] * (p.high - p.low);
  }
  return x;
}

// The same parameters, up to optimize.json's 10 significant digits (a resumed run's record).
bool sameDesign(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (size_t k = 0; k < a.size(); ++k)
    if (std::abs(a[k] - b[k]) > 1e-9 * (std::abs(a[k]) + std::abs(b[k])) + 1e-300) return false;
  return true;
}

// One evaluation (or its replay from a resumed run) recorded in the outcome.
OptimizeEvaluation record(Search& s, const std::vector<double>& x, const EvaluationLimits& limits, bool retrace) {
  OptimizeEvaluation e;
  if (s.replayed < s.resumed.size() && sameDesign(s.resumed[s.replayed].x, x)) {
    e = s.resumed[s.replayed++];
  } else {
    e.x = x;
    e.retrace = retrace;
    e.score = s.evaluator->evaluate(s.parameters->apply(x), limits);
    // Stopped in the middle: its score is of an unfinished trace, so it is not kept (a resumed
    // run traces it again).
    if (s.options->run.interrupted && s.options->run.interrupted()) {
      s.interrupted = true;
      e.score.objective = INFINITY;
      return e;
    }
  }
  s.out->evaluations.push_back(e);
  if (s.options->progress) s.options->progress(*s.out);
  return s.out->evaluations.back();
}

bool clearlyBetter(const DesignScore& a, const DesignScore& b) {
  return a.objective < b.objective - kComparisonZ * std::hypot(a.sigma, b.sigma);
}

// The new evaluation `index` against the best: better beyond noise, or within it after both are
// traced again at half the noise (the lower mean wins).
void updateBest(Search& s, size_t index) {
  OptimizeOutcome& out = *s.out;
  if (out.best < 0) {
    if (std::isfinite(out.evaluations[index].score.objective)) out.best = long(index);
    return;
  }
  const DesignScore now = out.evaluations[index].score, best = out.evaluations[size_t(out.best)].score;
  if (!(now.objective < best.objective)) return;
  if (clearlyBetter(now, best)) {
    out.best = long(index);
    return;
  }
  // Within noise, with no room in the budget to trace both again: the lower mean wins.
  if (long(out.evaluations.size()) + 2 > s.spec->evaluations) {
    out.best = long(index);
    return;
  }
  const EvaluationLimits finer{s.spec->targetNoise / 2, s.spec->maxSeconds * 4};
  const std::vector<double> xNow = out.evaluations[index].x, xBest = out.evaluations[size_t(out.best)].x;
  const size_t again = out.evaluations.size();
  record(s, xNow, finer, true);
  record(s, xBest, finer, true);
  if (out.evaluations.size() < again + 2) return;  // interrupted
  if (out.evaluations[again].score.objective < out.evaluations[again + 1].score.objective) out.best = long(again);
}

double objective(unsigned n, const double* normalised, double*, void* data) {
  Search& s = *static_cast<Search*>(data);
  (void)n;
  const size_t index = s.out->evaluations.size();
  const EvaluationLimits limits{s.spec->targetNoise, s.spec->maxSeconds};
  const double value = record(s, fullX(s, normalised), limits, false).score.objective;
  if (!s.interrupted) updateBest(s, index);
  if (s.opt && (s.interrupted || long(s.out->evaluations.size()) >= s.spec->evaluations)) nlopt_force_stop(s.opt);
  return std::isfinite(value) ? value : 1e300;
}

nlopt_algorithm algorithmOf(const std::string& method) {
  if (method == "cobyla") return NLOPT_LN_COBYLA;
  if (method == "neldermead") return NLOPT_LN_NELDERMEAD;
  return NLOPT_LN_BOBYQA;
}

// The radical inverse of i in `base`: the i-th Halton coordinate, in [0, 1).
double halton(unsigned i, unsigned base) {
  double f = 1, r = 0;
  for (; i > 0; i /= base) {
    f /= base;
    r += f * (i % base);
  }
  return r;
}

std::vector<double> normalisedOf(const Search& s, const std::vector<double>& x) {
  std::vector<double> out;
  for (size_t k : s.searched) {
    const DesignParameter& p = s.parameters->parameters()[k];
    out.push_back((x[k] - p.low) / (p.high - p.low));
  }
  return out;
}

// A look over the whole space before the local search: the start, then Halton points (bases 2,
// 3, 5, 7, ...) over the normalised ranges, 2n + 1 designs in all (as many as BOBYQA's own first
// model takes), at most a quarter of the evaluations. A local method
// stays in the basin it starts from, and a lamp's objective has several (a wide spread and a
// narrow one may both pass); the local search starts from the best design found here.
std::vector<double> scout(Search& s, std::vector<double> x0) {
  static constexpr unsigned kBases[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37};
  const unsigned n = unsigned(s.searched.size());
  const int points = std::min(s.spec->evaluations / 4, int(2 * n + 1));
  objective(n, x0.data(), nullptr, &s);
  for (int i = 1; i < points && !s.interrupted && n <= std::size(kBases); ++i) {
    std::vector<double> x(n);
    for (unsigned k = 0; k < n; ++k) x[k] = halton(unsigned(i), kBases[k]);
    objective(n, x.data(), nullptr, &s);
  }
  if (s.out->best >= 0) x0 = normalisedOf(s, s.out->evaluations[size_t(s.out->best)].x);
  return x0;
}

// NLopt over the searched parameters, normalised to [0, 1] each, after the scout; returns why it
// stopped.
std::string runNlopt(Search& s) {
  const unsigned n = unsigned(s.searched.size());
  std::vector<double> x0 = normalisedOf(s, s.parameters->start()), lo(n, 0.0), hi(n, 1.0), step(n, kInitialStep);
  x0 = scout(s, x0);
  const int left = s.spec->evaluations - int(s.out->evaluations.size());
  if (s.interrupted) return "interrupted";
  if (left <= 0) return "evaluations";
  s.opt = nlopt_create(algorithmOf(s.spec->method), n);
  nlopt_set_lower_bounds(s.opt, lo.data());
  nlopt_set_upper_bounds(s.opt, hi.data());
  nlopt_set_initial_step(s.opt, step.data());
  nlopt_set_min_objective(s.opt, objective, &s);
  nlopt_set_maxeval(s.opt, left);
  nlopt_set_xtol_abs1(s.opt, 1e-3);
  double best = 0;
  const nlopt_result r = nlopt_optimize(s.opt, x0.data(), &best);
  nlopt_destroy(s.opt);
  s.opt = nullptr;
  if (s.interrupted) return "interrupted";
  if (r == NLOPT_MAXEVAL_REACHED || r == NLOPT_FORCED_STOP) return "evaluations";
  return "converged";
}

// The run as if every LED had `factor` times its flux: far fields are linear in flux.
void scaleFluxes(RunOutcome& run, double factor) {
  for (Source& src : run.scene.sources) src.fluxLm *= factor;
  if (run.intensity) run.intensity->scaleFlux(factor);
  for (IntensityGrid& g : run.functionGrids) g.scaleFlux(factor);
  if (run.functions) run.functions->scaleFluxes(factor);
}

// least_flux's bounds on the common flux factor: every varied flux within its range.
std::pair<double, double> fluxScaleRange(const DesignParameters& parameters) {
  double lo = 0, hi = INFINITY;
  for (const DesignParameter& p : parameters.parameters())
    if (p.isFlux && p.start > 0) {
      lo = std::max(lo, p.low / p.start);
      hi = std::min(hi, p.high / p.start);
    }
  return {lo, hi};
}

// The best design at the run's own target noise; under least_flux its fluxes scaled.
void finalEvaluation(Search& s, const RunOptions& run, const Scene& scene) {
  OptimizeOutcome& out = *s.out;
  const EvaluationLimits full{run.targetNoise.value_or(scene.trace.targetNoise),
                              run.maxSeconds.value_or(scene.trace.maxSeconds)};
  const std::vector<double> x = out.evaluations[size_t(out.best)].x;
  out.bestFinal = s.evaluator->evaluate(s.parameters->apply(x), full);
  out.bestX = x;
  if (s.spec->goal == OptimizeGoal::LeastFlux)
    for (size_t k = 0; k < x.size(); ++k)
      if (s.parameters->parameters()[k].isFlux) out.bestX[k] = x[k] * out.bestFinal.fluxScale;
  out.bestSceneText = designText(*s.parameters, out.bestX);
  out.bestRun = s.evaluator->takeLastOutcome();
  if (out.bestRun && s.spec->goal == OptimizeGoal::LeastFlux) scaleFluxes(*out.bestRun, out.bestFinal.fluxScale);
}

}  // namespace

std::string designText(const DesignParameters& parameters, const std::vector<double>& x) {
  YAML::Emitter text;
  text << parameters.apply(x);
  return std::string(text.c_str()) + "\n";
}

Result<OptimizeOutcome> optimizeScene(const OptimizeOptions& options) {
  const std::string& path = options.run.scenePath;
  LAMPYRIS_ASSIGN_OR_RETURN(const Scene scene, loadScene(path));
  if (!scene.optimize) return makeError(path, 0, "found no 'optimize:' block, expected one saying what to vary");
  const OptimizeSpec& spec = *scene.optimize;
  LAMPYRIS_ASSIGN_OR_RETURN(const YAML::Node root, parseYamlFile(path));
  LAMPYRIS_ASSIGN_OR_RETURN(const DesignParameters parameters, DesignParameters::resolve(root, spec, path));
  const auto [minScale, maxScale] = fluxScaleRange(parameters);
  const bool leastFlux = spec.goal == OptimizeGoal::LeastFlux;
  DesignEvaluator evaluator(path, spec, options.run, leastFlux ? minScale : 1, leastFlux ? maxScale : 1);
  OptimizeOutcome out;
  out.spec = spec;
  out.judged = scene.regulation || !scene.functions.empty();
  out.parameters = parameters.parameters();
  Search s{&spec, &parameters, &evaluator, &options, {}, &out};
  if (options.run.resume) {
    LAMPYRIS_ASSIGN_OR_RETURN(s.resumed, readOptimizeProgress(options.run.outDir, out.parameters));
  }
  for (size_t k = 0; k < parameters.size(); ++k)
    if (!(leastFlux && parameters.parameters()[k].isFlux)) s.searched.push_back(k);
  if (s.searched.empty()) {
    record(s, parameters.start(), {spec.targetNoise, spec.maxSeconds}, false);
    if (!s.interrupted) updateBest(s, 0);
    out.stoppedBy = s.interrupted ? "interrupted" : "no_parameters";
  } else {
    out.stoppedBy = runNlopt(s);
  }
  if (out.best >= 0 && out.stoppedBy != "interrupted") finalEvaluation(s, options.run, scene);
  return out;
}

}  // namespace lampyris::app
