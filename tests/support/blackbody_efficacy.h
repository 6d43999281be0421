#pragma once
// The luminous efficacy of a blackbody, integrated independently of the library's spectra (the
// sun's default spectrum in the part-irradiance tests).
#include <cmath>

#include "lampyris/core/cie.h"

namespace lampyris::testing {

// Lumens per watt of a blackbody at T over all wavelengths: ∫ B ȳ dλ (0.05 nm steps over the
// CIE table) × 683 over ∫ B dλ (log-spaced trapezoids from 50 nm to 1 mm).
inline double blackbodyEfficacy(double kelvin) {
  auto planck = [&](double nm) {
    const double m = nm * 1e-9;
    return 1 / (std::pow(m, 5) * std::expm1(1.4388e-2 / (m * kelvin)));
  };
  double luminous = 0;
  for (double nm = 360; nm < 830; nm += 0.05) luminous += planck(nm + 0.025) * cmf(nm + 0.025).Y * 0.05;
  double radiant = 0;
  const double ratio = 1.0001;
  for (double nm = 50; nm < 1e6; nm *= ratio) radiant += (planck(nm) + planck(nm * ratio)) / 2 * nm * (ratio - 1);
  return kLumensPerWatt * luminous / radiant;
}

}  // namespace lampyris::testing
