// Import + tessellation time of STEP files, cold (meshed, then written to a fresh cache) and
// warm (read back from the cache), at the fine and a coarse setting. Median of a few runs.
// Default files: the sample lamp and the largest real STEP file (as1-oc-214.stp, 442 kB).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "lampyris/cad/import.h"

namespace {

using Clock = std::chrono::steady_clock;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Seconds of one import; sets `triangles`.
double timeImport(const std::string& path, const lampyris::cad::ImportOptions& o, size_t& triangles, bool& fromCache) {
  const auto t0 = Clock::now();
  auto model = lampyris::cad::importStep(path, o);
  const double s = std::chrono::duration<double>(Clock::now() - t0).count();
  if (!model) {
    std::fprintf(stderr, "%s\n", model.error().toString().c_str());
    std::exit(2);
  }
  triangles = 0;
  for (const auto& p : model->parts) triangles += p.triangles.size();
  fromCache = model->fromCache;
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> files(argv + 1, argv + argc);
  if (files.empty()) {
    files = {std::string(LAMPYRIS_SOURCE_DIR) + "/data/lamps/rear-lamp/lamp.step",
             std::string(LAMPYRIS_TEST_DATA_DIR) + "/real/step/as1-oc-214.stp"};
  }
  const std::string cacheRoot = (std::filesystem::temp_directory_path() / "lampyris-bench-cad").string();
  constexpr int kRuns = 3;
  std::printf("%-22s %9s %8s %10s %9s %9s\n", "file", "chordal", "angular", "triangles", "cold_s", "cached_s");
  for (const std::string& file : files) {
    for (const auto& setting :
         {lampyris::cad::TessellationSettings{0.01, 5}, lampyris::cad::TessellationSettings{0.1, 10}}) {
      std::vector<double> cold, warm;
      size_t triangles = 0;
      for (int run = 0; run < kRuns; ++run) {
        lampyris::cad::ImportOptions o;
        o.tessellation = setting;
        o.cacheDir = cacheRoot + "/" + std::to_string(run);
        std::filesystem::remove_all(o.cacheDir);
        bool fromCache = false;
        cold.push_back(timeImport(file, o, triangles, fromCache));
        warm.push_back(timeImport(file, o, triangles, fromCache));
        if (!fromCache)
          std::fprintf(stderr, "warning: second import of %s did not come from the cache\n", file.c_str());
      }
      std::printf("%-22s %9.3f %8.1f %10zu %9.3f %9.3f\n", std::filesystem::path(file).filename().c_str(),
                  setting.chordalMm, setting.angularDeg, triangles, median(cold), median(warm));
    }
  }
  std::filesystem::remove_all(cacheRoot);
  return 0;
}
