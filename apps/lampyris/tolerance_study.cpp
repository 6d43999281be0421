#include "tolerance_study.h"

#include <algorithm>
#include <cmath>

#include "lampyris/core/cie.h"
#include "lampyris/core/json_writer.h"
#include "lampyris/core/rng.h"
#include "version.h"

namespace lampyris::app {

using namespace lampyris::regulation;

namespace {

constexpr double kZ95 = 1.959963984540054;

// Every drawn quantity in draw order (what the sensitivity ranks).
std::vector<ToleranceVariable> variablesOf(const Tolerances& tol) {
  std::vector<ToleranceVariable> v;
  for (const SourceTolerance& t : tol.sources) {
    if (t.hasFlux) v.push_back({t.source + " flux_lm", "lm"});
    if (t.hasChromaticity) {
      v.push_back({t.source + " x", "CIE 1931 x"});
      v.push_back({t.source + " y", "CIE 1931 y"});
    }
  }
  return v;
}

// A chromaticity tolerance scales the source's X and Z by ratios to its nominal x/y and z/y.
Status checkChromaticityMovable(const Scene& scene) {
  for (const SourceTolerance& t : scene.tolerances->sources) {
    if (!t.hasChromaticity) continue;
    const XYZ c = spectrumToXYZ(scene.sources[t.sourceIndex].spectrum);
    if (!(c.X > 0 && c.Y > 0 && c.Z > 0))
      return Error{scene.path, 0, 0,
                   "tolerances of source '" + t.source +
                       "': found a spectrum with no X or Z (CIE 1931), expected one whose chromaticity a colour bin "
                       "can move (give the source a spectrum with light across the visible range)"};
  }
  return {};
}

// Sample k: one scale per source (nominal where the file gives no tolerance) and the values
// drawn. Each tolerance takes the same random numbers whatever it draws (2 for a flux, 3 for a
// chromaticity), so adding a bin table to one source leaves the others' draws as they were.
void drawSample(const Scene& scene, long k, std::vector<SourceScale>& scales, std::vector<double>& values) {
  const Tolerances& tol = *scene.tolerances;
  Rng rng(tol.seed, kToleranceStream, uint64_t(k));
  scales.assign(scene.sources.size(), SourceScale{});
  values.clear();
  for (const SourceTolerance& t : tol.sources) {
    const Source& src = scene.sources[t.sourceIndex];
    const double u1 = rng.uniform(), u2 = rng.uniform();
    const double u3 = rng.uniform(), u4 = rng.uniform(), u5 = rng.uniform();
    SourceScale s;
    if (t.hasFlux) {
      const double lm = std::max(0.0, t.fluxLm.draw(u1, u2));  // a normal's far tail, clipped at no light
      const double f = lm / src.fluxLm;
      s = {f, f, f};
      values.push_back(lm);
    }
    if (t.hasChromaticity) {
      const XYZ c = spectrumToXYZ(src.spectrum);
      const double sum = c.X + c.Y + c.Z;
      const auto xy = t.chromaticity.draw(u3, u4, u5);
      const SourceScale moved = chromaticityScale(c.X / sum, c.Y / sum, xy[0], xy[1]);
      s = {s.x * moved.x, s.y * moved.y, s.z * moved.z};
      values.insert(values.end(), {xy[0], xy[1]});
    }
    scales[t.sourceIndex] = s;
  }
}

void count(Verdict v, long& passed, long& failed, long& undecided) {
  if (v == Verdict::Pass) ++passed;
  if (v == Verdict::Fail) ++failed;
  if (v == Verdict::Undecided) ++undecided;
}

// The value at fraction q of sorted `v` (linear between order statistics).
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const double at = q * double(v.size() - 1);
  const size_t i = size_t(at);
  if (i + 1 >= v.size()) return v.back();
  return v[i] + (at - double(i)) * (v[i + 1] - v[i]);
}

std::vector<Sensitivity> rankEffects(const std::vector<ToleranceVariable>& vars,
                                     const std::vector<std::vector<double>>& drawn, const std::vector<double>& cd) {
  std::vector<Sensitivity> out;
  const double n = double(cd.size());
  if (n < 2) return out;
  double mc = 0;
  for (double c : cd) mc += c / n;
  for (size_t j = 0; j < vars.size(); ++j) {
    double mv = 0, vv = 0, cov = 0;
    for (size_t k = 0; k < cd.size(); ++k) mv += drawn[k][j] / n;
    for (size_t k = 0; k < cd.size(); ++k) {
      vv += (drawn[k][j] - mv) * (drawn[k][j] - mv);
      cov += (drawn[k][j] - mv) * (cd[k] - mc);
    }
    out.push_back({vars[j].name, vv > 0 ? cov / std::sqrt(vv * (n - 1)) : 0.0});
  }
  std::sort(out.begin(), out.end(),
            [](const Sensitivity& a, const Sensitivity& b) { return std::abs(a.effectCd) > std::abs(b.effectCd); });
  return out;
}

void addOthers(const Verdicts& v, std::vector<ItemCount>& others) {
  if (others.empty()) {
    for (const auto& g : v.groups) others.push_back({"group " + g.name});
    for (const auto& r : v.rules) others.push_back({r.name});
    others.push_back({"colour"});
  }
  size_t i = 0;
  for (const auto& g : v.groups) count(g.verdict, others[i].passed, others[i].failed, others[i].undecided), ++i;
  for (const auto& r : v.rules) count(r.verdict, others[i].passed, others[i].failed, others[i].undecided), ++i;
  if (v.color.verdict != Verdict::NotChecked)
    count(v.color.verdict, others[i].passed, others[i].failed, others[i].undecided);
  else
    ++others[i].passed;  // no colour requirement: nothing to fail
}

// The item with the fewest passes (ties: the most fails); "" when every item always passes.
std::string leastPassing(const ToleranceSummary& s) {
  std::string name;
  long passes = s.samples, fails = -1;
  auto consider = [&](const std::string& n, long p, long f) {
    if (p < passes || (p == passes && p < s.samples && f > fails)) name = n, passes = p, fails = f;
  };
  for (const auto& p : s.points) consider(p.point.name, p.passed, p.failed);
  for (const auto& o : s.others) consider(o.name, o.passed, o.failed);
  return name;
}

}  // namespace

double wilsonLower(long k, long n, double z) {
  if (n <= 0) return 0;
  const double p = double(k) / double(n), z2n = z * z / double(n);
  return std::max(0.0, (p + z2n / 2 - z * std::sqrt(p * (1 - p) / double(n) + z2n / (4 * double(n)))) / (1 + z2n));
}

double wilsonUpper(long k, long n, double z) {
  if (n <= 0) return 1;
  const double p = double(k) / double(n), z2n = z * z / double(n);
  return std::min(1.0, (p + z2n / 2 + z * std::sqrt(p * (1 - p) / double(n) + z2n / (4 * double(n)))) / (1 + z2n));
}

Result<ToleranceSummary> studyTolerances(const Scene& scene, const SourceFarFieldAccumulator& far,
                                         const Regulation& reg) {
  if (!scene.tolerances) return Error{scene.path, 0, 0, "found no `tolerances:` block, expected one for tolerance"};
  LAMPYRIS_TRY(checkChromaticityMovable(scene));
  ToleranceSummary s;
  s.samples = scene.tolerances->samples;
  s.variables = variablesOf(*scene.tolerances);
  for (const auto& p : reg.points) s.points.push_back({p});
  std::vector<std::vector<double>> cd(reg.points.size()), drawn;
  std::vector<SourceScale> scales;
  std::vector<double> values;
  for (long k = 0; k < s.samples; ++k) {
    drawSample(scene, k, scales, values);
    drawn.push_back(values);
    auto v = check(reg, far.combine(scales));
    if (!v) return v.error();
    count(v->verdict, s.passed, s.failed, s.undecided);
    for (size_t i = 0; i < v->points.size(); ++i) {
      count(v->points[i].verdict, s.points[i].passed, s.points[i].failed, s.points[i].undecided);
      cd[i].push_back(v->points[i].valueCd);
    }
    addOthers(*v, s.others);
  }
  for (size_t i = 0; i < s.points.size(); ++i) {
    PointSpread& p = s.points[i];
    p.p05Cd = quantile(cd[i], 0.05);
    p.p50Cd = quantile(cd[i], 0.50);
    p.p95Cd = quantile(cd[i], 0.95);
    if (p.passed < s.samples) p.sensitivity = rankEffects(s.variables, drawn, cd[i]);
  }
  s.yieldLo = wilsonLower(s.passed, s.samples, kZ95);
  s.yieldHi = wilsonUpper(s.passed + s.undecided, s.samples, kZ95);
  s.firstToFail = leastPassing(s);
  return s;
}

std::string toleranceJson(const ToleranceSummary& s, const std::string& scenePath, const ProgressiveSummary& run,
                          double seconds) {
  const double n = double(std::max(1L, s.samples));
  JsonWriter j;
  j.beginObject();
  j.field("lampyris_version", kLampyrisVersion).field("scene", scenePath);
  j.field("samples", s.samples).field("passed", s.passed).field("failed", s.failed).field("undecided", s.undecided);
  j.field("yield", s.yield());
  j.key("yield_ci95").beginArray().value(s.yieldLo).value(s.yieldHi).endArray();
  j.field("yield_interval",
          "Wilson 95 %; undecided samples count as fails for the lower bound, as passes for the upper");
  j.field("first_to_fail", s.firstToFail);
  j.key("variables").beginArray();
  for (const auto& v : s.variables) j.beginObject().field("name", v.name).field("unit", v.unit).endObject();
  j.endArray();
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
    j.beginObject().field("point", p.point.name).field("unit", "cd per standard deviation of the variable");
    j.key("ranked").beginArray();
    for (const auto& e : p.sensitivity)
      j.beginObject().field("variable", e.variable).field("effect_cd", e.effectCd).endObject();
    j.endArray().endObject();
  }
  j.endArray();
  j.key("far_field").beginObject().field("passes", run.passes).field("photons", run.photons);
  j.field("noise_reached", run.noise)
      .field("seconds", run.seconds)
      .field("stopped_by", toString(run.reason))
      .endObject();
  j.field("seconds", seconds);
  j.endObject();
  return j.str() + "\n";
}

}  // namespace lampyris::app
