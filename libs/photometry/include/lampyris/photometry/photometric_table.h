#pragma once
// One luminaire's candela table as read from an IES LM-63 or EULUMDAT file, multipliers applied.
//
// Angle systems (LM-63 codes; CIE 121 names in brackets). Directions are given in the
// luminaire's local frame (x, y, z), right-handed, x = y × z:
//
//   type C (C-γ)  z = the polar axis, the nadir (γ = 0); x = the C = 0° half-plane, y = the
//                 C = 90° half-plane.  γ = acos z,  C = atan2(y, x) in [0°, 360°).
//                 Note: in this right-handed frame C grows from x toward y, which is clockwise
//                 seen from above (looking along +z, toward the nadir). Photometric software
//                 commonly counts C counter-clockwise seen from above; a table placed with this
//                 frame is then mirrored about its C0–C180 plane (no effect on symmetric files).
//   type A (A-α)  polar axis vertical: z = the photometric axis (H = 0, V = 0), y = up (toward
//                 V > 0), x = toward H > 0.  V = asin y,  H = atan2(x, z).  This is the scene file's
//                 vertical_polar exactly (V elevation, H azimuth about up): IES type A is the
//                 headlamp regulations' sphere.
//   type B (B-β)  polar axis horizontal (the x axis): same frame as type A, but
//                 H = asin x,  V = atan2(y, z).  This is the scene file's horizontal_polar exactly
//                 (V is the tilt of the plane through the x axis, H the angle within it).
//
// The CIE and IFC define A as B turned 90° about the photometric axis, which is what the two
// formulas above say: in both systems the "horizontal" angle runs left–right.
//
// Symmetry (as in LM-63-2002 §"horizontal angles"; an EULUMDAT table is stored the same way):
//   type C: one horizontal angle → rotationally symmetric; 0…90 → symmetric in each quadrant;
//           0…180 → symmetric about the C0–C180 plane; 90…270 → symmetric about C90–C270;
//           a first angle of 0 and a last one above 180 → no symmetry (the gap from the last
//           angle to 360° is interpolated toward the 0° plane).
//   types A, B: a first horizontal angle of 0 → symmetric left–right (I(−H) = I(H)).
// Outside the table's angular range (after symmetry) the intensity is 0.
#include <string>
#include <utility>
#include <vector>

#include "lampyris/core/vec.h"

namespace lampyris {

enum class PhotometricType { A = 3, B = 2, C = 1 };  // LM-63 codes
std::string toString(PhotometricType t);             // "A", "B", "C"

// How a table's horizontal angles expand over the whole circle.
enum class HorizontalSymmetry {
  None,          // type C 0…>180, or type A/B −90…90
  Rotational,    // type C, one horizontal angle
  Quadrant,      // type C 0…90
  PlaneC0C180,   // type C 0…180
  PlaneC90C270,  // type C 90…270
  LeftRight,     // type A/B starting at 0
};
std::string toString(HorizontalSymmetry s);

struct PhotometricTable {
  PhotometricType type = PhotometricType::C;
  std::vector<double> verticalDeg;    // as in the file, strictly increasing
  std::vector<double> horizontalDeg;  // as in the file, strictly increasing
  // [ih * verticalDeg.size() + iv], cd, candela multiplier and ballast factor applied.
  std::vector<double> candela;
  // Lamp lumens stated by the file: lamps × lumens per lamp (IES), Σ lamp flux (EULUMDAT);
  // −1 when the file declares absolute photometry (IES lumens per lamp = −1).
  double statedLumens = -1;
  // Fraction of the lamp flux leaving the luminaire when the file states it (EULUMDAT LORL);
  // negative when unknown (IES files do not carry it).
  double lightOutputRatio = -1;
  // The coarsest decimal step among the file's nonzero candela values, in cd with the
  // multipliers applied: each value is known to ± candelaQuantum / 2. 0 when not from a file.
  double candelaQuantum = 0;
  std::string format;                                         // "LM-63-2002", "LM-63-1986", "EULUMDAT", ...
  std::vector<std::pair<std::string, std::string>> keywords;  // header fields, in file order
  std::vector<std::string> warnings;                          // anything odd, for `info`

  [[nodiscard]] size_t index(size_t ih, size_t iv) const { return ih * verticalDeg.size() + iv; }
  [[nodiscard]] HorizontalSymmetry symmetry() const;

  // Intensity (cd) toward the unit direction dirLocal in the frame above: symmetry applied,
  // bilinear interpolation in the file's (horizontal, vertical) angles, 0 outside the range.
  [[nodiscard]] double intensity(const Vec3d& dirLocal) const;
  // Intensity at file angles (degrees) after symmetry; the same interpolation.
  [[nodiscard]] double intensityAt(double horizontalDeg, double verticalDeg) const;
  // ∫ I dΩ over the sphere (lm), exact for the bilinear interpolant above: each cell's integral
  // is done in closed form (linear in one angle, linear × sin or cos in the other), then
  // multiplied by the symmetry's number of copies.
  [[nodiscard]] double integratedLumens() const;
  // Lumens the table should integrate to when the file says: stated lumens × light output
  // ratio (1 when unknown); negative for absolute photometry.
  [[nodiscard]] double expectedLumens() const;
  [[nodiscard]] std::string toString() const;
};

// Checks the structure every reader and writer relies on (sizes, increasing angles, ranges that
// the symmetry rules above understand, finite non-negative candela). Message: what was found.
[[nodiscard]] std::string checkTableShape(const PhotometricTable& t);  // "" when fine

}  // namespace lampyris
