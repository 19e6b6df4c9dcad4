#pragma once
/// \file
/// \brief The carried object: a rigid box (Assumption 1 of the paper: rigid, geometry known).

#include <Eigen/Core>
#include <string>

namespace m3plan::model {

/// \brief A rigid box-shaped object, centred on its frame O_obj.
struct ObjectModel {
  /// \brief Largest accepted extent of an object [m] (problem files, standalone resolves).
  static constexpr double kMaxExtent = 100.0;
  /// \brief Name used in messages.
  std::string name = "object";
  /// \brief Full extents along the object's x, y, z [m], each in (0, kMaxExtent].
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
};

}  // namespace m3plan::model
