#include "lampyris/run/function_far_fields.h"

#include <algorithm>
#include <map>

namespace lampyris::app {

namespace {

// What tells a source's light apart in some function: its factor in every function, and in
// which "D" lamp of each function it is (a failed lamp turns exactly those sources off).
std::vector<double> signatureOf(const Scene& scene, size_t source) {
  std::vector<double> sig;
  for (const LampFunction& f : scene.functions) {
    sig.push_back(f.fluxFactors[source]);
    for (size_t l = 0; l < f.dLamps.size(); ++l) {
      const auto& in = f.dLamps[l].sources;
      sig.push_back(std::find(in.begin(), in.end(), uint32_t(source)) != in.end() ? 1 : 0);
    }
  }
  return sig;
}

// Each source's group: sources of the same signature share one (groups numbered in the order
// of their first source).
std::vector<uint32_t> groupSources(const Scene& scene, std::vector<std::vector<double>>& signatures) {
  std::map<std::vector<double>, uint32_t> index;
  std::vector<uint32_t> groupOf(scene.sources.size());
  for (size_t s = 0; s < scene.sources.size(); ++s) {
    std::vector<double> sig = signatureOf(scene, s);
    auto [it, added] = index.try_emplace(sig, uint32_t(signatures.size()));
    if (added) signatures.push_back(std::move(sig));
    groupOf[s] = it->second;
  }
  return groupOf;
}

SourceScale uniform(double f) { return {f, f, f}; }

// Per source: its group's largest share of a function's flux (or of the lamp's), over the
// group's share of the lamp's flux.
std::vector<double> emphasisOf(const Scene& scene, const std::vector<uint32_t>& groupOf, size_t groups) {
  std::vector<double> groupFlux(groups, 0.0);
  double lampFlux = 0;
  for (size_t s = 0; s < groupOf.size(); ++s) {
    groupFlux[groupOf[s]] += scene.sources[s].fluxLm;
    lampFlux += scene.sources[s].fluxLm;
  }
  std::vector<double> share(groups, 0.0);
  for (size_t g = 0; g < groups; ++g) share[g] = lampFlux > 0 ? groupFlux[g] / lampFlux : 0;
  for (const LampFunction& f : scene.functions) {
    std::vector<double> lit(groups, 0.0);
    double total = 0;
    for (size_t s = 0; s < groupOf.size(); ++s) {
      lit[groupOf[s]] += f.fluxFactors[s] * scene.sources[s].fluxLm;
      total += f.fluxFactors[s] * scene.sources[s].fluxLm;
    }
    for (size_t g = 0; g < groups; ++g)
      if (total > 0) share[g] = std::max(share[g], lit[g] / total);
  }
  std::vector<double> emphasis;
  for (size_t s = 0; s < groupOf.size(); ++s) {
    const size_t g = groupOf[s];
    emphasis.push_back(groupFlux[g] > 0 && lampFlux > 0 ? share[g] / (groupFlux[g] / lampFlux) : 1.0);
  }
  return emphasis;
}

}  // namespace

FunctionFarFields::FunctionFarFields(const Scene& scene, const IntensityDetector& detector) : tallies_(detector, 1) {
  std::vector<std::vector<double>> signatures;
  groupOf_ = groupSources(scene, signatures);
  tallies_ = SourceFarFieldAccumulator(detector, signatures.size());
  emphasis_ = emphasisOf(scene, groupOf_, signatures.size());
  // A group's factor in a function is that of any of its sources (they are all alike).
  std::vector<uint32_t> firstSource(signatures.size());
  for (size_t s = groupOf_.size(); s-- > 0;) firstSource[groupOf_[s]] = uint32_t(s);
  for (const LampFunction& f : scene.functions) {
    names_.push_back(f.name);
    std::vector<SourceScale> scales;
    for (const uint32_t s : firstSource) scales.push_back(uniform(f.fluxFactors[s]));
    std::vector<std::vector<SourceScale>> lamps;
    dLampNames_.emplace_back();
    for (const auto& lamp : f.dLamps) {
      dLampNames_.back().push_back(lamp.pattern);
      std::vector<SourceScale> off = scales;
      for (const uint32_t s : lamp.sources) off[groupOf_[s]] = uniform(0);
      lamps.push_back(std::move(off));
    }
    scales_.push_back(std::move(scales));
    failed_.push_back(std::move(lamps));
  }
}

void FunctionFarFields::scaleFluxes(double factor) {
  auto scale = [&](std::vector<SourceScale>& groups) {
    for (SourceScale& g : groups) g = {g.x * factor, g.y * factor, g.z * factor};
  };
  for (auto& f : scales_) scale(f);
  for (auto& f : failed_)
    for (auto& lamp : f) scale(lamp);
}

IntensityGrid FunctionFarFields::grid(size_t function) const { return tallies_.combine(scales_[function]); }

IntensityGrid FunctionFarFields::failedLampGrid(size_t function, size_t lamp) const {
  return tallies_.combine(failed_[function][lamp]);
}

std::vector<BinMean> FunctionFarFields::difference(size_t numerator, size_t denominator, double k) const {
  std::vector<SourceScale> d = scales_[numerator];
  for (size_t g = 0; g < d.size(); ++g) d[g] = uniform(d[g].y - k * scales_[denominator][g].y);
  return tallies_.meanAndError(d);
}

double FunctionFarFields::worstNoise() const {
  double worst = 0;
  for (const auto& scales : scales_) worst = std::max(worst, tallies_.noiseAtBrightest(scales));
  return worst;
}

// Computed when asked (a resumed stage has its passes before any add).
double WorstFunctionNoise::noise() const {
  return passes() > 0 ? std::max(inner_.noise(), functions_.worstNoise()) : INFINITY;
}

}  // namespace lampyris::app
