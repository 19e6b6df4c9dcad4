#include "octree_file_check.hpp"

#include <cmath>
#include <cstring>
#include <sstream>
#include <vector>

namespace m3plan::world::detail {
namespace {

constexpr std::string_view kBinaryHeader = "# Octomap OcTree binary file";
constexpr std::string_view kFullHeader = "# Octomap OcTree file";
constexpr int kTreeDepth = 16;  // OctoMap's fixed depth: leaves at depth 16

/// Walks OctoMap's recursive node grammar iteratively (explicit stack: bounded memory).
class NodeWalker {
 public:
  NodeWalker(std::string_view data, bool binary, std::uint64_t maxNodes)
      : data_(data), binary_(binary), maxNodes_(maxNodes) {}

  std::string walk(std::uint64_t& nodeCount) {
    // Each stack entry: depth of a node whose record is next in the stream.
    std::vector<int> pending{0};
    std::size_t pos = 0;
    nodeCount = 0;
    while (!pending.empty()) {
      const int depth = pending.back();
      pending.pop_back();
      if (++nodeCount > maxNodes_) return "more than " + std::to_string(maxNodes_) + " nodes";
      std::vector<int> children;
      if (binary_) {
        // Inner node record: two bytes, 2 bits per child: 01 occupied leaf, 10 free leaf,
        // 11 inner child (its record follows, depth-first, children 0–3 then 4–7 — OctoMap reads
        // the first byte's inner children before the second byte).
        if (pos + 2 > data_.size()) return "truncated: node data ends at byte " + std::to_string(pos);
        const auto b0 = static_cast<unsigned char>(data_[pos]), b1 = static_cast<unsigned char>(data_[pos + 1]);
        pos += 2;
        int inner0 = 0, inner1 = 0;
        for (int i = 0; i < 4; ++i) {
          const bool lo0 = b0 >> (2 * i) & 1, hi0 = b0 >> (2 * i + 1) & 1;
          const bool lo1 = b1 >> (2 * i) & 1, hi1 = b1 >> (2 * i + 1) & 1;
          inner0 += lo0 && hi0;
          inner1 += lo1 && hi1;
          // Leaves count as nodes too.
          nodeCount += (lo0 != hi0) + (lo1 != hi1);
        }
        if ((inner0 + inner1) > 0 && depth + 1 >= kTreeDepth) {
          return "corrupt: a node at depth " + std::to_string(depth + 1) + " has children (maximum depth 16)";
        }
        if (nodeCount > maxNodes_) return "more than " + std::to_string(maxNodes_) + " nodes";
        // The records of inner children follow in order; push in reverse for depth-first order.
        for (int i = 0; i < inner0 + inner1; ++i) pending.push_back(depth + 1);
      } else {
        // Full node record: float log-odds, then one byte with a bit per existing child.
        if (pos + 5 > data_.size()) return "truncated: node data ends at byte " + std::to_string(pos);
        float value = 0.0f;
        std::memcpy(&value, data_.data() + pos, sizeof value);
        if (!std::isfinite(value)) return "corrupt: node value is not finite at byte " + std::to_string(pos);
        const auto bits = static_cast<unsigned char>(data_[pos + 4]);
        pos += 5;
        int count = 0;
        for (int i = 0; i < 8; ++i) count += bits >> i & 1;
        if (count > 0 && depth + 1 > kTreeDepth) {
          return "corrupt: a node at depth " + std::to_string(depth) + " has children (maximum depth 16)";
        }
        for (int i = 0; i < count; ++i) pending.push_back(depth + 1);
      }
    }
    if (pos != data_.size()) {
      return "corrupt: " + std::to_string(data_.size() - pos) + " bytes after the last node";
    }
    return {};
  }

 private:
  std::string_view data_;
  bool binary_;
  std::uint64_t maxNodes_;
};

}  // namespace

std::string checkOctreeFile(std::string_view bytes, std::uint64_t maxNodes, OctreeFileInfo& info) {
  if (bytes.empty()) return "empty file";
  const auto firstLineEnd = bytes.find('\n');
  if (firstLineEnd == std::string_view::npos) return "not an OctoMap file (no header line)";
  std::string_view first = bytes.substr(0, firstLineEnd);
  if (!first.empty() && first.back() == '\r') first.remove_suffix(1);
  if (first.rfind(kBinaryHeader, 0) == 0) {
    info.binary = true;
  } else if (first.rfind(kFullHeader, 0) == 0) {
    info.binary = false;
  } else {
    return "not an OctoMap file (first line is not '" + std::string(kBinaryHeader) + "' or '" +
           std::string(kFullHeader) + "')";
  }
  // Header: whitespace-separated key/value tokens up to the line holding "data"; comment lines
  // start with '#'.
  std::size_t pos = firstLineEnd + 1;
  bool haveId = false, haveSize = false, haveRes = false;
  while (true) {
    const auto end = bytes.find('\n', pos);
    if (end == std::string_view::npos) return "truncated header (no 'data' line)";
    std::string line(bytes.substr(pos, end - pos));
    pos = end + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::istringstream tokens(line);
    std::string key;
    tokens >> key;
    if (key == "data") break;
    if (key == "id") {
      tokens >> info.id;
      haveId = !info.id.empty();
    } else if (key == "size") {
      long long size = -1;
      if (!(tokens >> size) || size < 0) return "bad header: 'size' is not a non-negative integer";
      info.declaredSize = static_cast<std::uint64_t>(size);
      haveSize = true;
    } else if (key == "res") {
      if (!(tokens >> info.resolution) || !std::isfinite(info.resolution) || info.resolution <= 0.0) {
        return "bad header: 'res' is not a positive number";
      }
      haveRes = true;
    } else {
      return "bad header: unknown key '" + key + "'";
    }
  }
  if (!haveId) return "bad header: no 'id'";
  if (info.id != "OcTree") return "unsupported tree type '" + info.id + "' (only OcTree)";
  if (!haveSize) return "bad header: no 'size'";
  if (!haveRes) return "bad header: no 'res'";
  if (info.declaredSize > maxNodes) {
    return "too large: header declares " + std::to_string(info.declaredSize) + " nodes, the limit is " +
           std::to_string(maxNodes);
  }
  info.dataOffset = pos;
  const std::string_view data = bytes.substr(pos);
  if (info.declaredSize == 0) {
    if (!data.empty()) return "corrupt: header declares 0 nodes but data follows";
    info.nodeCount = 0;
    return {};
  }
  NodeWalker walker(data, info.binary, maxNodes);
  if (auto error = walker.walk(info.nodeCount); !error.empty()) return error;
  if (info.nodeCount != info.declaredSize) {
    return "corrupt: header declares " + std::to_string(info.declaredSize) + " nodes but the data holds " +
           std::to_string(info.nodeCount);
  }
  return {};
}

}  // namespace m3plan::world::detail
