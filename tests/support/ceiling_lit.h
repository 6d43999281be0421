#pragma once
// A room-like case lit only through a diffuse surface: a Lambertian LED 1.2 m up facing a white
// ceiling (ρ = 0.8, 4 × 4 m, 2 m up), a desk receiver on the ground below facing up. Shared by
// the bidirectional receivers' tests and their bench.
#include <string>

namespace lampyris::testing {

// `receivers`: YAML list items under detectors.illuminance; `spectrum` the LED's; `trace` the
// trace block's items ("" for none).
inline std::string ceilingLitScene(const std::string& receivers,
                                   const std::string& spectrum = "{peak_nm: 555, fwhm_nm: 20}",
                                   const std::string& trace = "") {
  return "version: 1\nmaterials:\n  white: {type: lambert, reflectance: 0.8}\n"
         "geometry:\n  - {name: ceiling, shape: {type: rectangle, center: [0, 0, 2000], normal: [0, 0, -1],"
         " up: [0, 1, 0], size: [4000, 4000]}, material: white}\n"
         "sources:\n  - {name: led, position: [0, 0, 1200], axis: [0, 0, 1], flux_lm: 1000, distribution: lambertian,\n"
         "     spectrum: " +
         spectrum + "}\ndetectors:\n  illuminance:\n" + receivers + (trace.empty() ? "" : "trace: {" + trace + "}\n");
}

// The 2 × 2 m desk of 10 × 10 cells on the ground under the LED, with `method`.
inline std::string deskReceiver(const std::string& method) {
  return "    - {name: desk, rectangle: {center: [0, 0, 0], normal: [0, 0, 1], up: [0, 1, 0], size: [2000, 2000]},"
         " pixels: [10, 10], method: " +
         method + "}\n";
}

}  // namespace lampyris::testing
