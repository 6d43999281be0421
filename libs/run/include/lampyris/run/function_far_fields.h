#pragma once
// A lamp's functions from one trace (shared DESIGN.md section 9). The sources that every
// function and every failed "D" lamp drive alike share one far-field tally (a source group: the
// rear-combination lamp's LEDs are three tallies, red, amber and white, however many LEDs each
// has). Each function's far field is those tallies recombined with its flux factors, with the
// noise a run of that function alone on the same photons would report (source_far_field.h).
#include <string>
#include <vector>

#include "lampyris/scene/scene.h"
#include "lampyris/trace/far_field/source_far_field.h"
#include "lampyris/trace/path/progressive.h"

namespace lampyris::app {

class FunctionFarFields {
 public:
  FunctionFarFields(const Scene& scene, const IntensityDetector& detector);
  // Per scene source, its tally; and how many tallies (ForwardTracer::keepPerGroup).
  [[nodiscard]] const std::vector<uint32_t>& groupOfSource() const { return groupOf_; }
  [[nodiscard]] size_t groupCount() const { return scales_.empty() ? 0 : scales_[0].size(); }
  // How the photons are shared (ForwardTracer::emphasiseSources): a group's share is its
  // largest share of any function's flux, or of the whole lamp's (so intensity.csv keeps at least
  // its photons), not its share of the lamp's flux; within a group, by flux. A lamp of a red,
  // an amber and a white group, each a function of its own, gives each a third of the photons,
  // where by flux the red (the dimmest, and the tail's) would have had a quarter.
  [[nodiscard]] const std::vector<double>& sourceEmphasis() const { return emphasis_; }
  [[nodiscard]] SourceFarFieldAccumulator& tallies() { return tallies_; }
  [[nodiscard]] const SourceFarFieldAccumulator& tallies() const { return tallies_; }
  [[nodiscard]] size_t size() const { return names_.size(); }
  [[nodiscard]] const std::string& name(size_t function) const { return names_[function]; }
  // The function's far field (cd, colour, noise).
  [[nodiscard]] IntensityGrid grid(size_t function) const;
  // With the sources of its "D" lamp `lamp` off (LampFunction::dLamps).
  [[nodiscard]] IntensityGrid failedLampGrid(size_t function, size_t lamp) const;
  [[nodiscard]] size_t dLampCount(size_t function) const { return failed_[function].size(); }
  [[nodiscard]] const std::string& dLampName(size_t function, size_t lamp) const { return dLampNames_[function][lamp]; }
  // Per bin, numerator − k · denominator (Y, cd) and its standard error: the two functions come
  // from the same photons, so this is the error of the difference, not of either.
  [[nodiscard]] std::vector<BinMean> difference(size_t numerator, size_t denominator, double k) const;
  // The noise target's measure for the lamp: the largest of the functions' (each the rms
  // relative error at its brightest 10 % of bins).
  [[nodiscard]] double worstNoise() const;
  // Every source's flux times `factor` (least_flux's scale: far fields are linear in flux).
  void scaleFluxes(double factor);

 private:
  std::vector<std::string> names_;
  std::vector<uint32_t> groupOf_;
  std::vector<double> emphasis_;                               // per source
  std::vector<std::vector<SourceScale>> scales_;               // [function][group]
  std::vector<std::vector<std::vector<SourceScale>>> failed_;  // [function][lamp][group]
  std::vector<std::vector<std::string>> dLampNames_;           // [function][lamp]: its glob
  SourceFarFieldAccumulator tallies_;
};

// A stage's estimate whose noise is also the functions' worst: a lamp reaches its noise target
// when every function has, not when the lamp with every source at its flux_lm has.
class WorstFunctionNoise final : public ProgressiveEstimate {
 public:
  WorstFunctionNoise(ProgressiveEstimate& inner, const FunctionFarFields& functions)
      : inner_(inner), functions_(functions) {}
  PassTally trace(long pass) override { return inner_.trace(pass); }
  void add(const PassTally& pass) override { inner_.add(pass); }
  [[nodiscard]] long passes() const override { return inner_.passes(); }
  [[nodiscard]] long photons() const override { return inner_.photons(); }
  [[nodiscard]] double noise() const override;

 private:
  ProgressiveEstimate& inner_;
  const FunctionFarFields& functions_;
};

}  // namespace lampyris::app
