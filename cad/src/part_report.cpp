// The `lampyris import` part table and JSON (docs/cli.md, `import`), and `info`'s short form.
#include <cstdio>
#include <sstream>

#include "lampyris/cad/import.h"
#include "lampyris/core/json_writer.h"
#include "lampyris/core/text.h"
#include "part21_scan.h"

namespace lampyris::cad {

namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f", v);
  return buf;
}

std::string jsonPoint(const Vec3d& p) { return "[" + num(p.x) + "," + num(p.y) + "," + num(p.z) + "]"; }

std::string jsonOptional(const std::optional<std::string>& s) { return s ? jsonEscape(*s) : "null"; }

// [{"color": "#C8C8C8", "faces": 12, "triangles": 3400}, ...]; `key` is "color" or "layer".
std::string jsonFaceCounts(const std::vector<FaceAttributeCount>& counts, const char* key) {
  std::string out = "[";
  for (size_t i = 0; i < counts.size(); ++i)
    out += std::string(i ? "," : "") + "{\"" + key + "\":" + jsonOptional(counts[i].value) +
           ",\"faces\":" + std::to_string(counts[i].faces) + ",\"triangles\":" + std::to_string(counts[i].triangles) +
           "}";
  return out + "]";
}

// "#C8C8C8 (12 faces, 3400 triangles), none (1 face, 20 triangles)".
std::string textFaceCounts(const std::vector<FaceAttributeCount>& counts) {
  std::string out;
  for (const FaceAttributeCount& c : counts)
    out += (out.empty() ? "" : ", ") + c.value.value_or("none") + " (" + std::to_string(c.faces) +
           (c.faces == 1 ? " face, " : " faces, ") + std::to_string(c.triangles) + " triangles)";
  return out;
}

// The colour / layer column: the part's (or its faces' single one), "several", or "-".
std::string column(const std::optional<std::string>& reported, const std::vector<FaceAttributeCount>& counts) {
  return reported ? *reported : counts.size() > 1 ? "several" : "-";
}

size_t triangleTotal(const Model& m) {
  size_t n = 0;
  for (const Part& p : m.parts) n += p.triangles.size();
  return n;
}

int closedCount(const Model& m) {
  int n = 0;
  for (const Part& p : m.parts) n += p.closed();
  return n;
}

}  // namespace

std::string formatPartJson(const Model& model) {
  std::string out = "[";
  for (size_t i = 0; i < model.parts.size(); ++i) {
    const Part& p = model.parts[i];
    const Bounds3d b = p.bounds();
    out += i ? ",\n " : "\n ";
    out += "{\"name\":" + jsonEscape(p.name) + ",\"path\":" + jsonEscape(p.path) +
           ",\"color\":" + jsonOptional(reportedColor(p)) + ",\"layer\":" + jsonOptional(reportedLayer(p)) +
           ",\"triangles\":" + std::to_string(p.triangles.size()) + ",\"closed\":" + (p.closed() ? "true" : "false") +
           ",\"bbox_mm\":[" + jsonPoint(b.lo) + "," + jsonPoint(b.hi) + "]" +
           ",\"face_colors\":" + jsonFaceCounts(faceColors(p), "color") +
           ",\"face_layers\":" + jsonFaceCounts(faceLayers(p), "layer") + "}";
  }
  return out + "\n]\n";
}

std::string formatPartTable(const Model& model) {
  std::ostringstream out;
  char line[512];
  std::snprintf(line, sizeof line, "%-28s %-8s %-14s %10s %-6s %s\n", "name", "color", "layer", "triangles", "closed",
                "bbox_mm [min] [max]");
  out << line;
  for (const Part& p : model.parts) {
    const Bounds3d b = p.bounds();
    const auto colors = faceColors(p), layers = faceLayers(p);
    std::snprintf(line, sizeof line, "%-28s %-8s %-14s %10zu %-6s [%.2f %.2f %.2f] [%.2f %.2f %.2f]\n", p.name.c_str(),
                  column(reportedColor(p), colors).c_str(), column(reportedLayer(p), layers).c_str(),
                  p.triangles.size(), p.closed() ? "yes" : "no", b.lo.x, b.lo.y, b.lo.z, b.hi.x, b.hi.y, b.hi.z);
    out << line;
    if (colors.size() > 1) out << "    face colours: " << textFaceCounts(colors) << "\n";
    if (layers.size() > 1) out << "    face layers: " << textFaceCounts(layers) << "\n";
    if (!p.closed() && p.isSolid) out << "    (solid, but " << p.checks.toString() << ")\n";
  }
  out << model.parts.size() << " parts, " << triangleTotal(model) << " triangles, source unit "
      << (model.sourceUnit.empty() ? "not stated" : model.sourceUnit) << (model.fromCache ? " (from cache)" : "")
      << "\n";
  for (const std::string& w : model.warnings) out << "warning: " << w << "\n";
  return out.str();
}

Result<std::string> describeStep(const std::string& path, bool json) {
  LAMPYRIS_ASSIGN_OR_RETURN(auto text, readWholeFile(path));
  LAMPYRIS_ASSIGN_OR_RETURN(auto header, detail::scanPart21(path, text));
  ImportOptions options;
  options.tessellation = {0.1, 10};
  LAMPYRIS_ASSIGN_OR_RETURN(auto model, importStep(path, options));
  const std::string schema = header.schemas.empty() ? "" : header.schemas.front();
  const size_t triangles = triangleTotal(model);
  Bounds3d b;
  for (const Part& p : model.parts) b.extend(p.bounds());
  if (json) {
    return "{\"type\":\"step\",\"schema\":" + jsonEscape(schema) + ",\"unit\":" + jsonEscape(model.sourceUnit) +
           ",\"entities\":" + std::to_string(header.entityCount) + ",\"parts\":" + std::to_string(model.parts.size()) +
           ",\"closed_parts\":" + std::to_string(closedCount(model)) +
           ",\"triangles_at_0.1mm\":" + std::to_string(triangles) + ",\"bbox_mm\":[" + jsonPoint(b.lo) + "," +
           jsonPoint(b.hi) + "]}\n";
  }
  std::ostringstream out;
  out << path << ": STEP " << (schema.empty() ? "(no schema)" : schema) << ", unit "
      << (model.sourceUnit.empty() ? "not stated" : model.sourceUnit) << ", " << header.entityCount << " entities, "
      << model.parts.size() << " parts (" << closedCount(model) << " closed), " << triangles
      << " triangles at 0.1 mm, bbox [" << num(b.lo.x) << " " << num(b.lo.y) << " " << num(b.lo.z) << "] ["
      << num(b.hi.x) << " " << num(b.hi.y) << " " << num(b.hi.z) << "] mm\n";
  return out.str();
}

}  // namespace lampyris::cad
