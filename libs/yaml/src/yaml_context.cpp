#include <algorithm>
#include <utility>

#include "lampyris/core/text.h"
#include "lampyris/yaml/closest_key.h"
#include "lampyris/yaml/yaml_reader.h"

namespace lampyris {

namespace {

int oneBased(int zeroBased) { return zeroBased >= 0 ? zeroBased + 1 : 0; }

std::string joined(const YamlKeys& keys) {
  std::string out;
  for (std::string_view k : keys) out += (out.empty() ? "" : ", ") + std::string(k);
  return out;
}

// The first line (1-based) whose indentation holds a tab, and its column; {0, 0} when none.
std::pair<int, int> tabInIndentation(const std::string& text) {
  int line = 1;
  for (size_t start = 0; start < text.size(); ++line) {
    const size_t end = std::min(text.find('\n', start), text.size());
    for (size_t i = start; i < end && (text[i] == ' ' || text[i] == '\t'); ++i)
      if (text[i] == '\t') return {line, int(i - start) + 1};
    start = end + 1;
  }
  return {0, 0};
}

}  // namespace

Result<YAML::Node> parseYaml(const std::string& text, const std::string& file) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    // yaml-cpp reports a tab in the indentation as a map or list it cannot close; say what it is.
    if (const auto [line, column] = tabInIndentation(text); line > 0)
      return Error{file, line, column,
                   "found a tab in the indentation, expected spaces (YAML does not allow tabs there)"};
    return Error{file, oneBased(e.mark.line), oneBased(e.mark.column), "found malformed YAML: " + e.msg};
  }
}

Result<YAML::Node> parseYamlFile(const std::string& path) {
  LAMPYRIS_ASSIGN_OR_RETURN(const std::string text, readWholeFile(path));
  return parseYaml(text, path);
}

std::string describeYaml(const YAML::Node& n) {
  if (!n.IsDefined()) return "nothing";
  switch (n.Type()) {
    case YAML::NodeType::Null:
      return "nothing";
    case YAML::NodeType::Scalar:
      return "'" + n.Scalar() + "'";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a mapping";
    default:
      return "nothing";
  }
}

Error YamlContext::error(const YAML::Node& at, const std::string& message) const {
  const YAML::Mark m = at.IsDefined() ? at.Mark() : YAML::Mark::null_mark();
  return Error{file_, oneBased(m.line), oneBased(m.column), message};
}

void YamlContext::addUnknown(const YAML::Node& key, const YamlKeys& valid) {
  const std::string k = key.IsScalar() ? key.Scalar() : describeYaml(key);
  const auto near = closestKey(k, valid);
  keys_.push_back({k, oneBased(key.Mark().line), oneBased(key.Mark().column), near ? std::string(*near) : "",
                   joined(valid), false});
}

void YamlContext::addUnused(const YAML::Node& key) {
  keys_.push_back({key.Scalar(), oneBased(key.Mark().line), oneBased(key.Mark().column), "", "", true});
}

// One key: "unknown key 'flux_lumen' (did you mean 'flux_lm'?)", "unknown key 'colour', expected
// one of ...", "key 'view' not used: it does not apply beside the other keys given". Several:
// "unknown keys 'a' (line 3, did you mean 'b'?), 'c' (line 9); keys not used: 'd' (line 12)".
Error YamlContext::keyProblems() const {
  std::vector<KeyProblem> sorted = keys_;
  std::stable_sort(sorted.begin(), sorted.end(), [](const KeyProblem& a, const KeyProblem& b) {
    return a.line != b.line ? a.line < b.line : a.column < b.column;
  });
  const KeyProblem& first = sorted.front();
  std::string message;
  if (sorted.size() == 1) {
    message = first.unused ? "key '" + first.key + "' not used: it does not apply beside the other keys given"
              : !first.suggestion.empty() ? "unknown key '" + first.key + "' (did you mean '" + first.suggestion + "'?)"
                                          : "unknown key '" + first.key + "', expected one of " + first.validKeys;
    return Error{file_, first.line, first.column, message};
  }
  std::string unknown, unused;
  size_t unknownCount = 0;
  for (const KeyProblem& p : sorted) {
    std::string& list = p.unused ? unused : unknown;
    list += (list.empty() ? "'" : ", '") + p.key + "' (line " + std::to_string(p.line);
    if (!p.suggestion.empty()) list += ", did you mean '" + p.suggestion + "'?";
    list += ")";
    unknownCount += p.unused ? 0 : 1;
  }
  if (!unknown.empty()) message = (unknownCount > 1 ? "unknown keys " : "unknown key ") + unknown;
  if (!unused.empty())
    message += (message.empty() ? "" : "; ") + std::string(sorted.size() - unknownCount > 1 ? "keys" : "key") +
               " not used beside the other keys given: " + unused;
  return Error{file_, first.line, first.column, message};
}

Status YamlContext::check(const Status& s) const {
  if (hasKeyProblems()) return keyProblems();
  return s;
}

}  // namespace lampyris
