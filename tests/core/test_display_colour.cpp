// XYZ → sRGB against the published figures of IEC 61966-2-1:1999 (D65 white, the primaries'
// XYZ of its RGB → XYZ matrix, the transfer function's break point), and the false-colour map
// against matplotlib's viridis table.
#include <gtest/gtest.h>

#include <cmath>

#include "lampyris/core/display_colour.h"

namespace lampyris {

// D65 at (x, y) = (0.3127, 0.3290): XYZ = (0.9505, 1, 1.0890) per unit luminance.
const XYZ kD65{0.95047, 1.0, 1.08883};

TEST(DisplayColour, D65WhiteIsWhiteAtItsExposure) {
  for (double white : {1.0, 250.0, 3.2e4}) {
    const LinearRgb l = linearSrgb(kD65 * white, white);
    EXPECT_NEAR(l.r, 1, 1e-3) << white;
    EXPECT_NEAR(l.g, 1, 1e-3) << white;
    EXPECT_NEAR(l.b, 1, 1e-3) << white;
    EXPECT_EQ(displaySrgb8(kD65 * white, white), (Rgb8{255, 255, 255}));
  }
  // Half the white's luminance is the sRGB grey 188 (0.5^(1/2.4) × 1.055 − 0.055 = 0.7354).
  EXPECT_EQ(displaySrgb8(kD65 * 50.0, 100), (Rgb8{188, 188, 188}));
}

// The columns of the standard's RGB → XYZ matrix are the XYZ of the primaries at full drive.
TEST(DisplayColour, PrimariesGiveTheirChannel) {
  struct Case {
    XYZ xyz;
    Rgb8 srgb;
  };
  for (const Case& c : {Case{{0.4124, 0.2126, 0.0193}, {255, 0, 0}}, Case{{0.3576, 0.7152, 0.1192}, {0, 255, 0}},
                        Case{{0.1805, 0.0722, 0.9505}, {0, 0, 255}}}) {
    const LinearRgb l = linearSrgb(c.xyz, 1);
    EXPECT_NEAR(std::max({std::abs(l.r - c.srgb[0] / 255.0), std::abs(l.g - c.srgb[1] / 255.0),
                          std::abs(l.b - c.srgb[2] / 255.0)}),
                0, 2e-3)
        << c.xyz.toString();
    EXPECT_EQ(displaySrgb8(c.xyz, 1), c.srgb) << c.xyz.toString();
  }
}

TEST(DisplayColour, TransferFunctionAtItsPublishedPoints) {
  EXPECT_NEAR(srgbEncode(0.0031308), 0.04045, 1e-5);  // where the linear and power segments meet
  EXPECT_NEAR(srgbEncode(0.001), 0.01292, 1e-9);      // the linear segment: 12.92 × L
  EXPECT_NEAR(srgbEncode(0.214), 0.5, 1e-3);          // mid-grey of the encoding
  EXPECT_DOUBLE_EQ(srgbEncode(1.7), 1.0);
  EXPECT_DOUBLE_EQ(srgbEncode(-0.2), 0.0);
}

// Over-exposed colours are scaled down whole, so a saturated red stays red instead of going
// orange: linear (0.8, 0.4, 0.2) × 3 shows as linear (1, 0.5, 0.25).
TEST(DisplayColour, OverExposureKeepsTheHue) {
  const XYZ primaryR{0.4124, 0.2126, 0.0193}, primaryG{0.3576, 0.7152, 0.1192}, primaryB{0.1805, 0.0722, 0.9505};
  const XYZ c = (primaryR * 0.8 + primaryG * 0.4 + primaryB * 0.2) * 3.0;
  const Rgb8 shown = displaySrgb8(c, 1);
  EXPECT_EQ(shown[0], 255);
  EXPECT_NEAR(shown[1], 188, 1);  // sRGB of 0.5
  EXPECT_NEAR(shown[2], 137, 1);  // sRGB of 0.25: 1.055 × 0.25^(1/2.4) − 0.055 = 0.5371
}

// matplotlib 3.6 `viridis` (256 entries), 8-bit: its ends and three entries between the
// samples the map interpolates.
TEST(FalseColour, FollowsViridis) {
  struct Case {
    double t;
    Rgb8 mpl;
  };
  for (const Case& c : {Case{0, {68, 1, 84}}, Case{0.1, {72, 36, 117}}, Case{0.33, {49, 103, 142}},
                        Case{0.5, {33, 145, 140}}, Case{0.9, {189, 223, 38}}, Case{1, {253, 231, 37}}}) {
    const Rgb8 got = falseColour(c.t);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[size_t(k)], c.mpl[size_t(k)], 2) << "t = " << c.t << " channel " << k;
  }
  EXPECT_EQ(falseColour(-3), falseColour(0));
  EXPECT_EQ(falseColour(7), falseColour(1));
  EXPECT_EQ(falseColour(NAN), falseColour(0));
}

// Brighter reads as brighter: the map's relative luminance (of its linear sRGB) rises with t.
TEST(FalseColour, LuminanceRisesMonotonically) {
  auto luminance = [](Rgb8 c) {
    auto lin = [](int v) {
      const double s = v / 255.0;
      return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
    };
    return 0.2126 * lin(c[0]) + 0.7152 * lin(c[1]) + 0.0722 * lin(c[2]);
  };
  double last = -1;
  for (int i = 0; i <= 64; ++i) {
    const double y = luminance(falseColour(i / 64.0));
    EXPECT_GT(y, last) << "t = " << i / 64.0;
    last = y;
  }
}

}  // namespace lampyris
