#pragma once
// The validated scene (docs/scene-file.md). Lengths are in millimetres whatever the file's
// `units`: the loader converts once, so nothing downstream knows about units.
#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lampyris/bsdf/bsdf.h"
#include "lampyris/core/frame.h"
#include "lampyris/core/spectrum.h"
#include "lampyris/photometry/goniometer.h"
#include "lampyris/photometry/intensity_grid.h"
#include "lampyris/scene/emission.h"
#include "lampyris/scene/optimize_spec.h"
#include "lampyris/scene/tolerances.h"

namespace lampyris {

// Homogeneous medium inside a dielectric: coefficients per mm, Henyey–Greenstein g.
struct Medium {
  Spectrum absorptionPerMm = Spectrum::constant(0);
  double scatteringPerMm = 0;
  double g = 0;
  [[nodiscard]] bool scatters() const { return scatteringPerMm > 0; }
};

// What an analytic material's BSDF is built from (the scene file's keys), kept with the
// material so that an edit (the Python API) rebuilds it through rebuildMaterialBsdf, the factory
// the loader uses. Measured and fitted materials have none: their BSDF is their file's.
struct MaterialParameters {
  Spectrum reflectance = Spectrum::constant(0);  // lambert, mirror; ggx: at normal incidence
  std::optional<Spectrum> transmittance;         // lambert: a diffuser
  double A = 0, B = 1, g = 0, specular = 0;      // abg
  double alpha = 0;                              // ggx; dielectric: 0 = a smooth interface
};

struct Material {
  std::string name;
  std::string type;               // absorber, lambert, mirror, dielectric, ...
  std::unique_ptr<Bsdf> bsdf;     // null for absorber
  MaterialParameters parameters;  // of lambert, mirror, abg, ggx, dielectric
  bool isDielectric = false;      // a closed solid with an inside
  Spectrum ior = Spectrum::constant(1.0);
  Medium medium;  // inside a dielectric (Beer–Lambert absorption, scattering)
  [[nodiscard]] bool absorbs() const { return !bsdf; }
};

// Checks a material's parameters (for a dielectric also its ior and medium) and builds its BSDF
// from them, for lambert, mirror, abg, ggx and dielectric; other types keep their BSDF. On an
// error ("material 'x': found …, expected …") the material is left as it was.
Status rebuildMaterialBsdf(Material& material);

// One part: a triangle mesh in world millimetres, one material per triangle.
struct Part {
  std::string name;
  std::vector<Vec3d> positions;
  std::vector<Vec3d> normals;  // per vertex (shading), empty = flat
  std::vector<std::array<uint32_t, 3>> triangles;
  std::vector<uint32_t> triangleMaterial;  // index into Scene::materials, per triangle
  bool closed = false;                     // watertight, consistently oriented outward
  [[nodiscard]] Bounds3d bounds() const;
};

// A source given by a ray file (TM-25, LightTools, Zemax, Speos): rays in the source's frame,
// picked in proportion to their flux. Their wavelengths, when the file has them, replace the
// spectrum; `meanYbar` = Σ pᵢ ȳ(λᵢ) normalises their luminous weight.
struct RaySource {
  std::vector<Vec3d> positionMm, direction;
  std::vector<double> nm;  // empty: wavelengths from the source's spectrum
  Distribution1D pick;     // over rays, ∝ flux
  double meanYbar = 1;
  std::string description;
};

// Extension: the sun, a distant source. Its photons start on a disk across the
// scene's bounds (the tracer sizes it); every point of the scene sees the sun's disk.
struct SunParameters {
  Vec3d direction;                   // unit: the direction the sunlight travels
  double illuminanceLx = 0;          // on a plane facing the sun (normal incidence)
  double angularDiameterDeg = 0.53;  // the disk's full apparent diameter
};

// The outline of a flat emitter: an LED die is a rectangle; an emitting surface (type: surface) a
// rectangle or a disk (an ellipse inscribed in width × height, both the diameter).
enum class EmitterShape { Rectangle, Disk };

struct Source {
  std::string name;
  Vec3d position;                                  // centre of the emitter, mm
  Frame frame;                                     // z = axis (emission), x/y span the emitter
  double emitterWidthMm = 0, emitterHeightMm = 0;  // along frame.x, frame.y
  EmitterShape emitterShape = EmitterShape::Rectangle;
  // Extension (type: surface): an emitting shape, front (frame.z) side only, its flux set from
  // its luminance along the normal by its area (Lambertian: Φ = π·L·A). Rays cross it.
  bool surface = false;
  double fluxLm = 0;
  std::shared_ptr<const EmissionProfile> profile;  // angular distribution in the source frame
  std::shared_ptr<const RaySource> rays;           // instead of emitter + profile, when a ray file
  Spectrum spectrum;
  std::string spectrumText;          // for the run plan ("peak 625 nm, fwhm 18 nm")
  std::optional<SunParameters> sun;  // set: the sun (position, die and fluxLm unused, fluxLm 0)
  [[nodiscard]] double emitterAreaMm2() const {
    const double rect = emitterWidthMm * emitterHeightMm;
    return emitterShape == EmitterShape::Disk ? rect * 0.78539816339744831 : rect;  // π/4 of the square
  }
  // Luminance along the normal (cd/m²) of a flat emitter with area: Φ·density(axis)/A.
  [[nodiscard]] double luminanceAlongAxisCdM2() const;
  // Radiant watts per lumen of the source's light over its whole spectrum (a blackbody over all
  // wavelengths, a file over its range, ray-file wavelengths by their ȳ): part irradiance's
  // lm → W.
  double wattsPerLumen = 0;
};

struct IntensityDetector {
  GoniometricFrame frame;
  IntensityGrid grid;  // axes and convention; values empty
};

// Extension: a rectangle that counts the light arriving on its normal side and
// blocks nothing. Cells are row-major from the top-left one (toward −right and +up), as images.
// How a receiver is computed: by photon binning, bidirectionally (a camera pass from its cells,
// photons gathered at what they see), or as the run's pilot finds better (docs/scene-file.md).
enum class ReceiverMethod { Auto, Photons, Bidirectional };
std::string toString(ReceiverMethod m);

struct IlluminanceReceiver {
  std::string name;
  Vec3d center;                      // mm
  Frame frame;                       // x = right (= up × normal), y = up, z = normal
  double widthMm = 0, heightMm = 0;  // along right, along up
  int cellsU = 0, cellsV = 0;        // along right, along up
  ReceiverMethod method = ReceiverMethod::Auto;
};

// Extension: absorbed power on the parts whose names match `patterns` (globs), in
// patches about patchMm across (part_irradiance.h).
struct PartIrradianceDetector {
  std::vector<std::string> patterns;  // as given
  std::vector<uint32_t> parts;        // indices into Scene::parts that match one, in scene order
  double patchMm = 2;
};

// Extension of the contract: an observer at a finite distance (keys position, look_at,
// fov_deg of an image). The horizontal field of view spans the image width.
struct PerspectiveView {
  Vec3d position, lookAt;  // mm
  double fovDeg = 40;
};

struct ImageDetector {
  std::string name;
  HV view;                      // far-field direction the image looks back from
  std::optional<Vec3d> center;  // default: the centre of the scene's bounds
  int width = 0, height = 0;
  double pixelMm = 0;                          // orthographic pixel size (unused by a perspective image)
  std::optional<PerspectiveView> perspective;  // set: a perspective image instead of `view`
};

// Extension: the sun positions `lampyris sun-sweep` runs, every elevation with every azimuth.
// The sun stands where the frame's vertical_polar direction (H = azimuth, V = elevation) points:
// azimuth 0 on the lamp's reference axis (shining into the lamp), +90° on its right.
struct SunSweep {
  uint32_t source = 0;  // index into Scene::sources of the type: sun source it moves
  std::vector<double> elevationDeg, azimuthDeg;
  GoniometricFrame frame;
};

struct RegulationRequest {
  std::string standard, function, category, color;
  // Extensions: the lamp variant the regulation distinguishes.
  std::string mounting = "normal";  // normal | low (H plane below 750 mm) | high (above 2100 mm)
  std::string outboard = "right";   // which side +H (the detector's `right`) is: right | left
  bool markedD = false;             // UN "D" lamp
  std::string condition;            // variable categories: "" | day | night (UN R148 4.8.3.4.2)
  int line = 0;                     // the scene file's `regulation:` line (0: made in code)
};

// One function of a lamp (`functions:`, shared DESIGN.md section 9): its regulation and a flux
// factor per source, from one trace of the whole lamp. A function's sources are every source
// lit while it is on (a stop lamp whose position light stays lit lists both).
struct LampFunction {
  std::string name;  // [A-Za-z0-9_-]+: it names intensity_<name>.csv
  RegulationRequest regulation;
  std::vector<double> fluxFactors;  // one per Scene::sources entry; 0: off
  // A "D" lamp (regulation marked_d): the sources of each of its two lamps; the minima are
  // checked with each of them failed (UN R148 4.8.3.2). Empty otherwise.
  struct DLamp {
    std::string pattern;
    std::vector<uint32_t> sources;
  };
  std::vector<DLamp> dLamps;
  int line = 0;  // the function's line in the scene file
};

// A setting outside its range: the scene-file key under `trace` and one line naming the field,
// its value and the bound ("found backward_depth = 0, expected at least 1").
struct InvalidSetting {
  std::string key, message;
};

struct TraceSettings {
  std::string method = "auto";  // auto | forward | backward | bidirectional
  double targetNoise = 0.01;    // in (0, 1)
  double maxSeconds = 120;      // > 0
  uint64_t seed = 1;
  // Extensions of the contract (optional keys):
  long photonsPerPass = 1'000'000;        // ≥ 1
  long imagePhotonsPerPass = 0;           // an image's photons per pass, ≥ 1; 0: the run plan
                                          // chooses (at most photonsPerPass)
  long minPasses = 4;                     // ≤ maxPasses and ≥ 2: the noise estimate needs two
                                          // passes (1 only when maxPasses is 1)
  long maxPasses = 1'000'000;             // ≥ 1
  int maxBounces = 1000;                  // ≥ 1
  int backwardDepth = 1;                  // non-specular vertices a camera path may sample
                                          // through, in [1, 1000]
  int samplesPerPixel = 0;                // camera samples per pixel and pass, in [1, 65536];
                                          // 0: the run plan chooses
  long maxVisibilityPoints = 10'000'000;  // per camera pass (memory bound), ≥ 1000
  double radiusAlpha = 1;                 // integration-radius reduction per pass (SPPM's α), in (0, 1]
  bool guidePhotons = true;               // image photons aimed where a pilot found them useful
  bool adaptiveSampling = true;           // image camera samples spread where a pilot found lit pixels vary
  // Stray-light path classes (`path_classes: true` or {max_visits, top}): each detector's light
  // by the parts it went through (trace/path_class.h); off by default, at no cost.
  struct PathClasses {
    bool on = false;
    int maxVisits = 6;  // visits kept per path, in [1, 12]; longer paths end in "+ more"
    int top = 10;       // classes named in run.json per detector, in [1, 1000]
  } pathClasses;

  // The first setting outside its range, or nothing when all are valid (as Ceres'
  // Solver::Options::IsValid): settings are refused, never clamped.
  [[nodiscard]] std::optional<InvalidSetting> invalid() const;
};

// Which `assign` rule of a `step:` item gave how many faces of a CAD part their material (what
// `lampyris import --scene` prints): one entry per part and rule that matched, in rule order.
struct AssignRuleUse {
  std::string stepFile;  // the item's STEP file, resolved from the scene's folder
  std::string part;      // the part's name in the scene (its assembly path)
  int ruleLine = 0;      // line of the rule in the scene file
  std::string rule;      // what it matches: "name 'Lens*'", "color #C8C8C8", "default", ...
  std::string material;
  size_t faces = 0, triangles = 0;
};

// A generated part (geometry `generate:`, DESIGN.md §8): traced like any part; `lampyris design`
// writes it as STEP through `writeStep` and puts a `step:` item in its place.
struct GeneratedPart {
  std::string name, kind;    // kind: reflector | pillow_lens | light_guide
  size_t geometryIndex = 0;  // its item in the file's `geometry` list
  std::string material;
  std::function<Status(const std::string& stepPath)> writeStep;
};

// Where the file names another file (a STEP, a table, a spectrum): 0-based, as yaml-cpp marks.
struct FileReference {
  int line = 0, column = 0;
  std::string resolved;  // the path it names, resolved from the scene's folder
};

struct Scene {
  std::string path;  // the scene file
  std::vector<std::unique_ptr<Material>> materials;
  std::vector<Part> parts;
  std::vector<Source> sources;
  std::optional<IntensityDetector> intensity;
  std::vector<ImageDetector> images;
  std::vector<IlluminanceReceiver> illuminance;
  std::optional<PartIrradianceDetector> partIrradiance;
  std::optional<RegulationRequest> regulation;
  std::vector<LampFunction> functions;  // a scene has `regulation` or `functions`, not both
  TraceSettings trace;
  std::optional<Tolerances> tolerances;       // read by `lampyris tolerance`
  std::optional<SunSweep> sunSweep;           // read by `lampyris sun-sweep`
  double fileUnitMm = 1.0;                    // 1 for mm, 1000 for m: what the file's lengths were scaled by
  std::vector<AssignRuleUse> assignRuleUses;  // of every `step:` item
  std::vector<GeneratedPart> generated;       // the `generate:` items, in file order
  std::vector<FileReference> fileReferences;  // every file the scene names
  std::optional<OptimizeSpec> optimize;       // read by `lampyris optimize`

  // Parts, LED sources and illuminance receivers (the sun is everywhere).
  [[nodiscard]] Bounds3d bounds() const;
  [[nodiscard]] double totalFluxLm() const;
};

// Reads, validates and builds the scene. Every problem is an Error naming file, line, what.
Result<Scene> loadScene(const std::string& path);
// The same from the file's text (an edited copy of it): `path` names it in messages and its
// folder resolves the files it names.
Result<Scene> loadSceneText(const std::string& text, const std::string& path);

}  // namespace lampyris
