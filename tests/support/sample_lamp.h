#pragma once
// The sample rear lamp (data/lamps/rear-lamp/lamp.yaml, what `./setup.sh sample` evaluates) as
// the far-field part of the main job, and its stored long-run reference
// (tests/data/reference/rear-lamp.json, written by tests/reference/make_rear_lamp_reference.sh).
// One definition of the run serves the test and the reference, so they differ only in their
// seed and their photon budget.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>
#include <vector>

#include "cli.h"
#include "lampyris/core/json_writer.h"
#include "test_dir.h"

namespace lampyris::testing {

inline const std::filesystem::path kSampleLamp =
    std::filesystem::path(LAMPYRIS_SOURCE_DIR) / "data/lamps/rear-lamp/lamp.yaml";
inline const std::filesystem::path kSampleLampReference =
    std::filesystem::path(LAMPYRIS_SOURCE_DIR) / "tests/data/reference/rear-lamp.json";

// The sample lamp without its image (the far field alone: all that the regulation checker
// reads), its paths made absolute.
inline std::string lampWithoutImage() {
  std::string s = slurp(kSampleLamp);
  const size_t a = s.find("  images:"), b = s.find("regulation:");
  s.erase(a, b - a);
  const std::string dir = kSampleLamp.parent_path().string() + "/";
  s.replace(s.find("step: lamp.step"), 15, "step: " + dir + "lamp.step");
  s.replace(s.find("file: ../../materials/"), 22, "file: " + dir + "../../materials/");
  return s;
}

// The same with exactly `passes` passes of `photonsPerPass` photons: no noise target, no time
// limit, so a run is the same photons on every machine.
inline std::string sampleLampFarFieldScene(long photonsPerPass, long passes) {
  std::string s = lampWithoutImage();
  s.erase(s.find("\ntrace:") + 1);
  return s + "trace: {photons_per_pass: " + std::to_string(photonsPerPass) + ", min_passes: " + std::to_string(passes) +
         ", max_passes: " + std::to_string(passes) + ", target_noise: 1e-9, max_seconds: 1e9}\n";
}

struct PointValue {
  std::string name;
  double hDeg = 0, vDeg = 0, cd = 0, relNoise = 0;
};

// What the main job reports: the intensity at every regulation test point and the lamp's colour,
// with their noise, and how the run was made.
struct LampValues {
  std::vector<PointValue> points;
  double x = 0, y = 0, colorSigma = 0;
  long seed = 0, photonsPerPass = 0, passes = 0;
  double seconds = 0;
  std::string made;  // how the reference was made (command, commit)
};

// The points and colour of a report.json or of the reference (the same keys).
inline void readPointsAndColor(const YAML::Node& r, LampValues& v) {
  for (const auto& p : r["points"])
    v.points.push_back({p["name"].as<std::string>(), p["h_deg"].as<double>(), p["v_deg"].as<double>(),
                        p["value_cd"].as<double>(), p["rel_noise"].as<double>()});
  v.x = r["color"]["x"].as<double>();
  v.y = r["color"]["y"].as<double>();
  v.colorSigma = r["color"]["sigma"].as<double>();
}

// From an `evaluate` output folder (report.json, run.json).
inline LampValues valuesOfRun(const std::filesystem::path& out) {
  LampValues v;
  readPointsAndColor(YAML::LoadFile((out / "report.json").string()), v);
  const YAML::Node run = YAML::LoadFile((out / "run.json").string());
  v.passes = run["passes"].as<long>();
  v.seconds = run["seconds"].as<double>();
  return v;
}

inline std::string toJson(const LampValues& v) {
  JsonWriter w;
  w.beginObject();
  w.field("scene", "data/lamps/rear-lamp/lamp.yaml without its image (tests/support/sample_lamp.h)");
  w.field("made", v.made);
  w.field("seed", v.seed)
      .field("photons_per_pass", v.photonsPerPass)
      .field("passes", v.passes)
      .field("seconds", v.seconds);
  w.key("points").beginArray();
  for (const PointValue& p : v.points) {
    w.beginObject();
    w.field("name", p.name)
        .field("h_deg", p.hDeg)
        .field("v_deg", p.vDeg)
        .field("value_cd", p.cd)
        .field("rel_noise", p.relNoise);
    w.endObject();
  }
  w.endArray();
  w.key("color").beginObject().field("x", v.x).field("y", v.y).field("sigma", v.colorSigma).endObject();
  w.endObject();
  return w.str() + "\n";
}

inline LampValues readReference(const std::filesystem::path& path) {
  const YAML::Node r = YAML::LoadFile(path.string());
  LampValues v;
  readPointsAndColor(r, v);
  v.seed = r["seed"].as<long>();
  v.photonsPerPass = r["photons_per_pass"].as<long>();
  v.passes = r["passes"].as<long>();
  v.seconds = r["seconds"].as<double>();
  v.made = r["made"].as<std::string>();
  return v;
}

}  // namespace lampyris::testing
