#include "rear_combination.h"

namespace lampyris::samplelamp {

namespace {

// Geometry, mm. Rows of LEDs (top to bottom) and each section's LED columns and lens.
constexpr std::array<double, 3> kRowZ{26, 0, -26};
constexpr double kLensInnerY = -22, kLensHalfZ = 44, kLensThickness = 3, kPillowHeight = 3;

struct Section {
  const char* led;        // LED name stem: red1, red2, ...
  const char* reflector;  // the cups' part
  const char* lens;       // the lens's part
  cad::Rgb8 lensColor;
  std::vector<double> ledX;
  double lensX0, lensX1;                // the lens's extent in x
  double pitchX, pitchZ, pillowRadius;  // its pillows
};

std::vector<Section> sections() {
  return {
      // Tail and stop: wide horizontally (Figure A3-I down to 10 % at 20° H), ±13° V.
      {"red", "Reflector_Red", "Lens_Red", kLensRed, {30, 56, 82, 108}, 15, 123, 12, 8, 9},
      // Turn: the same optics behind a clear lens; the LEDs give the amber.
      {"amber", "Reflector_Turn", "Lens_Clear_Turn", kLensClear, {-30, -4}, -47, 13, 12, 8, 9},
      // Reversing: Figure A3-V wants 15 cd at 45° for 80 cd on the axis: wider still in H.
      {"white", "Reflector_Reversing", "Lens_Clear_Reversing", kLensClear, {-97, -71}, -119, -49, 10, 4, 6},
  };
}

TopoDS_Shape housingShape() {
  const TopoDS_Shape outer = box(-122, -21.5, -47, 126, 35, 47);
  // A front cavity per section (0.5 mm round its lens, walls between them down to y = -1),
  // then one cavity behind for the board, open toward -y.
  std::vector<TopoDS_Shape> cavities;
  for (const Section& s : sections())
    cavities.push_back(box(s.lensX0 - 0.5, -23, -kLensHalfZ - 0.5, s.lensX1 + 0.5, -0.5, kLensHalfZ + 0.5));
  cavities.push_back(box(-119.5, -1, -kLensHalfZ - 0.5, 123.5, 32, kLensHalfZ + 0.5));
  return openHousing(outer, cavities);
}

SampleLamp build() {
  SampleLamp lamp;
  lamp.parts.push_back({"Housing", housingShape(), kHousingGrey, std::string("HOUSING"), gp_Trsf(), {}});
  for (const Section& s : sections()) {
    CupArray cups{s.reflector, s.reflector, {}, {s.lensX0, -kLensHalfZ, s.lensX1, kLensHalfZ}};
    int n = 0;
    for (double z : kRowZ) {
      for (double x : s.ledX) {
        cups.ledXZ.push_back({x, z});
        lamp.leds.push_back({s.led + std::to_string(++n), {x, 0.0, z}, {0.0, -1.0, 0.0}});
      }
    }
    lamp.parts.push_back(cupReflector(cups));
  }
  lamp.parts.push_back(
      {"LED_Board", box(-119, 0, -44, 123, 1.6, 44), kBoardGreen, std::string("ELECTRONICS"), gp_Trsf(), {}});
  for (const Section& s : sections()) {
    const double half = (s.lensX1 - s.lensX0) / 2;
    const gp_Vec inner((s.lensX0 + s.lensX1) / 2, kLensInnerY, 0);
    lamp.parts.push_back(pillowLens({s.lens, s.lens, s.lensColor, half, kLensHalfZ, s.pitchX, s.pitchZ, s.pillowRadius,
                                     kPillowHeight, kLensThickness, inner}));
  }
  return lamp;
}

}  // namespace

Result<SampleLamp> buildRearCombination() { return buildChecked(build); }

}  // namespace lampyris::samplelamp
