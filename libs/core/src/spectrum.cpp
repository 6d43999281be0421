#include "lampyris/core/spectrum.h"

#include <algorithm>
#include <cmath>

#include "lampyris/core/cie.h"
#include "lampyris/core/text.h"

namespace lampyris {

Spectrum::Spectrum(std::vector<double> nm, std::vector<double> values, Outside outside)
    : nm_(std::move(nm)), v_(std::move(values)), outside_(outside) {
  if (nm_.size() == 1) constant_ = v_[0];
  nmSearch_ = GuidedSearch(nm_);
}

Spectrum Spectrum::constant(double v) { return Spectrum({550.0}, {v}, Outside::Clamp); }

Spectrum Spectrum::gaussian(double peakNm, double fwhmNm) {
  const double sigma = fwhmNm / (2 * std::sqrt(2 * std::log(2.0)));
  std::vector<double> nm, v;
  // 0.25 nm steps (or finer for very narrow lines) out to 6 σ resolve the line well.
  const double step = std::min(0.25, sigma / 8);
  for (double l = std::max(kCieMinNm, peakNm - 6 * sigma); l <= std::min(kCieMaxNm, peakNm + 6 * sigma); l += step) {
    nm.push_back(l);
    v.push_back(std::exp(-0.5 * std::pow((l - peakNm) / sigma, 2)));
  }
  return Spectrum(std::move(nm), std::move(v), Outside::Zero);
}

Spectrum Spectrum::blackbody(double kelvin) {
  constexpr double c2 = 1.4388e-2;  // m·K
  std::vector<double> nm, v;
  for (double l = kCieMinNm; l <= kCieMaxNm; l += 1) {
    const double m = l * 1e-9;
    nm.push_back(l);
    v.push_back(1.0 / (std::pow(m, 5) * std::expm1(c2 / (m * kelvin))) * 1e-20);
  }
  return Spectrum(std::move(nm), std::move(v), Outside::Zero);
}

double Spectrum::operator()(double l) const {
  if (nm_.size() <= 1) return constant_;
  if (std::isnan(l)) return l;
  if (l < nm_.front()) return outside_ == Outside::Clamp ? v_.front() : 0.0;
  if (l > nm_.back()) return outside_ == Outside::Clamp ? v_.back() : 0.0;
  const size_t i = std::min(size_t(nmSearch_.lastNotAbove(nm_, l) + 1), nm_.size() - 1);
  const size_t i0 = i - 1;
  const double t = (l - nm_[i0]) / (nm_[i] - nm_[i0]);
  return v_[i0] + t * (v_[i] - v_[i0]);
}

double Spectrum::maxValue() const { return v_.empty() ? 0.0 : *std::max_element(v_.begin(), v_.end()); }

std::string Spectrum::toString() const {
  if (nm_.size() <= 1) return "Spectrum{constant " + std::to_string(constant_) + "}";
  return "Spectrum{" + std::to_string(nm_.size()) + " samples, " + std::to_string(nm_.front()) + "–" +
         std::to_string(nm_.back()) + " nm}";
}

Result<Spectrum> readSpectrumFile(const std::string& path, Spectrum::Outside outside) {
  LAMPYRIS_ASSIGN_OR_RETURN(auto text, readWholeFile(path));
  std::vector<double> nm, v;
  int lineNo = 0;
  bool sawData = false;
  for (std::string_view line : splitLines(text)) {
    ++lineNo;
    line = trim(line);
    if (line.empty() || line[0] == '#') continue;
    auto fields = splitAny(line, ",;\t ", true);
    std::optional<double> a, b;
    if (fields.size() >= 2) {
      a = parseDouble(fields[0]);
      b = parseDouble(fields[1]);
    }
    if (!a || !b) {
      if (!sawData && nm.empty()) continue;  // a header line before the data
      return makeError(path, lineNo, "found '" + std::string(line) + "', expected two numbers: wavelength, value");
    }
    if (!std::isfinite(*a) || !std::isfinite(*b))
      return makeError(path, lineNo, "found a non-finite number, expected finite values");
    if (*b < 0) return makeError(path, lineNo, "found negative value " + std::string(fields[1]) + ", expected ≥ 0");
    if (!nm.empty() && *a <= nm.back())
      return makeError(path, lineNo,
                       "found wavelength " + std::string(fields[0]) +
                           " not above the previous one, expected increasing wavelengths");
    sawData = true;
    nm.push_back(*a);
    v.push_back(*b);
  }
  if (nm.size() < 2)
    return makeError(path, 0, "found fewer than two spectrum samples, expected a table of wavelength, value");
  if (nm.back() < 10.0)  // micrometres
    for (double& l : nm) l *= 1000.0;
  if (nm.back() < kCieMinNm || nm.front() > kCieMaxNm)
    return makeError(path, 0,
                     "found wavelengths " + std::to_string(nm.front()) + "–" + std::to_string(nm.back()) +
                         " nm, expected some inside 360–830 nm");
  return Spectrum(std::move(nm), std::move(v), outside);
}

WavelengthSampler::WavelengthSampler(const Spectrum& s) : spectrum_(s) {
  if (!s.isConstant()) {
    lo_ = std::max(kCieMinNm, s.minNm());
    hi_ = std::min(kCieMaxNm, s.maxNm());
  }
  const int cells = std::max(1, int(std::ceil((hi_ - lo_) / 0.25)));
  std::vector<double> w(static_cast<size_t>(cells));
  for (int i = 0; i < cells; ++i) {
    const double l = lo_ + (i + 0.5) * (hi_ - lo_) / cells;
    w[size_t(i)] = s(l) * cmf(l).sum();
  }
  dist_ = Distribution1D(w);
}

double WavelengthSampler::sample(double u, double* weight) const {
  double pdfUnit = 0;
  const double t = dist_.sample(u, &pdfUnit);
  const double l = lo_ + t * (hi_ - lo_);
  const double pdf = pdfUnit / (hi_ - lo_);
  *weight = pdf > 0 ? spectrum_(l) / pdf : 0.0;
  return l;
}

}  // namespace lampyris
