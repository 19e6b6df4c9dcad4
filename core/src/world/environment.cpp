#include "m3plan/world/environment.hpp"

#include <octomap/OcTree.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "m3plan/world/world_error.hpp"
#include "octree_file_check.hpp"

namespace m3plan::world {
namespace {

Eigen::AlignedBox3d defaultWorkspace(const octomap::OcTree& tree) {
  double x0 = 0, y0 = 0, z0 = 0, x1 = 0, y1 = 0, z1 = 0;
  if (tree.size() == 0) return Eigen::AlignedBox3d(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  tree.getMetricMin(x0, y0, z0);
  tree.getMetricMax(x1, y1, z1);
  return Eigen::AlignedBox3d(Eigen::Vector3d(x0, y0, std::min(0.0, z0)), Eigen::Vector3d(x1, y1, z1));
}

}  // namespace

Environment::Environment(std::shared_ptr<const octomap::OcTree> octree, Eigen::AlignedBox3d workspace,
                         std::string source)
    : octree_(std::move(octree)), resolution_(octree_->getResolution()), source_(std::move(source)) {
  workspace_ = workspace.isEmpty() ? defaultWorkspace(*octree_) : workspace;
  for (auto it = octree_->begin_leafs(), end = octree_->end_leafs(); it != end; ++it) {
    if (octree_->isNodeOccupied(*it)) ++occupiedLeaves_;
  }
}

bool Environment::isOccupied(const Eigen::Vector3d& p) const {
  const octomap::OcTreeNode* node = octree_->search(p.x(), p.y(), p.z());
  return node != nullptr && octree_->isNodeOccupied(node);
}

std::shared_ptr<const Environment> loadEnvironmentFile(const std::filesystem::path& path,
                                                       const Eigen::AlignedBox3d& workspace,
                                                       const EnvironmentLimits& limits) {
  const std::string name = path.string();
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(path, ec);
  if (ec) throw WorldError(name + ": cannot read octree file: " + ec.message());
  if (bytes > limits.maxFileBytes) {
    throw WorldError(name + ": octree file is too large (" + std::to_string(bytes) + " bytes, limit " +
                     std::to_string(limits.maxFileBytes) + ")");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw WorldError(name + ": cannot open octree file");
  std::string content(static_cast<std::size_t>(bytes), '\0');
  in.read(content.data(), static_cast<std::streamsize>(bytes));
  if (in.gcount() != static_cast<std::streamsize>(bytes)) throw WorldError(name + ": short read of octree file");
  return loadEnvironmentBytes(content, name, workspace, limits);
}

std::shared_ptr<const Environment> loadEnvironmentBytes(const std::string& content, const std::string& name,
                                                        const Eigen::AlignedBox3d& workspace,
                                                        const EnvironmentLimits& limits) {
  if (content.size() > limits.maxFileBytes) {
    throw WorldError(name + ": octree is too large (" + std::to_string(content.size()) + " bytes, limit " +
                     std::to_string(limits.maxFileBytes) + ")");
  }
  detail::OctreeFileInfo info;
  if (const auto error = detail::checkOctreeFile(content, limits.maxNodes, info); !error.empty()) {
    throw WorldError(name + ": invalid octree file: " + error);
  }
  if (info.resolution < limits.minResolution || info.resolution > limits.maxResolution) {
    throw WorldError(name + ": octree resolution " + std::to_string(info.resolution) + " m is outside [" +
                     std::to_string(limits.minResolution) + ", " + std::to_string(limits.maxResolution) + "]");
  }
  std::istringstream stream(content);
  std::shared_ptr<octomap::OcTree> tree;
  if (info.binary) {
    tree = std::make_shared<octomap::OcTree>(info.resolution);
    if (!tree->readBinary(stream)) throw WorldError(name + ": OctoMap could not read the binary octree");
  } else {
    std::unique_ptr<octomap::AbstractOcTree> abstract(octomap::AbstractOcTree::read(stream));
    auto* concrete = dynamic_cast<octomap::OcTree*>(abstract.get());
    if (!concrete) throw WorldError(name + ": OctoMap could not read the octree");
    abstract.release();
    tree.reset(concrete);
  }
  return std::make_shared<const Environment>(std::move(tree), workspace, name);
}

std::shared_ptr<const Environment> buildEnvironment(const std::vector<ObstaclePrimitive>& obstacles,
                                                    double resolution, const Eigen::AlignedBox3d& workspace,
                                                    const std::string& source) {
  if (!(resolution > 0.0) || !std::isfinite(resolution)) throw WorldError(source + ": resolution must be > 0");
  // Only the part of an obstacle near the workspace can meet a robot (bases stay inside it, arms
  // reach less than kObstacleClipMargin beyond), and the voxels visited are counted before any is
  // set: a huge obstacle or a fine resolution is refused, not rasterised for hours (found by
  // tests/fuzz/problem_fuzzer).
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> regions;
  double voxels = 0.0;
  for (const auto& obstacle : obstacles) {
    Eigen::Vector3d lo, hi;
    obstacle.bounds(lo, hi);
    if (!workspace.isEmpty()) {
      lo = lo.cwiseMax((workspace.min().array() - kObstacleClipMargin).matrix());
      hi = hi.cwiseMin((workspace.max().array() + kObstacleClipMargin).matrix());
    }
    if (!lo.allFinite() || !hi.allFinite()) throw WorldError(source + ": an obstacle's extent is not finite");
    if ((hi.array() < lo.array()).any()) {
      regions.emplace_back(lo, hi);  // outside the clipped region: nothing to visit
      continue;
    }
    voxels += ((hi / resolution).array().floor() - (lo / resolution).array().floor() + 1.0).prod();
    if (voxels > kMaxRasterVoxels) {
      throw WorldError(source + ": the obstacles cover more than " + std::to_string(static_cast<long>(kMaxRasterVoxels)) +
                       " voxels at resolution " + std::to_string(resolution) +
                       " m; use a coarser resolution or smaller obstacles");
    }
    regions.emplace_back(lo, hi);
  }
  auto tree = std::make_shared<octomap::OcTree>(resolution);
  for (std::size_t k = 0; k < obstacles.size(); ++k) {
    const auto& obstacle = obstacles[k];
    const auto& [lo, hi] = regions[k];
    // Visit the voxel centres of the bounding box: voxel k spans [k·res, (k+1)·res).
    const auto first = [&](double v) { return static_cast<long>(std::floor(v / resolution)); };
    if ((hi.array() < lo.array()).any()) continue;
    for (long ix = first(lo.x()); ix <= first(hi.x()); ++ix) {
      for (long iy = first(lo.y()); iy <= first(hi.y()); ++iy) {
        for (long iz = first(lo.z()); iz <= first(hi.z()); ++iz) {
          const Eigen::Vector3d c((static_cast<double>(ix) + 0.5) * resolution,
                                  (static_cast<double>(iy) + 0.5) * resolution,
                                  (static_cast<double>(iz) + 0.5) * resolution);
          if (obstacle.contains(c)) tree->updateNode(octomap::point3d(c.x(), c.y(), c.z()), true, true);
        }
      }
    }
  }
  tree->updateInnerOccupancy();
  tree->toMaxLikelihood();
  tree->prune();
  return std::make_shared<const Environment>(std::move(tree), workspace, source);
}

void writeBinaryOctree(const Environment& environment, const std::filesystem::path& path) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw WorldError(path.string() + ": cannot open for writing");
  if (!environment.octree()->writeBinaryConst(out) || !out.flush()) {
    throw WorldError(path.string() + ": failed to write the octree");
  }
}

}  // namespace m3plan::world
