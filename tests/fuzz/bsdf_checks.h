#pragma once
// What a measured table accepted by a reader must support: building the `measured` BSDF
// (which may refuse the table with an Error) and, when built, finite non-negative values,
// pdfs and sample weights for a few fixed directions (bsdf.h conventions).
#include <cmath>
#include <string>

#include "fuzz_input.h"
#include "lampyris/bsdf/measured.h"

namespace lampyris::fuzz {

inline void checkFinite(double v, const char* what) {
  if (!(std::isfinite(v) && v >= 0))
    contractBroken(std::string(what) + " = " + std::to_string(v) + ", expected finite and >= 0");
}

inline void checkAcceptedBsdfTable(const MeasuredTable& table) {
  for (const ScatterBlock& b : table.blocks) (void)blockEnergy(b);
  auto bsdf = makeTabulatedBsdf(table);
  if (!bsdf) {
    note(bsdf);  // the table read, but no BSDF was built from it
    return;
  }
  const Vec3d wo = normalize(Vec3d{0.3, 0.1, 0.9});
  for (const Vec3d& wi : {Vec3d{0, 0, 1}, normalize(Vec3d{-0.5, 0.2, 0.8}), normalize(Vec3d{0.2, 0.3, -0.9})}) {
    for (TransportMode mode : {TransportMode::Radiance, TransportMode::Importance}) {
      checkFinite((*bsdf)->eval(wo, wi, 550, mode), "eval");
      checkFinite((*bsdf)->pdf(wo, wi, 550, mode), "pdf");
    }
  }
  for (double u : {0.0, 0.25, 0.5, 0.999}) {
    const auto s = (*bsdf)->sample(wo, 550, u, 1 - u, 0.5 * u, TransportMode::Importance);
    if (!s) continue;
    checkFinite(s->weight, "sample weight");
    checkFinite(s->pdf, "sample pdf");
    if (!(std::abs(length(s->wi) - 1) < 1e-6)) contractBroken("sampled a direction that is not a unit vector");
  }
  (void)(*bsdf)->toString();
}

}  // namespace lampyris::fuzz
