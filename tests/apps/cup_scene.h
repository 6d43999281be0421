#pragma once
// The analytic sample lamp (paraboloid cup, PMMA box lens, black back) as an inline scene for
// the apps tests, lengths scaled by `k` into `units` (keys ending in _mm stay in millimetres by
// their name), with a fixed number of passes.
#include <string>

namespace lampyris::testing {

inline std::string cupScene(const std::string& units, double k, long photons, long passes) {
  auto L = [&](double mm) { return std::to_string(mm * k); };
  return "version: 1\nunits: " + units +
         "\ngeometry:\n"
         "  - {name: Reflector, shape: {type: paraboloid, vertex: [0, 0, " +
         L(-5) + "], axis: [0, 0, 1], focal_mm: 5, aperture_radius: " + L(20) +
         "}, material: al}\n"
         "  - {name: Back, shape: {type: rectangle, center: [0, 0, " +
         L(-6) + "], normal: [0, 0, 1], up: [0, 1, 0], size: [" + L(60) + ", " + L(60) +
         "]}, material: black}\n"
         "  - {name: Lens, shape: {type: box, min: [" +
         L(-25) + ", " + L(-25) + ", " + L(18) + "], max: [" + L(25) + ", " + L(25) + ", " + L(21) +
         "]}, material: pmma}\n"
         "materials:\n  al: {type: mirror, reflectance: 0.88}\n  black: {type: absorber}\n"
         "  pmma: {type: dielectric, ior: 1.49, internal_transmittance: {value: 0.85, thickness_mm: 3}}\n"
         "sources:\n  - {name: led, position: [0, 0, 0], axis: [0, 0, 1], emitter_mm: [1, 1], flux_lm: 30, "
         "distribution: lambertian,\n"
         "     spectrum: {peak_nm: 625, fwhm_nm: 18}}\n"
         "detectors:\n  intensity: {axis: [0, 0, 1], up: [0, 1, 0], h_deg: [-30, 30, 2], v_deg: [-20, 20, 2]}\n"
         "trace: {photons_per_pass: " +
         std::to_string(photons) + ", min_passes: " + std::to_string(passes) +
         ", max_passes: " + std::to_string(passes) + ", target_noise: 0.0001, max_seconds: 1000}\n";
}

}  // namespace lampyris::testing
