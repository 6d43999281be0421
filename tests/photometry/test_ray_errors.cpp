// Acceptance 6 for ray files: truncated, garbled or inconsistent copies of the real files are
// refused with a message naming the file, the byte offset (binary) or line (text), what was
// found and what was expected. One table row per structural check.
#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>

#include "lampyris/photometry/ray_file.h"

namespace lampyris {
namespace {

namespace fs = std::filesystem;
const std::string kDir = std::string(LAMPYRIS_TEST_DATA_DIR) + "/real/rayfiles/";

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

template <typename T>
void put(std::string& b, size_t offset, T v) {
  std::memcpy(b.data() + offset, &v, sizeof v);
}

void replaceText(std::string& b, const std::string& from, const std::string& to) {
  const size_t at = b.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  b.replace(at, from.size(), to);
}

struct Case {
  const char* name;    // also the name of the corrupted copy
  const char* source;  // a real file in rayfiles/
  std::function<void(std::string&)> corrupt;
  std::vector<std::string> expected;  // substrings of the message besides the file name
};

constexpr size_t kOsramRays = 36992;  // 36288 bytes of fixed blocks + 704 of spectral table
const char* kOsram = "rayfile_LERTDUW_S2WP_green_100k_20161013_IES_TM25.TM25RAY";
const float kNaN = std::numeric_limits<float>::quiet_NaN();

const std::vector<Case>& cases() {
  static const std::vector<Case> c = {
      {"tm25_cut_in_rays.TM25RAY",
       kOsram,
       [](std::string& b) { b.resize(kOsramRays + 10 * 28 + 5); },
       {"byte 36992", "found 285 bytes of ray data", "expected 100000 rays of 7 float items", "truncated"}},
      {"tm25_cut_in_header.TM25RAY",
       kOsram,
       [](std::string& b) { b.resize(1000); },
       {"byte 0", "1000 bytes left", "expected the TM-25 header"}},
      {"tm25_version.TM25RAY",
       kOsram,
       [](std::string& b) { put<int32_t>(b, 4, 2012); },
       {"byte 4", "found file version 2012", "expected 2013"}},
      {"tm25_flag.TM25RAY",
       kOsram,
       [](std::string& b) { put<int32_t>(b, 272, 7); },
       {"byte 272", "found luminous flux flag 7", "expected 0 or 1"}},
      {"tm25_no_flux_item.TM25RAY",
       kOsram,
       [](std::string& b) { put<int32_t>(b, 272, 0); },
       {"byte 264", "neither the radiant nor the luminous flux flag", "expected at least one"}},
      {"tm25_trailing.TM25RAY",
       kOsram,
       [](std::string& b) { b += "junk"; },
       {"byte 2836992", "found 4 bytes after the 100000 rays", "expected the end of the file"}},
      {"tm25_nan.TM25RAY",
       kOsram,
       [](std::string& b) { put(b, kOsramRays + 2 * 28, kNaN); },
       {"byte 37048", "ray 3", "found position", "expected finite coordinates"}},
      {"tm25_negative_flux.TM25RAY",
       kOsram,
       [](std::string& b) { put(b, kOsramRays + 24, -1.0f); },
       {"byte 36992", "ray 1", "found flux -1", "expected a finite flux >= 0"}},
      {"tm25_no_table.TM25RAY",
       kOsram,
       [](std::string& b) { put<int32_t>(b, 76, 0); },
       {"byte 76", "found no spectral table with spectral data identifier 3", "expected at least one"}},
      {"tm25_table_order.TM25RAY",
       kOsram,
       [](std::string& b) { put(b, 36292 + 8, 400.0f); },
       {"byte 36300", "found wavelength 400 nm after 450 nm", "expected increasing wavelengths"}},
      {"tm25_ray_count.TM25RAY",
       kOsram,
       [](std::string& b) { put<uint64_t>(b, 20, 100001); },
       {"byte 36992", "expected 100001 rays", "truncated"}},
      {"zemax_count.DAT",
       "test_08_dat.DAT",
       [](std::string& b) { put<uint32_t>(b, 4, 12); },
       {"byte 208", "found 308 bytes of ray data", "expected 12 rays of 28 bytes", "truncated"}},
      {"zemax_format.DAT",
       "test_08_dat.DAT",
       [](std::string& b) { put<int32_t>(b, 192, 1); },
       {"byte 192", "found ray format type 1", "expected 0 (flux only) or 2 (spectral)"}},
      {"zemax_units.DAT",
       "test_08_dat.DAT",
       [](std::string& b) { put<uint32_t>(b, 136, 9); },
       {"byte 136", "found dimension unit code 9", "expected 0 (m)"}},
      {"zemax_direction.DAT",
       "test_08_dat.DAT",
       [](std::string& b) { put(b, 208 + 28 + 20, 0.0f); },
       {"byte 236", "ray 2", "found direction", "expected a non-zero direction vector"}},
      {"lt_no_end_marker.ray",
       "ThreeRays_Wavelength.1.ray",
       [](std::string& b) { b.resize(b.size() - 3); },
       {"byte 140", "found 3 whole 32-byte rays and then 4 bytes",
        "expected whole rays followed by the 7-byte end marker 'LTRFEND'"}},
      {"lt_tristimulus.ray",
       "ThreeRays_Wavelength.1.ray",
       [](std::string& b) { put<uint32_t>(b, 20, 1); },
       {"byte 20", "found colour info 1 (tristimulus values)", "expected 0 (none) or 2 (wavelength)"}},
      {"lt_version.ray",
       "ThreeRays_Wavelength.1.ray",
       [](std::string& b) { put<uint32_t>(b, 4, 7); },
       {"byte 4", "found major version 7", "expected 2"}},
      {"lt_text_cut.txt",
       "ThreeRays_Wavelength.1.txt",
       [](std::string& b) { b.resize(b.find("lt_endofdata")); },
       {":14:", "found the end of the file after 3 rays", "expected lt_endofdata", "truncated"}},
      {"lt_text_garbled.txt",
       "ThreeRays_Wavelength.1.txt",
       [](std::string& b) { replaceText(b, "0.001553301", "0.0015x3301"); },
       {":14:", "expected a ray of 8 numbers"}},
      {"lt_text_columns.txt",
       "ThreeRays_Wavelength.1.txt",
       [](std::string& b) { replaceText(b, "0.004659902            450", "0.004659902"); },
       {":13:", "found 7 numbers", "expected a ray of 8 numbers"}},
      {"lt_text_datatype.txt",
       "ThreeRays_Wavelength.1.txt",
       [](std::string& b) { replaceText(b, "radiant_power", "candela"); },
       {":5:", "found lt_datatype 'candela'", "expected luminous_flux or radiant_power"}},
      {"table_columns.txt",
       "ZemaxWavelengthText.txt",
       [](std::string& b) { replaceText(b, "\t12.103610\t0.52", "\t12.103610"); },
       {":3:", "found 7 numbers", "expected a ray of 8 numbers like the first ray"}},
      {"speos_wavelength.ray",
       "test_08_ray.ray",
       [](std::string& b) { put(b, 28 + 32 + 24, 0.0f); },
       {"byte 60", "ray 2", "found wavelength 0 nm", "expected a positive wavelength",
        "recognised as a Speos .ray by its size"}},
      {"speos_size.ray",
       "test_08_ray.ray",
       [](std::string& b) { b += "12345"; },
       {"byte 0", "found 00 00 80 3f", "expected a ray file"}},
      {"empty.ray",
       "test_08_ray.ray",
       [](std::string& b) { b.clear(); },
       {"found an empty file", "expected a ray file"}},
  };
  return c;
}

class RayFileErrors : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("lampyris_ray_errors_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

}  // namespace

TEST_F(RayFileErrors, EachCorruptionHasItsOwnLocatedMessage) {
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name);
    std::string bytes = slurp(kDir + c.source);
    ASSERT_FALSE(bytes.empty());
    c.corrupt(bytes);
    const std::string path = (dir_ / c.name).string();
    std::ofstream(path, std::ios::binary) << bytes;
    auto r = readRayFile(path);
    ASSERT_FALSE(r.ok()) << r->toString();
    const std::string msg = r.error().toString();
    EXPECT_EQ(msg.rfind(path, 0), 0u) << msg;  // starts with the file's name
    for (const std::string& s : c.expected)
      EXPECT_NE(msg.find(s), std::string::npos) << "missing '" << s << "' in: " << msg;
  }
}

TEST_F(RayFileErrors, MissingFileIsNamed) {
  const std::string path = (dir_ / "nope.TM25RAY").string();
  auto r = readRayFile(path);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().toString(), path + ": file not found");
}

}  // namespace lampyris
