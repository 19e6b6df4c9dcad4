#pragma once
/// \file
/// \brief The error raised when a robot model or description cannot be loaded.

#include <stdexcept>
#include <string>

namespace m3plan::model {

/// \brief A robot model, URDF or description file is unusable. The message names the file and
/// the element at fault (link, joint, key) so that a user can fix it without a debugger.
class ModelError : public std::runtime_error {
 public:
  explicit ModelError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace m3plan::model
