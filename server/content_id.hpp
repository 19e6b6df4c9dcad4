#pragma once
/// \file
/// \brief Content IDs: what the server calls a loaded robot, environment or problem. The same
/// bytes always get the same ID, so loading them again is a no-op and any replica can name them.

#include <string>
#include <string_view>
#include <vector>

namespace m3plan::server {

/// \brief `<kind>-<first 16 hex digits of SHA-256>` over the parts (each length-prefixed, so that
/// moving bytes from one part to the next changes the ID). E.g. "robot-3f2a9c0d1e4b5a67".
std::string contentId(std::string_view kind, const std::vector<std::string_view>& parts);

}  // namespace m3plan::server
