#pragma once
/// \file
/// \brief Inverse kinematics: the paper's computeIK(t_g, q_b) (Alg. 2) and whole-body IK.
///
/// Levenberg–Marquardt with error-dependent damping (Sugihara, "Solvability-unconcerned inverse
/// kinematics by the Levenberg–Marquardt method", IEEE T-RO 2011): each step solves
/// (J Jᵀ + λ I) y = e, Δq = Jᵀ y with λ = ½‖e‖² + λ̄, then clamps to the joint limits; a joint at
/// a limit that Δq pushes outwards is left out and Δq solved again, so the other joints make up
/// for it. An attempt that stalls restarts from a random in-limit arm configuration (TRAC-IK
/// style).

#include <cstdint>
#include <string>

#include "m3plan/kinematics/kinematics_workspace.hpp"

namespace m3plan::kinematics {

/// \brief Which coordinates IK may move.
enum class IkMode {
  BaseFixed,  ///< q_b fixed, solve for q_a (the paper's computeIK(t_g, q_b))
  WholeBody,  ///< solve for q_b and q_a together
};

/// \brief Tunables of the IK solver; defaults are the ones the benchmarks report.
struct IkParams {
  /// \brief Convergence: position error ≤ tolerance [m] and orientation error ≤ tolerance [rad].
  /// Default 0.005 (the paper's projection criterion, Section IV-A).
  double tolerance = 0.005;
  /// \brief LM iterations per attempt. Default 100.
  int maxIterations = 100;
  /// \brief Attempts: the first from the seed, the others from random restarts. Default 50.
  int maxAttempts = 50;
  /// \brief An attempt is abandoned when its error has not dropped by `stallRatio` within
  /// `stallWindow` iterations. Defaults 12 and 0.5.
  int stallWindow = 12;
  /// \brief See stallWindow.
  double stallRatio = 0.5;
  /// \brief λ̄, the constant part of the LM damping [m²]. Default 1e-6.
  double dampingBias = 1e-6;
  /// \brief Seed of the restart sequence: equal inputs and seed give equal results on any thread.
  std::uint64_t randomSeed = 0x6d33706c616eULL;
  /// \brief computeIK(t_g, q_b) (solveBaseFixedIk) answers in closed form where the arm has one
  /// (UR type). False: the iterative solver only — the paper's setting when it compares SCHF with
  /// the centralized baselines ("for the fairness of the comparison"). Default true.
  bool closedForm = true;

  /// \brief Empty when valid, else a message naming the bad field.
  std::string validate() const;
};

/// \brief Outcome of an IK call (status separate from any transport).
enum class IkStatus {
  Solved,        ///< within tolerance and within joint limits
  NotConverged,  ///< no attempt reached the tolerance (pose unreachable or budget exhausted)
  InvalidInput,  ///< non-finite target or seed, wrong seed size, or invalid parameters
};

/// \brief Human-readable name of an IkStatus.
const char* toString(IkStatus status);

/// \brief What solveIk returns.
struct IkResult {
  IkStatus status = IkStatus::InvalidInput;
  /// \brief Best configuration found (size dof()); limits always respected.
  JointVector q;
  /// \brief ‖p_target − p(q)‖ [m].
  double positionError = 0.0;
  /// \brief Rotation angle between target and f_k(q) [rad].
  double orientationError = 0.0;
  /// \brief LM iterations over all attempts.
  int iterations = 0;
  /// \brief Attempts used (1 = solved from the seed).
  int attempts = 0;
};

/// \brief Solves f_k(q) = target for q = (q_b, q_a), starting from `seed` (size dof()). In
/// BaseFixed mode q_b stays seed's base. The model is shared; `ws` is the caller's.
IkResult solveIk(const model::RobotModel& model, const Pose& target, const JointVector& seed, IkMode mode,
                 const IkParams& params, KinematicsWorkspace& ws);

}  // namespace m3plan::kinematics
