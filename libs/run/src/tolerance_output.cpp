#include "lampyris/run/tolerance_output.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "lampyris/core/json_writer.h"
#include "lampyris/core/text.h"
#include "lampyris/run/version.h"

namespace lampyris::app {

using namespace lampyris::regulation;

namespace {

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string q = "\"";
  for (char c : text) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string g9(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::string percent(double fraction) { return toShortString(100 * fraction) + " %"; }

// How near a point comes to its limit over the samples: its 5 % value over its minimum, or its
// 95 % value under its maximum, minus 1 (negative: at least 5 % of the samples fail it).
double closeness(const PointSpread& p) {
  double m = INFINITY;
  if (p.point.minCd > 0) m = p.p05Cd / p.point.minCd - 1;
  if (p.point.maxCd < kNoMaximum) m = std::min(m, 1 - p.p95Cd / p.point.maxCd);
  return m;
}

}  // namespace

namespace {

// The yield and its interval: the lamp's, or one function's.
void writeYield(JsonWriter& j, const ToleranceSummary& s) {
  j.field("samples", s.samples).field("passed", s.passed).field("failed", s.failed).field("undecided", s.undecided);
  j.field("yield", s.yield());
  j.key("yield_ci95").beginArray().value(s.yieldLo).value(s.yieldHi).endArray();
  j.field("yield_interval",
          "Wilson 95 %; undecided samples count as fails for the lower bound, as passes for the upper");
  j.field("first_to_fail", s.firstToFail);
}

// Per test point, group, rule and colour: how often each passes, and what drives the points.
void writeItems(JsonWriter& j, const ToleranceSummary& s) {
  const double n = double(std::max(1L, s.samples));
  j.key("points").beginArray();
  for (const auto& p : s.points) {
    j.beginObject().field("name", p.point.name).field("h_deg", p.point.at.hDeg).field("v_deg", p.point.at.vDeg);
    j.field("min_cd", p.point.minCd);
    if (p.point.maxCd < kNoMaximum) j.field("max_cd", p.point.maxCd);
    j.field("pass_fraction", double(p.passed) / n).field("fail_fraction", double(p.failed) / n);
    j.field("undecided_fraction", double(p.undecided) / n);
    j.field("p05_cd", p.p05Cd).field("p50_cd", p.p50Cd).field("p95_cd", p.p95Cd).endObject();
  }
  j.endArray();
  j.key("others").beginArray();
  for (const auto& o : s.others)
    j.beginObject()
        .field("name", o.name)
        .field("pass_fraction", double(o.passed) / n)
        .field("fail_fraction", double(o.failed) / n)
        .field("undecided_fraction", double(o.undecided) / n)
        .endObject();
  j.endArray();
  j.key("sensitivity").beginArray();  // per point that does not always pass
  for (const auto& p : s.points) {
    if (p.sensitivity.empty()) continue;
    j.beginObject().field("point", p.point.name).field("unit", "cd");
    j.field("effect", "slope: cd per standard deviation of the variable");
    j.field("spread", "standard deviation of the intensity a parabola in the variable alone explains; ranked by it");
    j.key("ranked").beginArray();
    for (const auto& e : p.sensitivity)
      j.beginObject()
          .field("variable", e.variable)
          .field("effect_cd", e.effectCd)
          .field("spread_cd", e.spreadCd)
          .endObject();
    j.endArray().endObject();
  }
  j.endArray();
}

void writeRunInfo(JsonWriter& j, const ToleranceRunInfo& info) {
  const ProgressiveSummary& run = info.nominal;
  j.key("far_field").beginObject().field("passes", run.passes).field("photons", run.photons);
  j.field("noise_reached", run.noise)
      .field("seconds", run.seconds)
      .field("stopped_by", toString(run.reason))
      .endObject();
  j.key("retrace").beginObject().field("samples", info.retracedSamples);
  j.field("passes_per_sample", info.passesPerSample).field("photons_per_pass", info.photonsPerPass);
  j.field("random_numbers", "common: every sample traces the nominal run's seed, passes and photons");
  j.field("seconds", info.retraceSeconds).endObject();
  j.field("seconds", info.seconds).field("cpu_seconds", info.cpuSeconds);
}

}  // namespace

std::string toleranceJson(const ToleranceSummary& s, const std::string& scenePath, const ToleranceRunInfo& info,
                          const std::vector<FunctionTolerance>* functions) {
  JsonWriter j;
  j.beginObject();
  j.field("lampyris_version", kLampyrisVersion).field("scene", scenePath);
  writeYield(j, s);
  j.key("variables").beginArray();
  for (const auto& v : s.variables) j.beginObject().field("name", v.name).field("unit", v.unit).endObject();
  j.endArray();
  if (functions) {
    j.key("functions").beginArray();
    for (const FunctionTolerance& f : *functions) {
      j.beginObject().field("name", f.name);
      writeYield(j, f.summary);
      writeItems(j, f.summary);
      j.endObject();
    }
    j.endArray();
  } else {
    writeItems(j, s);
  }
  writeRunInfo(j, info);
  j.endObject();
  return j.str() + "\n";
}

std::string toleranceSamplesCsv(const ToleranceSummary& s, const std::vector<FunctionTolerance>* functions) {
  std::string out = "sample";
  for (const auto& v : s.variables) out += "," + csvField(v.name + " (" + v.unit + ")");
  out += ",verdict";
  // One function's columns, or each function's prefixed by its name.
  std::vector<std::pair<std::string, const ToleranceSummary*>> parts;
  if (functions)
    for (const FunctionTolerance& f : *functions) parts.emplace_back(f.name + " ", &f.summary);
  else
    parts.emplace_back("", &s);
  for (const auto& [prefix, f] : parts) {
    if (!prefix.empty()) out += "," + csvField(prefix + "verdict");
    for (const auto& p : f->points) out += "," + csvField(prefix + p.point.name + " (cd)");
  }
  out += "\n";
  for (size_t k = 0; k < s.drawn.size(); ++k) {
    out += std::to_string(k);
    for (double v : s.drawn[k]) out += "," + g9(v);
    out += "," + toString(s.verdicts[k]);
    for (const auto& [prefix, f] : parts) {
      if (!prefix.empty()) out += "," + toString(f->verdicts[k]);
      for (const auto& p : f->points) out += "," + g9(p.valuesCd[k]);
    }
    out += "\n";
  }
  return out;
}

ReportContext::ToleranceStudy toleranceReport(const ToleranceSummary& s, const ToleranceRunInfo& run) {
  ReportContext::ToleranceStudy t;
  t.summary = "Yield " + toShortString(s.yield()) + " (95 % interval " + toShortString(s.yieldLo) + " … " +
              toShortString(s.yieldHi) + ") over " + std::to_string(s.samples) +
              " samples: " + std::to_string(s.passed) + " pass, " + std::to_string(s.failed) + " fail, " +
              std::to_string(s.undecided) + " undecided" +
              (s.firstToFail.empty() ? "." : "; first to fail: " + s.firstToFail + ".");
  t.header = {"point",     "min (cd)", "max (cd)",  "pass",      "fail",
              "undecided", "5 % (cd)", "50 % (cd)", "95 % (cd)", "driven by (spread, cd)"};
  const double n = double(std::max(1L, s.samples));
  std::vector<const PointSpread*> order;
  for (const auto& p : s.points) {
    order.push_back(&p);
    const bool moves = !p.sensitivity.empty() && p.sensitivity[0].spreadCd > 0;
    const std::string top =
        moves ? p.sensitivity[0].variable + " (" + toShortString(p.sensitivity[0].spreadCd) + ")" : "–";
    t.rows.push_back({p.point.name, p.point.minCd > 0 ? toShortString(p.point.minCd) : "–",
                      p.point.maxCd < kNoMaximum ? toShortString(p.point.maxCd) : "–", percent(double(p.passed) / n),
                      percent(double(p.failed) / n), percent(double(p.undecided) / n), toShortString(p.p05Cd),
                      toShortString(p.p50Cd), toShortString(p.p95Cd), top});
  }
  std::stable_sort(order.begin(), order.end(), [](const PointSpread* a, const PointSpread* b) {
    return a->passed != b->passed ? a->passed < b->passed : closeness(*a) < closeness(*b);
  });
  for (size_t i = 0; i < order.size() && i < 4; ++i) {
    const PointSpread& p = *order[i];
    if (i > 0 && p.passed == s.samples) break;  // one always-passing point (the closest) at most
    t.histograms.push_back({p.point.name,
                            p.point.name + ": pass " + percent(double(p.passed) / n) + ", fail " +
                                percent(double(p.failed) / n) + ", undecided " + percent(double(p.undecided) / n) +
                                " of " + std::to_string(s.samples) + " samples; red: the regulation's limits",
                            p.valuesCd, p.point.minCd, p.point.maxCd < kNoMaximum ? p.point.maxCd : HUGE_VAL});
  }
  t.note =
      "Yield interval: Wilson 95 %, undecided samples counted as fails for the lower bound and as passes for "
      "the upper. Flux and colour recombined exactly from per-source tallies; ";
  t.note += run.retracedSamples > 0
                ? std::to_string(run.retracedSamples) + " samples re-traced with common random numbers (" +
                      std::to_string(run.passesPerSample) + " passes of " + std::to_string(run.photonsPerPass) +
                      " photons each, " + toShortString(run.retraceSeconds) + " s)."
                : "no sample re-traced (no position, tilt, part or material tolerance).";
  return t;
}

}  // namespace lampyris::app
