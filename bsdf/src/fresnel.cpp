#include "lampyris/bsdf/fresnel.h"

#include <algorithm>
#include <cmath>

namespace lampyris {

double fresnelDielectric(double cosI, double eta) {
  cosI = std::clamp(cosI, 0.0, 1.0);
  const double sin2T = (1 - cosI * cosI) / (eta * eta);
  if (sin2T >= 1) return 1.0;
  return fresnelDielectricFromCosines(cosI, std::sqrt(1 - sin2T), eta);
}

}  // namespace lampyris
