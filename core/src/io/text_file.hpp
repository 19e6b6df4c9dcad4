#pragma once
// Whole-file reads for m3plan's small text inputs (YAML, URDF). Internal to core.

#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

namespace m3plan::io {

/// \brief The file's content, or nothing when it cannot be opened.
inline std::optional<std::string> readTextFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace m3plan::io
