// Image files: the EXR holds Y, X, Z in cd/m² and the pixel size; the PNGs, read back by an
// independent decoder, show the image enlarged with its scale bar; statistics, the exposure
// and the cd/m² scale follow their definitions on known images.
#include <gtest/gtest.h>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>

#include <fstream>

#include "lampyris/trace/output/image_output.h"
#include "lampyris/trace/output/image_preview.h"
#include "png_read.h"
#include "trace_harness.h"

namespace lampyris {

namespace {
// A width × height image of luminance yOf(i) at pixel i (row-major), of chromaticity
// X / Y = xPerY, Z / Y = zPerY, 1 % noise per pixel.
template <class YOf>
ImageResult makeImage(const char* name, int width, int height, YOf yOf, double xPerY, double zPerY) {
  ImageResult r;
  r.name = name;
  r.width = width;
  r.height = height;
  for (int i = 0; i < width * height; ++i) {
    const double y = yOf(i);
    r.X.push_back(xPerY * y);
    r.Y.push_back(y);
    r.Z.push_back(zPerY * y);
    r.relNoise.push_back(0.01);
  }
  r.stats = imageStatistics(r.Y);
  return r;
}

ImageResult rampImage() {
  ImageResult r = makeImage(
      "ramp", 8, 4, [](int i) { return i < 16 ? 0.0 : 100.0 + i; }, 0.9, 0.3);  // top half dark
  r.pixelMm = 0.25;
  return r;
}

// 1000 pixels of Y = 1 … 1000 cd/m², D65-white; 40 × 25.
ImageResult countingImage() {
  return makeImage(
      "count", 40, 25, [](int i) { return i + 1.0; }, 0.95047, 1.08883);
}
}  // namespace

TEST(ImageOutput, ExrRoundTripAndPngSignature) {
  const auto dir = testing::testDir("image_output");
  const ImageResult r = rampImage();
  ASSERT_TRUE(writeImageFiles(r, dir.string()).ok());
  Imf::InputFile in((dir / "image_ramp.exr").c_str());
  const auto dw = in.header().dataWindow();
  ASSERT_EQ(dw.max.x - dw.min.x + 1, 8);
  ASSERT_EQ(dw.max.y - dw.min.y + 1, 4);
  for (const char* c : {"X", "Y", "Z"}) EXPECT_NE(in.header().channels().findChannel(c), nullptr) << c;
  const auto* pixelMm = in.header().findTypedAttribute<Imf::FloatAttribute>("pixelMm");
  ASSERT_NE(pixelMm, nullptr);
  EXPECT_FLOAT_EQ(pixelMm->value(), 0.25f);
  std::vector<float> Y(32);
  Imf::FrameBuffer fb;
  fb.insert("Y", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(Y.data()), sizeof(float), sizeof(float) * 8));
  in.setFrameBuffer(fb);
  in.readPixels(dw.min.y, dw.max.y);
  for (int i = 0; i < 32; ++i) EXPECT_FLOAT_EQ(Y[size_t(i)], float(r.Y[size_t(i)]));
  // Each PNG decodes to exactly the raster it was made from.
  const ImagePreview p = previewOf(r);
  for (const auto& [file, raster] : {std::pair{"image_ramp.png", trueColourView(r, p)},
                                     std::pair{"image_ramp_luminance.png", luminanceView(r, p)}}) {
    const testing::PngImage png = testing::readPng(dir / file);
    ASSERT_TRUE(png.ok) << file;
    ASSERT_EQ(png.width, raster.width());
    ASSERT_EQ(png.height, raster.height());
    int differ = 0;
    for (int y = 0; y < png.height; ++y)
      for (int x = 0; x < png.width; ++x) {
        const Rgb8 c = raster.at(x, y);
        differ += png.at(x, y) != std::array<int, 3>{c[0], c[1], c[2]};
      }
    EXPECT_EQ(differ, 0) << file;
  }
  for (const char* f : {"image_ramp.exr.tmp", "image_ramp.png.tmp", "image_ramp_luminance.png.tmp"})
    EXPECT_FALSE(std::filesystem::exists(dir / f)) << f;
}

TEST(ImageOutput, StatisticsOverLitPixels) {
  const ImageResult r = rampImage();
  // Lit: Y ≥ 5% of the 99.5th percentile (here the maximum, 131): the bottom half.
  EXPECT_EQ(r.stats.litPixels, 16);
  EXPECT_DOUBLE_EQ(r.stats.maxCdM2, 131);
  EXPECT_DOUBLE_EQ(r.stats.meanCdM2, 123.5);
  EXPECT_DOUBLE_EQ(r.stats.uniformityMinMax, 116.0 / 131);
  EXPECT_DOUBLE_EQ(r.stats.uniformityMinMean, 116.0 / 123.5);
}

// Lit: Y ≥ 5 % of the 99.5th percentile (996) = 49.8, so the 951 pixels 50 … 1000; their 99th
// percentile (entry 941 counted from 0) is 991 cd/m². For D65 light the largest linear sRGB
// component equals Y / white, so white is 991 cd/m² too. Ticks: 991 / 5 = 198 → 200; both
// bars end at the next tick, 1000.
TEST(ImagePreview, ExposureAndScaleFromTheLitPixels) {
  const ImagePreview p = previewOf(countingImage());
  EXPECT_NEAR(p.whiteCdM2, 991, 0.2);  // the standard's 4-digit matrix maps D65 to 1 within 1e-4
  for (const BarScale& bar : {p.trueColourBar, p.luminanceBar}) {
    EXPECT_DOUBLE_EQ(bar.tickCdM2, 200);
    EXPECT_DOUBLE_EQ(bar.topCdM2, 1000);
  }
  EXPECT_DOUBLE_EQ(scalePosition(p, 500), 0.5);
  EXPECT_DOUBLE_EQ(scalePosition(p, 2500), 1.0);  // above the scale: the top colour
  EXPECT_DOUBLE_EQ(scalePosition(p, -1), 0.0);
  ImageResult dark = countingImage();
  for (auto* c : {&dark.X, &dark.Y, &dark.Z}) std::fill(c->begin(), c->end(), 0.0);
  EXPECT_DOUBLE_EQ(previewOf(dark).whiteCdM2, 1);  // nothing lit: a stated 1 cd/m², not a division by 0
}

// Saturated light: pixels of the sRGB red primary have r = Y / 0.2126, so white is
// 991 / 0.2126 = 4661 cd/m² and the pixel at 991 cd/m² shows as full red, not clipped white.
TEST(ImagePreview, SaturatedRedIsExposedToItsOwnRange) {
  ImageResult r = countingImage();
  for (size_t i = 0; i < r.Y.size(); ++i) {
    r.X[i] = r.Y[i] * 0.4124 / 0.2126;
    r.Z[i] = r.Y[i] * 0.0193 / 0.2126;
  }
  const ImagePreview p = previewOf(r);
  EXPECT_NEAR(p.whiteCdM2, 991 / 0.2126, 2);
  EXPECT_DOUBLE_EQ(p.luminanceBar.topCdM2, 1000);  // the luminance scale does not depend on colour
  const Raster v = trueColourView(r, p);
  EXPECT_EQ(v.at(990 % 40 * 15 + 7, 990 / 40 * 15 + 7), (Rgb8{255, 0, 0}));  // Y = 991
  const double half = 1.055 * std::pow(495 / 0.2126 / p.whiteCdM2, 1 / 2.4) - 0.055;
  EXPECT_EQ(v.at(494 % 40 * 15 + 7, 494 / 40 * 15 + 7),
            (Rgb8{static_cast<unsigned char>(std::lround(255 * half)), 0, 0}))
      << "Y = 495: r = 495 / 991 of full red";
}

// Integer enlargement: the shorter side reaches 360 px unless the longer would pass 4096 px.
TEST(ImagePreview, EnlargementMakesSmallImagesReadable) {
  struct Case {
    int w, h, scale;
  };
  for (const Case& c : {Case{320, 180, 2}, Case{48, 48, 8}, Case{40, 25, 15}, Case{360, 400, 1}, Case{4000, 3000, 1},
                        Case{10, 2000, 2}, Case{8000, 8, 1}}) {
    ImageResult r;
    r.width = c.w;
    r.height = c.h;
    EXPECT_EQ(previewOf(r).pixelScale, c.scale) << c.w << " x " << c.h;
  }
}

// The false-colour view: every image pixel is a pixelScale square of viridis at Y / scale top;
// the bar under it runs from the bottom to the top colour, with white ticks at 0, 200 … 1000.
TEST(ImagePreview, LuminanceViewShowsPixelsAndItsScale) {
  const ImageResult r = countingImage();
  const ImagePreview p = previewOf(r);
  const ViewLayout l = viewLayout(r, p);
  const Raster v = luminanceView(r, p);
  ASSERT_EQ(p.pixelScale, 15);
  EXPECT_EQ(l.imageWidthPx, 600);
  EXPECT_EQ(l.imageHeightPx, 375);
  for (int i : {0, 1, 499, 777, 999}) {  // Y = i + 1
    const int x = i % 40, y = i / 40;
    for (int dy : {0, 14})
      for (int dx : {0, 14}) EXPECT_EQ(v.at(x * 15 + dx, y * 15 + dy), falseColour((i + 1) / 1000.0)) << i;
  }
  EXPECT_EQ(v.at(l.barX, l.barY + 1), falseColour(0));
  EXPECT_EQ(v.at(l.barX + l.barWidthPx - 1, l.barY + 1), falseColour(1));
  EXPECT_EQ(v.at(l.barX + (l.barWidthPx - 1) / 2, l.barY + 1), falseColour(0.5));
  const Rgb8 white{255, 255, 255}, black{0, 0, 0};
  for (int k = 0; k <= 5; ++k) {
    const int x = l.barX + int(std::lround(k * 0.2 * (l.barWidthPx - 1)));
    EXPECT_EQ(v.at(x, l.barY + l.barHeightPx + 1), white) << "tick " << k * 200;
    EXPECT_EQ(v.at(x + 3, l.barY + l.barHeightPx + 1), black) << "beside tick " << k * 200;
  }
}

// The true-colour view: D65 pixels show as the sRGB grey of Y / white (clipped at the white);
// its bar spans 0 … 1000 cd/m², white from the white level up.
TEST(ImagePreview, TrueColourViewIsExposedAtTheStatedWhite) {
  const ImageResult r = countingImage();
  const ImagePreview p = previewOf(r);
  const Raster v = trueColourView(r, p);
  auto grey = [](double linear) {
    const auto b = static_cast<unsigned char>(std::lround(srgbEncode(linear) * 255));
    return Rgb8{b, b, b};
  };
  for (int i : {0, 99, 494, 990, 999}) {
    const int x = i % 40, y = i / 40;
    EXPECT_EQ(v.at(x * 15 + 7, y * 15 + 7), grey(std::min(1.0, (i + 1) / p.whiteCdM2))) << "Y = " << i + 1;
  }
  const ViewLayout l = viewLayout(r, p);
  EXPECT_EQ(v.at(l.barX, l.barY + 1), (Rgb8{0, 0, 0}));
  EXPECT_EQ(v.at(l.barX + l.barWidthPx - 1, l.barY + 1), (Rgb8{255, 255, 255}));
  EXPECT_EQ(v.at(l.barX + int(std::lround(0.5 * (l.barWidthPx - 1))), l.barY + 1), grey(500 / p.whiteCdM2));
}

}  // namespace lampyris
