// LM-63-2019 writing: a table written and read back is the same table; intensity.ies from a
// far-field grid reads back to the grid's values at the grid's own directions, found through the
// goniometer's (H, V) mapping — an independent check that type A is vertical_polar and type B
// horizontal_polar.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "lampyris/core/text.h"
#include "lampyris/photometry/eulumdat.h"
#include "lampyris/photometry/goniometer.h"
#include "lampyris/photometry/ies.h"

namespace lampyris {

namespace {

const std::string kFolder = std::string(LAMPYRIS_TEST_DATA_DIR) + "/real/photometry/";

IntensityGrid makeGrid(AngleConvention c) {
  IntensityGrid g;
  g.h = {-30, 30, 2.5};
  g.v = {-15, 20, 2.5};
  g.convention = c;
  g.resize();
  for (int iv = 0; iv < g.v.count(); ++iv)
    for (int ih = 0; ih < g.h.count(); ++ih)  // asymmetric in H and V so a swapped axis shows
      g.Y[g.index(ih, iv)] = 300 + 3 * g.h.at(ih) + 0.1 * g.h.at(ih) * g.v.at(iv) + 2 * g.v.at(iv) + 1.0 / 3.0;
  return g;
}

}  // namespace

TEST(IesWrite, RealFilesRoundTripToTheSameTable) {
  for (const auto& entry : std::filesystem::directory_iterator(kFolder)) {
    const auto ext = entry.path().extension();
    if (ext != ".ies" && ext != ".ldt") continue;
    auto t = ext == ".ies" ? readIes(entry.path().string()) : readEulumdat(entry.path().string());
    ASSERT_TRUE(t.ok()) << t.error().toString();
    const std::string text = writeIes(*t, {"t", "lab", "2024-01-01", "m", {}});
    auto back = parseIes(text, "written.ies");
    ASSERT_TRUE(back.ok()) << entry.path() << ": " << back.error().toString() << "\n" << text.substr(0, 400);
    EXPECT_EQ(back->format, "LM-63-2019");
    EXPECT_EQ(back->type, t->type);
    EXPECT_EQ(back->verticalDeg, t->verticalDeg) << entry.path();
    EXPECT_EQ(back->horizontalDeg, t->horizontalDeg) << entry.path();
    EXPECT_EQ(back->candela, t->candela) << entry.path();
    EXPECT_EQ(back->statedLumens, t->statedLumens) << entry.path();
    EXPECT_TRUE(back->warnings.empty()) << entry.path() << ": " << back->warnings.front();
    for (const auto& line : splitLines(text)) EXPECT_LE(line.size(), 256u) << entry.path();
  }
}

TEST(IesWrite, IntensityIesReadsBackAsTheGrid) {
  for (auto convention : {AngleConvention::VerticalPolar, AngleConvention::HorizontalPolar}) {
    SCOPED_TRACE(toString(convention));
    const IntensityGrid g = makeGrid(convention);
    const std::string text = writeIesLm63_2019(g, "sample scene", "2024-05-01");
    EXPECT_EQ(text.rfind("IES:LM-63-2019\n", 0), 0u);
    EXPECT_NE(text.find("[_LAMPYRIS_CONVENTION] " + toString(convention)), std::string::npos);
    auto t = parseIes(text, "intensity.ies");
    ASSERT_TRUE(t.ok()) << t.error().toString();
    EXPECT_EQ(t->type, convention == AngleConvention::VerticalPolar ? PhotometricType::A : PhotometricType::B);
    EXPECT_LT(t->statedLumens, 0) << "absolute photometry";
    ASSERT_EQ(t->verticalDeg.size(), size_t(g.v.count()));
    ASSERT_EQ(t->horizontalDeg.size(), size_t(g.h.count()));
    // Same table, value for value.
    for (int ih = 0; ih < g.h.count(); ++ih)
      for (int iv = 0; iv < g.v.count(); ++iv)
        EXPECT_EQ(t->candela[t->index(size_t(ih), size_t(iv))], g.Y[g.index(ih, iv)]);
    // The direction of each grid point by the goniometer, in a frame with axis z, up y,
    // right x (the table's local frame), gives back that point's value.
    const auto frame = GoniometricFrame::make({0, 0, 1}, {0, 1, 0}, {1, 0, 0}, convention).value();
    for (int ih = 0; ih < g.h.count(); ih += 3)
      for (int iv = 0; iv < g.v.count(); iv += 2) {
        const Vec3d d = frame.toDirection({g.h.at(ih), g.v.at(iv)});
        EXPECT_NEAR(t->intensity(d), g.Y[g.index(ih, iv)], 1e-9 * g.Y[g.index(ih, iv)])
            << g.h.at(ih) << "," << g.v.at(iv);
      }
  }
}

// EULUMDAT: hand-made tables of every symmetry code, written and read back.
TEST(EulumdatWrite, EverySymmetryCodeRoundTrips) {
  auto table = [](std::vector<double> h, double statedLumens) {
    PhotometricTable t;
    t.type = PhotometricType::C;
    t.horizontalDeg = std::move(h);
    for (int g = 0; g <= 180; g += 10) t.verticalDeg.push_back(g);
    for (double c : t.horizontalDeg)
      for (double g : t.verticalDeg) t.candela.push_back(500 + 2 * c + 1.5 * g + 0.123456789 * c * g / 7);
    t.statedLumens = statedLumens;
    t.lightOutputRatio = 0.8;
    return t;
  };
  auto steps = [](double a, double b, double s) {
    std::vector<double> r;
    for (double x = a; x <= b + 1e-9; x += s) r.push_back(x);
    return r;
  };
  const struct {
    const char* label;
    std::vector<double> h;
    int isym;
  } cases[] = {{"Isym 0", steps(0, 345, 15), 0},
               {"Isym 1", {0}, 1},
               {"Isym 2", steps(0, 180, 15), 2},
               {"Isym 3", steps(90, 270, 15), 3},
               {"Isym 4", steps(0, 90, 15), 4}};
  for (const auto& c : cases) {
    for (double lumens : {1000.0, 1234.5}) {
      SCOPED_TRACE(std::string(c.label) + " at " + std::to_string(lumens) + " lm");
      const PhotometricTable t = table(c.h, lumens);
      auto text = writeEulumdat(t);
      ASSERT_TRUE(text.ok()) << text.error().toString();
      EXPECT_EQ(splitLines(*text)[2], std::to_string(c.isym));
      auto back = parseEulumdat(*text, "written.ldt");
      ASSERT_TRUE(back.ok()) << back.error().toString();
      EXPECT_EQ(back->horizontalDeg, t.horizontalDeg);
      EXPECT_EQ(back->verticalDeg, t.verticalDeg);
      ASSERT_EQ(back->candela.size(), t.candela.size());
      // cd → cd/klm → cd: exact at 1000 lm (scale 1), within two roundings otherwise.
      for (size_t i = 0; i < t.candela.size(); ++i)
        EXPECT_NEAR(back->candela[i], t.candela[i], lumens == 1000 ? 0 : 4e-16 * t.candela[i]) << i;
      EXPECT_DOUBLE_EQ(back->lightOutputRatio, 0.8);
      EXPECT_NEAR(back->integratedLumens(), t.integratedLumens(), 1e-12 * t.integratedLumens());
    }
  }
  PhotometricTable typeA = table(steps(0, 90, 15), 1000);
  typeA.type = PhotometricType::A;
  typeA.verticalDeg = steps(-90, 90, 10);
  EXPECT_NE(writeEulumdat(typeA).error().message.find("expected type C"), std::string::npos);
}

// The real EULUMDAT files written as EULUMDAT come back the same.
TEST(EulumdatWrite, RealFilesRoundTrip) {
  for (const char* name : {"sample_01.ldt", "sample_03.ldt", "sample_05.ldt", "sample_11.ldt"}) {
    auto t = readEulumdat(kFolder + name);
    ASSERT_TRUE(t.ok()) << t.error().toString();
    auto text = writeEulumdat(*t);
    ASSERT_TRUE(text.ok()) << name << ": " << text.error().toString();
    auto back = parseEulumdat(*text, name);
    ASSERT_TRUE(back.ok()) << name << ": " << back.error().toString();
    EXPECT_EQ(back->horizontalDeg, t->horizontalDeg) << name;
    for (size_t i = 0; i < t->candela.size(); ++i)
      EXPECT_NEAR(back->candela[i], t->candela[i], 4e-16 * t->candela[i]) << name;
    EXPECT_EQ(back->statedLumens, t->statedLumens);
  }
}

}  // namespace lampyris
