#pragma once
// Scenes shared by the illuminance receivers' tests (test_illuminance*.cpp): a Lambertian LED
// over a plane and a closed white sphere with an LED at its centre, each with a one-cell
// spectrum (every photon carries the same luminous weight), and the helpers that run them.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "lambertian_over_plane.h"
#include "lampyris/trace/receivers/illuminance.h"
#include "trace_harness.h"

namespace lampyris::testing {

constexpr double kHeight = 500, kFlux = 1000;

// The LED 500 mm above the origin, looking down. `receivers` and `geometry` are YAML list items.
inline std::string ledScene(const std::string& receivers, const std::string& geometry = "") {
  return "version: 1\n" + geometry +
         "sources:\n"
         "  - {name: led, position: [0, 0, 500], axis: [0, 0, -1], flux_lm: 1000, distribution: lambertian,\n"
         "     spectrum: {file: line.csv}}\n"
         "detectors:\n  illuminance:\n" +
         receivers;
}

// A 1000 × 800 mm floor of 10 × 8 cells under the LED, off its axis; `method` "" for the default.
inline std::string floorReceiver(const std::string& method = "") {
  return "    - {name: floor, rectangle: {center: [100, -50, 0], normal: [0, 0, 1], up: [0, 1, 0], size: [1000, "
         "800]},\n"
         "       pixels: [10, 8]" +
         (method.empty() ? std::string() : ", method: " + method) + "}\n";
}

// Expected share of the flux per cell of the floor (row-major from the top-left: +y, −x).
inline std::vector<double> floorShares() {
  std::vector<double> p;
  const double x0 = 100 - 500, y1 = -50 + 400, d = 100;
  for (int row = 0; row < 8; ++row)
    for (int col = 0; col < 10; ++col)
      p.push_back(rectangleShare(x0 + col * d, x0 + (col + 1) * d, y1 - (row + 1) * d, y1 - row * d, kHeight));
  return p;
}

// The closed white sphere (R = 100 mm, ρ = 0.8) with a Lambertian LED at its centre facing up
// (+z), and 10 × 10 mm receivers of one cell tangent to the wall 1 mm inside it, facing the
// centre: w0 at the bottom pole, w1–w4 at 30° south (none lit directly; the first `walls` of
// them) and, with `withTop`, "top" at the top pole on the LED's axis.
inline std::string sphereScene(const std::string& method = "", bool withTop = false, int walls = 5) {
  std::string yaml =
      "version: 1\nmaterials:\n  white: {type: lambert, reflectance: 0.8}\n"
      "geometry:\n  - {name: sphere, shape: {type: sphere, center: [0, 0, 0], radius: 100}, material: white}\n"
      "sources:\n  - {name: led, position: [0, 0, 0], axis: [0, 0, 1], flux_lm: 1000, distribution: lambertian,\n"
      "     spectrum: {file: line.csv}}\n"
      "detectors:\n  illuminance:\n";
  const std::string how = method.empty() ? "" : ", method: " + method;
  for (int i = 0; i < walls; ++i) {
    const double lat = i == 0 ? -std::numbers::pi / 2 : -std::numbers::pi / 6, lon = i * std::numbers::pi / 2;
    const Vec3d u{std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat)};
    char buf[300];
    std::snprintf(buf, sizeof buf,
                  "    - {name: w%d, rectangle: {center: [%.9f, %.9f, %.9f], normal: [%.9f, %.9f, %.9f], up: [%s],"
                  " size: [10, 10]}, pixels: [1, 1]%s}\n",
                  i, 99 * u.x, 99 * u.y, 99 * u.z, -u.x, -u.y, -u.z, i == 0 ? "0, 1, 0" : "0, 0, 1", how.c_str());
    yaml += buf;
  }
  if (withTop)
    yaml +=
        "    - {name: top, rectangle: {center: [0, 0, 99], normal: [0, 0, -1], up: [0, 1, 0], size: [10, 10]},"
        " pixels: [1, 1]" +
        how + "}\n";
  return yaml;
}

// In the sphere of sphereScene (radius R mm, reflectance ρ, flux Φ lm): the illuminance (lx) at a
// point p facing n inside it from the first reflection of the LED's direct light (Φ/π cos γ/R² on
// the upper hemisphere, reflected by ρ, Lambertian), by a midpoint quadrature over that
// hemisphere of ρ/π E_d cos θ_p cos θ_q / d². On the wall itself it is ρΦ/(4πR²), the ideal
// sphere's; 1 mm inside it, about 1 % more below the LED's plane and 3 % less at the top pole.
inline double sphereFirstReflectionLx(const Vec3d& p, const Vec3d& n, double R, double rho, double flux) {
  constexpr int kTheta = 600, kPhi = 1200;
  const double dTheta = std::numbers::pi / 2 / kTheta, dPhi = 2 * std::numbers::pi / kPhi, m2 = 1e-6;
  double sum = 0;
  for (int i = 0; i < kTheta; ++i) {
    const double theta = (i + 0.5) * dTheta, ed = flux / std::numbers::pi * std::cos(theta) / (R * R * m2);
    for (int j = 0; j < kPhi; ++j) {
      const double phi = (j + 0.5) * dPhi;
      const Vec3d q{R * std::sin(theta) * std::cos(phi), R * std::sin(theta) * std::sin(phi), R * std::cos(theta)};
      const Vec3d d = q - p;
      const double dist2 = dot(d, d), dist = std::sqrt(dist2);
      const double cosP = dot(d, n) / dist, cosQ = dot(q, d) / (R * dist);  // the wall's normal is −q/R
      if (cosP > 0 && cosQ > 0)
        sum += rho / std::numbers::pi * ed * cosP * cosQ / (dist2 * m2) * R * R * std::sin(theta) * dTheta * dPhi * m2;
    }
  }
  return sum;
}

// The area of a part's triangles, m².
inline double partAreaM2(const Part& part) {
  double a = 0;
  for (const auto& t : part.triangles)
    a += length(cross(part.positions[t[1]] - part.positions[t[0]], part.positions[t[2]] - part.positions[t[0]])) / 2;
  return a * 1e-6;
}

inline LoadedScene loadWithLine(const std::string& name, const std::string& yaml) {
  const auto dir = testDir(name);
  writeText(dir / "line.csv", "nm,value\n555,1\n555.25,1\n");
  return loadInline(dir, yaml);
}

// Exactly `passes` passes on the one driver.
inline void runPasses(IlluminanceEstimate& estimate, long passes) {
  DriverOptions d;
  d.limits.minPasses = d.limits.maxPasses = passes;
  d.limits.targetNoise = 0;
  d.limits.maxSeconds = 1e9;
  runProgressive(estimate, d);
}

}  // namespace lampyris::testing
