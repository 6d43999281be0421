// importStep: validate options, pre-check the Part 21 text, look in the cache, read the XCAF
// tree, mesh each leaf, store in the cache.
#include "lampyris/cad/import.h"

#include <cmath>
#include <cstdio>

#include "lampyris/core/text.h"
#include "part21_scan.h"
#include "tessellate.h"
#include "tessellation_cache.h"
#include "xcaf_tree.h"

namespace lampyris::cad {

namespace {

std::string shortNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

Status positive(const std::string& field, double value, double lo, double hi) {
  if (!std::isfinite(value) || value < lo || value > hi)
    return Error{"", 0, 0,
                 field + " is " + shortNumber(value) + ", expected a value in [" + shortNumber(lo) + ", " +
                     shortNumber(hi) + "]"};
  return {};
}

Result<Model> importUncached(const std::string& path, const ImportOptions& options,
                             const detail::Part21Summary& header) {
  LAMPYRIS_ASSIGN_OR_RETURN(auto content, detail::readXcaf(path));
  Model model;
  model.sourceUnit = content.sourceUnit;
  model.warnings = content.warnings;
  model.externalFiles = content.externalFiles;
  const double scale = content.mmPerShapeUnit * options.unitScale;
  for (const detail::ShapeLeaf& leaf : content.leaves) {
    auto part = detail::tessellateLeaf(leaf, scale, options, model.warnings);
    if (!part) return part.error().withContext(path);
    if (part->triangles.empty()) {
      model.warnings.push_back("part '" + leaf.path + "' has no faces (wireframe or points only); skipped");
      continue;
    }
    model.parts.push_back(std::move(*part));
  }
  if (model.parts.empty()) {
    std::string schema = header.schemas.empty() ? "none" : header.schemas.front();
    std::string why =
        detail::isMechanicalStepSchema(schema) ? "" : " (FILE_SCHEMA '" + schema + "' is not AP203/AP214/AP242)";
    return makeError(path, 0,
                     "found no solid, shell or face to mesh" + why + ", expected at least one part with faces");
  }
  return model;
}

}  // namespace

Status TessellationSettings::validate() const {
  LAMPYRIS_TRY(positive("tessellation chordal_mm", chordalMm, 1e-5, 100));
  LAMPYRIS_TRY(positive("tessellation angular_deg", angularDeg, 0.1, 90));
  return {};
}

Status ImportOptions::validate() const {
  LAMPYRIS_TRY(tessellation.validate());
  LAMPYRIS_TRY(positive("unit scale", unitScale, 1e-9, 1e9));
  return {};
}

Result<Model> importStep(const std::string& path, const ImportOptions& options) {
  LAMPYRIS_TRY(options.validate());
  LAMPYRIS_ASSIGN_OR_RETURN(auto text, readWholeFile(path));
  LAMPYRIS_ASSIGN_OR_RETURN(auto header, detail::scanPart21(path, text));
  const bool cached = options.useCache && !options.measureDeviation;
  detail::TessellationCache cache(options);
  if (cached) {
    if (auto hit = cache.load(path, text)) return std::move(*hit);
  }
  LAMPYRIS_ASSIGN_OR_RETURN(Model model, importUncached(path, options, header));
  if (cached) {
    if (Status s = cache.store(path, text, model); !s.ok())
      model.warnings.push_back("cache not written: " + s.error().toString());
  }
  return model;
}

}  // namespace lampyris::cad
