#pragma once
/// \file
/// \brief The value of the redundancy metric f_RC,i with its three factors (paper, Eq. (16)).

namespace m3plan::redundancy {

/// \brief f_RC,i = μ · F · B and its factors, each in [0, 1] (1 = best).
struct MetricValue {
  /// \brief f_RC,i; for metrics that are not a product, still in [0, 1].
  double value = 0.0;
  /// \brief μ: arm manipulability relative to its maximum.
  double dexterity = 0.0;
  /// \brief F: closeness of the base to its place in the team's formation.
  double formation = 0.0;
  /// \brief B: base clearance from ground obstacles relative to a safe distance.
  double clearance = 0.0;
  /// \brief False when the metric could not be evaluated (e.g. it threw or produced NaN); such a
  /// configuration is treated as invalid.
  bool ok = true;
};

}  // namespace m3plan::redundancy
