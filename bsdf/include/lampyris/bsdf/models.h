#pragma once
// The analytic models the foundation needs. Each is `final`; build with the make* helpers.
#include <memory>
#include <utility>
#include <vector>

#include "lampyris/bsdf/bsdf.h"
#include "lampyris/core/spectrum.h"

namespace lampyris {

// Ideal diffuse reflection f = ρ(λ)/π on the front side (z > 0); nothing on the back.
std::unique_ptr<Bsdf> makeLambertReflection(Spectrum reflectance);
// Ideal diffuse transmission f = τ(λ)/π into the other hemisphere (both sides).
std::unique_ptr<Bsdf> makeLambertTransmission(Spectrum transmittance);
// Perfect specular reflection with reflectance ρ(λ), either side.
std::unique_ptr<Bsdf> makeMirror(Spectrum reflectance);
// Smooth dielectric interface: Fresnel reflection and Snell refraction, total internal
// reflection. ior(λ) of the inside (the side −z); the outside is air (n = 1).
std::unique_ptr<Bsdf> makeSmoothDielectric(Spectrum ior);

// ABg scatter (the `abg` material, docs/scene-file.md) on the front side, f = A / (B + |β − β0|^g), plus a
// mirror lobe of reflectance `specular`. Sampled exactly in the projected plane, where
// f·cos θ dω = f dβ. Requires A ≥ 0, B > 0, g > 0, 0 ≤ specular ≤ 1.
std::unique_ptr<Bsdf> makeAbg(double A, double B, double g, double specular);
// GGX microfacet reflection of a conductor on the front side: Schlick Fresnel with
// normal-incidence reflectance `reflectance`(λ); height-correlated Smith G2; visible-normal
// sampling (Heitz 2018). alpha is clamped to [1e-3, 1].
std::unique_ptr<Bsdf> makeGgxConductor(double alpha, Spectrum reflectance);
// GGX microfacet reflection weighted by the dielectric Fresnel factor of index ior(λ): the
// glossy reflection of a varnish or a plastic, without what the coat transmits.
std::unique_ptr<Bsdf> makeGgxDielectricReflection(double alpha, Spectrum ior);
// Rough dielectric interface (Walter et al. 2007): GGX reflection and refraction, both sides,
// ior(λ) inside (−z), air outside; visible-normal sampling; 1/η² on Radiance refraction.
std::unique_ptr<Bsdf> makeRoughDielectric(double alpha, Spectrum ior);

// Weighted sum f = Σ w_k f_k (w_k ≥ 0). sample() picks component k with probability
// proportional to `selection`[k] (default: the weights) and returns the one-sample MIS weight
// over all non-specular components, so pdf() is the selection-weighted sum of their pdfs.
std::unique_ptr<Bsdf> makeMixture(std::vector<std::pair<double, std::unique_ptr<Bsdf>>> components,
                                  std::vector<double> selection = {});

}  // namespace lampyris
