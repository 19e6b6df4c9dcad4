// f_C³ and J_C³ of the centralized baselines: zero at the scenes' starts, and the analytic
// Jacobian against central finite differences at random composite configurations of mixed teams.

#include <gtest/gtest.h>

#include <random>

#include "common/test_scenes.hpp"
#include "m3plan/baselines/closed_chain_constraint.hpp"

namespace m3plan::baselines {
namespace {

TEST(CompositeLayout, PacksAndUnpacksEveryPart) {
  const auto& problem = test::shippedScene("a").problem;
  const CompositeLayout layout(*problem.team);
  int dof = 0;
  for (const auto& m : problem.team->members) dof += m.robot->dof();
  EXPECT_EQ(layout.dimension(), dof + 6);
  const Eigen::VectorXd c = layout.pack(problem.startObjectPose, problem.startConfigurations);
  EXPECT_TRUE(layout.objectPose(c).isApprox(problem.startObjectPose, 1e-12));
  const auto configurations = layout.configurations(c);
  ASSERT_EQ(configurations.size(), problem.startConfigurations.size());
  for (std::size_t i = 0; i < configurations.size(); ++i) EXPECT_EQ(configurations[i], problem.startConfigurations[i]);
}

class ClosedChainOnScene : public ::testing::TestWithParam<const char*> {};

TEST_P(ClosedChainOnScene, VanishesAtTheStart) {
  const auto& problem = test::shippedScene(GetParam()).problem;
  ClosedChainFunction f(*problem.team);
  Eigen::VectorXd value(f.rows());
  f.value(f.layout().pack(problem.startObjectPose, problem.startConfigurations), value);
  EXPECT_LT(value.cwiseAbs().maxCoeff(), 5e-3);  // the scenes' starts hold within the validation tolerance
}

TEST_P(ClosedChainOnScene, JacobianMatchesFiniteDifferences) {
  const auto& problem = test::shippedScene(GetParam()).problem;
  ClosedChainFunction f(*problem.team);
  const auto& layout = f.layout();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Eigen::VectorXd start = layout.pack(problem.startObjectPose, problem.startConfigurations);
  for (int trial = 0; trial < 20; ++trial) {
    // Near the start and far from it: rotation errors up to about 2 rad, object tilted.
    Eigen::VectorXd c = start;
    const double spread = trial < 10 ? 0.05 : 0.8;
    for (int k = 0; k < c.size(); ++k) c[k] += spread * unit(rng);
    Eigen::MatrixXd analytic(f.rows(), layout.dimension()), numeric(f.rows(), layout.dimension());
    f.jacobian(c, analytic);
    Eigen::VectorXd plus(f.rows()), minus(f.rows());
    constexpr double h = 1e-6;
    for (int k = 0; k < c.size(); ++k) {
      Eigen::VectorXd cp = c, cm = c;
      cp[k] += h;
      cm[k] -= h;
      f.value(cp, plus);
      f.value(cm, minus);
      numeric.col(k) = (plus - minus) / (2.0 * h);
    }
    EXPECT_LT((analytic - numeric).cwiseAbs().maxCoeff(), 1e-5) << "trial " << trial << "\nanalytic\n"
                                                               << analytic << "\nnumeric\n" << numeric;
  }
}

INSTANTIATE_TEST_SUITE_P(MixedAndIdenticalTeams, ClosedChainOnScene, ::testing::Values("a", "b", "f"));

}  // namespace
}  // namespace m3plan::baselines
