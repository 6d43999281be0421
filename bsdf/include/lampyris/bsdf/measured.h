#pragma once
// Measured BSDF tables: what the readers produce, the checks made on read, and the BSDFs built
// from them (the `measured` material: interpolated, importance-sampled from tabulated CDFs per
// incidence angle, normalised to the table's TIS).
//
// Conventions (docs/scene-file.md, `materials`). A table is isotropic: measured with the incidence at
// φi = 0, so every azimuth is relative to the incidence's, and the mirror direction of
// incidence θi is (θs = θi, φs = 180°). The incidence is wo's direction: a table is traced
// with wo as the incident direction in both transport modes, i.e. it is assumed reciprocal
// (Helmholtz for a BRDF; for a BTDF of a sheet with air on both sides). Tables describe the
// front side (z > 0) only, except LBNL files, which may hold back-side data.
#include <array>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lampyris/bsdf/bsdf.h"
#include "lampyris/core/error.h"

namespace lampyris {

// How a block's grid sits on the sphere: `Normal` grids measure the polar angle from the
// normal of the scattering side (+z for reflection, −z for transmission) and the azimuth from
// the incidence plane (0 toward the incidence side); `Specular` grids (Zemax) measure it from
// the mirror (or straight-through) direction, azimuth 0 pointing from it toward the normal.
enum class GridFrame { Normal, Specular };

// One incidence angle (and wavelength) of a table on a polar × azimuth grid.
struct ScatterBlock {
  double thetaIDeg = 0;
  double nm = 0;  // 0 when the table is not spectral
  bool transmission = false;
  GridFrame frame = GridFrame::Normal;
  std::vector<double> polarDeg;    // strictly increasing
  std::vector<double> azimuthDeg;  // strictly increasing, within [0, 360]
  std::vector<double> values;      // BSDF in 1/sr, values[i * azimuthDeg.size() + j]
  bool planeSymmetric = false;     // azimuths cover [0, 180]; mirrored onto (180, 360)
  double tis = NAN;                // total integrated scatter stated by the file, if any
  int line = 0;                    // where the block starts in the file
};

// One measured value in the contract's coordinates (θs > 90° for transmission).
struct MeasuredPoint {
  double thetaIDeg, thetaSDeg, phiSDeg, value, nm;
};

// The LBNL Klems angle basis and the matrices of an LBNL/WINDOW BSDF XML file.
struct KlemsRing {
  double thetaLoDeg, thetaHiDeg;
  int phiCount, first;  // index of its first patch
};
struct KlemsTable {
  std::vector<KlemsRing> rings;
  int patches = 0;
  // Reflection front, transmission front, reflection back, transmission back; each empty or
  // patches² values f[out * patches + in] in 1/sr.
  std::array<std::vector<double>, 4> matrices;
  std::string material;
};

struct MeasuredTable {
  std::string file;
  std::string format;  // "zemax", "csv", "goniometric-csv", "lbnl-klems"
  std::vector<ScatterBlock> blocks;
  std::optional<KlemsTable> klems;
  std::vector<MeasuredPoint> points;  // every value as measured, for fitting and `info`
  std::vector<std::string> warnings;  // energy excess, filled gaps, normalisation notes
  std::vector<std::string> notes;     // how the file was interpreted
};

// Readers: each checks structure, counts, finiteness, signs and angle ranges, and names
// file:line and the problem in its Error.
Result<MeasuredTable> readZemaxBsdf(const std::string& path);
Result<MeasuredTable> readBsdfCsv(const std::string& path);         // the contract's CSV
Result<MeasuredTable> readGoniometricCsv(const std::string& path);  // in-plane spectral CSV
Result<MeasuredTable> readLbnlXml(const std::string& path);         // Klems bases
// Any supported table, recognised by its content; then the energy check (a warning per
// incidence whose ∫ f cos dω exceeds 1, with the excess).
Result<MeasuredTable> readMeasuredTable(const std::string& path);

// ∫ f cos θs dω of a block (after TIS normalisation when the block states one).
double blockEnergy(const ScatterBlock& block);

// The `measured` BSDF of a table.
Result<std::unique_ptr<Bsdf>> makeTabulatedBsdf(const MeasuredTable& table);
Result<std::unique_ptr<Bsdf>> loadMeasuredBsdf(const std::string& path);
Result<std::unique_ptr<Bsdf>> loadMeasuredBsdf(const std::string& path, std::vector<std::string>* warnings);

// What a BSDF file holds, for `lampyris info` (plain text, or JSON when `json`).
Result<std::string> describeBsdfFile(const std::string& path, bool json);

// Acceptance helper: the contract's CSV of any BSDF's reflection (and transmission, when
// `transmission`) sampled at the given incidences on a θs × φs grid, φs over [0, 180] (the
// table is plane-symmetric). Used to check that a tabulated Lambertian traces as `lambert`.
std::string tabulateBsdfAsCsv(const Bsdf& bsdf, const std::vector<double>& incidencesDeg, double thetaStepDeg = 5,
                              double phiStepDeg = 15, bool transmission = false, double nm = 550);

}  // namespace lampyris
