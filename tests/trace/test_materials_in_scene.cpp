// A table made from a Lambertian surface, used as a `measured` material, gives the same far
// field as the `lambert` material within noise. The real TM-25 LED ray file used as a source,
// traced with no geometry: its far-field flux equals the file's flux, and its intensity equals
// the one binned directly from the rays.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "grid_compare.h"
#include "lampyris/bsdf/measured.h"
#include "lampyris/bsdf/models.h"
#include "lampyris/core/statistics.h"
#include "lampyris/photometry/ray_file.h"
#include "trace_harness.h"

namespace lampyris {

namespace {

// An LED lighting a large diffuse plate at 45°; the far field sees only the plate's reflection.
std::string plateScene(const std::string& material) {
  return "version: 1\n"
         "geometry:\n  - {name: plate, shape: {type: disk, center: [0, 0, 0], normal: [0, 0, 1], radius: 200}, "
         "material: m}\n"
         "materials:\n  m: " +
         material +
         "\n"
         "sources:\n  - {name: led, position: [0, -20, 20], axis: [0, 1, -1], emitter_mm: [1, 1], flux_lm: 20,\n"
         "     distribution: lambertian, spectrum: {peak_nm: 550, fwhm_nm: 30}}\n"
         "detectors:\n  intensity: {axis: [0, 0, 1], up: [0, 1, 0], h_deg: [-75, 75, 10], v_deg: [-75, 75, 10]}\n";
}

}  // namespace

TEST(MeasuredMaterial, LambertianTableTracesLikeLambert) {
  const auto dir = testing::testDir("measured_lambert");
  const double rho = 0.6;
  testing::writeText(dir / "lambert.csv",
                     tabulateBsdfAsCsv(*makeLambertReflection(Spectrum::constant(rho)), {0, 15, 30, 45, 60, 75, 89}));
  const long passes = 10;
  auto analytic = testing::traceScene(dir, plateScene("{type: lambert, reflectance: 0.6}"), 200000, passes, 11);
  auto measured = testing::traceScene(dir, plateScene("{type: measured, file: lambert.csv}"), 200000, passes, 12);
  EXPECT_GT(testing::expectGridsAgreeWithinNoise(analytic.grid, measured.grid, passes, "lambert", "measured"), 150);
  // Both reflect ρ of what reaches the plate into the same directions: the flux each grid holds
  // (Σ I·Ω over the ±75° grid) agrees within their joint noise, σ of each the root-sum-square of
  // its bins' (from the spread of its passes; a photon lands in one bin only, so the bins'
  // covariances are negative and that σ is an upper bound), Student t with P − 1 dof at false
  // alarm 1e-3. The bins' noise is the photons' (which reach the plate, and where the measured
  // table sends them), about 0.1 % of the flux here: a 1 % bound would pass a table off by ten
  // of its standard errors.
  const auto fluxInGrid = [](const IntensityGrid& g, double& sigma) {
    double flux = 0, var = 0;
    for (int iv = 0; iv < g.v.count(); ++iv)
      for (int ih = 0; ih < g.h.count(); ++ih) {
        const size_t i = g.index(ih, iv);
        flux += g.Y[i] * g.binSolidAngle(ih, iv);
        var += std::pow(g.relNoise[i] * g.Y[i] * g.binSolidAngle(ih, iv), 2);
      }
    sigma = std::sqrt(var);
    return flux;
  };
  double sigmaA = 0, sigmaM = 0;
  const double fluxA = fluxInGrid(analytic.grid, sigmaA), fluxM = fluxInGrid(measured.grid, sigmaM);
  const double z = (fluxM - fluxA) / std::hypot(sigmaA, sigmaM);
  std::printf("flux in the grid: lambert %.4f ± %.4f lm, measured %.4f ± %.4f lm (z = %.2f); escaped %.4f, %.4f lm\n",
              fluxA, sigmaA, fluxM, sigmaM, z, analytic.summary.energy.escaped / passes,
              measured.summary.energy.escaped / passes);
  EXPECT_LE(std::abs(z), familyThreshold(1, passes - 1));
  EXPECT_LT(sigmaA, 0.01 * fluxA) << "too noisy to tell a per-cent error";
}

TEST(RayFileSource, RealTm25LedFarFieldEqualsItsRays) {
  const std::string file =
      std::string(LAMPYRIS_TEST_DATA_DIR) + "/real/rayfiles/rayfile_LERTDUW_S2WP_green_100k_20161013_IES_TM25.TM25RAY";
  auto rays = readRayFile(file);
  ASSERT_TRUE(rays.ok()) << rays.error().toString();
  const std::string yaml =
      "version: 1\n"
      "sources:\n  - {name: osram, position: [0, 0, 0], axis: [0, 0, 1], up: [0, 1, 0], distribution: {rayfile: " +
      file +
      "}}\n"
      "detectors:\n  intensity: {axis: [0, 0, 1], up: [0, 1, 0], h_deg: [-175, 175, 10], v_deg: [-85, 85, 10]}\n";
  const long passes = 10;
  auto r = testing::traceScene(testing::testDir("tm25"), yaml, 200000, passes);
  const IntensityGrid& g = r.grid;
  // Flux: the file states 337 lm; the far field (the whole sphere) must hold it.
  const double stated = rays->statedLumens.value_or(rays->totalFlux);
  double farFlux = 0;
  for (int iv = 0; iv < g.v.count(); ++iv)
    for (int ih = 0; ih < g.h.count(); ++ih) farFlux += g.intensity(ih, iv) * g.binSolidAngle(ih, iv);
  EXPECT_NEAR(r.scene.sources[0].fluxLm, stated, 1e-9 * stated);
  EXPECT_NEAR(farFlux, stated, 3e-3 * stated);  // noise of the rays' spectral weights only
  // The intensity binned directly from the rays (flux per bin over its solid angle), scaled to
  // the stated flux, against the traced grid: every bin expecting ≥ 50 photons per pass.
  std::vector<double> direct(g.Y.size(), 0.0);
  double sum = 0;
  for (const Ray& ray : rays->rays) sum += ray.flux;
  FarFieldAccumulator binning(*r.scene.intensity);
  for (const Ray& ray : rays->rays) {
    const int bin = binning.binOf(ray.direction);
    if (bin >= 0) direct[size_t(bin)] += ray.flux / sum * stated;
  }
  int compared = 0;
  for (int iv = 0; iv < g.v.count(); ++iv)
    for (int ih = 0; ih < g.h.count(); ++ih) {
      const size_t i = g.index(ih, iv);
      direct[i] /= g.binSolidAngle(ih, iv);
      compared += direct[i] * g.binSolidAngle(ih, iv) / stated * 200000 >= 50;
    }
  ASSERT_GT(compared, 50);
  // Two estimates: the traced grid (noise from its passes) and the direct binning of 10^5 rays
  // (multinomial noise: σ ≈ I·sqrt(1/n_bin)).
  const double t = familyThreshold(compared, passes - 1);
  for (int iv = 0; iv < g.v.count(); ++iv)
    for (int ih = 0; ih < g.h.count(); ++ih) {
      const size_t i = g.index(ih, iv);
      const double expectedPerPass = direct[i] * g.binSolidAngle(ih, iv) / stated * 200000;
      if (expectedPerPass < 50) continue;
      const double nRays = direct[i] * g.binSolidAngle(ih, iv) / stated * double(rays->rays.size());
      const double sigma = std::hypot(g.relNoise[i] * g.Y[i], direct[i] / std::sqrt(nRays));
      EXPECT_LE(std::abs(g.Y[i] - direct[i]), t * sigma)
          << "H=" << g.h.at(ih) << " V=" << g.v.at(iv) << ": traced " << g.Y[i] << " cd, rays " << direct[i] << " cd";
    }
}

}  // namespace lampyris
