#pragma once
/// \file
/// \brief ParameterMap: the flat `key: value` configuration a plugin (or any component) is
/// created with, parsed from YAML or JSON text, with typed reads and a strict unknown-key check.

#include <map>
#include <set>
#include <stdexcept>
#include <string>

namespace m3plan::config {

/// \brief A configuration is malformed: bad syntax, wrong type, value out of range, unknown key.
/// The message names the key.
class ParameterError : public std::invalid_argument {
 public:
  explicit ParameterError(const std::string& message) : std::invalid_argument(message) {}
};

/// \brief A flat mapping of scalar parameters. Every read marks its key as used, so that
/// `rejectUnused()` can refuse a misspelt key instead of silently ignoring it.
class ParameterMap {
 public:
  ParameterMap() = default;
  /// \brief Parses a YAML (or JSON, a subset of YAML) mapping of scalars; empty or blank text is
  /// an empty map. `context` prefixes every message (e.g. "metric 'manipulability'").
  static ParameterMap parse(const std::string& text, const std::string& context);

  /// \brief The value of `key`, or `fallback` when absent; throws ParameterError when present but
  /// not a finite number.
  double number(const std::string& key, double fallback);
  /// \brief An integer value (no fractional part), or `fallback`.
  int integer(const std::string& key, int fallback);
  /// \brief true/false (also yes/no, on/off as YAML allows), or `fallback`.
  bool flag(const std::string& key, bool fallback);
  /// \brief The text of `key`, or `fallback`.
  std::string text(const std::string& key, const std::string& fallback);
  /// \brief Whether `key` is present (does not mark it as used).
  bool has(const std::string& key) const { return values_.count(key) != 0; }
  /// \brief Throws ParameterError naming every key that no read asked for, with the keys that
  /// were read (the valid ones).
  void rejectUnused() const;
  /// \brief Throws ParameterError "<context>: <key>: <what>".
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  /// \brief Throws ParameterError "<context>: <message>".
  [[noreturn]] void fail(const std::string& message) const;

 private:
  std::string context_;
  std::map<std::string, std::string> values_;
  std::set<std::string> used_;
};

}  // namespace m3plan::config
