#pragma once
// Fresnel reflectance of a smooth interface between dielectrics, unpolarised light.
#include <algorithm>
#include <cmath>

namespace lampyris {

// cosThetaI is the cosine of the incident angle on the side the light comes from (> 0);
// eta = n_transmitted / n_incident. Returns 1 under total internal reflection.
double fresnelDielectric(double cosThetaI, double eta);

// The same from both cosines, when the caller has the refracted one already (no total internal
// reflection): inline, for the specular step of the photon walk.
inline double fresnelDielectricFromCosines(double cosI, double cosT, double eta) {
  const double rs = (cosI - eta * cosT) / (cosI + eta * cosT);
  const double rp = (eta * cosI - cosT) / (eta * cosI + cosT);
  return 0.5 * (rs * rs + rp * rp);
}

// A smooth dielectric met by wo with c = wo·n about its outward normal n (c > 0: from outside)
// and index ior: what its two lobes are. The one definition sampleSpecularInterface and the
// camera pass's per-node weights share, so that both choose the same lobe from the same numbers.
struct DielectricFresnel {
  double cosI = 0;  // |c|, at most 1
  double eta = 1;   // n_transmitted / n_incident
  double cosT = 0;  // the refracted direction's cosine (0 under total internal reflection)
  double F = 1;     // the reflectance: 1 under total internal reflection
  bool totalInternalReflection = false;
  // The refracted lobe's weight for radiance (1/η²: radiance is compressed into the denser medium).
  [[nodiscard]] double radianceScale() const {
    const double invEta = 1 / eta;
    return invEta * invEta;
  }
};
inline DielectricFresnel dielectricFresnel(double c, double ior) {
  DielectricFresnel d;
  d.eta = c > 0 ? ior : 1.0 / ior;
  d.cosI = std::min(std::abs(c), 1.0);
  const double sin2T = (1 - d.cosI * d.cosI) / (d.eta * d.eta);
  d.totalInternalReflection = sin2T >= 1;
  if (d.totalInternalReflection) return d;
  d.cosT = std::sqrt(1 - sin2T);
  d.F = fresnelDielectricFromCosines(d.cosI, d.cosT, d.eta);
  return d;
}

}  // namespace lampyris
