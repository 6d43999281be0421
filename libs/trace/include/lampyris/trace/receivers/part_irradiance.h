#pragma once
// Irradiance on parts (sun load): the radiant power each chosen part absorbs and its peak
// surface density, from the absorption the photon walk locates (photon_walk.h's onAbsorbedAt)
// in the illuminance receivers' photon pass (illuminance.h: one forward pass feeds both).
//
// Patches: a part's surface is cut into patches about `patchMm` across. Each triangle is split
// into n² similar sub-triangles (n = ⌈longest edge / patchMm⌉), and the sub-triangles whose
// centroid falls in the same cube of a patchMm lattice and whose triangle faces the same way
// (the dominant axis of its normal, with its sign: the two faces of a thin wall stay apart)
// make one patch; a patch of less than a quarter of patchMm² joins its largest neighbour of
// the same facing. A patch's area is the exact sum of its sub-triangles'; its centre their
// area-weighted centroid.
//
// Watts: a photon's luminous flux (lm, Y) divided by its source's luminous efficacy over the
// source's whole spectrum (Source::wattsPerLumen): parts are taken as grey, absorbing the
// invisible part of the spectrum (the sun's infrared) in the proportion they absorb its light.
//
// Tallies (one ImageAccumulator, Y only): one cell per patch, part after part, in W/m², then one
// cell per part, its absorbed W; passes give every figure a standard error from their spread.
#include <cstdint>
#include <string>
#include <vector>

#include "lampyris/core/json_writer.h"
#include "lampyris/core/statistics.h"
#include "lampyris/photometry/intensity_grid.h"
#include "lampyris/scene/scene.h"
#include "lampyris/trace/images/image_accumulator.h"

namespace lampyris {

class PartPatches final {
 public:
  PartPatches(const Scene& scene, const PartIrradianceDetector& detector);
  [[nodiscard]] size_t partCount() const { return parts_.size(); }
  [[nodiscard]] const std::string& partName(size_t k) const { return names_[k]; }
  [[nodiscard]] size_t patchCount() const { return areaM2_.size(); }
  [[nodiscard]] size_t firstPatch(size_t k) const { return first_[k]; }  // k ≤ partCount()
  [[nodiscard]] double patchAreaM2(size_t patch) const { return areaM2_[patch]; }
  [[nodiscard]] const Vec3d& patchCentreMm(size_t patch) const { return centre_[patch]; }
  [[nodiscard]] double patchMm() const { return patchMm_; }
  // The accumulator's cells: the patches, then one per part.
  [[nodiscard]] size_t cellCount() const { return patchCount() + partCount(); }
  // The patch holding point p on triangle `triangle` of scene part `part`; −1 when the part is
  // not one of the chosen.
  [[nodiscard]] long patchOf(uint32_t part, uint32_t triangle, const Vec3d& p) const;

 private:
  void addPart(const Part& part, double patchMm);
  struct TriangleCells {
    uint32_t first = 0;  // into cells_: 2n² entries, (i·n + j)·2 + upper
    uint32_t n = 1;
  };
  const Scene& scene_;
  std::vector<uint32_t> parts_;  // scene indices
  std::vector<std::string> names_;
  std::vector<long> chosen_;                     // per scene part: index into parts_, or −1
  std::vector<std::vector<TriangleCells>> tri_;  // per chosen part, per triangle
  std::vector<uint32_t> cells_;                  // sub-triangle → patch
  std::vector<double> areaM2_;
  std::vector<Vec3d> centre_;
  std::vector<size_t> first_;  // partCount() + 1 entries
  double patchMm_ = 0;
};

struct PartIrradiance {
  std::string part;
  double absorbedW = 0, absorbedSigmaW = 0;
  double peakWm2 = 0, peakRelNoise = INFINITY;
  Vec3d peakAtMm;
  double peakPatchAreaMm2 = 0;
  size_t patches = 0;
  // The row's relative standard error: the larger of the absorbed power's and the peak's.
  [[nodiscard]] double relNoise() const;
};

struct PartIrradianceResult {
  std::vector<PartIrradiance> parts;  // in the scene's part order
  double patchMm = 0;
  long passes = 0, photons = 0;
  double noise = INFINITY;
  // How the errors were estimated (the photon batches of every pass, or the passes' spread) and
  // their degrees of freedom.
  NoiseMethod noiseMethod = NoiseMethod::PassSpread;
  double noiseDof = 0;
  // Part k's absorbed power's interval at `confidence` (a photon tally's, core
  // photonTallyInterval); [0, ∞] while its error is unknown.
  [[nodiscard]] Interval absorbedInterval(size_t k, double confidence = 0.95) const;
};

// The figures from the summed passes. The peak is the largest patch mean: with many patches of
// nearly the same density it lies above the true peak by up to a few times its rel. noise.
PartIrradianceResult partIrradiance(const PartPatches& patches, const ImageAccumulator& acc);
// The stop rule's measure: the largest relNoise() over the parts that absorbed anything (0 when
// none did, after two passes; INFINITY before two passes).
double partIrradianceNoise(const PartPatches& patches, const ImageAccumulator& acc);

// part_irradiance.csv: header
// part,absorbed_w,peak_w_m2,peak_x_mm,peak_y_mm,peak_z_mm,rel_noise,ci95_low_w,ci95_high_w, one
// row per part; the peak's place is its patch's centre; rel_noise inf where nothing was absorbed;
// the last two the absorbed power's 95 % interval.
std::string partIrradianceCsv(const PartIrradianceResult& r);
// run.json's "part_irradiance": patch size, passes, noise, each source's W/lm, per part its figures.
void writePartIrradianceJson(JsonWriter& json, const PartIrradianceResult& r, const Scene& scene);

}  // namespace lampyris
