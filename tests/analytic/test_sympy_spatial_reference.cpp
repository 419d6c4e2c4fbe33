// crossdyn's spatial model against an independent symbolic derivation
// (tools/sympy_spatial_reference.py: sympy Euler–Lagrange from the contract's
// positions and rotations alone, angular velocity read off Ṙ Rᵀ rather than
// joint axes, evaluated with mpmath at 50 digits) on seeded random spatial
// arms of 1 to 4 links (axes x, y, z or oblique) and states: tau, M, the
// velocity terms h = C q̇, G, T and U, each from both formulations. The data
// file is committed; running this test needs no sympy. Figures:
//   ./build/foundation_tests --gtest_filter='SympySpatialReference.*'
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "analytic/lagrangian.hpp"
#include "analytic/newton_euler.hpp"

namespace crossdyn::analytic {
namespace {

using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;

struct SympySpatialCase {
  Arm arm;
  Vector q, qd, qdd;
  Vector tau, h, G;         // [N·m]
  Matrix M;                 // [kg·m²]
  double T = 0.0, U = 0.0;  // [J]
};

const char* const kFile = "tests/data/sympy_spatial_reference.csv";

// One row: n; per link length, width, height, mass, damping, kx, ky, kz;
// gx, gy, gz; q; qd; qdd; tau; M (row-major); h; G; T; U.
std::vector<SympySpatialCase> load_spatial_cases() {
  std::ifstream in(std::string(CROSSDYN_SOURCE_DIR) + "/" + kFile);
  std::vector<SympySpatialCase> cases;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<double> v;
    std::stringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) v.push_back(std::stod(cell));
    const int n = static_cast<int>(v[0]);
    const std::size_t want = 1 + 8 * n + 3 + 3 * n + 3 * n + n * n + 2;
    if (v.size() != want) {
      ADD_FAILURE() << kFile << ": a row of " << n << " links has " << v.size() << " fields, not " << want;
      continue;
    }
    SympySpatialCase c;
    std::size_t k = 1;
    for (int i = 0; i < n; ++i, k += 8) {
      Link l{v[k], v[k + 1], v[k + 2], v[k + 3], v[k + 4]};
      l.axis = {v[k + 5], v[k + 6], v[k + 7]};
      c.arm.links.push_back(l);
    }
    c.arm.gravity = {v[k], v[k + 1], v[k + 2]};
    k += 3;
    auto take = [&](Vector& x) {
      x = Eigen::Map<Vector>(v.data() + k, n);
      k += n;
    };
    take(c.q), take(c.qd), take(c.qdd), take(c.tau);
    c.M = Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(v.data() + k, n,
                                                                                             n);
    k += n * n;
    take(c.h), take(c.G);
    c.T = v[k], c.U = v[k + 1];
    cases.push_back(c);
  }
  return cases;
}

double relative(const Matrix& x, const Matrix& ref, double scale) {
  return (x - ref).cwiseAbs().maxCoeff() / scale;
}

TEST(SympySpatialReference, LagrangianAndNewtonEulerAgreeTo1e12Relative) {
  const std::vector<SympySpatialCase> cases = load_spatial_cases();
  ASSERT_EQ(cases.size(), 24u) << kFile << " missing or truncated";
  double worst_lag = 0.0, worst_rnea = 0.0;
  int oblique = 0;
  for (const SympySpatialCase& c : cases) {
    const int n = c.arm.dof();
    for (const Link& l : c.arm.links)
      oblique += (l.axis[0] != 0.0) + (l.axis[1] != 0.0) + (l.axis[2] != 0.0) > 1;
    // Torque-like terms relative to the row's largest torque, M to its
    // largest entry, energies to |T| + |U|: the contract's 1e-12 bar.
    const double torque = std::max(
                     {c.tau.cwiseAbs().maxCoeff(), c.h.cwiseAbs().maxCoeff(), c.G.cwiseAbs().maxCoeff()}),
                 inertia = c.M.cwiseAbs().maxCoeff(), energy = std::abs(c.T) + std::abs(c.U);
    const Lagrangian m(c.arm);
    const Vector G = m.gravity_torque(c.q);
    const double lag =
        std::max({relative(m.inverse_dynamics(c.q, c.qd, c.qdd), c.tau, torque),
                  relative(m.mass_matrix(c.q), c.M, inertia), relative(m.bias(c.q, c.qd) - G, c.h, torque),
                  relative(G, c.G, torque), std::abs(m.kinetic_energy(c.q, c.qd) - c.T) / energy,
                  std::abs(m.potential_energy(c.q) - c.U) / energy});
    const NewtonEulerT<double> ne(c.arm);
    const Vector b = ne.bias_and_damping(c.q, c.qd) - m.damping_torque(c.qd);
    const double rnea = std::max({relative(ne.inverse(c.q, c.qd, c.qdd), c.tau, torque),
                                  relative(ne.mass_matrix(c.q), c.M, inertia), relative(b, c.h + c.G, torque),
                                  std::abs(ne.kinetic_energy(c.q, c.qd) - c.T) / energy,
                                  std::abs(ne.potential_energy(c.q) - c.U) / energy});
    worst_lag = std::max(worst_lag, lag);
    worst_rnea = std::max(worst_rnea, rnea);
    // The contract's bar, 1e-12. Double round-off only (the reference is
    // good to 1e-49: its 50- and 70-digit evaluations differ by 5.6e-50):
    // measured 2.2e-15 (Lagrangian) and 1.2e-15 (Newton-Euler) worst; the
    // bar is ~450x that.
    EXPECT_LT(lag, 1e-12) << n << " links, Lagrangian";
    EXPECT_LT(rnea, 1e-12) << n << " links, Newton-Euler";
  }
  // Not vacuous: the data hold oblique axes, not only x, y and z.
  EXPECT_GT(oblique, 5);
  std::printf(
      "worst relative difference to sympy (tau, M, h, G, T, U): %.3g Lagrangian, %.3g Newton-Euler; "
      "%d oblique axes\n",
      worst_lag, worst_rnea, oblique);
}

}  // namespace
}  // namespace crossdyn::analytic
