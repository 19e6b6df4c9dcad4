#pragma once
/// \file
/// \brief What the fuzz targets share: splitting an input into NUL-separated parts, the source
/// tree's shipped models, and the rule that only a documented error may leave a target.

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>

namespace m3plan::fuzz {

/// \brief Reads an input as NUL-terminated fields and length-prefixed byte runs, so a multi-file
/// input (a description, its URDF, binary meshes) stays readable text where it is text. Past the
/// end every field is empty.
class FieldReader {
 public:
  FieldReader(const unsigned char* data, std::size_t size) : rest_(reinterpret_cast<const char*>(data), size) {}
  bool atEnd() const { return rest_.empty(); }
  /// \brief Up to the next NUL (skipped) or the end.
  std::string field() {
    const std::size_t end = rest_.find('\0');
    std::string value(rest_.substr(0, end));
    rest_ = end == std::string_view::npos ? std::string_view() : rest_.substr(end + 1);
    return value;
  }
  /// \brief A field holding a decimal length (digits only, at most 9), then that many bytes
  /// (fewer at the end) and the NUL after them.
  std::string lengthPrefixed() {
    std::size_t n = 0;
    for (const char c : field().substr(0, 9)) {
      if (c >= '0' && c <= '9') n = n * 10 + static_cast<std::size_t>(c - '0');
    }
    n = std::min(n, rest_.size());
    std::string value(rest_.substr(0, n));
    rest_.remove_prefix(n);
    if (!rest_.empty() && rest_.front() == '\0') rest_.remove_prefix(1);
    return value;
  }

 private:
  std::string_view rest_;
};

/// \brief The source tree (the shipped robots and scenes the targets preload).
inline std::filesystem::path sourceDirectory() {
  if (const char* dir = std::getenv("M3PLAN_SOURCE_DIR"); dir && *dir) return dir;
  return M3PLAN_SOURCE_DIR;
}

/// \brief With M3PLAN_FUZZ_VERBOSE set, a target prints each input's outcome (to see what seeds reach).
inline void outcome(const std::string& what) {
  static const bool verbose = std::getenv("M3PLAN_FUZZ_VERBOSE") != nullptr;
  if (verbose) std::fprintf(stderr, "outcome: %s\n", what.c_str());
}

/// \brief Ends the run as a finding: an input made the code under test break its contract
/// (an undocumented exception type, an INTERNAL error). libFuzzer saves the input.
[[noreturn]] inline void contractBroken(const std::string& what) {
  std::fprintf(stderr, "fuzz target: contract broken: %s\n", what.c_str());
  std::abort();
}

}  // namespace m3plan::fuzz
