// The generated scale formations are universally rigid with a controllable
// follower block (lattice.hpp's claim), for N = 5..150: the stress the
// project designs for them (formation::designStress) is an equilibrium
// stress, PSD with exactly d + 1 zero eigenvalues (rank N - d - 1), and its
// followers' block Omega_ff is positive definite. Checked here with an
// eigen-decomposition of our own, not the design's diagnostics.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "formation/stress.hpp"
#include "scenario/lattice.hpp"
#include "scenario/scenario.hpp"

namespace swarm::scenario {
namespace {

struct Rigidity {
  int zero_eigenvalues = 0;
  double min_eigenvalue_rel = 0;   // smallest eigenvalue / largest (>= -tol: PSD)
  double gap_rel = 0;              // (d+2)-th smallest eigenvalue / largest (> 0: rank N-d-1)
  double equilibrium_rel = 0;      // max |Omega [P 1]| / largest eigenvalue
  double omega_ff_min_rel = 0;     // smallest eigenvalue of Omega_ff / largest of Omega
};

constexpr double kZeroRel = 1e-9;

Rigidity check(const formation::FormationSpec& f) {
  const formation::StressDesign d = formation::designStress(f);
  const int n = f.numAgents(), dim = f.dimension;
  const Eigen::MatrixXd& w = d.omega;
  EXPECT_LT((w - w.transpose()).cwiseAbs().maxCoeff(), 1e-12);
  const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(w, Eigen::EigenvaluesOnly).eigenvalues();
  const double top = ev(n - 1);
  Rigidity r;
  for (int i = 0; i < n; ++i) r.zero_eigenvalues += std::abs(ev(i)) <= kZeroRel * top;
  r.min_eigenvalue_rel = ev(0) / top;
  r.gap_rel = ev(dim + 1) / top;
  Eigen::MatrixXd p1(n, dim + 1);
  for (int i = 0; i < n; ++i) {
    p1.row(i).head(dim) = f.nominal[static_cast<size_t>(i)].head(dim).transpose();
    p1(i, dim) = 1.0;
  }
  r.equilibrium_rel = (w * p1).cwiseAbs().maxCoeff() / top;
  std::vector<int> followers;
  for (int id = 1; id <= n; ++id)
    if (!f.isLeader(id)) followers.push_back(id - 1);
  Eigen::MatrixXd ff(followers.size(), followers.size());
  for (size_t a = 0; a < followers.size(); ++a)
    for (size_t b = 0; b < followers.size(); ++b) ff(a, b) = w(followers[a], followers[b]);
  r.omega_ff_min_rel =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(ff, Eigen::EigenvaluesOnly).eigenvalues().minCoeff() / top;
  return r;
}

void expectRigid(const formation::FormationSpec& f) {
  const Rigidity r = check(f);
  SCOPED_TRACE(f.name);
  EXPECT_EQ(r.zero_eigenvalues, f.dimension + 1) << "rank N - d - 1";
  EXPECT_GT(r.min_eigenvalue_rel, -kZeroRel) << "PSD";
  EXPECT_GT(r.gap_rel, 1e-6) << "the first non-zero eigenvalue is well clear of zero";
  EXPECT_LT(r.equilibrium_rel, 1e-9) << "Omega [P 1] = 0";
  EXPECT_GT(r.omega_ff_min_rel, 1e-6) << "Omega_ff positive definite";
}

// One ctest entry per size. designStress's interior-point design grows fast
// with N (N = 50: ~1.5 s, 100: ~11 s, 150: ~33 s on a loaded 2-core
// machine), so N = 100 and 150 are built into lattice_large_test (label slow).
#ifdef SWARM_LATTICE_LARGE
const auto kScaleGridSizes = ::testing::Values(100, 150);
#else
const auto kScaleGridSizes = ::testing::Values(5, 6, 7, 10, 16, 25, 36, 50);
#endif

class ScaleGrid : public ::testing::TestWithParam<int> {};

TEST_P(ScaleGrid, FormationIsUniversallyRigid) {
  // Exactly what `swarm-launch config/scenarios/scale_grid.yaml --agents N` flies.
  LoadOptions o;
  o.agents = GetParam();
  const ScenarioSpec s = loadScenario(std::string(SWARM_SOURCE_DIR) + "/config/scenarios/scale_grid.yaml", o);
  ASSERT_EQ(s.numAgents(), GetParam());
  expectRigid(s.formation);
}
INSTANTIATE_TEST_SUITE_P(LatticeRigidity, ScaleGrid, kScaleGridSizes);

#ifndef SWARM_LATTICE_LARGE
class Grid2dFrontLeadersOnly : public ::testing::TestWithParam<int> {};
TEST_P(Grid2dFrontLeadersOnly, FormationIsUniversallyRigid) {
  expectRigid(generateLattice("grid2d", GetParam(), 2.0, 0.5, 1).formation);
}
INSTANTIATE_TEST_SUITE_P(LatticeRigidity, Grid2dFrontLeadersOnly, ::testing::Values(5, 9, 25, 60));

class Lattice3d : public ::testing::TestWithParam<int> {};
TEST_P(Lattice3d, FormationIsUniversallyRigid) {
  expectRigid(generateLattice("lattice3d", GetParam(), 2.0, 0.5, 1).formation);
}
INSTANTIATE_TEST_SUITE_P(LatticeRigidity, Lattice3d, ::testing::Values(7, 10, 25, 40));

TEST(LatticeRigidity, TooFewAgentsAreRejected) {
  EXPECT_THROW(generateLattice("grid2d", 3, 2.0, 0.5, 1), std::invalid_argument);
  EXPECT_THROW(generateLattice("lattice3d", 4, 2.0, 0.5, 1), std::invalid_argument);
  // lattice3d needs 7 (its fourth leader sits in the second column), and says so.
  for (int n : {5, 6}) {
    try {
      generateLattice("lattice3d", n, 2.0, 0.5, 1);
      ADD_FAILURE() << "lattice3d with " << n << " agents was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("at least 7"), std::string::npos) << e.what();
    }
  }
  EXPECT_NO_THROW(generateLattice("lattice3d", 7, 2.0, 0.5, 1));
  EXPECT_THROW(generateLattice("hexagon", 10, 2.0, 0.5, 1), std::invalid_argument);
}

#endif  // SWARM_LATTICE_LARGE

}  // namespace
}  // namespace swarm::scenario
