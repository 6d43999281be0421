#pragma once
// Ray files: measured or simulated light sources given as a list of rays (position, direction,
// flux, and a wavelength where the file has one). One reader per format, one common result.
//
// Formats read (dispatched on content, not on the file name):
//   - IES TM-25-13 binary (.TM25RAY): header 4.7.1, flags 4.7.2, description 4.7.3, spectral
//     tables 4.7.4, extra column names 4.7.5, text 4.7.6, then rays as float32 items.
//   - LightTools binary ('LTRF', version 2) and LightTools ASCII ray data (lt_rdf_version 2.0).
//   - Zemax/OpticStudio binary source files (.dat/.sdf, format code 1010, flux-only or spectral)
//     and plain text ray tables in Zemax column order (x y z l m n flux [wavelength µm]).
//   - Ansys Speos binary .ray (28-byte header, rays of x y z l m n λ[nm] energy).
//
// Conventions of the result:
//   - positions in mm (converted from the file's unit), directions unit vectors (normalised
//     when the file's are not; a warning counts them);
//   - `flux` per ray exactly as stored, in the unit `fluxIsRadiometric` names (W or lm; a
//     TM-25 file with a luminous-flux item is read in lm, else in W). Some
//     formats store relative weights (Speos, many LightTools exports): the rays then do not sum
//     to `totalFlux`, and a source must scale each ray by totalFlux / rayFluxSum (a warning says
//     so when the two differ by more than 0.1 %);
//   - `wavelengthNm` per ray when `hasWavelengths`, else 0; a file that states one wavelength
//     for all rays gives it in `singleWavelengthNm` instead.
// Errors name the file and a byte offset (binary) or line (text), what was found and what was
// expected. Truncated or inconsistent files are refused, never partly read.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "lampyris/core/error.h"
#include "lampyris/core/spectrum.h"
#include "lampyris/core/vec.h"

namespace lampyris {

struct Ray {
  Vec3d positionMm;
  Vec3d direction;          // unit
  double flux = 0;          // W or lm (RaySet::fluxIsRadiometric), as stored
  double wavelengthNm = 0;  // 0 = none
};

struct RaySet {
  std::vector<Ray> rays;
  double totalFlux = 0;                             // as the file states it, in the rays' unit
  bool fluxIsRadiometric = false;                   // true: W, false: lm
  bool hasWavelengths = false;                      // every ray carries its own wavelength
  double singleWavelengthNm = 0;                    // the one wavelength the header states for all rays (0 = none)
  std::optional<double> statedLumens, statedWatts;  // every total the header states
  double rayFluxSum = 0;                            // Σ ray.flux, computed
  std::string format;                               // e.g. "IES TM-25-13", "LightTools ASCII 2.0"
  std::optional<Spectrum> spectrum;                 // when the file carries one (TM-25 spectral table)
  std::vector<std::pair<std::string, std::string>> header;  // header fields as read, in order
  std::vector<std::string> warnings;

  [[nodiscard]] const char* fluxUnit() const { return fluxIsRadiometric ? "W" : "lm"; }
  [[nodiscard]] std::string toString() const;
};

// Reads any of the formats above; the format is recognised from the content.
Result<RaySet> readRayFile(const std::string& path);

// Whether the content looks like one of the ray formats (magic, LightTools keys, Zemax format
// code, Speos size, or a text row of 7 or 8 numbers with a direction) without reading it
// all: lets `lampyris info` tell a ray file from a spectrum before choosing a reader, so a
// damaged ray file gets the ray reader's message.
bool looksLikeRayFile(const std::string& path);

// What the file holds (format, counts, flux, wavelengths, spectrum, extent, header fields,
// warnings) as an aligned text table, or as one JSON object when `json`.
Result<std::string> describeRayFile(const std::string& path, bool json);

}  // namespace lampyris
