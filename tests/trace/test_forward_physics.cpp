// The forward far-field tracer against analytic answers. Every comparison
// uses the tracer's own noise estimate (spread between passes, t-distributed) with a
// family-wise false-alarm probability of 1e-3 over the bins compared (Bonferroni).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "far_field_exact.h"
#include "lampyris/bsdf/fresnel.h"
#include "lampyris/core/cie.h"
#include "lampyris/core/statistics.h"
#include "lampyris/photometry/ies.h"
#include "trace_harness.h"

namespace lampyris {

using testing::binAverage;
using testing::testDir;
using testing::traceScene;

namespace {

constexpr double kPi = std::numbers::pi;

// A source and a detector looking along +z (up +y, right +x), grid and trace settings appended.
std::string lambertianScene(double flux, const std::string& extra, const std::string& grid) {
  return "version: 1\n" + extra + R"(
sources:
  - {name: led, type: led, position: [0, 0, 0], axis: [0, 0, 1], up: [0, 1, 0], emitter_mm: [0.5, 0.5],
     flux_lm: )" +
         std::to_string(flux) + R"(, distribution: lambertian, spectrum: {peak_nm: 590, fwhm_nm: 20}}
detectors:
  intensity: {axis: [0, 0, 1], up: [0, 1, 0], )" +
         grid + R"(}
)";
}

double totalFlux(const IntensityGrid& g) {
  double f = 0;
  for (int iv = 0; iv < g.v.count(); ++iv)
    for (int ih = 0; ih < g.h.count(); ++ih) f += g.intensity(ih, iv) * g.binSolidAngle(ih, iv);
  return f;
}

}  // namespace

// 1. A Lambertian emitter alone: I(θ) = (Φ/π) cos θ in every bin, and the flux is conserved.
TEST(ForwardPhysics, LambertianEmitterFollowsCosineLawAndConservesFlux) {
  const double flux = 100;
  const long passes = 16;
  auto r = traceScene(testDir("lambert"), lambertianScene(flux, "", "h_deg: [-175, 175, 10], v_deg: [-85, 85, 10]"),
                      400000, passes);
  const IntensityGrid& g = r.grid;
  int compared = 0;
  for (int iv = 0; iv < g.v.count(); ++iv)
    for (int ih = 0; ih < g.h.count(); ++ih) compared += g.intensity(ih, iv) > 0;
  const double t = familyThreshold(compared, passes - 1);
  for (int iv = 0; iv < g.v.count(); ++iv)
    for (int ih = 0; ih < g.h.count(); ++ih) {
      const double exact = binAverage(g, r.scene.intensity->frame, ih, iv,
                                      [&](const Vec3d& d) { return d.z > 0 ? flux / kPi * d.z : 0.0; });
      const double got = g.intensity(ih, iv);
      if (exact == 0) {
        EXPECT_EQ(got, 0) << "light behind the emitter at bin " << ih << "," << iv;
        continue;
      }
      const double sigma = g.relNoise[g.index(ih, iv)] * got;
      EXPECT_LE(std::abs(got - exact), t * sigma)
          << "bin H=" << g.h.at(ih) << " V=" << g.v.at(iv) << " got " << got << " exact " << exact;
    }
  // Flux: the grid covers the sphere, so Σ I ΔΩ is the emitted flux; its noise comes from the
  // spectral weights only (each photon's luminous weight varies with its wavelength).
  const double escaped = r.summary.energy.escaped / passes;
  EXPECT_NEAR(totalFlux(g), escaped, 1e-9 * flux);
  EXPECT_NEAR(r.summary.energy.emitted / passes, flux, 3e-3 * flux);
  EXPECT_DOUBLE_EQ(r.summary.energy.absorbed, 0);
  EXPECT_NEAR(escaped, r.summary.energy.emitted / passes, 1e-9 * flux);
}

// 2. A clear PMMA slab in front of a collimated-ish emitter: transmittance (1−R)/(1+R) with all
// the multiple reflections, and (1−R)²τ/(1−R²τ²) with internal transmittance τ.
// The source is a 1°-wide cone (an IES table) so the Fresnel factor is that of normal
// incidence to 1e-6; the forward hemisphere is one bin, so the bin holds the transmitted flux.
TEST(ForwardPhysics, SlabTransmittanceWithMultipleReflections) {
  const auto dir = testDir("slab");
  // LM-63-2002 type C: 1000 cd from γ = 0° to 1°, none from 1.5°.
  testing::writeText(dir / "cone.ies",
                     "IESNA:LM-63-2002\n[TEST] narrow cone\nTILT=NONE\n1 -1 1 4 1 1 2 0 0 0\n1 1 0\n0 0.5 1 "
                     "1.5\n0\n1000 1000 1000 0\n");
  // PMMA clear and absorbing; and n = 1.8, whose multiple reflections change the result by
  // 0.7 %, so the test shows it tells them from a single pass ((1−R)²τ).
  struct Case {
    double n;
    std::string transmittance;
    double tau;
    bool mustExcludeSinglePass;
  };
  for (const Case& c :
       {Case{1.49, "", 1.0, false}, Case{1.49, "internal_transmittance: {value: 0.8, thickness_mm: 4}", 0.8, false},
        Case{1.8, "", 1.0, true}}) {
    const double R = fresnelDielectric(1.0, c.n);
    const std::string yaml =
        "version: 1\n"
        "geometry:\n  - {name: slab, shape: {type: box, min: [-50, -50, 2], max: [50, 50, 6]}, material: pmma}\n"
        "materials:\n  pmma: {type: dielectric, ior: " +
        std::to_string(c.n) + (c.transmittance.empty() ? "" : ", " + c.transmittance) +
        "}\n"
        "sources:\n  - {name: led, position: [0, 0, 0], axis: [0, 0, 1], up: [0, 1, 0], emitter_mm: [0.1, 0.1], "
        "flux_lm: 10,\n"
        "     distribution: {ies: cone.ies}, spectrum: {peak_nm: 590, fwhm_nm: 20}}\n"
        "detectors:\n  intensity: {axis: [0, 0, 1], up: [0, 1, 0], h_deg: [0, 0, 180], v_deg: [0, 0, 180]}\n";
    const long passes = 16;
    auto r = traceScene(dir, yaml, 250000, passes);
    const double forward = r.grid.intensity(0, 0) * r.grid.binSolidAngle(0, 0);
    const double emitted = r.summary.energy.emitted / passes;
    const double T = (1 - R) * (1 - R) * c.tau / (1 - R * R * c.tau * c.tau);
    if (c.tau == 1.0) {
      EXPECT_NEAR(T, (1 - R) / (1 + R), 1e-15);  // the clear-slab form
    }
    const double sigma = r.grid.relNoise[0] * forward;
    EXPECT_LE(std::abs(forward - T * emitted), familyThreshold(1, passes - 1) * sigma)
        << "tau " << c.tau << ": transmitted " << forward / emitted << ", expected " << T << " (single pass would be "
        << (1 - R) * (1 - R) * c.tau << ")";
    if (c.mustExcludeSinglePass) {
      EXPECT_GT(std::abs(forward - (1 - R) * (1 - R) * c.tau * emitted), 6 * sigma);
    }
  }
}

// 3. A 300 mm polished PMMA rod fed at one end by a Lambertian LED: every ray keeps its angle to
// the axis through total internal reflection, so the flux out of the far end is
// ∫ (1−R)² τ / (1 − R² τ²) dP over the Lambertian input, R = R(θ), τ = exp(−αL/cos θ_in).
TEST(ForwardPhysics, PolishedRodDeliversFresnelAndAbsorptionPrediction) {
  const double n = 1.49, L = 300, radius = 5, tau300 = 0.9;  // internal transmittance over 300 mm
  const double alpha = -std::log(tau300) / L;
  const std::string yaml =
      "version: 1\n"
      "geometry:\n  - {name: rod, shape: {type: cylinder, base: [0, 0, 0], axis: [0, 0, 300], radius: 5}, material: "
      "pmma}\n"
      "materials:\n  pmma: {type: dielectric, ior: 1.49, internal_transmittance: {value: 0.9, thickness_mm: 300}}\n"
      "sources:\n  - {name: led, position: [0, 0, -0.001], axis: [0, 0, 1], up: [0, 1, 0], emitter_mm: [0.5, 0.5], "
      "flux_lm: 10,\n"
      "     distribution: lambertian, spectrum: {peak_nm: 590, fwhm_nm: 20}}\n"
      "detectors:\n  intensity: {axis: [0, 0, 1], up: [0, 1, 0], h_deg: [0, 0, 180], v_deg: [0, 0, 180]}\n"
      "trace: {max_bounces: 100000}\n";
  const long passes = 12;
  auto r = traceScene(testDir("rod"), yaml, 100000, passes);
  // Quadrature of the prediction over the Lambertian input, dP = 2 sin θ cos θ dθ.
  double predicted = 0;
  const int steps = 20000;
  for (int i = 0; i < steps; ++i) {
    const double te = (i + 0.5) / steps * kPi / 2;
    const double ti = std::asin(std::sin(te) / n);
    const double Rf = fresnelDielectric(std::cos(te), n);
    const double tau = std::exp(-alpha * L / std::cos(ti));
    predicted +=
        (1 - Rf) * (1 - Rf) * tau / (1 - Rf * Rf * tau * tau) * 2 * std::sin(te) * std::cos(te) * (kPi / 2 / steps);
  }
  (void)radius;
  const double emitted = r.summary.energy.emitted / passes;
  const double out = r.grid.intensity(0, 0) * r.grid.binSolidAngle(0, 0) / emitted;
  const double sigma = r.grid.relNoise[0] * out;
  EXPECT_LE(std::abs(out - predicted), familyThreshold(1, passes - 1) * sigma)
      << "far end " << out << " predicted " << predicted;
  EXPECT_EQ(r.summary.energy.bounceLimit, 0);
}

// 3b. No leaks: a Lambertian LED inside a closed, perfectly reflecting box; 10^7 photons, 6
// bounces each (every one meets the box's shared edges and corners at random); not one may get
// out. Then the same inside a tessellated sphere (tens of thousands of shared edges).
TEST(ForwardPhysics, ClosedMirrorBoxAndSphereLeakNothing) {
  struct Case {
    const char* shape;
    long photons;
    int bounces;
  };
  for (const Case& c : {Case{"{type: box, min: [-7, -5, -3], max: [6, 4, 9]}", 2'500'000, 6},
                        Case{"{type: sphere, center: [0.3, -0.2, 0.1], radius: 10}", 100'000, 10}}) {
    const std::string yaml =
        std::string("version: 1\n") + "geometry:\n  - {name: shell, shape: " + c.shape +
        ", material: perfect}\n"
        "materials:\n  perfect: {type: mirror, reflectance: 1.0}\n"
        "sources:\n  - {name: led, position: [0, 0, 0], axis: [0.2, 0.3, 1], emitter_mm: [1, 1], flux_lm: 1,\n"
        "     distribution: lambertian, spectrum: {peak_nm: 550, fwhm_nm: 30}}\n"
        "detectors:\n  intensity: {axis: [0, 0, 1], up: [0, 1, 0], h_deg: [0, 0, 180], v_deg: [0, 0, 180]}\n"
        "trace: {max_bounces: " +
        std::to_string(c.bounces) + "}\n";
    auto r = traceScene(testDir("leak"), yaml, c.photons, 4);
    EXPECT_EQ(r.summary.energy.escaped, 0.0) << c.shape;
    EXPECT_NEAR(r.summary.energy.bounceLimit, r.summary.energy.emitted, 1e-9 * r.summary.energy.emitted) << c.shape;
  }
}

// 4. A point-like Lambertian LED at the focus of a mirror paraboloid, facing its vertex: the
// reflector catches the cone up to its rim, sin²θmax of the flux, and sends it along the axis,
// so the on-axis bin holds ρ·Φ·sin²θmax / ΔΩ and the bins around it nothing reflected.
TEST(ForwardPhysics, ParaboloidFocusesOnAxis) {
  const double f = 10, R = 15, rho = 0.9, flux = 50;
  const std::string yaml =
      "version: 1\n"
      "geometry:\n  - {name: reflector, shape: {type: paraboloid, vertex: [0, 0, 0], axis: [0, 0, 1], focal_mm: 10, "
      "aperture_radius: 15}, material: al}\n"
      "materials:\n  al: {type: mirror, reflectance: 0.9}\n"
      "sources:\n  - {name: led, position: [0, 0, 10], axis: [0, 0, -1], emitter_mm: [0.01, 0.01], flux_lm: 50,\n"
      "     distribution: lambertian, spectrum: {peak_nm: 625, fwhm_nm: 18}}\n"
      "detectors:\n  intensity: {axis: [0, 0, 1], up: [0, 1, 0], h_deg: [-3, 3, 1], v_deg: [-3, 3, 1]}\n";
  const long passes = 8;
  auto r = traceScene(testDir("paraboloid"), yaml, 200000, passes);
  const double zRim = R * R / (4 * f);
  const double sin2 = R * R / (R * R + (f - zRim) * (f - zRim));
  const IntensityGrid& g = r.grid;
  const int c = g.h.binOf(0), cv = g.v.binOf(0);
  const double expected = rho * flux * sin2 / g.binSolidAngle(c, cv);
  const double got = g.intensity(c, cv);
  EXPECT_LE(std::abs(got - expected), familyThreshold(1, passes - 1) * g.relNoise[g.index(c, cv)] * got)
      << "on-axis " << got << " cd, geometric optics " << expected << " cd";
  for (int iv = 0; iv < g.v.count(); ++iv)
    for (int ih = 0; ih < g.h.count(); ++ih)
      if (ih != c || iv != cv) {
        EXPECT_EQ(g.intensity(ih, iv), 0) << "stray light at " << g.h.at(ih) << "," << g.v.at(iv);
      }
}

// 6. The chromaticity of an LED's far field equals that of its spectrum to 0.001.
TEST(ForwardPhysics, FarFieldChromaticityEqualsSpectrum) {
  for (const std::string& spectrum : {std::string("{peak_nm: 625, fwhm_nm: 18}"), std::string("{blackbody_k: 3000}")}) {
    std::string yaml = lambertianScene(10, "", "h_deg: [-175, 175, 10], v_deg: [-85, 85, 10]");
    yaml.replace(yaml.find("{peak_nm: 590, fwhm_nm: 20}"), 27, spectrum);
    auto r = traceScene(testDir("colour"), yaml, 200000, 4);
    XYZ total;
    for (size_t i = 0; i < r.grid.Y.size(); ++i) total += XYZ{r.grid.X[i], r.grid.Y[i], r.grid.Z[i]};
    const XYZ direct = spectrumToXYZ(r.scene.sources[0].spectrum);
    EXPECT_NEAR(total.x(), direct.x(), 1e-3) << spectrum;
    EXPECT_NEAR(total.y(), direct.y(), 1e-3) << spectrum;
  }
}

// The chromaticity's standard error from the spread of passes (delta method on the pass totals)
// equals the spread of x and y between independent runs. 40 runs of 8 passes of a 3000 K LED
// (each photon has its own wavelength, so x, y are noisy): the runs' sample variance over the
// mean predicted variance is χ²₃₉/39-distributed, inside [0.45, 1.8] with 99.9 % probability
// (the predicted variance itself is the mean of 40 eight-pass estimates, ±8 %). A missing 1/n
// or a wrong Jacobian is off by a factor 2 or more.
TEST(ForwardPhysics, ChromaticityNoiseEqualsTheSpreadBetweenIndependentRuns) {
  std::string yaml = lambertianScene(10, "", "h_deg: [-175, 175, 10], v_deg: [-85, 85, 10]");
  yaml.replace(yaml.find("{peak_nm: 590, fwhm_nm: 20}"), 27, "{blackbody_k: 3000}");
  const int runs = 40;
  std::vector<double> xs, ys;
  double predictedX2 = 0, predictedY2 = 0;
  for (int run = 0; run < runs; ++run) {
    const auto r = traceScene(testDir("colour_noise"), yaml, 4000, 8, uint64_t(100 + run));
    XYZ total;
    for (int iv = 0; iv < r.grid.v.count(); ++iv)
      for (int ih = 0; ih < r.grid.h.count(); ++ih) {
        const size_t i = r.grid.index(ih, iv);
        total += XYZ{r.grid.X[i], r.grid.Y[i], r.grid.Z[i]} * r.grid.binSolidAngle(ih, iv);
      }
    xs.push_back(total.x());
    ys.push_back(total.y());
    const auto& noise = r.colourNoise;
    predictedX2 += noise.sigmaX * noise.sigmaX / runs;
    predictedY2 += noise.sigmaY * noise.sigmaY / runs;
    EXPECT_GE(noise.worst, std::max(noise.sigmaX, noise.sigmaY) * (1 - 1e-12));
    EXPECT_EQ(r.grid.chromaticitySigma, noise.worst);
  }
  const double ratioX = sampleVariance(xs) / predictedX2, ratioY = sampleVariance(ys) / predictedY2;
  std::printf("chromaticity: sigma x predicted %.3g, between runs %.3g; y %.3g, %.3g\n", std::sqrt(predictedX2),
              std::sqrt(sampleVariance(xs)), std::sqrt(predictedY2), std::sqrt(sampleVariance(ys)));
  EXPECT_GT(ratioX, 0.45);
  EXPECT_LT(ratioX, 1.8);
  EXPECT_GT(ratioY, 0.45);
  EXPECT_LT(ratioY, 1.8);
}

// A bin's rel_noise (the standard error from the spread between passes) equals the spread of
// the bin between independent runs, on the red cup (mirror and lens: photon weights vary), at
// its peak and at two bins on the beam's flank. 60 runs of 6 passes: the runs' sample variance
// over the mean predicted variance is χ²₅₉/59-distributed, inside [0.55, 1.6] with 99.9 %
// probability each (the mean predicted variance itself is ±6 %).
TEST(ForwardPhysics, RelNoiseEqualsTheSpreadBetweenIndependentRuns) {
  auto scene = loadScene(std::string(LAMPYRIS_SOURCE_DIR) + "/data/samples/red-lens-cup/scene.yaml");
  ASSERT_TRUE(scene) << scene.error().toString();
  auto embree = EmbreeScene::build(*scene);
  ASSERT_TRUE(embree) << embree.error().toString();
  struct Bin {
    double h, v;
    std::vector<double> values;
    double predicted2 = 0;
  };
  std::vector<Bin> bins = {{0, 0, {}}, {3, -2, {}}, {-6, 4, {}}};
  const int runs = 60;
  for (int run = 0; run < runs; ++run) {
    FarFieldAccumulator acc(*scene->intensity);
    const ForwardTracer tracer(*scene, **embree, acc);
    ProgressiveOptions o;
    o.seed = uint64_t(1000 + run);
    o.photonsPerPass = 20000;
    o.limits.minPasses = o.limits.maxPasses = 6;
    o.limits.targetNoise = 1e-9;
    o.limits.maxSeconds = 1e9;
    runForwardProgressive(tracer, acc, o);
    const IntensityGrid g = acc.result();
    for (Bin& b : bins) {
      const size_t i = g.index(g.h.binOf(b.h), g.v.binOf(b.v));
      b.values.push_back(g.Y[i]);
      b.predicted2 += std::pow(g.relNoise[i] * g.Y[i], 2) / runs;
    }
  }
  for (const Bin& b : bins) {
    double mean = 0;
    for (double y : b.values) mean += y / runs;
    const double s2 = sampleVariance(b.values);
    const double ratio = s2 / b.predicted2;
    std::printf("H %.0f V %.0f: %.4g cd, sigma predicted %.3g, between runs %.3g (variance ratio %.2f)\n", b.h, b.v,
                mean, std::sqrt(b.predicted2), std::sqrt(s2), ratio);
    EXPECT_GT(ratio, 0.55);
    EXPECT_LT(ratio, 1.6);
  }
}

// After one pass the noise is known from the pass's batches of 256 photons: 4000 photons make
// 16 batches, so 15 degrees of freedom, for every bin and for the colour.
TEST(ForwardPhysics, NoiseIsKnownAfterOnePassFromItsBatches) {
  const auto r = traceScene(testDir("colour_noise_one_pass"),
                            lambertianScene(10, "", "h_deg: [-175, 175, 10], v_deg: [-85, 85, 10]"), 4000, 1);
  EXPECT_EQ(r.grid.noiseMethod, NoiseMethod::Batches);
  EXPECT_EQ(r.grid.noiseDof, 15);
  EXPECT_TRUE(std::isfinite(r.grid.chromaticitySigma));
  EXPECT_GT(r.grid.chromaticitySigma, 0);
  const auto& g = r.grid;
  const size_t axis = g.index(g.h.binOf(0), g.v.binOf(0));
  EXPECT_TRUE(std::isfinite(g.relNoise[axis]) && g.relNoise[axis] > 0);
}
}  // namespace lampyris

namespace lampyris {

// 5. An IES distribution used as a source, traced with no geometry, comes back in the far
// field within noise: every bin against the table's own intensity averaged over the bin.
TEST(ForwardPhysics, IesSourceComesBackInTheFarField) {
  const std::string ies = std::string(LAMPYRIS_TEST_DATA_DIR) + "/real/photometry/comet.ies";
  const std::string yaml =
      "version: 1\n"
      "sources:\n  - {name: lum, position: [0, 0, 0], axis: [0, 0, 1], up: [0, 1, 0], emitter_mm: [0, 0],\n"
      "     distribution: {ies: " +
      ies +
      "}, spectrum: {blackbody_k: 3000}}\n"
      "detectors:\n  intensity: {axis: [0, 0, 1], up: [0, 1, 0], h_deg: [-175, 175, 10], v_deg: [-85, 85, 10]}\n";
  const long passes = 12;
  auto r = traceScene(testDir("ies_source"), yaml, 200000, passes);
  auto table = readIes(ies);
  ASSERT_TRUE(table.ok()) << table.error().toString();
  const IntensityGrid& g = r.grid;
  // The pass-to-pass noise estimate is only trustworthy (t-distributed z) where a bin gets many
  // photons in every pass: compare the bins expecting at least 50 per pass, the brightest
  // nearly all; the thin bins at the poles get a handful and are left out.
  const double photonsPerLumen = 200000 / table->integratedLumens();
  std::vector<double> exactOf(g.Y.size());
  int compared = 0;
  for (int iv = 0; iv < g.v.count(); ++iv)
    for (int ih = 0; ih < g.h.count(); ++ih) {
      const double exact =
          binAverage(g, r.scene.intensity->frame, ih, iv, [&](const Vec3d& d) { return table->intensity(d); });
      exactOf[g.index(ih, iv)] = exact;
      compared += exact * g.binSolidAngle(ih, iv) * photonsPerLumen >= 50;
    }
  ASSERT_GT(compared, 100);
  const double t = familyThreshold(compared, passes - 1);
  double worst = 0;
  for (int iv = 0; iv < g.v.count(); ++iv)
    for (int ih = 0; ih < g.h.count(); ++ih) {
      const double exact = exactOf[g.index(ih, iv)];
      const double got = g.intensity(ih, iv);
      if (exact == 0) {
        EXPECT_EQ(got, 0) << "light where the table has none, bin " << ih << "," << iv;
        continue;
      }
      if (exact * g.binSolidAngle(ih, iv) * photonsPerLumen < 50) continue;
      const double z = (got - exact) / (g.relNoise[g.index(ih, iv)] * got);
      worst = std::max(worst, std::abs(z));
      EXPECT_LE(std::abs(z), t) << "H=" << g.h.at(ih) << " V=" << g.v.at(iv) << " got " << got << " table " << exact;
    }
  EXPECT_NEAR(r.scene.sources[0].fluxLm, table->integratedLumens(), 1e-9 * table->integratedLumens());
  RecordProperty("worst_abs_z", std::to_string(worst));
}

// 5b. intensity.ies written by the run and read back gives the same table as intensity.csv.
TEST(ForwardPhysics, IntensityIesRoundTripsTheGrid) {
  auto r = traceScene(testDir("ies_round_trip"), lambertianScene(10, "", "h_deg: [-30, 30, 5], v_deg: [-20, 20, 5]"),
                      20000, 2);
  const auto dir = testDir("ies_round_trip_out");
  testing::writeText(dir / "intensity.ies", writeIesLm63_2019(r.grid, "round trip"));
  auto back = readIes((dir / "intensity.ies").string());
  ASSERT_TRUE(back.ok()) << back.error().toString();
  EXPECT_EQ(back->type, PhotometricType::A);
  const IntensityGrid& g = r.grid;
  for (int iv = 0; iv < g.v.count(); ++iv)
    for (int ih = 0; ih < g.h.count(); ++ih)
      EXPECT_DOUBLE_EQ(back->intensityAt(g.h.at(ih), g.v.at(iv)), g.intensity(ih, iv)) << ih << "," << iv;
}

}  // namespace lampyris
