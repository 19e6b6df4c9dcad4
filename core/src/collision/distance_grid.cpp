#include "m3plan/collision/distance_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace m3plan::collision {
namespace {

constexpr double kFar = std::numeric_limits<double>::infinity();

/// 1-D squared distance transform of f (Felzenszwalb–Huttenlocher lower envelope of parabolas),
/// built from finite entries only so that "no obstacle on this line" stays exactly infinite.
void transformLine(const double* f, int n, double* out, std::vector<int>& v, std::vector<double>& z) {
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (!std::isfinite(f[q])) continue;
    double s = -kFar;
    while (k >= 0) {
      const int p = v[static_cast<std::size_t>(k)];
      s = ((f[q] + double(q) * q) - (f[p] + double(p) * p)) / (2.0 * (q - p));
      if (s > z[static_cast<std::size_t>(k)]) break;
      --k;
    }
    ++k;
    v[static_cast<std::size_t>(k)] = q;
    z[static_cast<std::size_t>(k)] = k == 0 ? -kFar : s;
  }
  if (k < 0) {
    std::fill(out, out + n, kFar);
    return;
  }
  int j = 0;
  for (int q = 0; q < n; ++q) {
    while (j < k && z[static_cast<std::size_t>(j + 1)] <= q) ++j;
    const int p = v[static_cast<std::size_t>(j)];
    out[q] = double(q - p) * (q - p) + f[p];
  }
}

}  // namespace

DistanceGrid::DistanceGrid(Eigen::Vector3d origin, double cellSize, Eigen::Vector3i dims,
                           const std::vector<std::uint8_t>& occupied)
    : origin_(std::move(origin)), cell_(cellSize), dims_(dims) {
  const long nx = dims.x(), ny = dims.y(), nz = dims.z();
  const auto total = static_cast<std::size_t>(nx * ny * nz);
  // Squared distances in cell units stay integers below 2^24, exact in float.
  std::vector<float> squared(total);
  for (std::size_t i = 0; i < total; ++i) squared[i] = occupied[i] ? 0.0f : std::numeric_limits<float>::infinity();

  const long longest = std::max({nx, ny, nz});
  std::vector<double> line(static_cast<std::size_t>(longest)), result(line.size());
  std::vector<int> v(line.size());
  std::vector<double> z(line.size() + 1);
  auto pass = [&](long count, long stride, long outerA, long strideA, long outerB, long strideB) {
    for (long b = 0; b < outerB; ++b) {
      for (long a = 0; a < outerA; ++a) {
        const long base = a * strideA + b * strideB;
        for (long i = 0; i < count; ++i) line[static_cast<std::size_t>(i)] = static_cast<double>(squared[static_cast<std::size_t>(base + i * stride)]);
        transformLine(line.data(), static_cast<int>(count), result.data(), v, z);
        for (long i = 0; i < count; ++i) {
          squared[static_cast<std::size_t>(base + i * stride)] = static_cast<float>(result[static_cast<std::size_t>(i)]);
        }
      }
    }
  };
  pass(nx, 1, ny, nx, nz, nx * ny);       // along x
  pass(ny, nx, nx, 1, nz, nx * ny);       // along y
  if (nz > 1) pass(nz, nx * ny, nx, 1, ny, nx);  // along z
  for (float& d : squared) {
    d = std::isfinite(d) ? static_cast<float>(std::sqrt(static_cast<double>(d)) * cell_) : std::numeric_limits<float>::max();
  }
  distance_ = std::move(squared);
}

double DistanceGrid::boundaryDistance(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d rel = p - origin_;
  const Eigen::Vector3d extent = dims_.cast<double>() * cell_;
  double d = std::min(rel.x(), extent.x() - rel.x());
  d = std::min(d, std::min(rel.y(), extent.y() - rel.y()));
  if (dims_.z() > 1) d = std::min(d, std::min(rel.z(), extent.z() - rel.z()));
  return d;
}

double DistanceGrid::nearest(const Eigen::Vector3d& p) const {
  bool unused = false;
  return nearest(p, unused);
}

double DistanceGrid::nearest(const Eigen::Vector3d& p, bool& insideOccupied) const {
  insideOccupied = false;
  if (distance_.empty()) return 0.0;
  const double edge = boundaryDistance(p);
  if (!(edge > 0.0)) return 0.0;
  const Eigen::Vector3d rel = (p - origin_) / cell_;  // within (0, dims): edge > 0
  const int i = std::min(static_cast<int>(rel.x()), dims_.x() - 1);
  const int j = std::min(static_cast<int>(rel.y()), dims_.y() - 1);
  const bool flat = dims_.z() == 1;
  const int k = flat ? 0 : std::min(static_cast<int>(rel.z()), dims_.z() - 1);
  const double d = at(i, j, k);
  if (d == 0.0) {
    const auto awayFromFaces = [](double u) {
      const double within = u - std::floor(u);
      return within >= 1e-6 && within <= 1.0 - 1e-6;
    };
    insideOccupied = awayFromFaces(rel.x()) && awayFromFaces(rel.y()) && (flat || awayFromFaces(rel.z()));
  }
  return std::min(d, edge);
}

double DistanceGrid::bilinear2d(double x, double y) const {
  if (distance_.empty()) return 0.0;
  // boundaryDistance() in the plane, inline: this is the base clearance's inner loop.
  const double rx = x - origin_.x(), ry = y - origin_.y();
  const double edge = std::min(std::min(rx, dims_.x() * cell_ - rx), std::min(ry, dims_.y() * cell_ - ry));
  if (!(edge > 0.0)) return std::min(edge, 0.0);
  // Sample points are cell centres. Inside the grid u, w > -0.5, where truncation equals floor
  // after the clamp to 0.
  const double u = rx / cell_ - 0.5, w = ry / cell_ - 0.5;
  const int i0 = std::min(std::max(static_cast<int>(u), 0), dims_.x() - 1);
  const int j0 = std::min(std::max(static_cast<int>(w), 0), dims_.y() - 1);
  const int i1 = std::min(i0 + 1, dims_.x() - 1), j1 = std::min(j0 + 1, dims_.y() - 1);
  const double fu = std::clamp(u - i0, 0.0, 1.0), fw = std::clamp(w - j0, 0.0, 1.0);
  const auto row0 = static_cast<std::size_t>(j0) * static_cast<std::size_t>(dims_.x());
  const auto row1 = static_cast<std::size_t>(j1) * static_cast<std::size_t>(dims_.x());
  const auto value = [this](std::size_t index) { return static_cast<double>(distance_[index]); };
  const double d00 = value(row0 + static_cast<std::size_t>(i0)), d10 = value(row0 + static_cast<std::size_t>(i1));
  const double d01 = value(row1 + static_cast<std::size_t>(i0)), d11 = value(row1 + static_cast<std::size_t>(i1));
  const double d = (1 - fu) * (1 - fw) * d00 + fu * (1 - fw) * d10 + (1 - fu) * fw * d01 + fu * fw * d11;
  return std::min(d, edge);
}

}  // namespace m3plan::collision
