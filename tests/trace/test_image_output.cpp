// Image files: the EXR holds Y, X, Z in cd/m² and the pixel size; the PNG is a valid file;
// statistics follow their definitions on a known image.
#include <gtest/gtest.h>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>

#include <fstream>

#include "lampyris/trace/image_output.h"
#include "trace_harness.h"

namespace lampyris {

namespace {
ImageResult rampImage() {
  ImageResult r;
  r.name = "ramp";
  r.width = 8;
  r.height = 4;
  r.pixelMm = 0.25;
  for (int i = 0; i < 32; ++i) {
    const double y = i < 16 ? 0.0 : 100.0 + i;  // the top half dark
    r.Y.push_back(y);
    r.X.push_back(0.9 * y);
    r.Z.push_back(0.3 * y);
    r.relNoise.push_back(0.01);
  }
  r.stats = imageStatistics(r.Y);
  return r;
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
  std::ifstream png(dir / "image_ramp.png", std::ios::binary);
  std::string head(8, '\0');
  png.read(head.data(), 8);
  EXPECT_EQ(head, std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_FALSE(std::filesystem::exists(dir / "image_ramp.exr.tmp"));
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

}  // namespace lampyris
