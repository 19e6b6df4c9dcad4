#include "m3plan/kinematics/inverse_kinematics.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "m3plan/kinematics/forward_kinematics.hpp"
#include "m3plan/kinematics/jacobian.hpp"

namespace m3plan::kinematics {
namespace {

/// splitmix64: a tiny, fast, well-mixed generator for restart seeds (no allocation, no state
/// outside the call, so results do not depend on which thread runs them).
class RestartSequence {
 public:
  explicit RestartSequence(std::uint64_t seed) : state_(seed) {}
  double uniform() {  // [0, 1)
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * 0x1.0p-53;
  }

 private:
  std::uint64_t state_;
};

struct ErrorNorms {
  double position;
  double orientation;
};

ErrorNorms norms(const Vector6& e) { return {e.head<3>().norm(), e.tail<3>().norm()}; }

}  // namespace

std::string IkParams::validate() const {
  if (!(tolerance > 0.0) || !std::isfinite(tolerance)) return "ik.tolerance must be > 0";
  if (maxIterations < 1) return "ik.max_iterations must be ≥ 1";
  if (maxAttempts < 1) return "ik.max_attempts must be ≥ 1";
  if (stallWindow < 1) return "ik.stall_window must be ≥ 1";
  if (!(stallRatio > 0.0 && stallRatio <= 1.0)) return "ik.stall_ratio must be in (0, 1]";
  if (!(dampingBias > 0.0) || !std::isfinite(dampingBias)) return "ik.damping_bias must be > 0";
  return {};
}

const char* toString(IkStatus status) {
  switch (status) {
    case IkStatus::Solved: return "solved";
    case IkStatus::NotConverged: return "not_converged";
    case IkStatus::InvalidInput: return "invalid_input";
  }
  return "unknown";
}

IkResult solveIk(const model::RobotModel& model, const Pose& target, const JointVector& seed, IkMode mode,
                 const IkParams& params, KinematicsWorkspace& ws) {
  IkResult result;
  const int dof = model.dof();
  if (seed.size() != dof || !seed.allFinite() || !isFinite(target) || !params.validate().empty()) {
    result.status = IkStatus::InvalidInput;
    result.q = seed.size() == dof ? seed : model.neutralConfiguration();
    return result;
  }
  const int firstFree = mode == IkMode::BaseFixed ? kBaseDof : 0;
  const int freeCount = dof - firstFree;
  const auto& joints = model.armJoints();
  RestartSequence restarts(params.randomSeed);
  RobotJacobian jacobian;

  JointVector q = seed;
  model.enforceLimits(q);
  JointVector best = q;
  double bestError = std::numeric_limits<double>::infinity();
  ErrorNorms bestNorms{bestError, bestError};

  for (int attempt = 0; attempt < params.maxAttempts; ++attempt) {
    result.attempts = attempt + 1;
    if (attempt > 0) {
      // Restart: same base, a uniformly random in-limit arm.
      q = seed;
      for (int k = 0; k < model.armDof(); ++k) {
        const auto& j = joints[static_cast<std::size_t>(k)];
        q[kBaseDof + k] = j.lower + (j.upper - j.lower) * restarts.uniform();
      }
    }
    double windowStart = std::numeric_limits<double>::infinity();
    for (int it = 0; it < params.maxIterations; ++it) {
      ++result.iterations;
      computeFrames(model, q, ws);
      const Vector6 e = poseError(target, ws.tip);
      const ErrorNorms en = norms(e);
      const double error = 0.5 * e.squaredNorm();
      if (error < bestError) {
        bestError = error;
        best = q;
        bestNorms = en;
      }
      if (en.position <= params.tolerance && en.orientation <= params.tolerance) {
        result.status = IkStatus::Solved;
        result.q = q;
        result.positionError = en.position;
        result.orientationError = en.orientation;
        return result;
      }
      if (it % params.stallWindow == 0) {
        if (error > params.stallRatio * windowStart) break;  // stalled: restart
        windowStart = error;
      }
      geometricJacobianFromFrames(model, ws, jacobian);
      auto j = jacobian.middleCols(firstFree, freeCount);
      // Sugihara's LM in its 6×6 dual form: Δq = Jᵀ (J Jᵀ + λ I)⁻¹ e, λ = E + λ̄.
      const auto step = [&] {
        Eigen::Matrix<double, 6, 6> a = j * j.transpose();
        a.diagonal().array() += error + params.dampingBias;
        return JointVector(j.transpose() * a.llt().solve(e));
      };
      JointVector dq = step();
      // A joint held at a limit that the step pushes further out would be clamped back, and the
      // other joints would not make up for it: the error then shrinks over tens of iterations
      // (the iiwa in scene (f)). Solve again without such joints (an active set of one round).
      bool blocked = false;
      for (int k = std::max(0, kBaseDof - firstFree); k < freeCount; ++k) {
        const auto& joint = joints[static_cast<std::size_t>(firstFree + k - kBaseDof)];
        const double v = q[firstFree + k];
        if (!joint.continuous && ((v <= joint.lower && dq[k] < 0.0) || (v >= joint.upper && dq[k] > 0.0))) {
          j.col(k).setZero();
          blocked = true;
        }
      }
      if (blocked) dq = step();
      q.segment(firstFree, freeCount) += dq;
      model.enforceLimits(q);
    }
  }
  result.status = IkStatus::NotConverged;
  result.q = best;
  result.positionError = bestNorms.position;
  result.orientationError = bestNorms.orientation;
  return result;
}

}  // namespace m3plan::kinematics
