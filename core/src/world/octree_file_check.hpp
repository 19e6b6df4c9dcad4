#pragma once
// Structural check of OctoMap files before OctoMap parses them. OctoMap's readers trust their
// input: a truncated stream leaves bytes uninitialised and a corrupt one can recurse or allocate
// without bound. This walks the same grammar over the bytes and refuses anything inconsistent.

#include <cstdint>
#include <string>
#include <string_view>

namespace m3plan::world::detail {

/// \brief What a structurally valid octree file declares.
struct OctreeFileInfo {
  bool binary = true;          ///< `.bt` grammar (else `.ot`)
  std::string id;              ///< tree type, "OcTree" expected
  double resolution = 0.0;     ///< [m]
  std::uint64_t declaredSize = 0;  ///< node count in the header
  std::uint64_t nodeCount = 0;     ///< nodes found in the data
  std::size_t dataOffset = 0;      ///< first data byte
};

/// \brief Checks `bytes` as a `.bt` or `.ot` file (decided by its first line). Returns an empty
/// string and fills `info` when valid, else a message saying what is wrong.
std::string checkOctreeFile(std::string_view bytes, std::uint64_t maxNodes, OctreeFileInfo& info);

}  // namespace m3plan::world::detail
