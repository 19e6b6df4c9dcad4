#include "m3plan/config/parameter_map.hpp"

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace m3plan::config {

ParameterMap ParameterMap::parse(const std::string& text, const std::string& context) {
  ParameterMap map;
  map.context_ = context;
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) return map;
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ParameterError(context + ": invalid configuration at line " + std::to_string(e.mark.line + 1) + ": " +
                         e.msg);
  }
  if (root.IsNull()) return map;
  if (!root.IsMap()) throw ParameterError(context + ": the configuration must be a mapping of key: value");
  for (const auto& entry : root) {
    const auto key = entry.first.as<std::string>();
    if (!entry.second.IsScalar()) throw ParameterError(context + ": " + key + ": must be a single value");
    map.values_[key] = entry.second.Scalar();
  }
  return map;
}

void ParameterMap::fail(const std::string& key, const std::string& what) const {
  throw ParameterError(context_ + ": " + key + ": " + what);
}

void ParameterMap::fail(const std::string& message) const { throw ParameterError(context_ + ": " + message); }

double ParameterMap::number(const std::string& key, double fallback) {
  used_.insert(key);
  const auto it = values_.find(key);
  if (it == values_.end()) return fallback;
  const char* begin = it->second.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  if (end == begin || *end != '\0' || errno == ERANGE || !std::isfinite(v)) {
    fail(key, "expected a finite number, got '" + it->second + "'");
  }
  return v;
}

int ParameterMap::integer(const std::string& key, int fallback) {
  const double v = number(key, fallback);
  if (v != std::floor(v) || std::abs(v) > 2.0e9) fail(key, "expected an integer, got '" + values_.at(key) + "'");
  return static_cast<int>(v);
}

bool ParameterMap::flag(const std::string& key, bool fallback) {
  used_.insert(key);
  const auto it = values_.find(key);
  if (it == values_.end()) return fallback;
  const std::string& s = it->second;
  if (s == "true" || s == "True" || s == "yes" || s == "on") return true;
  if (s == "false" || s == "False" || s == "no" || s == "off") return false;
  fail(key, "expected true or false, got '" + s + "'");
}

std::string ParameterMap::text(const std::string& key, const std::string& fallback) {
  used_.insert(key);
  const auto it = values_.find(key);
  return it == values_.end() ? fallback : it->second;
}

void ParameterMap::rejectUnused() const {
  std::string unknown;
  for (const auto& [key, value] : values_) {
    if (!used_.count(key)) unknown += (unknown.empty() ? "'" : ", '") + key + "'";
  }
  if (unknown.empty()) return;
  std::string valid;
  for (const auto& key : used_) valid += (valid.empty() ? "" : ", ") + key;
  throw ParameterError(context_ + ": unknown parameter " + unknown + " (valid: " + (valid.empty() ? "none" : valid) +
                       ")");
}

}  // namespace m3plan::config
