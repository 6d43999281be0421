// The `optimize:` block (DESIGN.md §8): its form. Whether each key names a number (or a list of
// numbers) of this file is the optimiser's check (libs/run/design_parameters.cpp): it edits the
// file's YAML, which the loader does not keep.
#include "loader_detail.h"

namespace lampyris {

std::string toString(OptimizeGoal g) {
  switch (g) {
    case OptimizeGoal::LeastFlux:
      return "least_flux";
    case OptimizeGoal::MostMargin:
      return "most_margin";
    case OptimizeGoal::MostUniform:
      return "most_uniform";
  }
  return "?";
}

namespace detail {

namespace {

// A range: [low, high] for a number, [[l1, l2, ...], [h1, h2, ...]] for a list of numbers.
Status loadRange(LoadState& s, const YAML::Node& n, OptimizeVary& v) {
  if (!n.IsSequence() || n.size() != 2)
    return s.ctx.error(n, "found a range that is not [low, high], expected [low, high] or [[lows], [highs]]");
  auto numbersOf = [&](const YAML::Node& x, std::vector<double>& out) -> Status {
    if (x.IsScalar()) {
      LAMPYRIS_ASSIGN_OR_RETURN(const double d, yamlNumber(x, s.ctx, "a range bound"));
      out.push_back(d);
      return {};
    }
    if (!x.IsSequence() || x.size() == 0)
      return s.ctx.error(x, "found a range bound that is neither a number nor a list");
    for (size_t i = 0; i < x.size(); ++i) {
      LAMPYRIS_ASSIGN_OR_RETURN(const double d, yamlNumber(x[i], s.ctx, "a range bound"));
      out.push_back(d);
    }
    return {};
  };
  LAMPYRIS_TRY(numbersOf(n[0], v.low));
  LAMPYRIS_TRY(numbersOf(n[1], v.high));
  if (v.low.size() != v.high.size())
    return s.ctx.error(n, "found low and high bounds of different sizes, expected one high per low");
  for (size_t i = 0; i < v.low.size(); ++i)
    if (!(v.high[i] > v.low[i]))
      return s.ctx.error(n, "found a range whose high bound is not above its low one, expected low < high");
  return {};
}

Result<OptimizeVary> loadVary(LoadState& s, const YAML::Node& n) {
  LAMPYRIS_ASSIGN_OR_RETURN(auto m, YamlMap::from(n, s.ctx, "a 'vary' entry", {"key", "range"}));
  OptimizeVary v;
  v.line = n.Mark().line + 1;
  const YAML::Node key = m.node("key");
  if (key.IsSequence()) {
    LAMPYRIS_ASSIGN_OR_RETURN(v.keys, m.strings("key"));
  } else {
    LAMPYRIS_ASSIGN_OR_RETURN(const std::string k, m.string("key"));
    v.keys.push_back(k);
  }
  if (v.keys.empty()) return s.ctx.error(key, "found no key, expected a key such as sources.led1.flux_lm");
  if (!m.has("range")) return s.ctx.error(n, "a 'vary' entry: missing key 'range'");
  LAMPYRIS_TRY(loadRange(s, m.node("range"), v));
  m.finish();
  return v;
}

Result<OptimizeGoal> goalOf(LoadState& s, YamlMap& m) {
  LAMPYRIS_ASSIGN_OR_RETURN(const std::string goal, m.string("goal"));
  for (OptimizeGoal g : {OptimizeGoal::LeastFlux, OptimizeGoal::MostMargin, OptimizeGoal::MostUniform})
    if (toString(g) == goal) return g;
  return s.ctx.error(m.node("goal"), "found goal '" + goal + "', expected least_flux, most_margin or most_uniform");
}

Status loadPerEvaluation(LoadState& s, YamlMap& m, OptimizeSpec& o) {
  if (!m.has("per_evaluation")) return {};
  LAMPYRIS_ASSIGN_OR_RETURN(auto p, m.map("per_evaluation", {"target_noise", "max_seconds"}));
  LAMPYRIS_ASSIGN_OR_RETURN(o.targetNoise, p.number("target_noise", o.targetNoise));
  LAMPYRIS_ASSIGN_OR_RETURN(o.maxSeconds, p.number("max_seconds", o.maxSeconds));
  if (!(o.targetNoise > 0 && o.targetNoise < 1))
    return s.ctx.error(p.node("target_noise"), "found target_noise outside (0, 1), expected a relative error");
  if (!(o.maxSeconds > 0)) return s.ctx.error(p.node("max_seconds"), "found max_seconds not above 0");
  p.finish();
  return {};
}

// most_uniform's target: one image or one illuminance receiver of the scene.
Status checkUniformityTarget(LoadState& s, YamlMap& m, const YAML::Node& node, const OptimizeSpec& o) {
  if (o.image.empty() == o.receiver.empty())
    return s.ctx.error(node, "most_uniform: found " + std::string(o.image.empty() ? "neither" : "both") +
                                 " 'image' and 'receiver', expected one: what the uniformity is measured on");
  if (!o.image.empty()) {
    for (const ImageDetector& im : s.scene.images)
      if (im.name == o.image) return {};
    return s.ctx.error(m.node("image"),
                       "most_uniform: found image '" + o.image + "', expected the name of an image under 'detectors'");
  }
  for (const IlluminanceReceiver& r : s.scene.illuminance)
    if (r.name == o.receiver) return {};
  return s.ctx.error(m.node("receiver"), "most_uniform: found receiver '" + o.receiver +
                                             "', expected the name of an illuminance receiver under 'detectors'");
}

}  // namespace

Status loadOptimize(LoadState& s, const YAML::Node& node) {
  LAMPYRIS_ASSIGN_OR_RETURN(
      auto m, YamlMap::from(node, s.ctx, "'optimize'",
                            {"vary", "goal", "image", "receiver", "method", "evaluations", "per_evaluation"}));
  OptimizeSpec o;
  o.line = node.Mark().line + 1;
  const YAML::Node vary = m.node("vary");
  if (!vary.IsSequence() || vary.size() == 0)
    return s.ctx.error(node, "found no 'vary' list, expected the keys to vary with their ranges");
  for (size_t i = 0; i < vary.size(); ++i) {
    LAMPYRIS_ASSIGN_OR_RETURN(auto v, loadVary(s, vary[i]));
    o.vary.push_back(std::move(v));
  }
  LAMPYRIS_ASSIGN_OR_RETURN(o.goal, goalOf(s, m));
  LAMPYRIS_ASSIGN_OR_RETURN(o.image, m.string("image", ""));
  LAMPYRIS_ASSIGN_OR_RETURN(o.receiver, m.string("receiver", ""));
  if (o.goal == OptimizeGoal::MostUniform) LAMPYRIS_TRY(checkUniformityTarget(s, m, node, o));
  LAMPYRIS_ASSIGN_OR_RETURN(o.method, m.string("method", o.method));
  if (o.method != "bobyqa" && o.method != "cobyla" && o.method != "neldermead")
    return s.ctx.error(m.node("method"), "found method '" + o.method + "', expected bobyqa, cobyla or neldermead");
  LAMPYRIS_ASSIGN_OR_RETURN(const long n, m.integer("evaluations", o.evaluations));
  if (n < 1 || n > 100000) return s.ctx.error(m.node("evaluations"), "found evaluations outside 1 to 100000");
  o.evaluations = int(n);
  LAMPYRIS_TRY(loadPerEvaluation(s, m, o));
  m.finish();
  s.scene.optimize = std::move(o);
  return {};
}

}  // namespace detail

}  // namespace lampyris
