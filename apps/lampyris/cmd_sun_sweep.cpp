// lampyris sun-sweep SCENE --out DIR [run options]: the scene's sun_sweep (sun_sweep.h), its
// tables sun_sweep.csv (sun load per point and part), sun_sweep_phantom.csv (phantom luminance
// per point and image) and sun_sweep.json, each written whole or not at all. Exit 0, 2 on bad
// input, 130 when interrupted (the finished points' tables are written).
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "command.h"
#include "lampyris/core/text.h"
#include "lampyris/run/mpi_world.h"
#include "lampyris/run/sun_sweep.h"

namespace lampyris::app {

namespace {

void printTable(const SunSweepTable& t) {
  for (const auto& l : t.lit)
    std::printf("lit lamp, image '%s': %.4g cd/m² mean over %ld lit pixels, max %.4g cd/m² (%.1f s)\n", l.image.c_str(),
                l.meanCdM2, l.pixels, l.maxCdM2, t.litSeconds);
  for (const SunSweepPoint& p : t.points) {
    std::printf("sun at elevation %g°, azimuth %g° (%.1f s):\n", p.elevationDeg, p.azimuthDeg, p.seconds);
    if (p.parts)
      for (const auto& q : p.parts->parts)
        std::printf("  %s: %.4g W, peak %.4g W/m² (noise %.3g%%)\n", q.part.c_str(), q.absorbedW, q.peakWm2,
                    q.relNoise() * 100);
    for (const auto& l : p.phantom)
      std::printf("  phantom '%s': %.4g cd/m² mean, %.4g cd/m² max\n", l.image.c_str(), l.meanCdM2, l.maxCdM2);
  }
}

Status writeTables(const SunSweepTable& t, const Scene& scene, const std::string& outDir, double seconds) {
  const std::filesystem::path out(outDir);
  LAMPYRIS_TRY(writeFileAtomically((out / "sun_sweep.csv").string(), sunSweepPartsCsv(t)));
  LAMPYRIS_TRY(writeFileAtomically((out / "sun_sweep_phantom.csv").string(), sunSweepPhantomCsv(t)));
  return writeFileAtomically((out / "sun_sweep.json").string(), sunSweepJson(t, scene, seconds));
}

int sunSweepCommand(const std::vector<std::string>& args) {
  const auto start = std::chrono::steady_clock::now();
  auto options = parseRunOptions(args);
  if (!options) return fail(options.error());
  if (options->snapshots) return fail("option --snapshots: sun-sweep writes no snapshots");
  auto scene = loadScene(options->scenePath);
  if (!scene) return fail(scene.error());
  if (!scene->sunSweep)
    return fail(Error{scene->path, 0, 0, "found no `sun_sweep:` block, expected one for sun-sweep"});
  auto table = runSunSweep(*scene, *options);
  if (!table) return fail(table.error());
  if (!MpiWorld::instance().isRoot()) return table->interruptedIn.empty() ? kExitOk : kExitInterrupted;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (Status w = writeTables(*table, *scene, options->outDir, seconds); !w) return fail(w.error());
  printTable(*table);
  if (!table->interruptedIn.empty()) {
    std::fprintf(stderr, "lampyris: sun-sweep interrupted in %s; finished points written; continue with --resume\n",
                 table->interruptedIn.c_str());
    return kExitInterrupted;
  }
  return kExitOk;
}

const CommandRegistration registration{
    {"sun-sweep", "sun-sweep SCENE --out DIR [run options]   sun load and phantom light over the scene's sun_sweep",
     sunSweepCommand}};

}  // namespace

}  // namespace lampyris::app
