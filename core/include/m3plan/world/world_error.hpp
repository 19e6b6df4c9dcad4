#pragma once
/// \file
/// \brief The error raised when an environment or a problem file cannot be used.

#include <stdexcept>
#include <string>

namespace m3plan::world {

/// \brief An environment (octree file, primitives) or a problem file is unusable; the message
/// names the file, the key or robot at fault, and why.
class WorldError : public std::runtime_error {
 public:
  explicit WorldError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace m3plan::world
