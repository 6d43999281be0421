#pragma once
// The analytic BSDF formulas, written once and templated on the scalar T, so the tracer runs
// them in double and Ceres differentiates them with Jets (ceres::Jet) when fitting measured
// tables. Conventions of bsdf.h: local frame, z the normal, wo and wi pointing away from the
// surface, values in 1/sr WITHOUT the cosine. Only the functions of the scalar that both double
// and ceres::Jet provide are used (sqrt, pow, abs via a branch, exp, log).
#include <cmath>
#include <numbers>

#include "lampyris/core/vec.h"

namespace lampyris::analytic {

using std::pow;
using std::sqrt;

// Lambert: ρ/π.
template <typename T>
T lambert(const T& reflectance) {
  return reflectance * T(std::numbers::inv_pi);
}

// ABg (the `abg` material, docs/scene-file.md): A / (B + |β − β0|^g), β the projection of wi on the surface plane,
// β0 that of the mirror direction of wo, i.e. −(wo.x, wo.y). |β − β0|^g is computed as
// (|β − β0|² + tiny)^(g/2) so that Jets stay finite at the exact specular direction.
template <typename T>
T abg(const T& A, const T& B, const T& g, const Vec3d& wo, const Vec3d& wi) {
  const double dx = wi.x + wo.x, dy = wi.y + wo.y;
  const double d2 = dx * dx + dy * dy + 1e-300;
  return A / (B + pow(T(d2), g * T(0.5)));
}

// Unpolarised Fresnel reflectance of a dielectric interface, cosI > 0 on the side the light
// comes from, eta = n_transmitted / n_incident; 1 under total internal reflection.
template <typename T>
T fresnelDielectric(const T& cosI, const T& eta) {
  const T sin2T = (T(1) - cosI * cosI) / (eta * eta);
  if (sin2T >= T(1)) return T(1);
  const T cosT = sqrt(T(1) - sin2T);
  const T rs = (cosI - eta * cosT) / (cosI + eta * cosT);
  const T rp = (eta * cosI - cosT) / (eta * cosI + cosT);
  return T(0.5) * (rs * rs + rp * rp);
}

// Schlick's approximation with normal-incidence reflectance f0 (the conductor's colour).
template <typename T>
T fresnelSchlick(const T& cosI, const T& f0) {
  const T m = T(1) - cosI;
  const T m2 = m * m;
  return f0 + (T(1) - f0) * (m2 * m2 * m);
}

// GGX (Trowbridge–Reitz) normal distribution, isotropic roughness alpha; h is a unit half
// vector with h.z > 0.
template <typename T>
T ggxD(const T& alpha, double cosH) {
  if (cosH <= 0) return T(0);
  const double c2 = cosH * cosH;
  const T a2 = alpha * alpha;
  const T d = T(c2) * (a2 - T(1)) + T(1);
  return a2 / (T(std::numbers::pi) * d * d);
}

// Smith Λ for GGX, in terms of the direction's cosine to the macro normal.
template <typename T>
T ggxLambda(const T& alpha, double cosW) {
  const double c2 = cosW * cosW;
  if (c2 >= 1) return T(0);
  const double tan2 = (1 - c2) / c2;
  return (sqrt(T(1) + alpha * alpha * T(tan2)) - T(1)) * T(0.5);
}

template <typename T>
T ggxG1(const T& alpha, double cosW) {
  return T(1) / (T(1) + ggxLambda(alpha, cosW));
}

// Height-correlated Smith masking-shadowing (Heitz 2014).
template <typename T>
T ggxG2(const T& alpha, double cosO, double cosI) {
  return T(1) / (T(1) + ggxLambda(alpha, cosO) + ggxLambda(alpha, cosI));
}

// GGX reflection with a Fresnel factor given by `fresnel(cos(wo, h))`: D G F / (4 cosO cosI).
template <typename T, typename FresnelFn>
T ggxReflection(const T& alpha, const Vec3d& wo, const Vec3d& wi, FresnelFn fresnel) {
  if (wo.z <= 0 || wi.z <= 0) return T(0);
  Vec3d h = wo + wi;
  const double len = length(h);
  if (len == 0) return T(0);
  h = h / len;
  const double cosOH = std::max(0.0, dot(wo, h));
  return ggxD(alpha, h.z) * ggxG2(alpha, wo.z, wi.z) * fresnel(T(cosOH)) / T(4 * wo.z * wi.z);
}

// GGX reflection of a dielectric coat of index ior (air outside): Fresnel-weighted.
template <typename T>
T ggxDielectricReflection(const T& alpha, const T& ior, const Vec3d& wo, const Vec3d& wi) {
  return ggxReflection(alpha, wo, wi, [&](const T& c) { return fresnelDielectric(c, ior); });
}

// GGX reflection of a conductor, Schlick Fresnel with normal-incidence reflectance f0.
template <typename T>
T ggxConductor(const T& alpha, const T& f0, const Vec3d& wo, const Vec3d& wi) {
  return ggxReflection(alpha, wo, wi, [&](const T& c) { return fresnelSchlick(c, f0); });
}

}  // namespace lampyris::analytic
