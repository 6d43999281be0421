#pragma once
// The building blocks the sample lamps share (rear_lamp.h, rear_combination.h), in millimetres,
// in the lamp frame: light leaves along −y, up is +z, right +x; the LED board's front face is the
// plane y = 0 and every LED sits on it, emitting toward −y.
//   cupReflector  metallised paraboloid cups (focal 3 mm, focus on each LED, from just in front of
//                 the board to a 12 mm aperture radius at y = −9) and a flat web joining them at
//                 their apertures; one open shell.
//   pillowLens    a PMMA plate whose inner face (toward the LEDs) carries a grid of spherical
//                 pillow optics; a closed solid, placed by its assembly placement.
//   openHousing   a solid with cavities cut out of it (the housing, open toward −y).
#include <array>
#include <functional>
#include <string>
#include <vector>

#include <TopoDS_Shape.hxx>
#include <gp_Vec.hxx>

#include "lampyris/cad/step_writer.h"

namespace lampyris::samplelamp {

struct Led {
  std::string name;
  std::array<double, 3> position;  // mm, lamp frame
  std::array<double, 3> axis;      // unit
};

// A lamp as the tool writes it: the STEP parts and the LEDs for leds.json.
struct SampleLamp {
  std::vector<cad::StepPartSpec> parts;
  std::vector<Led> leds;
};

inline const cad::Rgb8 kHousingGrey{60, 60, 60};
inline const cad::Rgb8 kAluminium{200, 200, 200};  // #C8C8C8: scenes assign it the mirror
inline const cad::Rgb8 kBoardGreen{30, 110, 50};
inline const cad::Rgb8 kLensRed{200, 16, 46};
inline const cad::Rgb8 kLensClear{230, 235, 240};

// The cups' shape, shared by every sample lamp.
constexpr double kCupFocal = 3.0;      // paraboloid focal length
constexpr double kCupInnerY = -0.2;    // cups start just in front of the board
constexpr double kCupAperture = 12.0;  // cup aperture radius
constexpr double kCupWebY = kCupFocal - kCupAperture * kCupAperture / (4 * kCupFocal);  // = -9

TopoDS_Shape box(double x0, double y0, double z0, double x1, double y1, double z1);

// `outer` with each of `cavities` cut out, in order.
TopoDS_Shape openHousing(const TopoDS_Shape& outer, const std::vector<TopoDS_Shape>& cavities);

struct CupArray {
  std::string partName;                      // the STEP part ("Reflector", "Reflector_Red", ...)
  std::string facePrefix;                    // faces <prefix>_Web and <prefix>_Cup_<n>
  std::vector<std::array<double, 2>> ledXZ;  // the cups' foci (the LEDs) on y = 0: x, z; build order
  std::array<double, 4> web;                 // the web's outline at y = kCupWebY: x0, z0, x1, z1
};

cad::StepPartSpec cupReflector(const CupArray& cups);

struct PillowLens {
  std::string partName;    // the STEP part ("Lens_Outer", "Lens_Red", ...)
  std::string facePrefix;  // faces <prefix>_Pillow, _Exit, _Side (and _Inner_Flat, if any)
  cad::Rgb8 color;
  double halfX, halfZ;    // half size of the plate; whole numbers of cells
  double pitchX, pitchZ;  // the pillow cells (the horizontal and vertical spread grow with them)
  double radius;          // the pillows' sphere radius
  double height;          // the pillows' tops above the inner face
  double thickness;       // the plate, inner face to exit face
  gp_Vec innerCenter;     // the centre of the inner face in the lamp frame
};

cad::StepPartSpec pillowLens(const PillowLens& lens);

// Runs `build` (OpenCASCADE reports failures by exceptions) and checks every part's shape.
Result<SampleLamp> buildChecked(const std::function<SampleLamp()>& build);

}  // namespace lampyris::samplelamp
