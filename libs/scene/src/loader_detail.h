#pragma once
// Shared between the scene loader's section readers (not a public header).
#include <filesystem>
#include <map>

#include "lampyris/core/transform.h"
#include "lampyris/scene/scene.h"
#include "lampyris/yaml/yaml_reader.h"

namespace lampyris::detail {

struct LoadState {
  YamlContext ctx;
  std::filesystem::path dir;  // scene file's folder: paths are relative to it
  double unitMm = 1.0;        // length of one file unit in mm
  std::map<std::string, uint32_t> materialIndex;
  std::vector<std::pair<YAML::Node, size_t>> generateItems;  // `generate:` items, built after the sources
  Scene scene;
  explicit LoadState(const std::string& file) : ctx(file) {}
  [[nodiscard]] std::string resolve(const std::string& relative) const {
    const std::filesystem::path p(relative);
    return (p.is_absolute() ? p : dir / p).lexically_normal().string();
  }
};

Status loadMaterials(LoadState& s, const YAML::Node& node);
Status loadGeometry(LoadState& s, const YAML::Node& node);
Status loadSources(LoadState& s, const YAML::Node& node);
Status loadGeneratedParts(LoadState& s);
// An LED's `package_mm` box (a part of its own); `m` is the source's mapping.
Status loadLedPackage(LoadState& s, YamlMap& m,
                      const Source& src);  // the `generate:` geometry items; after the sources
Status loadDetectors(LoadState& s, const YAML::Node& node);
Status loadTrace(LoadState& s, const YAML::Node& node);
Status loadRegulation(LoadState& s, const YAML::Node& node);
// A `regulation:` block (the scene's, or a function's).
Result<RegulationRequest> loadRegulationRequest(LoadState& s, const YAML::Node& node);
Status loadFunctions(LoadState& s, const YAML::Node& node);   // after the sources: it names them
Status loadTolerances(LoadState& s, const YAML::Node& node);  // after the sources: it names them
Status loadSunSweep(LoadState& s, const YAML::Node& node);
Status loadOptimize(LoadState& s,
                    const YAML::Node& node);  // after the detectors (its image)    // after the sources and detectors
// {ies: FILE} / {ldt: FILE} / {rayfile: FILE} distributions; `m` is the distribution mapping.
// `frontOnly`: the table's intensity behind the source's plane (z < 0) is left out.
Result<std::shared_ptr<const EmissionProfile>> loadTableDistribution(LoadState& s, YamlMap& m, bool frontOnly = false);
// A source's `spectrum` (peak_nm/fwhm_nm, blackbody_k or file), its text for the run plan and
// its watts per lumen (Source::wattsPerLumen).
Result<Spectrum> loadSourceSpectrum(LoadState& s, const YAML::Node& n, std::string& text, double& wattsPerLm);
// A source's `distribution`: lambertian or a table (see loadTableDistribution).
Result<std::shared_ptr<const EmissionProfile>> loadDistribution(LoadState& s, const YAML::Node& n,
                                                                bool frontOnly = false);
// An emitting surface (type: surface); `m` is the source's mapping, src has its name.
Result<Source> loadSurfaceSource(LoadState& s, YamlMap& m, Source src);
// The outline of a flat shape: {type: rectangle, center, normal, up, size: [w, h]} or
// {type: disk, center, normal, radius}, in mm; `up` is the rectangle's (frame.y).
struct FlatShape {
  Vec3d center;
  Frame frame;
  double widthMm = 0, heightMm = 0;  // a disk: both its diameter
};
Result<FlatShape> loadFlatShape(LoadState& s, YamlMap& m, const std::string& type);
// A `step:` geometry item (CAD import, assign rules); `m` is the item's mapping.
Status loadStepItem(LoadState& s, YamlMap& m, const std::optional<Transform>& worldFromPart);

// A spectrum given as a number or {file: ...}: reflectances, transmittances (factor spectra).
Result<Spectrum> factorSpectrum(LoadState& s, const YAML::Node& n, const std::string& what, bool unitInterval);
// An existing file path relative to the scene, or an error at `at`.
Result<std::string> existingFile(LoadState& s, const YAML::Node& at, const std::string& relative);

}  // namespace lampyris::detail
