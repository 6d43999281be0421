#pragma once
// Spectra: relative spectral power (or a spectral reflectance / transmittance / index) sampled
// at wavelengths in nm, linearly interpolated, zero outside its range (clamped for `factor`
// spectra such as reflectance, which hold their end values).
#include <string>
#include <vector>

#include "lampyris/core/error.h"
#include "lampyris/core/sampling.h"

namespace lampyris {

class Spectrum {
 public:
  enum class Outside { Zero, Clamp };
  Spectrum() = default;
  Spectrum(std::vector<double> nm, std::vector<double> values, Outside outside = Outside::Zero);
  static Spectrum constant(double v);
  // Gaussian emission line: peak and full width at half maximum, in nm.
  static Spectrum gaussian(double peakNm, double fwhmNm);
  // Planck's law at temperature K, relative (c2 = 1.4388e-2 m·K as in CIE 015).
  static Spectrum blackbody(double kelvin);

  [[nodiscard]] double operator()(double nm) const;
  [[nodiscard]] double minNm() const { return nm_.empty() ? 0 : nm_.front(); }
  [[nodiscard]] double maxNm() const { return nm_.empty() ? 0 : nm_.back(); }
  [[nodiscard]] bool isConstant() const { return nm_.size() <= 1; }
  [[nodiscard]] double maxValue() const;
  [[nodiscard]] const std::vector<double>& wavelengths() const { return nm_; }
  [[nodiscard]] const std::vector<double>& values() const { return v_; }
  [[nodiscard]] std::string toString() const;

 private:
  std::vector<double> nm_, v_;
  GuidedSearch nmSearch_;
  Outside outside_ = Outside::Zero;
  double constant_ = 0;
};

// Reads a spectrum file: two columns (wavelength, value) separated by commas, tabs, spaces or
// semicolons; an optional header line; wavelengths in nm, or in µm when every one is below 10.
// Errors name the file and line.
Result<Spectrum> readSpectrumFile(const std::string& path, Spectrum::Outside outside);

// Draws wavelengths from a source spectrum for Monte Carlo: λ ~ p(λ) ∝ S(λ)·(x̄+ȳ+z̄)(λ) on
// 360–830 nm, so that X, Y and Z all have low variance. weight(λ) = S(λ)/p(λ).
class WavelengthSampler {
 public:
  WavelengthSampler() = default;
  explicit WavelengthSampler(const Spectrum& s);
  // Returns λ in nm and S(λ)/p(λ) in *weight.
  double sample(double u, double* weight) const;
  [[nodiscard]] const Spectrum& spectrum() const { return spectrum_; }

 private:
  Spectrum spectrum_;
  Distribution1D dist_;
  double lo_ = 360, hi_ = 830;
};

}  // namespace lampyris
