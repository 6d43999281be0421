// check(): point, group, rule and colour verdicts with their noise intervals (conventions in
// checker.h).
#include "lampyris/regulation/checker.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <utility>

#include "lampyris/core/statistics.h"

namespace lampyris::regulation {

std::string toString(Verdict v) {
  switch (v) {
    case Verdict::Pass:
      return "pass";
    case Verdict::Fail:
      return "fail";
    case Verdict::Undecided:
      return "undecided";
    case Verdict::NotChecked:
      return "not_checked";
  }
  return "?";
}

namespace {

constexpr double kCentreToleranceDeg = 1e-6;
constexpr double kInf = std::numeric_limits<double>::infinity();

// The verdict of one limit for the interval [low, high]. A non-finite end is undecided.
Verdict minVerdict(double low, double high, double limit) {
  if (!std::isfinite(low) || !std::isfinite(high)) return Verdict::Undecided;
  if (low >= limit) return Verdict::Pass;
  if (high < limit) return Verdict::Fail;
  return Verdict::Undecided;
}
Verdict maxVerdict(double low, double high, double limit) {
  if (!std::isfinite(low) || !std::isfinite(high)) return Verdict::Undecided;
  if (high <= limit) return Verdict::Pass;
  if (low > limit) return Verdict::Fail;
  return Verdict::Undecided;
}

// Both limits must pass; any sure failure fails.
Verdict both(Verdict a, Verdict b) {
  if (a == Verdict::Fail || b == Verdict::Fail) return Verdict::Fail;
  if (a == Verdict::Undecided || b == Verdict::Undecided) return Verdict::Undecided;
  return Verdict::Pass;
}
// Either passing suffices (a point excused by its group).
Verdict either(Verdict a, Verdict b) {
  if (a == Verdict::Pass || b == Verdict::Pass) return Verdict::Pass;
  if (a == Verdict::Fail && b == Verdict::Fail) return Verdict::Fail;
  return Verdict::Undecided;
}

// A bin's value and its interval at the check's confidence (IntensityGrid::interval, the one
// intensity.csv states); halfWidth is the interval's half width, z·σ where it is symmetric.
struct Sample {
  double value = 0, relNoise = 0, low = 0, high = 0, halfWidth = 0;
};

Sample sampleAt(const IntensityGrid& g, int ih, int iv, double confidence) {
  const size_t i = g.index(ih, iv);
  Sample s;
  s.value = g.Y[i];
  s.relNoise = i < g.relNoise.size() ? g.relNoise[i] : 0;
  const Interval in = g.interval(i, confidence);
  s.low = in.low;
  s.high = in.high;
  s.halfWidth = 0.5 * (s.high - s.low);  // ∞ while the noise is unknown
  return s;
}

Error noBinError(const HV& at, const std::string& what, const IntensityGrid& g) {
  char buf[300];
  std::snprintf(buf, sizeof buf,
                "found no bin centred on %s H = %g, V = %g deg in the intensity grid (H %s, V %s), expected a bin "
                "centre within %g deg",
                what.c_str(), at.hDeg, at.vDeg, g.h.toString().c_str(), g.v.toString().c_str(), kCentreToleranceDeg);
  return Error{"", 0, 0, buf};
}

// The first bin whose X, Y or Z is not a finite value ≥ 0, as an error (checker.h).
Status checkValuesAreIntensities(const Regulation& reg, const IntensityGrid& g) {
  for (int iv = 0; iv < g.v.count(); ++iv)
    for (int ih = 0; ih < g.h.count(); ++ih) {
      const size_t i = g.index(ih, iv);
      for (const auto& [what, value] :
           {std::pair{"intensity", g.Y[i]}, std::pair{"X", g.X[i]}, std::pair{"Z", g.Z[i]}}) {
        if (std::isfinite(value) && value >= 0) continue;
        std::string point;
        for (const auto& p : reg.points)
          if (std::abs(p.at.hDeg - g.h.at(ih)) <= kCentreToleranceDeg &&
              std::abs(p.at.vDeg - g.v.at(iv)) <= kCentreToleranceDeg)
            point = " (test point " + p.name + ")";
        char buf[300];
        std::snprintf(buf, sizeof buf,
                      "found %s %g cd in the bin at H = %g, V = %g deg%s, expected a finite value >= 0 cd", what, value,
                      g.h.at(ih), g.v.at(iv), point.c_str());
        return Error{"", 0, 0, buf};
      }
    }
  return {};
}

// Margin of a minimum and a maximum, positive inside (checker.h).
void setMargin(PointResult& r) {
  const double mMin = r.point.minCd > 0 ? r.valueCd / r.point.minCd - 1 : kInf;
  const double mMax = std::isfinite(r.point.maxCd) ? 1 - r.valueCd / r.point.maxCd : kInf;
  r.governedByMax = mMax < mMin;
  if (r.governedByMax) {
    r.margin = mMax;
    r.marginHalfWidth = r.halfWidthCd / r.point.maxCd;
  } else if (std::isfinite(mMin)) {
    r.margin = mMin;
    r.marginHalfWidth = r.halfWidthCd / r.point.minCd;
  } else {  // neither limit: nothing to fail (cannot happen with data files, kept total)
    r.margin = kInf;
    r.marginHalfWidth = 0;
  }
}

Result<std::vector<PointResult>> checkPoints(const Regulation& reg, const IntensityGrid& g, double confidence) {
  std::vector<PointResult> out;
  for (const auto& p : reg.points) {
    int ih, iv;
    if (!binCentredOn(g, p.at, ih, iv)) return noBinError(p.at, "test point " + p.name, g);
    const Sample s = sampleAt(g, ih, iv, confidence);
    PointResult r;
    r.point = p;
    r.valueCd = s.value;
    r.relNoise = s.relNoise;
    r.halfWidthCd = s.halfWidth;
    r.lowCd = s.low;
    r.highCd = s.high;
    setMargin(r);
    const Verdict lo = p.minCd > 0 ? minVerdict(s.low, s.high, p.minCd) : Verdict::Pass;
    const Verdict hi = std::isfinite(p.maxCd) ? maxVerdict(s.low, s.high, p.maxCd) : Verdict::Pass;
    r.verdict = both(lo, hi);
    out.push_back(r);
  }
  return out;
}

std::vector<GroupResult> checkGroups(const Regulation& reg, const std::vector<PointResult>& points) {
  std::vector<GroupResult> out;
  for (const auto& g : reg.groups) {
    GroupResult r;
    r.name = g.name;
    r.minTotalCd = g.minTotalCd;
    double var = 0;
    for (int i : g.points) {
      r.totalCd += points[size_t(i)].valueCd;
      const double hw = points[size_t(i)].halfWidthCd;
      var += hw * hw;  // (z σ)² adds like σ²: the half width of the sum is z·sqrt(Σσ²)
    }
    r.halfWidthCd = std::sqrt(var);
    r.margin = r.totalCd / r.minTotalCd - 1;
    r.marginHalfWidth = r.halfWidthCd / r.minTotalCd;
    r.verdict = minVerdict(r.totalCd - r.halfWidthCd, r.totalCd + r.halfWidthCd, r.minTotalCd);
    out.push_back(r);
  }
  return out;
}

// PointRule::GroupAlternative: a point that misses its minimum passes when its group passes
// (its maximum still holds).
void applyGroupAlternative(const Regulation& reg, std::vector<PointResult>& points,
                           const std::vector<GroupResult>& groups) {
  if (reg.pointRule != PointRule::GroupAlternative) return;
  for (auto& r : points) {
    if (r.point.group < 0 || r.verdict == Verdict::Pass) continue;
    const Verdict lo = r.point.minCd > 0 ? minVerdict(r.lowCd, r.highCd, r.point.minCd) : Verdict::Pass;
    const Verdict hi = std::isfinite(r.point.maxCd) ? maxVerdict(r.lowCd, r.highCd, r.point.maxCd) : Verdict::Pass;
    const Verdict combined = both(either(lo, groups[size_t(r.point.group)].verdict), hi);
    r.passedViaGroup = combined == Verdict::Pass && lo != Verdict::Pass;
    r.verdict = combined;
  }
}

// Accumulates a many-direction rule: worst margin, counts of failed and undecided directions.
struct RuleAccumulator {
  RuleResult r;
  bool any = false;
  void add(const HV& at, const Sample& s, double limit, bool isMin) {
    const Verdict v = isMin ? minVerdict(s.low, s.high, limit) : maxVerdict(s.low, s.high, limit);
    const double margin = isMin ? s.value / limit - 1 : 1 - s.value / limit;
    ++r.directions;
    if (v == Verdict::Fail) ++r.failed;
    if (v == Verdict::Undecided) ++r.undecided;
    if (!any || margin < r.margin) {
      any = true;
      r.worst = at;
      r.worstValueCd = s.value;
      r.limitCd = limit;
      r.margin = margin;
      r.marginHalfWidth = s.halfWidth / limit;
    }
  }
  RuleResult finish() {
    r.verdict = r.failed > 0 ? Verdict::Fail : r.undecided > 0 ? Verdict::Undecided : Verdict::Pass;
    return r;
  }
};

Result<RuleResult> checkField(const Regulation& reg, const IntensityGrid& g, double confidence) {
  RuleAccumulator acc;
  acc.r.name = "field_of_visibility";
  acc.r.description = "Field of geometric visibility: " + reg.field.description + " (" + reg.field.cite + ") [" +
                      reg.field.status + "]";
  for (const auto& at : reg.field.points) {
    int ih, iv;
    if (!binCentredOn(g, at, ih, iv)) return noBinError(at, "field-of-visibility direction", g);
    const Sample s = sampleAt(g, ih, iv, confidence);
    acc.add(at, s, reg.field.minCd, true);
  }
  return acc.finish();
}

// UN section 4.8.3.1(b): in no direction may the intensity exceed the maximum.
RuleResult checkMaxEverywhere(const Regulation& reg, const IntensityGrid& g, double confidence) {
  RuleAccumulator acc;
  acc.r.name = "maximum_everywhere";
  std::string bands;
  for (const auto& b : reg.maxEverywhere) {
    char buf[96];
    if (std::isfinite(b.vMinDeg) || std::isfinite(b.vMaxDeg))
      std::snprintf(buf, sizeof buf, "%g cd for V in [%g, %g]", b.maxCd, b.vMinDeg, b.vMaxDeg);
    else
      std::snprintf(buf, sizeof buf, "%g cd", b.maxCd);
    bands += (bands.empty() ? "" : "; ") + std::string(buf);
  }
  acc.r.description = "Maximum in every direction of the grid: " + bands + " (" + reg.source + ")";
  for (int iv = 0; iv < g.v.count(); ++iv)
    for (int ih = 0; ih < g.h.count(); ++ih) {
      const HV at{g.h.at(ih), g.v.at(iv)};
      double limit = kNoMaximum;
      for (const auto& b : reg.maxEverywhere)
        if (at.vDeg >= b.vMinDeg && at.vDeg <= b.vMaxDeg) {
          limit = b.maxCd;
          break;
        }
      if (std::isfinite(limit)) acc.add(at, sampleAt(g, ih, iv, confidence), limit, false);
    }
  return acc.finish();
}

// The lamp's colour: the chromaticity of all light in the grid (bins weighted by solid angle,
// i.e. the flux-weighted mean). Unknown when the grid has no X, Z.
ColorResult checkColor(const Regulation& reg, const IntensityGrid& g, const CheckOptions& o, double z) {
  ColorResult c;
  c.region = reg.color.name;
  double X = 0, Y = 0, Z = 0;
  for (int iv = 0; iv < g.v.count(); ++iv)
    for (int ih = 0; ih < g.h.count(); ++ih) {
      const size_t i = g.index(ih, iv);
      const double w = g.binSolidAngle(ih, iv);
      X += w * g.X[i];
      Y += w * g.Y[i];
      Z += w * g.Z[i];
    }
  if (!(X + Z > 0) || !(Y > 0) || reg.color.empty()) return c;
  c.known = true;
  c.x = X / (X + Y + Z);
  c.y = Y / (X + Y + Z);
  c.sigma = o.colorSigma > 0 ? o.colorSigma : g.chromaticitySigma;  // the caller's, else the grid's own
  c.verdict = Verdict::Pass;
  for (const auto& cond : reg.color.evaluate(c.x, c.y)) {
    // A distance to a line is a unit-normal projection, so its σ is colorSigma.
    const double half = z * c.sigma;
    ColorResult::Line l{cond.name, cond.line, cond.distance, minVerdict(cond.distance - half, cond.distance + half, 0)};
    c.verdict = both(c.verdict, l.verdict);
    c.lines.push_back(l);
  }
  return c;
}

Verdict lampVerdict(const Verdicts& v) {
  Verdict all = Verdict::Pass;
  for (const auto& p : v.points) all = both(all, p.verdict);
  for (const auto& g : v.groups) all = both(all, g.verdict);
  for (const auto& r : v.rules) all = both(all, r.verdict);
  if (v.color.verdict != Verdict::NotChecked) all = both(all, v.color.verdict);
  return all;
}

}  // namespace

bool binCentredOn(const IntensityGrid& g, const HV& at, int& ih, int& iv) {
  ih = g.h.binOf(at.hDeg);
  iv = g.v.binOf(at.vDeg);
  if (ih < 0 || iv < 0) return false;
  return std::abs(g.h.at(ih) - at.hDeg) <= kCentreToleranceDeg && std::abs(g.v.at(iv) - at.vDeg) <= kCentreToleranceDeg;
}

Result<Verdicts> check(const Regulation& reg, const IntensityGrid& g, const CheckOptions& o) {
  if (g.convention != reg.convention)
    return Error{"", 0, 0,
                 "found an intensity grid in " + lampyris::toString(g.convention) + ", expected " +
                     lampyris::toString(reg.convention) + " (the convention of " + reg.title() + "'s test points)"};
  if (!(o.confidence > 0 && o.confidence < 1))
    return Error{"", 0, 0, "found confidence " + std::to_string(o.confidence) + ", expected a value in (0, 1)"};
  if (g.Y.size() != size_t(g.h.count()) * size_t(g.v.count()) || g.X.size() != g.Y.size() || g.Z.size() != g.Y.size())
    return Error{
        "", 0, 0,
        "found an intensity grid whose value arrays do not match its axes, expected resize() after setting them"};
  LAMPYRIS_TRY(checkValuesAreIntensities(reg, g));
  Verdicts v;
  v.regulation = reg;
  v.options = o;
  v.noiseDof = g.noiseDof;
  v.noiseMethod = g.noiseMethod;
  v.z = intervalFactor(o.confidence, g.noiseDof);
  LAMPYRIS_ASSIGN_OR_RETURN(v.points, checkPoints(reg, g, o.confidence));
  v.groups = checkGroups(reg, v.points);
  applyGroupAlternative(reg, v.points, v.groups);
  if (reg.hasField) {
    LAMPYRIS_ASSIGN_OR_RETURN(auto field, checkField(reg, g, o.confidence));
    v.rules.push_back(field);
  }
  if (!reg.maxEverywhere.empty()) v.rules.push_back(checkMaxEverywhere(reg, g, o.confidence));
  v.color = checkColor(reg, g, o, v.z);
  v.verdict = lampVerdict(v);
  return v;
}

bool allDecided(const Verdicts& v) {
  auto undecided = [](Verdict x) { return x == Verdict::Undecided; };
  for (const auto& p : v.points)
    if (undecided(p.verdict)) return false;
  for (const auto& g : v.groups)
    if (undecided(g.verdict)) return false;
  for (const auto& r : v.rules)
    if (undecided(r.verdict)) return false;
  return !undecided(v.color.verdict);
}

bool allDecided(const Regulation& reg, const IntensityGrid& g, const CheckOptions& options) {
  auto v = check(reg, g, options);
  return v.ok() && allDecided(*v);
}

std::function<bool(const IntensityGrid&)> makeStopRule(Regulation regulation, CheckOptions options) {
  return [reg = std::move(regulation), options](const IntensityGrid& g) { return allDecided(reg, g, options); };
}

namespace {
// The largest candidate step dividing every coordinate (all within 1e-6 deg).
double commonStep(const std::vector<double>& values) {
  for (double step : {5.0, 2.5, 1.0, 0.5, 0.25, 0.1, 0.05}) {
    const bool divides = std::all_of(values.begin(), values.end(),
                                     [&](double a) { return std::abs(a / step - std::round(a / step)) * step < 1e-6; });
    if (divides) return step;
  }
  return 0.01;
}

GridAxis axisThrough(const std::vector<double>& values) {
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  return GridAxis{*lo, *hi, commonStep(values)};
}
}  // namespace

RequiredGrid requiredGrid(const Regulation& reg) {
  RequiredGrid r;
  for (const auto& p : reg.points) r.directions.push_back(p.at);
  if (reg.hasField) r.directions.insert(r.directions.end(), reg.field.points.begin(), reg.field.points.end());
  if (r.directions.empty()) return r;
  std::vector<double> hs, vs;
  for (const auto& d : r.directions) {
    hs.push_back(d.hDeg);
    vs.push_back(d.vDeg);
  }
  r.h = axisThrough(hs);
  r.v = axisThrough(vs);
  // Align start to the step so that every coordinate is a bin centre.
  r.h.start = std::floor(r.h.start / r.h.step + 1e-9) * r.h.step;
  r.v.start = std::floor(r.v.start / r.v.step + 1e-9) * r.v.step;
  return r;
}

std::string Verdicts::toString() const {
  std::string s = regulation.title() + ": " + regulation::toString(verdict) + "\n";
  char buf[256];
  for (const auto& p : points)
    if (p.verdict != Verdict::Pass) {
      std::snprintf(buf, sizeof buf, "  point %s (H %g, V %g): %g cd, min %g, max %g, margin %+.4f ± %.4f: %s\n",
                    p.point.name.c_str(), p.point.at.hDeg, p.point.at.vDeg, p.valueCd, p.point.minCd, p.point.maxCd,
                    p.margin, p.marginHalfWidth, regulation::toString(p.verdict).c_str());
      s += buf;
    }
  for (const auto& g : groups)
    if (g.verdict != Verdict::Pass) {
      std::snprintf(buf, sizeof buf, "  group %s: total %g cd, min %g: %s\n", g.name.c_str(), g.totalCd, g.minTotalCd,
                    regulation::toString(g.verdict).c_str());
      s += buf;
    }
  for (const auto& r : rules)
    if (r.verdict != Verdict::Pass) {
      std::snprintf(buf, sizeof buf, "  %s: worst at H %g, V %g: %g cd vs %g: %s (%d failed, %d undecided)\n",
                    r.name.c_str(), r.worst.hDeg, r.worst.vDeg, r.worstValueCd, r.limitCd,
                    regulation::toString(r.verdict).c_str(), r.failed, r.undecided);
      s += buf;
    }
  if (color.verdict != Verdict::Pass) s += "  colour: " + regulation::toString(color.verdict) + "\n";
  return s;
}

}  // namespace lampyris::regulation
