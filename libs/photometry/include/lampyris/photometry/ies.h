#pragma once
// IES LM-63 files: read every variant met in practice (1986 layout without a version line,
// LM-63-1991, -1995, -2002, -2019, and non-standard version lines such as "IESNA95" or
// "IESNA:LM-63-95"), write LM-63-2019.
//
// Reading. The header runs to the TILT= line; only TILT=NONE is supported (TILT=INCLUDE and a
// TILT file are refused with their own message). The data after it is a stream of numbers
// separated by blanks, tabs, commas or line ends (one value per line and 500-character lines
// both occur). Tolerated with a warning: Latin-1 header text (converted to UTF-8), a trailing
// DOS end-of-file byte 0x1A, a trailing "END" word, header lines longer than the version
// allows, text lines outside [KEYWORD]s, the "future use" factor differing from 1.
// Candela values are returned multiplied by the candela multiplier and the ballast factor
// (and, for LM-63-1986/1991 where it is defined, by the ballast-lamp photometric factor).
// Every structural problem is an Error "file:line: found X, expected Y".
//
// Angles: see photometric_table.h for how types A, B and C map to the local frame. In short,
// type A is the scene file's vertical_polar and type B its horizontal_polar, both exactly.
#include <string>

#include "lampyris/core/error.h"
#include "lampyris/photometry/intensity_grid.h"
#include "lampyris/photometry/photometric_table.h"

namespace lampyris {

Result<PhotometricTable> readIes(const std::string& path);
// The same from text in memory; `name` stands for the file in messages.
Result<PhotometricTable> parseIes(const std::string& text, const std::string& name);

struct IesWriteOptions {
  std::string test = "none";                                       // [TEST]
  std::string testLab = "none";                                    // [TESTLAB]
  std::string issueDate;                                           // [ISSUEDATE]; empty: today's date (UTC, YYYY-MM-DD)
  std::string manufacturer = "none";                               // [MANUFAC]
  std::vector<std::pair<std::string, std::string>> extraKeywords;  // e.g. {"_LAMPYRIS_NOTE", ...}
};

// LM-63-2019 text of a table: its own type, angles and candela (multiplier 1, ballast factor 1),
// lumens per lamp = statedLumens (−1: absolute photometry). Numbers are written in the
// shortest form that reads back to the same double, so reading the text gives the same table.
// Lines stay within the 256 characters LM-63-2019 allows.
std::string writeIes(const PhotometricTable& t, const IesWriteOptions& options);

// The run's intensity.ies (docs/scene-file.md, "Output files") from a far-field grid: absolute photometry
// (lumens −1), candela = the grid's Y at its grid points, angles = the grid's.
//   vertical_polar grid   → photometric type A (LM-63 type A is exactly vertical_polar).
//   horizontal_polar grid → photometric type B (exactly horizontal_polar); there is no type A
//                           table with the same samples, so it is not resampled.
// Keywords state the convention ([_LAMPYRIS_CONVENTION]) and that the file is a simulation.
// The grid need not cover the LM-63-2002 ranges (−90 or 0 to 90); readers that demand a full
// exploration will refuse a partial one. A grid whose H starts exactly at 0 reads back as
// left-right symmetric (LM-63's rule for types A and B).
std::string writeIesLm63_2019(const IntensityGrid& grid, const std::string& testLabel,
                              const std::string& issueDate = "");

// Grid → table with the mapping above (no file round trip).
PhotometricTable tableFromGrid(const IntensityGrid& grid);

}  // namespace lampyris
