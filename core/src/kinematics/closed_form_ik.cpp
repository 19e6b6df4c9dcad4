#include "m3plan/kinematics/closed_form_ik.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "m3plan/kinematics/forward_kinematics.hpp"

namespace m3plan::kinematics {
namespace {

constexpr int kJoints = 6;
/// Sine of the angle under which two axes count as parallel, and the distance [m] under which two
/// axes count as meeting: URDF angles in 16 digits leave ~1e-16.
constexpr double kParallel = 1e-9;
constexpr double kMeet = 1e-9;
/// Below this a subproblem's data leaves its angle undetermined (a singularity).
constexpr double kDegenerate = 1e-6;

/// The product-of-exponentials data of the arm at q_a = 0 with the base fixed: joint k's unit axis
/// ω_k, a point on it, and the tip pose M, all in the world.
struct ZeroPose {
  std::array<Eigen::Vector3d, kJoints> axis;
  std::array<Eigen::Vector3d, kJoints> point;
  Pose tip;
};

/// What the subproblems need beyond ZeroPose.
struct UrStructure {
  Eigen::Vector3d n;  ///< direction of axes 2–4 (axis 2's)
  double sign3 = 1.0;  ///< axis 3 = sign3 · n
  double sign4 = 1.0;  ///< axis 4 = sign4 · n
  Eigen::Vector3d wrist;  ///< W₀, where axes 5 and 6 meet
};

ZeroPose zeroPose(const model::RobotModel& model, const Eigen::Vector3d& base, KinematicsWorkspace& ws) {
  JointVector q = JointVector::Zero(model.dof());
  q.head<3>() = base;
  computeFrames(model, q, ws);
  ZeroPose z;
  const auto& joints = model.armJoints();
  for (std::size_t k = 0; k < kJoints; ++k) {
    z.axis[k] = ws.frameRotation[k + 1] * joints[k].axis;
    z.point[k] = ws.framePosition[k + 1];
  }
  z.tip = ws.tip;
  return z;
}

Eigen::Vector2d planar(const Eigen::Vector3d& e1, const Eigen::Vector3d& e2, const Eigen::Vector3d& x) {
  return {e1.dot(x), e2.dot(x)};
}

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

std::optional<UrStructure> structureOf(const ZeroPose& z) {
  const auto& w = z.axis;
  const auto& p = z.point;
  UrStructure s;
  s.n = w[1];
  if (s.n.cross(w[2]).norm() > kParallel || s.n.cross(w[3]).norm() > kParallel) return std::nullopt;
  s.sign3 = s.n.dot(w[2]) > 0.0 ? 1.0 : -1.0;
  s.sign4 = s.n.dot(w[3]) > 0.0 ? 1.0 : -1.0;
  // Axis 1 or 5 along n would leave joint 1 or 5 out of the n components that determine them.
  if (s.n.cross(w[0]).norm() < kDegenerate || s.n.cross(w[4]).norm() < kDegenerate) return std::nullopt;
  const Eigen::Vector3d c = w[4].cross(w[5]);
  if (c.norm() < kDegenerate) return std::nullopt;
  const Eigen::Vector3d d = p[5] - p[4];
  if (std::abs(d.dot(c)) / c.norm() > kMeet) return std::nullopt;
  s.wrist = p[4] + (d.cross(w[5]).dot(c) / c.squaredNorm()) * w[4];
  // The two planar links (axis 2 to 3, axis 3 to 4) must have a length across n.
  const Eigen::Vector3d e1 = s.n.unitOrthogonal(), e2 = s.n.cross(e1);
  if ((planar(e1, e2, p[2]) - planar(e1, e2, p[1])).norm() < kDegenerate ||
      (planar(e1, e2, p[3]) - planar(e1, e2, p[2])).norm() < kDegenerate) {
    return std::nullopt;
  }
  return s;
}

/// The roots x of a cos x + b sin x = c (Paden–Kahan subproblems reduce to this). A |c| beyond
/// √(a² + b²) by at most `slack` is solved on the boundary and marked `clamped`.
struct TrigRoots {
  int count = 0;
  std::array<double, 2> x{};
  bool clamped = false;
  bool degenerate = false;  ///< a = b = 0: every x or none
};

TrigRoots solveTrig(double a, double b, double c, double slack) {
  TrigRoots r;
  const double rho = std::hypot(a, b);
  if (rho < kDegenerate) {
    r.degenerate = true;
    return r;
  }
  double ratio = c / rho;
  if (std::abs(ratio) > 1.0) {
    if (std::abs(c) - rho > slack) return r;
    ratio = std::copysign(1.0, ratio);
    r.clamped = true;
  }
  const double phi = std::atan2(b, a), delta = std::acos(ratio);
  r.x = {phi + delta, phi - delta};
  r.count = delta > 0.0 ? 2 : 1;
  return r;
}

/// x + 2πk for the k that puts it within the joint's limits nearest `seedValue`; false when no k
/// does. A continuous joint wraps to [−π, π).
bool intoLimits(const model::ArmJoint& joint, double seedValue, double& x) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  if (joint.continuous) {
    x = std::remainder(x, kTwoPi);
    return true;
  }
  const double nearest = x + kTwoPi * std::round((seedValue - x) / kTwoPi);
  bool found = false;
  double chosen = 0.0;
  for (const double y : {nearest, nearest - kTwoPi, nearest + kTwoPi}) {
    if (y < joint.lower || y > joint.upper) continue;
    if (!found || std::abs(y - seedValue) < std::abs(chosen - seedValue)) chosen = y;
    found = true;
  }
  x = chosen;
  return found;
}

struct Candidate {
  std::array<double, kJoints> q{};
  double distance = 0.0;  ///< squared distance to the seed's arm
  bool clamped = false;
};

}  // namespace

bool hasClosedFormIk(const model::RobotModel& model) {
  if (model.armDof() != kJoints) return false;
  KinematicsWorkspace ws(model);
  return structureOf(zeroPose(model, Eigen::Vector3d::Zero(), ws)).has_value();
}

std::optional<IkResult> solveIkClosedForm(const model::RobotModel& model, const Pose& target, const JointVector& seed,
                                          const IkParams& params, KinematicsWorkspace& ws) {
  if (model.armDof() != kJoints || seed.size() != model.dof() || !seed.allFinite() || !isFinite(target) ||
      !params.validate().empty()) {
    return std::nullopt;  // solveIk reports the invalid input
  }
  const ZeroPose zero = zeroPose(model, seed.head<3>(), ws);
  const auto structure = structureOf(zero);
  if (!structure) return std::nullopt;
  const Eigen::Vector3d& n = structure->n;
  const auto& w = zero.axis;
  const auto& p = zero.point;
  const auto& joints = model.armJoints();

  // T M⁻¹ = e^{ξ₁q₁} ··· e^{ξ₆q₆}; joints 5 and 6 fix W₀, so W = T M⁻¹ W₀ = e^{ξ₁q₁} ··· e^{ξ₄q₄} W₀.
  const Eigen::Matrix3d rd = target.linear() * zero.tip.linear().transpose();
  const Eigen::Vector3d td = target.translation() - rd * zero.tip.translation();
  const Eigen::Vector3d wrist = rd * structure->wrist + td;
  // How far a target within tolerance can move W [m] and the tool axis [rad], doubled: within
  // that beyond the boundary a subproblem takes its boundary root and the result is refined.
  const double slackLength = 2.0 * params.tolerance * (1.0 + (structure->wrist - zero.tip.translation()).norm());
  const double slackAngle = 4.0 * params.tolerance;

  // Joint 1: rotations about axes 2–4 keep components along n, so n · e^{−ξ₁q₁} W = n · W₀.
  const Eigen::Vector3d v = wrist - p[0];
  const double along1 = w[0].dot(v);
  const TrigRoots q1s = solveTrig(n.dot(v - along1 * w[0]), -n.dot(w[0].cross(v)),
                                  n.dot(structure->wrist - p[0]) - along1 * n.dot(w[0]), slackLength);
  if (q1s.degenerate) return std::nullopt;  // the wrist point on axis 1: joint 1 is free

  std::array<Candidate, 8> candidates;
  int count = 0;
  const Eigen::Vector3d e1 = n.unitOrthogonal(), e2 = n.cross(e1);  // e1 × e2 = n
  const double along5 = w[4].dot(w[5]);
  for (int i = 0; i < q1s.count; ++i) {
    const double q1 = q1s.x[static_cast<std::size_t>(i)];
    const Eigen::Matrix3d undo1 = Eigen::AngleAxisd(-q1, w[0]).toRotationMatrix();
    // Rot(n, θ) Rot(ω₅, q₅) Rot(ω₆, q₆) with θ = q₂ + sign3 q₃ + sign4 q₄.
    const Eigen::Matrix3d rest = undo1 * rd;
    const Eigen::Vector3d toolAxis = rest * w[5];
    // Joint 5: n · Rot(ω₅, q₅) ω₆ = n · toolAxis (rotations about n and ω₆ drop out).
    const TrigRoots q5s = solveTrig(n.dot(w[5] - along5 * w[4]), n.dot(w[4].cross(w[5])),
                                    n.dot(toolAxis) - along5 * n.dot(w[4]), slackAngle);
    for (int j = 0; j < q5s.count; ++j) {
      const double q5 = q5s.x[static_cast<std::size_t>(j)];
      const Eigen::Matrix3d r5 = Eigen::AngleAxisd(q5, w[4]).toRotationMatrix();
      // θ: Rot(n, θ) carries Rot(ω₅, q₅) ω₆ to the tool axis (subproblem 1 about n).
      Eigen::Vector3d from = r5 * w[5], to = toolAxis;
      from -= n.dot(from) * n;
      to -= n.dot(to) * n;
      // Axis 6 within the tolerance's reach of n: a turn the tolerance admits couples θ and q₆,
      // and the exact roots no longer tell reachable from not (the iterative solver decides).
      if (from.norm() < slackAngle || to.norm() < slackAngle) return std::nullopt;
      const double theta = std::atan2(n.dot(from.cross(to)), from.dot(to));
      // Joint 6: what remains, Rot(ω₆, q₆) = Rot(ω₅, q₅)ᵀ Rot(n, θ)ᵀ rest, read on a vector ⟂ ω₆.
      const Eigen::Matrix3d r6 = r5.transpose() * Eigen::AngleAxisd(-theta, n).toRotationMatrix() * rest;
      const Eigen::Vector3d e = w[5].unitOrthogonal(), turned = r6 * e;
      const double q6 = std::atan2(w[5].dot(e.cross(turned)), e.dot(turned));
      // e^{ξ₂q₂}e^{ξ₃q₃}e^{ξ₄q₄} = e^{−ξ₁q₁} T M⁻¹ e^{−ξ₆q₆} e^{−ξ₅q₅}; joint 4 fixes its axis' point p₄,
      // so joints 2 and 3 must carry p₄ to that product's image of it: a planar two-link problem.
      Eigen::Vector3d x = p[4] + r5.transpose() * (p[3] - p[4]);
      x = p[5] + Eigen::AngleAxisd(-q6, w[5]).toRotationMatrix() * (x - p[5]);
      x = p[0] + undo1 * (rd * x + td - p[0]);
      const Eigen::Vector2d a = planar(e1, e2, p[1]), u = planar(e1, e2, p[2]) - a,
                            link = planar(e1, e2, p[3]) - planar(e1, e2, p[2]), goal = planar(e1, e2, x) - a;
      // |u + R(φ₃) link| = |goal|: (u · link) cos φ₃ − (u × link) sin φ₃ = (|goal|² − |u|² − |link|²) / 2.
      const double reach = goal.norm();
      const TrigRoots elbows =
          solveTrig(u.dot(link), -cross2(u, link), 0.5 * (goal.squaredNorm() - u.squaredNorm() - link.squaredNorm()),
                    reach * slackLength + slackLength * slackLength);
      for (int k = 0; k < elbows.count; ++k) {
        const double phi3 = elbows.x[static_cast<std::size_t>(k)];
        const Eigen::Vector2d elbowOut = u + Eigen::Rotation2Dd(phi3) * link;
        const double phi2 = std::atan2(cross2(elbowOut, goal), elbowOut.dot(goal));
        Candidate c;
        c.q = {q1, phi2, structure->sign3 * phi3, structure->sign4 * (theta - phi2 - phi3), q5, q6};
        c.clamped = q1s.clamped || q5s.clamped || elbows.clamped;
        bool inLimits = true;
        for (std::size_t m = 0; m < kJoints && inLimits; ++m) {
          const double s = seed[kBaseDof + static_cast<int>(m)];
          inLimits = intoLimits(joints[m], s, c.q[m]);
          const double step = joints[m].continuous ? std::remainder(c.q[m] - s, 2.0 * std::numbers::pi) : c.q[m] - s;
          c.distance += step * step;
        }
        if (!inLimits) continue;
        // Kept in order: exact roots before boundary ones, then by distance to the seed.
        const auto after = [&c](const Candidate& other) {
          return other.clamped != c.clamped ? other.clamped : other.distance > c.distance;
        };
        int at = count++;
        for (; at > 0 && after(candidates[static_cast<std::size_t>(at - 1)]); --at) {
          candidates[static_cast<std::size_t>(at)] = candidates[static_cast<std::size_t>(at - 1)];
        }
        candidates[static_cast<std::size_t>(at)] = c;
      }
    }
  }

  IkResult result;
  result.attempts = 1;
  result.q = seed;
  double bestError = std::numeric_limits<double>::infinity();
  JointVector q = seed;
  for (int i = 0; i < count; ++i) {
    const Candidate& c = candidates[static_cast<std::size_t>(i)];
    for (std::size_t m = 0; m < kJoints; ++m) q[kBaseDof + static_cast<int>(m)] = c.q[m];
    computeFrames(model, q, ws);
    const Vector6 e = poseError(target, ws.tip);
    const double position = e.head<3>().norm(), orientation = e.tail<3>().norm();
    if (position <= params.tolerance && orientation <= params.tolerance) {
      result.status = IkStatus::Solved;
      result.q = q;
      result.positionError = position;
      result.orientationError = orientation;
      return result;
    }
    if (e.squaredNorm() < bestError) {
      bestError = e.squaredNorm();
      result.q = q;
      result.positionError = position;
      result.orientationError = orientation;
    }
  }
  // Just beyond the exact workspace the tolerance may still admit the pose: one iterative attempt
  // from each boundary solution decides.
  IkParams once = params;
  once.maxAttempts = 1;
  for (int i = 0; i < count; ++i) {
    const Candidate& c = candidates[static_cast<std::size_t>(i)];
    if (!c.clamped) continue;
    for (std::size_t m = 0; m < kJoints; ++m) q[kBaseDof + static_cast<int>(m)] = c.q[m];
    IkResult refined = solveIk(model, target, q, IkMode::BaseFixed, once, ws);
    result.iterations += refined.iterations;
    result.attempts += 1;
    if (refined.status == IkStatus::Solved) {
      refined.iterations = result.iterations;
      refined.attempts = result.attempts;
      return refined;
    }
  }
  result.status = IkStatus::NotConverged;
  if (count == 0) {  // nothing was evaluated: report the seed's error
    computeFrames(model, seed, ws);
    const Vector6 e = poseError(target, ws.tip);
    result.positionError = e.head<3>().norm();
    result.orientationError = e.tail<3>().norm();
  }
  return result;
}

IkResult solveBaseFixedIk(const model::RobotModel& model, const Pose& target, const JointVector& seed,
                          const IkParams& params, KinematicsWorkspace& ws) {
  if (params.closedForm) {
    if (auto closed = solveIkClosedForm(model, target, seed, params, ws)) return *closed;
  }
  return solveIk(model, target, seed, IkMode::BaseFixed, params, ws);
}

}  // namespace m3plan::kinematics
