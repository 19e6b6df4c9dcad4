#pragma once
// Strict reading of m3plan's YAML files: every message starts with "<file>: " and names the key
// ("base.footprint.length"), unknown keys are errors, numbers must be finite. Internal to core.

#include <yaml-cpp/yaml.h>

#include <array>
#include <cmath>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace m3plan::io {

/// \brief Reads values out of a parsed YAML tree and throws `Error` (constructible from a
/// string) with a precise message on any mismatch.
template <typename Error>
class YamlReader {
 public:
  explicit YamlReader(std::string source) : source_(std::move(source)) {}

  const std::string& source() const { return source_; }

  [[noreturn]] void fail(const std::string& what) const { throw Error(source_ + ": " + what); }

  /// Parses text, mapping syntax errors to a message with the line number.
  YAML::Node parse(const std::string& text) const {
    try {
      return YAML::Load(text);
    } catch (const YAML::Exception& e) {
      fail("invalid YAML at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
    }
  }

  void rejectUnknownKeys(const YAML::Node& map, const std::string& where, const std::set<std::string>& known) const {
    for (const auto& entry : map) {
      const auto key = entry.first.as<std::string>();
      if (!known.count(key)) {
        std::string list;
        for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
        fail("unknown key '" + key + "' in " + where + " (expected one of: " + list + ")");
      }
    }
  }

  YAML::Node requireMap(const YAML::Node& parent, const std::string& key, const std::string& where) const {
    const YAML::Node node = parent[key];
    if (!node) fail("missing required key '" + where + key + "'");
    if (!node.IsMap()) fail("'" + where + key + "' must be a mapping");
    return node;
  }

  YAML::Node requireNode(const YAML::Node& parent, const std::string& key, const std::string& where) const {
    const YAML::Node node = parent[key];
    if (!node) fail("missing required key '" + where + key + "'");
    return node;
  }

  std::string requireString(const YAML::Node& parent, const std::string& key, const std::string& where) const {
    return asString(requireNode(parent, key, where), where + key);
  }

  std::string asString(const YAML::Node& node, const std::string& what) const {
    if (!node.IsScalar()) fail("'" + what + "' must be a string");
    auto value = node.as<std::string>();
    if (value.empty()) fail("'" + what + "' must not be empty");
    return value;
  }

  double asNumber(const YAML::Node& node, const std::string& what) const {
    double value = 0.0;
    if (!node.IsScalar() || !YAML::convert<double>::decode(node, value)) fail("'" + what + "' must be a number");
    if (!std::isfinite(value)) fail("'" + what + "' must be finite");
    return value;
  }

  double number(const YAML::Node& parent, const std::string& key, const std::string& where,
                std::optional<double> fallback = std::nullopt) const {
    const YAML::Node node = parent[key];
    if (!node) {
      if (!fallback) fail("missing required key '" + where + key + "'");
      return *fallback;
    }
    return asNumber(node, where + key);
  }

  double positive(const YAML::Node& parent, const std::string& key, const std::string& where,
                  std::optional<double> fallback = std::nullopt) const {
    if (!parent[key] && fallback) return *fallback;
    const double value = number(parent, key, where);
    if (value <= 0.0) fail("'" + where + key + "' must be > 0 (got " + parent[key].template as<std::string>() + ")");
    return value;
  }

  std::vector<double> numbers(const YAML::Node& node, const std::string& what, std::optional<std::size_t> size = {}) const {
    if (!node.IsSequence()) fail("'" + what + "' must be a list of numbers");
    if (size && node.size() != *size) {
      fail("'" + what + "' must have " + std::to_string(*size) + " values (got " + std::to_string(node.size()) + ")");
    }
    std::vector<double> out;
    for (std::size_t i = 0; i < node.size(); ++i) out.push_back(asNumber(node[i], what + "[" + std::to_string(i) + "]"));
    return out;
  }

  std::vector<std::string> strings(const YAML::Node& node, const std::string& what) const {
    if (!node.IsSequence()) fail("'" + what + "' must be a list of names");
    std::vector<std::string> out;
    for (std::size_t i = 0; i < node.size(); ++i) out.push_back(asString(node[i], what + "[" + std::to_string(i) + "]"));
    return out;
  }

 private:
  std::string source_;
};

}  // namespace m3plan::io
