// trace: how long and how finely to trace. Every setting is checked against its range by
// TraceSettings::invalid, and refused with the line of its key.
#include <algorithm>
#include <climits>
#include <cstdio>

#include "lampyris/core/text.h"

#include "loader_detail.h"

namespace lampyris {

namespace {

// Whole-number settings against a lower or an upper bound.
std::optional<InvalidSetting> below(const char* key, long value, long bound, const char* why = "") {
  if (value >= bound) return std::nullopt;
  return InvalidSetting{key, std::string("found ") + key + " = " + std::to_string(value) + ", expected at least " +
                                 std::to_string(bound) + why};
}

std::optional<InvalidSetting> above(const char* key, long value, long bound, const char* why = "") {
  if (value <= bound) return std::nullopt;
  return InvalidSetting{key, std::string("found ") + key + " = " + std::to_string(value) + ", expected at most " +
                                 std::to_string(bound) + why};
}

}  // namespace

std::optional<InvalidSetting> TraceSettings::invalid() const {
  static const char* kMethods[] = {"auto", "forward", "backward", "bidirectional"};
  if (std::none_of(std::begin(kMethods), std::end(kMethods), [&](const char* k) { return method == k; }))
    return InvalidSetting{"method", "found method '" + method + "', expected auto, forward, backward or bidirectional"};
  if (!(targetNoise > 0 && targetNoise < 1))
    return InvalidSetting{
        "target_noise", "found target_noise = " + toShortString(targetNoise) + ", expected a relative error in (0, 1)"};
  if (!(radiusAlpha > 0 && radiusAlpha <= 1))
    return InvalidSetting{"radius_alpha", "found radius_alpha = " + toShortString(radiusAlpha) +
                                              ", expected a reduction factor in (0, 1]"};
  if (!(maxSeconds > 0))
    return InvalidSetting{"max_seconds",
                          "found max_seconds = " + toShortString(maxSeconds) + ", expected a positive time"};
  const std::optional<InvalidSetting> checks[] = {
      below("photons_per_pass", photonsPerPass, 1),
      below("image_photons_per_pass", imagePhotonsPerPass, 0),
      below("max_passes", maxPasses, 1),
      below("min_passes", minPasses, std::min(2L, maxPasses), " (the noise estimate needs two passes)"),
      above("min_passes", minPasses, maxPasses, " (= max_passes)"),
      below("max_bounces", maxBounces, 1),
      below("backward_depth", backwardDepth, 1),
      above("backward_depth", backwardDepth, 1000),
      below("samples_per_pixel", samplesPerPixel, 0),
      above("samples_per_pixel", samplesPerPixel, 65536),
      below("max_visibility_points", maxVisibilityPoints, 1000)};
  for (const auto& c : checks)
    if (c) return c;
  return std::nullopt;
}

namespace detail {

namespace {

// A whole-number setting: a long, or an int when `narrow` (refused beyond the int range).
Status readCount(LoadState& s, YamlMap& m, const char* key, long& value, bool narrow) {
  LAMPYRIS_ASSIGN_OR_RETURN(const long v, m.integer(key, value));
  if (narrow && (v > INT_MAX || v < INT_MIN))
    return s.ctx.error(m.node(key),
                       std::string("found ") + key + " = " + std::to_string(v) + ", expected at " +
                           (v > 0 ? "most " + std::to_string(INT_MAX) : "least " + std::to_string(INT_MIN)));
  value = v;
  return {};
}

// path_classes: true / false, or {max_visits, top} (on). `trace` is the trace mapping.
Status loadPathClasses(LoadState& s, YamlMap& trace, TraceSettings::PathClasses& p) {
  if (!trace.has("path_classes")) return {};
  const YAML::Node node = trace.node("path_classes");
  if (!node.IsMap()) {
    LAMPYRIS_ASSIGN_OR_RETURN(p.on, trace.boolean("path_classes", p.on));
    return {};
  }
  LAMPYRIS_ASSIGN_OR_RETURN(auto m, YamlMap::from(node, s.ctx, "'path_classes'", {"max_visits", "top"}));
  p.on = true;
  long visits = p.maxVisits, top = p.top;
  LAMPYRIS_ASSIGN_OR_RETURN(visits, m.integer("max_visits", visits));
  LAMPYRIS_ASSIGN_OR_RETURN(top, m.integer("top", top));
  if (visits < 1 || visits > 12)
    return s.ctx.error(m.node("max_visits"),
                       "found max_visits = " + std::to_string(visits) + ", expected a whole number 1 … 12");
  if (top < 1 || top > 1000)
    return s.ctx.error(m.node("top"), "found top = " + std::to_string(top) + ", expected a whole number 1 … 1000");
  p.maxVisits = int(visits);
  p.top = int(top);
  m.finish();
  return {};
}

}  // namespace

Status loadTrace(LoadState& s, const YAML::Node& node) {
  LAMPYRIS_ASSIGN_OR_RETURN(
      auto m,
      YamlMap::from(node, s.ctx, "'trace'",
                    {"method", "target_noise", "max_seconds", "seed", "photons_per_pass", "image_photons_per_pass",
                     "min_passes", "max_passes", "max_bounces", "backward_depth", "samples_per_pixel",
                     "max_visibility_points", "radius_alpha", "guide_photons", "adaptive_sampling", "path_classes"}));
  TraceSettings& t = s.scene.trace;
  LAMPYRIS_ASSIGN_OR_RETURN(t.method, m.string("method", t.method));
  LAMPYRIS_ASSIGN_OR_RETURN(t.targetNoise, m.number("target_noise", t.targetNoise));
  LAMPYRIS_ASSIGN_OR_RETURN(t.maxSeconds, m.number("max_seconds", t.maxSeconds));
  LAMPYRIS_ASSIGN_OR_RETURN(t.radiusAlpha, m.number("radius_alpha", t.radiusAlpha));
  LAMPYRIS_ASSIGN_OR_RETURN(t.guidePhotons, m.boolean("guide_photons", t.guidePhotons));
  LAMPYRIS_ASSIGN_OR_RETURN(t.adaptiveSampling, m.boolean("adaptive_sampling", t.adaptiveSampling));
  LAMPYRIS_ASSIGN_OR_RETURN(const long seed, m.integer("seed", long(t.seed)));
  if (seed < 0) return s.ctx.error(m.node("seed"), "found a negative seed, expected a whole number ≥ 0");
  t.seed = uint64_t(seed);
  long bounces = t.maxBounces, depth = t.backwardDepth, spp = t.samplesPerPixel;
  LAMPYRIS_TRY(readCount(s, m, "photons_per_pass", t.photonsPerPass, false));
  LAMPYRIS_TRY(readCount(s, m, "image_photons_per_pass", t.imagePhotonsPerPass, false));
  LAMPYRIS_TRY(readCount(s, m, "max_passes", t.maxPasses, false));
  // Without min_passes, the default stops at max_passes.
  if (!m.has("min_passes")) t.minPasses = std::min(t.minPasses, t.maxPasses);
  LAMPYRIS_TRY(readCount(s, m, "min_passes", t.minPasses, false));
  LAMPYRIS_TRY(readCount(s, m, "max_bounces", bounces, true));
  LAMPYRIS_TRY(readCount(s, m, "backward_depth", depth, true));
  LAMPYRIS_TRY(readCount(s, m, "samples_per_pixel", spp, true));
  LAMPYRIS_TRY(readCount(s, m, "max_visibility_points", t.maxVisibilityPoints, false));
  t.maxBounces = int(bounces);
  t.backwardDepth = int(depth);
  t.samplesPerPixel = int(spp);
  // Left out (0), the plan chooses; written, it must be a count.
  for (const auto& [key, value] :
       {std::pair{"samples_per_pixel", spp}, {"image_photons_per_pass", t.imagePhotonsPerPass}})
    if (const auto bad = m.has(key) ? below(key, value, 1) : std::nullopt)
      return s.ctx.error(m.node(key), bad->message);
  if (const auto bad = t.invalid()) return s.ctx.error(m.has(bad->key) ? m.node(bad->key) : node, bad->message);
  LAMPYRIS_TRY(loadPathClasses(s, m, t.pathClasses));
  m.finish();
  return {};
}

}  // namespace detail

}  // namespace lampyris
