#pragma once
// A measured goniophotometer table held against a simulation (`lampyris compare`, docs/cli.md):
// the measurement sampled on the simulation's own bins, the ratio simulated / measured per bin,
// both checked against the same regulation, their fluxes, and how their axes were aligned.
// compare.json and compare.html are written from it (compare_report.cpp).
#include <string>
#include <utility>
#include <vector>

#include "lampyris/core/error.h"
#include "lampyris/photometry/intensity_grid.h"
#include "lampyris/photometry/photometric_table.h"
#include "lampyris/regulation/checker.h"
#include "lampyris/regulation/measured.h"

namespace lampyris::regulation {

// How the measured lamp is turned before it is compared: first by rotateHDeg about its up axis
// (toward +H), then by rotateVDeg about the simulation's right axis (toward +V). Its frame is the
// lamp frame of gridFromTable (measured.h) before the turn.
struct MeasuredAlignment {
  double rotateHDeg = 0, rotateVDeg = 0;
};

// The table at the centres of `like`'s bins in `like`'s convention, turned by `alignment`. With no
// tilt (rotateVDeg 0), a type A table in vertical_polar is read at its own angles (H shifted by
// rotateHDeg), as is a type B table in horizontal_polar without a turn: values on its grid come
// back exactly. Other cases go through the direction. rel_noise 0, no chromaticity (as
// gridFromTable).
IntensityGrid sampleTableOn(const PhotometricTable& table, const IntensityGrid& like,
                            const MeasuredAlignment& alignment);

// Where the measured file's angles land in the simulation, and each side's convention, in words.
std::string alignmentText(const PhotometricTable& table, AngleConvention simulated, const MeasuredAlignment& alignment);

struct Comparison {
  IntensityGrid measured, simulated;  // on the same bins (the simulation's)
  std::vector<double> ratio;          // per bin: simulated / measured; NaN where the measurement is 0
  Verdicts measuredVerdicts, simulatedVerdicts;
  std::vector<PointComparison> points;                 // every test point, both values
  double measuredFileLm = 0;                           // ∫ I dΩ of the whole measured table
  double measuredInGridLm = 0, simulatedInGridLm = 0;  // Σ I ΔΩ over the simulation's bins
  MeasuredAlignment alignment;
  std::string alignmentNote;  // alignmentText of the comparison
};

// Compares `table` with `simulated` (a run's intensity.csv, its noise as the run wrote it)
// against `regulation`. Errors: the simulated grid cannot be checked (see check()).
Result<Comparison> compareWithMeasurement(const Regulation& regulation, const PhotometricTable& table,
                                          const IntensityGrid& simulated, const MeasuredAlignment& alignment,
                                          const CheckOptions& options = {});

// The flux in a grid's bins: Σ I ΔΩ (lm).
double gridFluxLm(const IntensityGrid& grid);

// The files. `context` pairs (measured file, results folder, versions) are copied into both.
std::string compareJson(const Comparison& c, const std::vector<std::pair<std::string, std::string>>& context);
Result<std::string> compareHtml(const Comparison& c, const std::vector<std::pair<std::string, std::string>>& context);
// DIR/compare.json and DIR/compare.html, each whole or not at all.
Status writeCompareFiles(const std::string& dir, const Comparison& c,
                         const std::vector<std::pair<std::string, std::string>>& context);

}  // namespace lampyris::regulation
