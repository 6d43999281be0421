#pragma once
// Spectrum files in the layouts LED makers and optical programs write, beyond the plain
// two-column table that lampyris/core/spectrum.h reads:
//   - tables with several value columns and a header row of names (CIE CSV data sets);
//   - Ansys Speos text spectra ("OPTIS - Spectrum file v1.0", a name line, the sample count,
//     then wavelength/value rows);
//   - LightTools spectral data ("dfat 1.0", "dataname:", continuous/discrete,
//     radiometric/photometric, then wavelength/value rows).
// Fields are separated by commas, semicolons, tabs or blanks; '#' starts a comment line;
// wavelengths are in nm, or in µm when every one is below 10 (as core's reader decides).
// Values are kept as stored (a Speos reflectance is in percent, a CIE table relative).
#include <string>
#include <utility>
#include <vector>

#include "lampyris/core/error.h"
#include "lampyris/core/spectrum.h"

namespace lampyris {

// Every column of a spectrum file.
struct SpectrumTable {
  std::string format;                       // "table", "Speos spectrum v1.0", "LightTools spectral data (dfat 1.0)"
  std::string name;                         // the name the file gives, if any
  std::vector<std::string> columns;         // names of the value columns ("column 2", ... without a header row)
  std::vector<double> nm;                   // increasing, in nm
  std::vector<std::vector<double>> values;  // values[k][i]: column k at nm[i]
  bool micrometres = false;                 // the file's wavelengths were in µm
  std::vector<std::pair<std::string, std::string>> header;  // header fields as read
  std::vector<std::string> warnings;

  [[nodiscard]] Spectrum column(size_t k, Spectrum::Outside outside) const { return Spectrum(nm, values[k], outside); }
};

Result<SpectrumTable> readSpectrumTable(const std::string& path);

// The spectrum of a file in any of the layouts: its first value column. Plain two-column
// files go through core's readSpectrumFile.
Result<Spectrum> readSpectrum(const std::string& path, Spectrum::Outside outside = Spectrum::Outside::Zero);

// One value column, chosen by its header name (exact, or ignoring case and surrounding
// blanks). The error lists the names the file has.
Result<Spectrum> readSpectrumColumn(const std::string& path, const std::string& column,
                                    Spectrum::Outside outside = Spectrum::Outside::Zero);

// What a spectrum file holds: layout, name, columns, samples, range and step, and per column
// the peak, the chromaticity (CIE 1931 2°) and the luminous efficacy of radiation.
Result<std::string> describeSpectrumFile(const std::string& path, bool json);

}  // namespace lampyris
