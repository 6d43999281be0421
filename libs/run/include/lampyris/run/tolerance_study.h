#pragma once
// `lampyris tolerance` as functions (the Python API may call them too): the far field traced
// once with every source apart, the scene's tolerance samples drawn and recombined, each sample
// checked against the regulation with the checker's per-point confidence, and the yield.
//
// Conventions:
// - Sample k draws its random numbers from the stream (tolerances.seed, kToleranceStream, k),
//   a fixed number per tolerance in file order, flux and colour first, then the re-traced ones
//   (tolerance_retrace.h): the same sample for every run of the scene.
// - A sample whose verdict is undecided (the tracer's noise leaves a point within its interval)
//   is neither a pass nor a fail. The yield is passed / samples; its 95 % interval is Wilson's,
//   with the undecided counted as fails for the lower bound and as passes for the upper one, so
//   it covers both the sampling over tolerances and the tracer's own noise.
// - Under MPI the samples are shared out (SampleSplit): rank r studies the samples k with
//   k mod ranks = r, and every rank then holds all of them in sample order, so the summary is
//   the one process's, bit for bit.
// - Sensitivity of a point: per drawn variable, the change of the point's intensity per
//   standard deviation of that variable over the samples (cov(v, I) / σ_v, cd, the regression
//   slope), and the spread: the standard deviation of the part of I a parabola in that variable
//   alone explains (cd; a symmetric effect such as a source moved off a reflector's focus has no
//   slope and still a spread). Ranked by the spread.
#include <functional>
#include <string>
#include <vector>

#include "lampyris/core/rng.h"
#include "lampyris/regulation/checker.h"
#include "lampyris/scene/scene.h"
#include "lampyris/trace/far_field/source_far_field.h"

namespace lampyris::app {

constexpr uint64_t kToleranceStream = 19;

// One drawn quantity: "led1 flux_lm" (lm), "led1 x", "led1 y" (CIE 1931), "led1 dx_mm", ...
struct ToleranceVariable {
  std::string name, unit;
};

struct Sensitivity {
  std::string variable;
  double effectCd = 0;  // change of the point's intensity per σ of the variable
  double spreadCd = 0;  // σ of the intensity a parabola in the variable explains
};

struct PointSpread {
  regulation::TestPoint point;
  long passed = 0, failed = 0, undecided = 0;
  double p05Cd = 0, p50Cd = 0, p95Cd = 0;
  std::vector<double> valuesCd;          // per sample
  std::vector<Sensitivity> sensitivity;  // only for a point that does not always pass
};

struct ItemCount {  // a group, a rule or the colour, by name
  std::string name;
  long passed = 0, failed = 0, undecided = 0;
};

struct ToleranceSummary {
  long samples = 0, passed = 0, failed = 0, undecided = 0;
  double yieldLo = 0, yieldHi = 1;  // 95 %
  std::vector<ToleranceVariable> variables;
  std::vector<PointSpread> points;
  std::vector<ItemCount> others;              // groups, rules, colour
  std::string firstToFail;                    // the item that passes least often ("" when all always pass)
  std::vector<std::vector<double>> drawn;     // per sample, its values in `variables` order
  std::vector<regulation::Verdict> verdicts;  // per sample
  [[nodiscard]] double yield() const { return samples > 0 ? double(passed) / double(samples) : 0; }
};

// Wilson's score interval for k successes in n trials at normal quantile z.
double wilsonLower(long k, long n, double z);
double wilsonUpper(long k, long n, double z);

// The far field of one sample, given the sample's random stream after its flux and colour
// draws; it appends what else it draws to `values` (`extra` variables of studyTolerances).
using SampleFarField = std::function<Result<const SourceFarFieldAccumulator*>(Rng& rng, std::vector<double>& values)>;

// How the samples are shared out over processes: this one is `rank` of `ranks`, and
// allGather gives every process every process's numbers in rank order (all of one call the
// same length). The default: one process, no exchange.
struct SampleSplit {
  int rank = 0, ranks = 1;
  std::function<std::vector<std::vector<double>>(const std::vector<double>&)> allGather;
};

// Draws the samples of scene.tolerances and checks each recombination of its far field;
// `nominal` (the nominal lamp's check) names the groups and rules the samples count. With
// `fluxFactors` (one per source: a lamp function's, scene.functions), each sample's sources are
// also scaled by them: the function's yield over the same samples as every other function's.
Result<ToleranceSummary> studyTolerances(const Scene& scene, const regulation::Regulation& reg,
                                         const SampleFarField& farOf, const std::vector<ToleranceVariable>& extra,
                                         const regulation::Verdicts& nominal, const SampleSplit& split = {},
                                         const std::vector<double>* fluxFactors = nullptr);
// Every sample recombined from one far field (flux and colour only).
Result<ToleranceSummary> studyTolerances(const Scene& scene, const SourceFarFieldAccumulator& far,
                                         const regulation::Regulation& reg, const SampleSplit& split = {},
                                         const std::vector<double>* fluxFactors = nullptr);
// The per-source scales of a function's flux factors (all 1 without).
std::vector<SourceScale> functionScales(size_t sources, const std::vector<double>* fluxFactors);

// The whole lamp over the same samples as its functions' studies: a sample passes when every
// function passes, fails when any fails, else is undecided; the yield and its interval as one
// function's. Its points are empty; `firstToFail` names the function that passes least often.
ToleranceSummary lampTolerance(const std::vector<std::string>& names, const std::vector<ToleranceSummary>& functions);

}  // namespace lampyris::app
