#pragma once
// Fresnel reflectance of a smooth interface between dielectrics, unpolarised light.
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

}  // namespace lampyris
