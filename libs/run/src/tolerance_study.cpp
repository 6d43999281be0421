#include "lampyris/run/tolerance_study.h"

#include <algorithm>
#include <cmath>

#include "lampyris/core/cie.h"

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
void drawSample(const Scene& scene, Rng& rng, std::vector<SourceScale>& scales, std::vector<double>& values) {
  const Tolerances& tol = *scene.tolerances;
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

// The standard deviation of the part of cd explained by a parabola in v alone (least squares on
// 1, t, t² with t = v standardised): an offset whose effect is symmetric (a reflector's focus)
// has no slope and still a spread.
double quadraticSpread(const std::vector<double>& v, const std::vector<double>& cd, double mv, double sv, double mc) {
  double a11 = 0, a12 = 0, a22 = 0, b1 = 0, b2 = 0;  // centred normal equations in t and t² − mean
  double mt2 = 0;
  const double n = double(cd.size());
  for (double x : v) mt2 += ((x - mv) / sv) * ((x - mv) / sv) / n;
  for (size_t k = 0; k < cd.size(); ++k) {
    const double t = (v[k] - mv) / sv, q = t * t - mt2, c = cd[k] - mc;
    a11 += t * t, a12 += t * q, a22 += q * q, b1 += t * c, b2 += q * c;
  }
  const double det = a11 * a22 - a12 * a12;
  if (!(det > 1e-9 * a11 * a22)) return a11 > 0 ? std::sqrt(b1 * b1 / a11 / (n - 1)) : 0;  // a line only
  const double c1 = (b1 * a22 - b2 * a12) / det, c2 = (a11 * b2 - a12 * b1) / det;
  return std::sqrt(std::max(0.0, c1 * b1 + c2 * b2) / (n - 1));  // explained sum of squares / (n − 1)
}

std::vector<Sensitivity> rankEffects(const std::vector<ToleranceVariable>& vars,
                                     const std::vector<std::vector<double>>& drawn, const std::vector<double>& cd) {
  std::vector<Sensitivity> out;
  const double n = double(cd.size());
  if (n < 3) return out;
  double mc = 0, vc = 0;
  for (double c : cd) mc += c / n;
  for (double c : cd) vc += (c - mc) * (c - mc) / n;
  const bool constant = !(vc > 1e-20 * mc * mc);  // the same in every sample, to rounding
  std::vector<double> v(cd.size());
  for (size_t j = 0; j < vars.size(); ++j) {
    double mv = 0, vv = 0, cov = 0;
    for (size_t k = 0; k < cd.size(); ++k) v[k] = drawn[k][j], mv += v[k] / n;
    for (size_t k = 0; k < cd.size(); ++k) {
      vv += (v[k] - mv) * (v[k] - mv);
      cov += (v[k] - mv) * (cd[k] - mc);
    }
    Sensitivity e{vars[j].name};
    if (vv > 0 && !constant) {
      e.effectCd = cov / std::sqrt(vv * (n - 1));
      e.spreadCd = quadraticSpread(v, cd, mv, std::sqrt(vv / n), mc);
    }
    out.push_back(e);
  }
  std::sort(out.begin(), out.end(), [](const Sensitivity& a, const Sensitivity& b) { return a.spreadCd > b.spreadCd; });
  return out;
}

// The groups, rules and colour of a check, by name (what ItemCount counts).
std::vector<ItemCount> othersOf(const Verdicts& v) {
  std::vector<ItemCount> others;
  for (const auto& g : v.groups) others.push_back({"group " + g.name});
  for (const auto& r : v.rules) others.push_back({r.name});
  others.push_back({"colour"});
  return others;
}

// Their verdicts in othersOf's order; no colour requirement counts as a pass (nothing to fail).
std::vector<Verdict> otherVerdicts(const Verdicts& v) {
  std::vector<Verdict> out;
  for (const auto& g : v.groups) out.push_back(g.verdict);
  for (const auto& r : v.rules) out.push_back(r.verdict);
  out.push_back(v.color.verdict != Verdict::NotChecked ? v.color.verdict : Verdict::Pass);
  return out;
}

// One sample's outcome as numbers (what the ranks exchange): its index, its drawn values, its
// verdict, per point the verdict and intensity (cd), the other items' verdicts.
void encodeSample(long k, const std::vector<double>& values, const Verdicts& v, std::vector<double>& out) {
  out.push_back(double(k));
  out.push_back(double(values.size()));
  out.insert(out.end(), values.begin(), values.end());
  out.push_back(double(int(v.verdict)));
  out.push_back(double(v.points.size()));
  for (const auto& p : v.points) out.insert(out.end(), {double(int(p.verdict)), p.valueCd});
  const std::vector<Verdict> others = otherVerdicts(v);
  out.push_back(double(others.size()));
  for (Verdict o : others) out.push_back(double(int(o)));
}

struct DecodedSample {
  long k = 0;
  std::vector<double> values;
  Verdict verdict = Verdict::Undecided;
  std::vector<std::pair<Verdict, double>> points;
  std::vector<Verdict> others;
};

// Reads one encodeSample record at `at` (moved past it).
DecodedSample decodeSample(const std::vector<double>& in, size_t& at) {
  DecodedSample d;
  d.k = long(in[at++]);
  const size_t nv = size_t(in[at++]);
  d.values.assign(in.begin() + long(at), in.begin() + long(at + nv));
  at += nv;
  d.verdict = Verdict(int(in[at++]));
  const size_t np = size_t(in[at++]);
  for (size_t i = 0; i < np; ++i, at += 2) d.points.push_back({Verdict(int(in[at])), in[at + 1]});
  const size_t no = size_t(in[at++]);
  for (size_t i = 0; i < no; ++i) d.others.push_back(Verdict(int(in[at++])));
  return d;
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

namespace {

// This rank's samples (k ≡ rank mod ranks), each checked and encoded.
Result<std::vector<double>> studyShare(const Scene& scene, const Regulation& reg, const SampleFarField& farOf,
                                       const SampleSplit& split, const std::vector<double>* fluxFactors) {
  const std::vector<SourceScale> lit = functionScales(scene.sources.size(), fluxFactors);
  std::vector<double> out;
  std::vector<SourceScale> scales;
  std::vector<double> values;
  for (long k = split.rank; k < scene.tolerances->samples; k += split.ranks) {
    Rng rng(scene.tolerances->seed, kToleranceStream, uint64_t(k));
    drawSample(scene, rng, scales, values);
    for (size_t i = 0; i < scales.size(); ++i)
      scales[i] = {scales[i].x * lit[i].x, scales[i].y * lit[i].y, scales[i].z * lit[i].z};
    LAMPYRIS_ASSIGN_OR_RETURN(const SourceFarFieldAccumulator* far, farOf(rng, values));
    LAMPYRIS_ASSIGN_OR_RETURN(const Verdicts v, check(reg, far->combine(scales)));
    encodeSample(k, values, v, out);
  }
  return out;
}

// Every rank's records on every rank, in sample order; a rank that failed sends {-1}, and then
// every rank fails (that one with its own error).
Result<std::vector<DecodedSample>> gatherSamples(const Result<std::vector<double>>& mine, const SampleSplit& split) {
  std::vector<double> sent = mine ? *mine : std::vector<double>{-1};
  std::vector<std::vector<double>> all{sent};
  if (split.ranks > 1) {
    const std::vector<std::vector<double>> sizes = split.allGather({double(sent.size())});
    size_t longest = 0;
    for (const auto& n : sizes) longest = std::max(longest, size_t(n[0]));
    sent.push_back(double(sent.size()));  // the record length, last, past the padding
    sent.resize(longest + 1, 0);
    sent.back() = double(mine ? mine->size() : 1);
    all = split.allGather(sent);
    for (auto& a : all) a.resize(size_t(a.back()));
  }
  if (!mine) return mine.error();
  std::vector<DecodedSample> out;
  for (const auto& a : all) {
    if (a.size() == 1 && a[0] == -1)
      return Error{"", 0, 0, "tolerance: another MPI rank failed (its message above), expected every rank to finish"};
    for (size_t at = 0; at < a.size();) out.push_back(decodeSample(a, at));
  }
  std::sort(out.begin(), out.end(), [](const auto& x, const auto& y) { return x.k < y.k; });
  return out;
}

}  // namespace

Result<ToleranceSummary> studyTolerances(const Scene& scene, const Regulation& reg, const SampleFarField& farOf,
                                         const std::vector<ToleranceVariable>& extra, const Verdicts& nominal,
                                         const SampleSplit& split, const std::vector<double>* fluxFactors) {
  if (!scene.tolerances) return Error{scene.path, 0, 0, "found no `tolerances:` block, expected one for tolerance"};
  LAMPYRIS_TRY(checkChromaticityMovable(scene));
  ToleranceSummary s;
  s.samples = scene.tolerances->samples;
  s.variables = variablesOf(*scene.tolerances);
  s.variables.insert(s.variables.end(), extra.begin(), extra.end());
  for (const auto& p : reg.points) s.points.push_back({p});
  s.others = othersOf(nominal);
  LAMPYRIS_ASSIGN_OR_RETURN(const std::vector<DecodedSample> samples,
                            gatherSamples(studyShare(scene, reg, farOf, split, fluxFactors), split));
  for (const DecodedSample& d : samples) {
    s.drawn.push_back(d.values);
    count(d.verdict, s.passed, s.failed, s.undecided);
    s.verdicts.push_back(d.verdict);
    for (size_t i = 0; i < d.points.size(); ++i) {
      count(d.points[i].first, s.points[i].passed, s.points[i].failed, s.points[i].undecided);
      s.points[i].valuesCd.push_back(d.points[i].second);
    }
    for (size_t i = 0; i < d.others.size() && i < s.others.size(); ++i)
      count(d.others[i], s.others[i].passed, s.others[i].failed, s.others[i].undecided);
  }
  for (PointSpread& p : s.points) {
    p.p05Cd = quantile(p.valuesCd, 0.05);
    p.p50Cd = quantile(p.valuesCd, 0.50);
    p.p95Cd = quantile(p.valuesCd, 0.95);
    if (p.passed < s.samples) p.sensitivity = rankEffects(s.variables, s.drawn, p.valuesCd);
  }
  s.yieldLo = wilsonLower(s.passed, s.samples, kZ95);
  s.yieldHi = wilsonUpper(s.passed + s.undecided, s.samples, kZ95);
  s.firstToFail = leastPassing(s);
  return s;
}

Result<ToleranceSummary> studyTolerances(const Scene& scene, const SourceFarFieldAccumulator& far,
                                         const Regulation& reg, const SampleSplit& split,
                                         const std::vector<double>* fluxFactors) {
  LAMPYRIS_ASSIGN_OR_RETURN(const Verdicts nominal,
                            check(reg, far.combine(functionScales(far.sources(), fluxFactors))));
  return studyTolerances(
      scene, reg, [&](Rng&, std::vector<double>&) -> Result<const SourceFarFieldAccumulator*> { return &far; }, {},
      nominal, split, fluxFactors);
}

std::vector<SourceScale> functionScales(size_t sources, const std::vector<double>* f) {
  std::vector<SourceScale> scales(sources);
  if (f)
    for (size_t i = 0; i < sources; ++i) scales[i] = {(*f)[i], (*f)[i], (*f)[i]};
  return scales;
}

ToleranceSummary lampTolerance(const std::vector<std::string>& names, const std::vector<ToleranceSummary>& fs) {
  ToleranceSummary lamp;
  if (fs.empty()) return lamp;
  lamp.samples = fs[0].samples;
  lamp.variables = fs[0].variables;
  lamp.drawn = fs[0].drawn;
  for (size_t k = 0; k < fs[0].verdicts.size(); ++k) {
    Verdict v = Verdict::Pass;
    for (const ToleranceSummary& f : fs) {
      if (f.verdicts[k] == Verdict::Fail) v = Verdict::Fail;
      if (f.verdicts[k] != Verdict::Pass && v == Verdict::Pass) v = Verdict::Undecided;
    }
    lamp.verdicts.push_back(v);
    count(v, lamp.passed, lamp.failed, lamp.undecided);
  }
  lamp.yieldLo = wilsonLower(lamp.passed, lamp.samples, kZ95);
  lamp.yieldHi = wilsonUpper(lamp.passed + lamp.undecided, lamp.samples, kZ95);
  long least = lamp.samples;
  for (size_t i = 0; i < fs.size(); ++i)
    if (fs[i].passed < least) {
      least = fs[i].passed;
      lamp.firstToFail = names[i] + (fs[i].firstToFail.empty() ? "" : ": " + fs[i].firstToFail);
    }
  return lamp;
}

}  // namespace lampyris::app
