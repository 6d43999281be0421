#pragma once
// `lampyris sun-sweep`: the scene's sun at every sun_sweep position (elevations × azimuths), the
// lamp unlit (the sun its only source), each point a `run` of its own in OUT/sun_el<e>_az<a>/
// (part irradiance: the sun load; images: the phantom light) without the far field; and, when
// the scene has images and other sources, one run of the lit lamp without the sun in OUT/lit/.
// The phantom luminance of an image is its mean over the pixels the lit lamp lights (its lit
// pixels, ≥ 5 % of the 99.5th percentile; all pixels without a lit run) and its maximum.
#include <optional>
#include <string>
#include <vector>

#include "lampyris/run/run_pipeline.h"
#include "lampyris/trace/receivers/part_irradiance.h"

namespace lampyris::app {

struct ImageLuminance {
  std::string image;
  double meanCdM2 = 0, maxCdM2 = 0;  // mean over the lit lamp's pixels, max over all
  long pixels = 0;                   // the pixels the mean is over
  double noise = INFINITY;           // the image's noise measure
};

struct SunSweepPoint {
  double elevationDeg = 0, azimuthDeg = 0;
  Vec3d sunlight;  // the direction the sunlight travels
  std::optional<PartIrradianceResult> parts;
  std::vector<ImageLuminance> phantom;
  double seconds = 0;
  std::string folder;  // its run's files, relative to OUT
};

struct SunSweepTable {
  std::vector<ImageLuminance> lit;  // empty without images or without other sources
  double litSeconds = 0;
  std::vector<SunSweepPoint> points;  // elevation-major
  std::string interruptedIn;          // set: the sweep stopped there (SIGINT/SIGTERM)
};

// The sunlight's direction at a sweep position.
Vec3d sweptSunlight(const SunSweep& sweep, double elevationDeg, double azimuthDeg);

// Runs the sweep on `scene` (given back as it came); each run takes the run options (their time
// limit is each run's). Under MPI every rank calls it; rank 0's table holds the image figures.
Result<SunSweepTable> runSunSweep(Scene& scene, const RunOptions& options);

// sun_sweep.csv: elevation_deg,azimuth_deg,part,absorbed_w,peak_w_m2,peak_x_mm,peak_y_mm,
// peak_z_mm,rel_noise, one row per point and part.
std::string sunSweepPartsCsv(const SunSweepTable& t);
// sun_sweep_phantom.csv: elevation_deg,azimuth_deg,image,phantom_cd_m2,phantom_max_cd_m2,
// lit_cd_m2,phantom_to_lit, one row per point and image (lit and ratio empty without a lit run).
std::string sunSweepPhantomCsv(const SunSweepTable& t);
std::string sunSweepJson(const SunSweepTable& t, const Scene& scene, double seconds);

}  // namespace lampyris::app
