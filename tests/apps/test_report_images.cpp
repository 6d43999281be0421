// `lampyris evaluate` with an image writes report.html that
// embeds the image's two views (true colour, false-colour luminance), each with its scale bar
// and a caption stating the exposure and the scale in cd/m² as run.json records them, beside
// the image's uniformity and noise; and headless Chromium, rendering the page, shows both views
// pixel for pixel; `check --results` shows the same. `--snapshots` writes the image's convergence on the final image's
// scale.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "chromium.h"
#include "cli.h"
#include "png_read.h"
#include "trace_harness.h"

namespace lampyris {

namespace fs = std::filesystem;

namespace {

// A red LED under a diffuser, seen face-on: 48 × 48 pixels of 1 mm, a few passes.
const char* kScene =
    "version: 1\n"
    "geometry:\n"
    "  - shape: {type: rectangle, center: [0, 0, 6], normal: [0, 0, 1], up: [0, 1, 0], size: [40, 40]}\n"
    "    material: diffuser\n"
    "materials:\n  diffuser: {type: lambert, reflectance: 0.2, transmittance: 0.7}\n"
    "sources:\n  - {name: led, position: [0, 0, 0], axis: [0, 0, 1], up: [0, 1, 0], emitter_mm: [1, 1], flux_lm: 20,\n"
    "     distribution: lambertian, spectrum: {peak_nm: 625, fwhm_nm: 18}}\n"
    "detectors:\n"
    "  intensity: {axis: [0, 0, 1], up: [0, 1, 0], right: [1, 0, 0], h_deg: [-45, 45, 5], v_deg: [-15, 15, 5]}\n"
    "  images:\n    - {name: front, view: {h_deg: 0, v_deg: 0}, center: [0, 0, 6], pixels: [48, 48], pixel_mm: 1}\n"
    "regulation: {standard: UN-R148, function: stop, category: S1, color: red}\n"
    "trace: {photons_per_pass: 20000, min_passes: 2, max_passes: 3, max_seconds: 60}\n";

// RFC 4648 base64, as a data URI carries a file.
std::string base64(const std::string& bytes) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const size_t n = std::min<size_t>(3, bytes.size() - i);
    uint32_t v = 0;
    for (size_t k2 = 0; k2 < 3; ++k2) v = v << 8 | (k2 < n ? (unsigned char)bytes[i + k2] : 0u);
    for (size_t c = 0; c < 4; ++c) out += c <= n ? k[(v >> (18 - 6 * c)) & 63] : '=';
  }
  return out;
}

// The number written after the first `label` in `html`; NaN when the label is missing.
double numberAfter(const std::string& html, const std::string& label) {
  const size_t at = html.find(label);
  return at == std::string::npos ? double(NAN) : std::strtod(html.c_str() + at + label.size(), nullptr);
}

// Where `part` appears pixel for pixel (every channel within 2) in `page`; (-1, -1) if nowhere.
std::pair<int, int> findIn(const testing::PngImage& page, const testing::PngImage& part) {
  auto same = [&](int px, int py, int x, int y) {
    const auto a = page.at(px, py), b = part.at(x, y);
    return std::abs(a[0] - b[0]) <= 2 && std::abs(a[1] - b[1]) <= 2 && std::abs(a[2] - b[2]) <= 2;
  };
  for (int y0 = 0; y0 + part.height <= page.height; ++y0)
    for (int x0 = 0; x0 + part.width <= page.width; ++x0) {
      bool match = true;
      for (int y = 0; y < part.height && match; ++y)
        for (int x = 0; x < part.width && match; ++x) match = same(x0 + x, y0 + y, x, y);
      if (match) return {x0, y0};
    }
  return {-1, -1};
}

}  // namespace

TEST(ReportImages, EvaluateEmbedsBothViewsWithTheirScaleAndFigures) {
  const auto dir = testing::testDir("report_images");
  const auto out = dir / "out";
  const std::string scene = testing::writeText(dir / "scene.yaml", kScene);
  const auto r = testing::runLampyris("evaluate " + scene + " --out " + out.string(), dir);
  ASSERT_TRUE(r.exitCode == 0 || r.exitCode == 1) << r.exitCode << ": " << r.err;
  const std::string html = testing::slurp(out / "report.html");
  const YAML::Node image = YAML::LoadFile((out / "run.json").string())["images"][0];
  const YAML::Node preview = image["preview"];
  ASSERT_TRUE(preview.IsMap()) << "run.json records the preview's exposure and scale";
  const double white = preview["white_cd_m2"].as<double>(), top = preview["luminance_bar_max_cd_m2"].as<double>();
  EXPECT_GT(top, 0);
  // A red LED: display white is brighter than the red pixels' luminance (r reaches 1 at about a
  // sixth of it), so the exposure is several times the luminance scale.
  EXPECT_GT(white, 2 * top);
  EXPECT_GE(preview["true_colour_bar_max_cd_m2"].as<double>(), white);
  // Both PNGs, byte for byte, as data URIs: the page needs no file beside it.
  for (const char* png : {"image_front.png", "image_front_luminance.png"}) {
    const std::string bytes = testing::slurp(out / png);
    ASSERT_FALSE(bytes.empty()) << png;
    EXPECT_NE(html.find("src='data:image/png;base64," + base64(bytes) + "'"), std::string::npos) << png;
    const testing::PngImage decoded = testing::readPng(out / png);
    ASSERT_TRUE(decoded.ok) << png;
    EXPECT_EQ(decoded.width, 48 * preview["pixel_scale"].as<int>()) << png;  // 8 × 8 screen pixels per pixel
    EXPECT_GT(decoded.height, 48 * preview["pixel_scale"].as<int>()) << png << ": the scale bar is below";
  }
  EXPECT_EQ(preview["pixel_scale"].as<int>(), 8);
  // The captions state the exposure and the scale as run.json has them (4 digits), in cd/m².
  auto near = [](double shown, double recorded, double digits) {
    return std::abs(shown - recorded) <= 0.5 * std::pow(10.0, 1 - digits) * std::abs(recorded);
  };
  const double tick = preview["luminance_bar_tick_cd_m2"].as<double>();
  EXPECT_PRED3(near, numberAfter(html, "exposed so that display white is "), white, 4);
  EXPECT_PRED3(near, numberAfter(html, "Luminance in false colour (viridis), linear from 0 to "), top, 4);
  const std::string luminanceCaption = html.substr(html.find("Luminance in false colour"));
  EXPECT_PRED3(near, numberAfter(luminanceCaption, "ticks every "), tick, 4);
  // The figures: uniformity, noise and mean luminance as run.json has them.
  auto figure = [&](const std::string& label) { return numberAfter(html, "<th class='l'>" + label + "</th><td>"); };
  EXPECT_PRED3(near, figure("uniformity min/max, lit pixels"), image["uniformity_min_max"].as<double>(), 3);
  EXPECT_PRED3(near, figure("uniformity min/mean, lit pixels"), image["uniformity_min_mean"].as<double>(), 3);
  EXPECT_PRED3(near, figure("noise, rms relative standard error over lit pixels"), 100 * image["noise"].as<double>(),
               3);
  EXPECT_PRED3(near, figure("mean luminance, lit pixels"), image["mean_cd_m2"].as<double>(), 4);
  EXPECT_NE(html.find(" %</td>"), std::string::npos);
  EXPECT_NE(html.find(" cd/m²</td>"), std::string::npos);

  // `check --results` re-checks the run and shows the same images, figures and captions, from
  // run.json and the PNGs.
  const auto recheck = testing::runLampyris(
      "check --results " + out.string() + " --scene " + scene + " --out " + (dir / "recheck").string(), dir);
  ASSERT_TRUE(recheck.exitCode == 0 || recheck.exitCode == 1) << recheck.err;
  auto imagesSection = [](const std::string& page) {
    const size_t a = page.find("<h2>Lit appearance</h2>"), b = page.find("<h2>Run and settings</h2>");
    return a == std::string::npos || b == std::string::npos ? std::string() : page.substr(a, b - a);
  };
  EXPECT_FALSE(imagesSection(html).empty());
  EXPECT_EQ(imagesSection(testing::slurp(dir / "recheck" / "report.html")), imagesSection(html));

  // Acceptance 3: the page as Chromium shows it holds both views, scale bars included, exactly.
  if (!fs::exists(testing::kChromium)) GTEST_SKIP() << "Debian's chromium is not installed: the page was not rendered";
  const auto shot = dir / "page.png";
  ASSERT_EQ(testing::screenshotInChromium(out / "report.html", dir, 1100, 9000, shot), 0)
      << testing::slurp(dir / "screenshot.log");
  const testing::PngImage page = testing::readPng(shot);
  ASSERT_TRUE(page.ok) << "Chromium's screenshot is no 8-bit RGB(A) PNG";
  std::pair<int, int> last{-1, -1};
  for (const char* png : {"image_front.png", "image_front_luminance.png"}) {
    const auto at = findIn(page, testing::readPng(out / png));
    EXPECT_GE(at.first, 0) << png << " is not shown pixel for pixel in the rendered page";
    EXPECT_GT(at.second, last.second) << png << ": the views follow each other down the page";
    last = at;
  }
}

// Five passes: frames after passes 1, 2, 4 and the last, 5; the last is the luminance PNG itself
// (same image, same scale), and the first differs from it (one pass is noisier than five).
TEST(Snapshots, FramesAtDoublingPassesOnTheFinalScale) {
  const auto dir = testing::testDir("snapshots");
  std::string text = kScene;
  text.replace(text.find("min_passes: 2, max_passes: 3"), 28, "min_passes: 5, max_passes: 5");
  const std::string scene = testing::writeText(dir / "scene.yaml", text);
  const auto out = dir / "out";
  const auto r = testing::runLampyris("run " + scene + " --snapshots --out " + out.string(), dir);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  std::vector<std::string> names;
  for (const auto& f : fs::directory_iterator(out / "snapshots")) names.push_back(f.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"image_front_pass_000001.png", "image_front_pass_000002.png",
                                             "image_front_pass_000004.png", "image_front_pass_000005.png"}));
  const testing::PngImage last = testing::readPng(out / "snapshots" / "image_front_pass_000005.png");
  const testing::PngImage first = testing::readPng(out / "snapshots" / "image_front_pass_000001.png");
  const testing::PngImage luminance = testing::readPng(out / "image_front_luminance.png");
  ASSERT_TRUE(last.ok && first.ok && luminance.ok);
  EXPECT_EQ(last.rgb, luminance.rgb);
  ASSERT_EQ(first.rgb.size(), last.rgb.size());
  EXPECT_NE(first.rgb, last.rgb);
  // Without the flag, no folder.
  const auto plain = testing::runLampyris("run " + scene + " --out " + (dir / "plain").string(), dir);
  ASSERT_EQ(plain.exitCode, 0) << plain.err;
  EXPECT_FALSE(fs::exists(dir / "plain" / "snapshots"));
}

}  // namespace lampyris
