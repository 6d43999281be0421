#pragma once
// The project's one YAML reader: scene files, regulation tables and .fit.yaml go through it.
//
// A mapping is opened with the keys it may hold (YamlMap::from). A key outside them is unknown:
// it is recorded at once in the file's YamlContext with its position and the closest valid key
// ("unknown key 'flux_lumen' (did you mean 'flux_lm'?)"). Every key is marked when read, and
// finish() records the keys a mapping accepts but that were not read (they do not apply beside
// the keys given, as blackbody_k beside peak_nm). A reader ends with YamlContext::check, which
// reports all recorded keys together ahead of any error that came after them: a misspelt key is
// never reported as the missing key it was meant to be.
//
// Every failure is an Error "file:line:col: found X, expected Y" at the node concerned (yaml-cpp
// marks are 0-based, messages 1-based). Numbers must be finite.
#include <yaml-cpp/yaml.h>

#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "lampyris/core/error.h"
#include "lampyris/core/vec.h"

namespace lampyris {

// YAML text or a whole file as a node tree; malformed YAML is "file:line:col: found malformed
// YAML: <what yaml-cpp says>".
Result<YAML::Node> parseYaml(const std::string& text, const std::string& file);
Result<YAML::Node> parseYamlFile(const std::string& path);

// "'text'", "a list", "a mapping", "nothing": what a node is, for "found X" messages.
std::string describeYaml(const YAML::Node& n);

// The keys a mapping may hold, in the order messages list them (string literals: they are
// kept as views).
using YamlKeys = std::vector<std::string_view>;

// One file being read: positions for messages, and the keys found wrong so far.
class YamlContext {
 public:
  explicit YamlContext(std::string file) : file_(std::move(file)) {}
  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] Error error(const YAML::Node& at, const std::string& message) const;

  // `key` (a key node of a mapping) is not among `valid`, or is valid but was not read.
  void addUnknown(const YAML::Node& key, const YamlKeys& valid);
  void addUnused(const YAML::Node& key);
  [[nodiscard]] bool hasKeyProblems() const { return !keys_.empty(); }
  // Every recorded key in one error at the first one in the file; only when hasKeyProblems().
  [[nodiscard]] Error keyProblems() const;

  // The recorded keys when there are any, else `s`: the wrong key comes before what it caused.
  [[nodiscard]] Status check(const Status& s) const;
  template <typename T>
  [[nodiscard]] Result<T> check(Result<T> r) const {
    if (hasKeyProblems()) return keyProblems();
    return r;
  }

 private:
  struct KeyProblem {
    std::string key;
    int line = 0, column = 0;
    std::string suggestion;  // unknown: the closest valid key, or empty
    std::string validKeys;   // unknown: every valid key, for when nothing is close
    bool unused = false;     // valid but not read
  };
  std::string file_;
  std::vector<KeyProblem> keys_;
};

// A YAML mapping whose keys are declared and tracked.
class YamlMap {
 public:
  // Fails unless `node` is a mapping; records its keys outside `keys` as unknown.
  static Result<YamlMap> from(const YAML::Node& node, YamlContext& ctx, const std::string& what, YamlKeys keys);

  [[nodiscard]] bool has(std::string_view key) const;
  [[nodiscard]] YAML::Node node(std::string_view key);  // marks it read; undefined if absent
  [[nodiscard]] const YAML::Node& self() const { return node_; }
  YamlContext& context() { return *ctx_; }
  void ignore(std::string_view key) { mark(key); }  // accepted, not needed by this reader

  // A nested mapping with its own keys; `what` defaults to "'key'". Fails when absent.
  Result<YamlMap> map(std::string_view key, YamlKeys keys);

  // Required unless given a fallback (returned, and the key marked, when the key is absent).
  Result<double> number(std::string_view key);
  Result<double> number(std::string_view key, double fallback);
  Result<double> positive(std::string_view key);
  Result<double> nonNegative(std::string_view key, std::optional<double> fallback = std::nullopt);
  Result<std::string> string(std::string_view key);
  Result<std::string> string(std::string_view key, const std::string& fallback);
  Result<std::vector<std::string>> strings(std::string_view key);  // a list of text
  Result<Vec3d> vec3(std::string_view key);
  Result<Vec3d> vec3(std::string_view key, const Vec3d& fallback);
  Result<std::vector<double>> numbers(std::string_view key, size_t count);
  Result<bool> boolean(std::string_view key, bool fallback);
  Result<long> integer(std::string_view key, long fallback);

  // Records every key present but not read as unused (for mappings read whole).
  void finish();

 private:
  YamlMap(YAML::Node n, YamlContext& ctx, YamlKeys keys) : node_(std::move(n)), ctx_(&ctx), valid_(std::move(keys)) {}
  void mark(std::string_view key);
  [[nodiscard]] YAML::Node at(std::string_view key) const;  // without marking
  Result<YAML::Node> required(std::string_view key);
  // An empty value (`key:` and nothing) has no position of its own in yaml-cpp (its mark is
  // the next token's): its errors are placed at the key.
  template <typename T>
  Result<T> atKeyIfEmpty(std::string_view key, Result<T> r) const {
    if (r.ok() || !at(key).IsNull()) return r;
    Error e = r.error();
    const YAML::Mark m = keyMark(key);
    e.line = m.line + 1;
    e.column = m.column + 1;
    return e;
  }
  [[nodiscard]] YAML::Mark keyMark(std::string_view key) const;
  YAML::Node node_;
  YamlContext* ctx_;
  YamlKeys valid_;
  std::set<std::string, std::less<>> read_;
};

// A node as a finite number, a list of three numbers, text, or a list of text; `what` names it
// in messages ("'radius'", "coef_x").
Result<double> yamlNumber(const YAML::Node& n, const YamlContext& ctx, const std::string& what);
Result<Vec3d> yamlVec3(const YAML::Node& n, const YamlContext& ctx, const std::string& what);
Result<std::string> yamlText(const YAML::Node& n, const YamlContext& ctx, const std::string& what);
Result<std::vector<std::string>> yamlTextList(const YAML::Node& n, const YamlContext& ctx, const std::string& what);
// A mapping whose keys are names chosen by the user (materials, figures): only its kind is checked.
Status yamlDictionary(const YAML::Node& n, const YamlContext& ctx, const std::string& what);

}  // namespace lampyris
