// Writes the long-run reference of the sample lamp's main job (tests/support/sample_lamp.h):
// `lampyris evaluate` on the lamp's far field with a fixed photon budget, then the intensity at
// every test point and the colour, with their noise and how they were made, as JSON.
//   make_rear_lamp_reference --out FILE --seed S --photons-per-pass N --passes P --made TEXT
// Run through tests/reference/make_rear_lamp_reference.sh, which states the budget.
#include <cstdio>
#include <map>
#include <string>

#include "lampyris/core/text.h"
#include "sample_lamp.h"

namespace {

int fail(const std::string& message) {
  std::fprintf(stderr, "make_rear_lamp_reference: %s\n", message.c_str());
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::map<std::string, std::string> args;
  for (int i = 1; i + 1 < argc; i += 2) args[argv[i]] = argv[i + 1];
  for (const char* key : {"--out", "--seed", "--photons-per-pass", "--passes", "--made"})
    if (!args.count(key))
      return fail(std::string("missing ") + key +
                  " (usage: --out FILE --seed S --photons-per-pass N --passes P --made TEXT)");
  namespace t = lampyris::testing;
  const auto dir = t::testDir("rear_lamp_reference");
  const long photons = std::stol(args["--photons-per-pass"]), passes = std::stol(args["--passes"]);
  const std::string scene = t::writeText(dir / "lamp.yaml", t::sampleLampFarFieldScene(photons, passes));
  const auto run =
      t::runLampyris("evaluate " + scene + " --seed " + args["--seed"] + " --out " + (dir / "out").string(), dir);
  if (run.exitCode != 0 && run.exitCode != 1)
    return fail("lampyris evaluate exited " + std::to_string(run.exitCode) + ": " + run.err);
  t::LampValues v = t::valuesOfRun(dir / "out");
  v.seed = std::stol(args["--seed"]);
  v.photonsPerPass = photons;
  v.made = args["--made"];
  const auto written = lampyris::writeFileAtomically(args["--out"], t::toJson(v));
  if (!written) return fail(written.error().toString());
  std::printf("%s: %zu points, colour (%.5f, %.5f) ± %.2g, %ld passes in %.0f s\n", args["--out"].c_str(),
              v.points.size(), v.x, v.y, v.colorSigma, v.passes, v.seconds);
  return 0;
}
