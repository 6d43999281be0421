// The STEP paraboloid (vertex at the origin, opening along −y, focus at (0, −f, 0)) as a perfect
// mirror, a Lambertian LED of 0.01 mm at the focus facing the vertex. Geometric optics: every
// ray the cup catches leaves parallel to the axis, so the on-axis bin holds Φ·sin²θmax, θmax the
// rim's angle from the LED axis; I = Φ·sin²θmax / ΔΩ_bin. Facets tilt the rays by their normal
// error, which pushes light out of the bin: the ratio shows how fine the mesh must be, and
// what CAD normals (shading with the exact surface normal) buy.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "lampyris/cad/step_writer.h"
#include "lampyris/trace/far_field/far_field_estimate.h"
#include "lampyris/trace/far_field/forward_tracer.h"

using namespace lampyris;

int main(int argc, char** argv) {
  const long photons = argc > 1 ? std::atol(argv[1]) : 400000;
  const double f = 10, R = 15, binDeg = 0.2, flux = 10;
  const auto dir = std::filesystem::temp_directory_path() / "lampyris_paraboloid_study";
  std::filesystem::create_directories(dir);
  const std::string step = (dir / "paraboloid.step").string();
  if (auto s = cad::writeParaboloidReflectorStep(step, f, R); !s) {
    std::fprintf(stderr, "%s\n", s.error().toString().c_str());
    return 2;
  }
  const double depth = R * R / (4 * f);  // rim height above the vertex
  const double sin2 = R * R / (R * R + (f - depth) * (f - depth));
  std::printf(
      "paraboloid f = %g mm, aperture radius %g mm, LED 0.01 mm at the focus facing the vertex, %ld photons x 4 "
      "passes\n",
      f, R, photons);
  std::printf("on-axis bin %.2f° x %.2f°; geometric optics: I = Φ·sin²θmax/ΔΩ\n\n", binDeg, binDeg);
  std::printf("%-12s %-12s %10s %14s %14s %10s %8s\n", "chordal_mm", "normals", "triangles", "I_traced_cd",
              "I_analytic_cd", "ratio", "noise");
  for (double chord : {0.1, 0.03, 0.01, 0.003, 0.001}) {
    for (const char* normals : {"true", "false"}) {
      char yaml[2048];
      std::snprintf(
          yaml, sizeof yaml,
          "version: 1\ngeometry:\n  - step: %s\n    tessellation: {chordal_mm: %g, angular_deg: 30}\n    cad_normals: "
          "%s\n"
          "    assign: [{default: perfect}]\nmaterials:\n  perfect: {type: mirror, reflectance: 1.0}\n"
          "sources:\n  - {name: led, position: [0, %g, 0], axis: [0, 1, 0], emitter_mm: [0.01, 0.01], flux_lm: %g,\n"
          "     distribution: lambertian, spectrum: {peak_nm: 590, fwhm_nm: 20}}\n"
          "detectors:\n  intensity: {axis: [0, -1, 0], up: [0, 0, 1], h_deg: [-1, 1, %g], v_deg: [-1, 1, %g]}\n",
          step.c_str(), chord, normals, -f, flux, binDeg, binDeg);
      const std::string path = (dir / "scene.yaml").string();
      std::ofstream(path) << yaml;
      auto scene = loadScene(path);
      if (!scene) {
        std::fprintf(stderr, "%s\n", scene.error().toString().c_str());
        return 2;
      }
      auto embree = EmbreeScene::build(*scene);
      if (!embree) {
        std::fprintf(stderr, "%s\n", embree.error().toString().c_str());
        return 2;
      }
      FarFieldAccumulator acc(*scene->intensity);
      ForwardTracer tracer(*scene, **embree, acc);
      ProgressiveOptions o;
      o.photonsPerPass = photons;
      o.limits.minPasses = o.limits.maxPasses = 4;
      o.limits.targetNoise = 1e-9;
      o.limits.maxSeconds = 1e9;
      runForwardProgressive(tracer, acc, o);
      const IntensityGrid g = acc.result();
      const int c = g.h.binOf(0), cv = g.v.binOf(0);
      const double analytic = flux * sin2 / g.binSolidAngle(c, cv);
      size_t triangles = 0;
      for (const auto& p : scene->parts) triangles += p.triangles.size();
      std::printf("%-12g %-12s %10zu %14.6g %14.6g %10.5f %7.3f%%\n", chord,
                  std::string(normals) == "true" ? "CAD" : "flat facets", triangles, g.intensity(c, cv), analytic,
                  g.intensity(c, cv) / analytic, 100 * g.relNoise[g.index(c, cv)]);
      std::fflush(stdout);
    }
  }
  return 0;
}
