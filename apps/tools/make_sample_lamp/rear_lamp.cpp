#include "rear_lamp.h"

namespace lampyris::samplelamp {

namespace {

// Geometry, mm.
constexpr std::array<double, 5> kLedX{-52, -26, 0, 26, 52};
constexpr std::array<double, 2> kLedZ{16, -16};
constexpr double kLensInnerY = -22;

SampleLamp build() {
  RearLamp lamp;
  const TopoDS_Shape outer = box(-75, -21.5, -40, 75, 35, 40);
  const TopoDS_Shape cavity = box(-72.5, -23, -36.5, 72.5, 32, 36.5);  // open toward -y
  lamp.parts.push_back({"Housing", openHousing(outer, {cavity}), kHousingGrey, std::string("HOUSING"), gp_Trsf(), {}});
  CupArray cups{"Reflector", "Reflector", {}, {-72, -36, 72, 36}};
  for (double z : kLedZ)
    for (double x : kLedX) cups.ledXZ.push_back({x, z});
  lamp.parts.push_back(cupReflector(cups));
  lamp.parts.push_back(
      {"LED_Board", box(-70, 0, -34, 70, 1.6, 34), kBoardGreen, std::string("ELECTRONICS"), gp_Trsf(), {}});
  // An 8 mm square pillow spreads the cups' beams about ±12° each way.
  lamp.parts.push_back(
      pillowLens({"Lens_Outer", "Lens", kLensRed, 72, 36, 8, 8, 9.0, 1.5, 3, gp_Vec(0, kLensInnerY, 0)}));
  int n = 0;
  for (double z : kLedZ)
    for (double x : kLedX) lamp.leds.push_back({"led" + std::to_string(++n), {x, 0.0, z}, {0.0, -1.0, 0.0}});
  return lamp;
}

}  // namespace

Result<RearLamp> buildRearLamp() { return buildChecked(build); }

}  // namespace lampyris::samplelamp
