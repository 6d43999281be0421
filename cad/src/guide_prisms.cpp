// The prisms of a light guide: their stations, their depths and the flux model that designs them
// for an even luminance (lampyris/cad/guide_prisms.h has the model's equations).
#include "lampyris/cad/guide_prisms.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace lampyris::cad {

namespace {

Error prismError(const std::string& message) { return makeError("", 0, "light guide prisms: " + message); }

double radiusOf(const LightGuideSpec& spec) { return spec.diameterMm / 2; }

// The deepest prism of a uniform design.
Result<double> uniformMaxDepth(const LightGuideSpec& spec) {
  const PrismSpec& prisms = *spec.prisms;
  if (prisms.depthMm.empty()) return defaultUniformMaxDepthMm(spec);
  if (prisms.depthMm.size() == 1 && prisms.depthMm[0] > 0) return prisms.depthMm[0];
  return prismError("found " + std::to_string(prisms.depthMm.size()) +
                    " depths with uniform: true, expected none or one positive (the deepest prism's)");
}

// The depth, in [0, r), at which a prism extracts `target` of the flux reaching it, its extraction
// scaled by `efficiency`; r when even that is too little (the caller then lowers its target).
double depthForExtraction(double target, double deepestBefore, double efficiency, double radius, double refillMm) {
  double low = 0, high = radius;
  if (efficiency * prismExtraction(high, deepestBefore, radius, refillMm) < target) return radius;
  for (int i = 0; i < 100 && high - low > 1e-12 * radius; ++i) {
    const double mid = (low + high) / 2;
    (efficiency * prismExtraction(mid, deepestBefore, radius, refillMm) < target ? low : high) = mid;
  }
  return (low + high) / 2;
}

// Depths for which every prism extracts the flux E (in units of the flux reaching the first):
// each prism's fraction is E / Φᵢ, Φᵢ₊₁ = (Φᵢ − E) k. Empty when a prism cannot extract it.
std::vector<double> marchDepths(double extracted, const std::vector<double>& stations, double attenuation,
                                double radius, double pitch, const std::vector<double>& efficiency) {
  std::vector<double> depths(stations.size());
  double reaching = 1, deepest = 0;
  for (size_t i = 0; i < stations.size(); ++i) {
    const double eta = efficiency.empty() ? 1.0 : efficiency[i];
    depths[i] = depthForExtraction(extracted / reaching, deepest, eta, radius, refillLengthMm(pitch, stations[i]));
    if (depths[i] >= radius) return {};
    deepest = std::max(deepest, depths[i]);
    reaching = (reaching - extracted) * attenuation;
  }
  return depths;
}

// The equal-extraction design whose last prism is `maxDepth` deep: E by bisection (the last depth
// grows with E).
std::vector<double> designDepths(const std::vector<double>& stations, double attenuation, double radius, double pitch,
                                 double maxDepth, const std::vector<double>& efficiency) {
  double low = 0, high = 1.0 / double(stations.size());
  for (int i = 0; i < 200 && high - low > 1e-15 * high; ++i) {
    const double mid = (low + high) / 2;
    const std::vector<double> d = marchDepths(mid, stations, attenuation, radius, pitch, efficiency);
    (!d.empty() && d.back() < maxDepth ? low : high) = mid;
  }
  return marchDepths(low, stations, attenuation, radius, pitch, efficiency);
}

// Rebuilds the flux reaching each prism from the measured shares (fractions of the flux entering
// the guide) and returns each prism's efficiency against the model's extraction.
Result<std::vector<double>> measuredEfficiencies(const LightGuideSpec& spec, const std::vector<double>& depths,
                                                 const std::vector<double>& measuredShare,
                                                 const std::vector<double>& stations) {
  if (measuredShare.size() != depths.size())
    return prismError("found " + std::to_string(measuredShare.size()) + " measured shares, expected " +
                      std::to_string(depths.size()) + " (one per prism)");
  const double alpha = spec.absorptionPerMm * guidedPathFactor(spec.ior);
  double reaching = std::exp(-alpha * (stations.empty() ? 0 : stations.front())), deepest = 0;
  std::vector<double> efficiency(depths.size());
  for (size_t i = 0; i < depths.size(); ++i) {
    if (!(measuredShare[i] > 0) || !(measuredShare[i] < reaching))
      return prismError("found measured share " + std::to_string(measuredShare[i]) + " at prism " + std::to_string(i) +
                        ", expected in (0, " + std::to_string(reaching) + ") (the flux left to reach it)");
    efficiency[i] = (measuredShare[i] / reaching) / prismExtraction(depths[i], deepest, radiusOf(spec),
                                                                    refillLengthMm(spec.prisms->pitchMm, stations[i]));
    deepest = std::max(deepest, depths[i]);
    reaching = (reaching - measuredShare[i]) * attenuationPerPitch(spec);
  }
  return efficiency;
}

}  // namespace

double defaultUniformMaxDepthMm(const LightGuideSpec& spec) {
  if (!spec.prisms) return 0;
  const double tanAngle = std::tan(spec.prisms->angleDeg * std::numbers::pi / 180);
  return std::min(kDefaultUniformMaxDepthOverRadius * radiusOf(spec),
                  kDefaultUniformMaxGrooveWidthOverPitch * spec.prisms->pitchMm * tanAngle / 2);
}

double prismEndClearanceMm(const LightGuideSpec& spec) {
  if (!spec.prisms) return 0;
  const double angle = spec.prisms->angleDeg * std::numbers::pi / 180;
  return spec.prisms->pitchMm / 2 + 2.0 + radiusOf(spec) / std::tan(angle);
}

std::vector<double> prismStationsMm(const LightGuideSpec& spec, double guideLengthMm) {
  if (!spec.prisms || !(spec.prisms->pitchMm > 0)) return {};
  const double usable = guideLengthMm - 2 * prismEndClearanceMm(spec);
  if (usable < 0) return {};
  const double pitch = spec.prisms->pitchMm;
  const auto count = size_t(std::floor(usable / pitch + 1e-9)) + 1;
  const double first = (guideLengthMm - double(count - 1) * pitch) / 2;
  std::vector<double> stations(count);
  for (size_t i = 0; i < count; ++i) stations[i] = first + double(i) * pitch;
  return stations;
}

double prismCaptureShare(double depthMm, double radiusMm) {
  const double d = std::clamp(depthMm, 0.0, 2 * radiusMm);
  const double h = radiusMm - d;  // the segment's chord from the axis
  const double segment = radiusMm * radiusMm * std::acos(h / radiusMm) - h * std::sqrt(radiusMm * radiusMm - h * h);
  return segment / (std::numbers::pi * radiusMm * radiusMm);
}

double depthForCaptureShare(double share, double radiusMm) {
  const double target = std::clamp(share, 0.0, 0.5);
  double low = 0, high = radiusMm;  // c rises monotonically on [0, r] from 0 to 1/2
  for (int i = 0; i < 200 && high - low > 1e-13 * radiusMm; ++i) {
    const double mid = (low + high) / 2;
    (prismCaptureShare(mid, radiusMm) < target ? low : high) = mid;
  }
  return (low + high) / 2;
}

double guidedPathFactor(double ior) {
  const double cosCritical = std::sqrt(1 - 1 / (ior * ior));
  return 2 / (1 + cosCritical);
}

double attenuationPerPitch(const LightGuideSpec& spec) {
  if (!spec.prisms) return 1;
  return std::exp(-spec.absorptionPerMm * guidedPathFactor(spec.ior) * spec.prisms->pitchMm);
}

double prismChordMm(double depthMm, double radiusMm) {
  const double d = std::clamp(depthMm, 0.0, radiusMm);
  return 2 * std::sqrt(2 * radiusMm * d - d * d);
}

double refillLengthMm(double pitchMm, double arcMm) {
  return pitchMm * (1 + kSteepRefill * std::exp(-arcMm / kSteepRefillLengthMm));
}

double prismExtraction(double depthMm, double deepestBeforeMm, double radiusMm, double refillMm) {
  const double zone =
      kZoneCapture * std::max(0.0, prismCaptureShare(depthMm, radiusMm) - prismCaptureShare(deepestBeforeMm, radiusMm));
  const double thinZone = std::min(1.0, depthMm / (refillMm * std::tan(kRefillAngleDeg * std::numbers::pi / 180)));
  const double refill =
      thinZone * kZoneRefill * refillMm * prismChordMm(depthMm, radiusMm) / (std::numbers::pi * radiusMm * radiusMm);
  return std::min(1.0, zone + refill);
}

Result<std::vector<double>> uniformPrismDepths(const LightGuideSpec& spec, const std::vector<double>& measuredShare) {
  if (!spec.prisms) return prismError("found a guide without prisms, expected prisms to design");
  LAMPYRIS_ASSIGN_OR_RETURN(const double maxDepth, uniformMaxDepth(spec));
  LAMPYRIS_ASSIGN_OR_RETURN(const double length, lightGuideLengthMm(spec));
  const std::vector<double> stations = prismStationsMm(spec, length);
  const double r = radiusOf(spec), k = attenuationPerPitch(spec), pitch = spec.prisms->pitchMm;
  if (stations.empty() && measuredShare.empty()) return std::vector<double>{};
  std::vector<double> depths = designDepths(stations, k, r, pitch, maxDepth, {});
  if (measuredShare.empty()) return depths;
  LAMPYRIS_ASSIGN_OR_RETURN(const std::vector<double> efficiency,
                            measuredEfficiencies(spec, depths, measuredShare, stations));
  return designDepths(stations, k, r, pitch, maxDepth, efficiency);
}

Result<std::vector<double>> prismDepthsMm(const LightGuideSpec& spec, size_t count) {
  if (!spec.prisms) return std::vector<double>{};
  const std::vector<double>& given = spec.prisms->depthMm;
  if (spec.prisms->uniform) return uniformPrismDepths(spec);
  if (given.size() == 1) return std::vector<double>(count, given[0]);
  if (given.size() > count)
    return prismError("found " + std::to_string(given.size()) + " depths for " + std::to_string(count) +
                      " prisms, expected at most one per prism");
  // Control depths spread evenly from the first prism to the last, linear between them: two are
  // a ramp, one per prism the depths themselves.
  std::vector<double> depths(count, given[0]);
  for (size_t i = 0; i < count && count > 1; ++i) {
    const double at = double(i) * double(given.size() - 1) / double(count - 1);
    const size_t k = std::min(size_t(at), given.size() - 2);
    depths[i] = given[k] + (given[k + 1] - given[k]) * (at - double(k));
  }
  return depths;
}

}  // namespace lampyris::cad
