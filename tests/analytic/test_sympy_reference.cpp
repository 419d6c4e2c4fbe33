// crossdyn's inverse dynamics against an independent symbolic derivation
// (tools/sympy_reference.py: sympy Euler–Lagrange from positions alone,
// evaluated in 30-digit arithmetic) on seeded random arms and states.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "analytic/lagrangian.hpp"
#include "analytic/newton_euler.hpp"

namespace crossdyn::analytic {
namespace {

struct Case {
  Arm arm;
  Eigen::VectorXd q, qd, qdd, tau;
};

std::vector<Case> load_cases() {
  std::ifstream in(std::string(CROSSDYN_SOURCE_DIR) + "/tests/data/sympy_reference.csv");
  std::vector<Case> cases;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<double> v;
    std::stringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) v.push_back(std::stod(cell));
    const int n = static_cast<int>(v[0]);
    Case c;
    std::size_t k = 1;
    for (int i = 0; i < n; ++i, k += 5) c.arm.links.push_back({v[k], v[k + 1], v[k + 2], v[k + 3], v[k + 4]});
    c.arm.gravity = {v[k], v[k + 1], 0.0};
    k += 2;
    auto take = [&](Eigen::VectorXd& x) {
      x = Eigen::Map<Eigen::VectorXd>(v.data() + k, n);
      k += n;
    };
    take(c.q), take(c.qd), take(c.qdd), take(c.tau);
    cases.push_back(c);
  }
  return cases;
}

TEST(SympyReference, LagrangianAndNewtonEulerAgreeTo1e12Relative) {
  const std::vector<Case> cases = load_cases();
  ASSERT_EQ(cases.size(), 24u) << "tests/data/sympy_reference.csv missing or truncated";
  double worst = 0.0;
  for (const Case& c : cases) {
    const double scale = c.tau.cwiseAbs().maxCoeff();
    const Eigen::VectorXd lag = Lagrangian(c.arm).inverse_dynamics(c.q, c.qd, c.qdd);
    const Eigen::VectorXd rnea = newton_euler_inverse(c.arm, c.q, c.qd, c.qdd);
    const double rel_lag = (lag - c.tau).cwiseAbs().maxCoeff() / scale;
    const double rel_rnea = (rnea - c.tau).cwiseAbs().maxCoeff() / scale;
    worst = std::max({worst, rel_lag, rel_rnea});
    // The contract's bar: 1e-12 relative to the largest torque (round-off of
    // double evaluation is ~1e-15 here; see the printed worst case).
    EXPECT_LT(rel_lag, 1e-12) << c.arm.dof() << " links, Lagrangian";
    EXPECT_LT(rel_rnea, 1e-12) << c.arm.dof() << " links, Newton-Euler";
  }
  std::printf("worst relative difference to sympy: %.3g\n", worst);
}

}  // namespace
}  // namespace crossdyn::analytic
