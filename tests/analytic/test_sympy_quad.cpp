// The quad-precision model against the 30-digit sympy data: the last rung of
// the precision ladder. tools/sympy_reference.py and
// tools/sympy_spatial_reference.py evaluate at exactly the binary doubles
// the C++ reads (not their decimal text), so the quad Lagrangian and the
// quad fast dynamics must agree with sympy's 30 digits to quad round-off,
// far below double's 1e-16: here ≤ 1e-25 relative (normwise, to the largest
// entry of each term).
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "analytic/fast_dynamics.hpp"
#include "analytic/lagrangian.hpp"
#include "analytic/quad.hpp"

namespace crossdyn::analytic {
namespace {

using QVector = VectorX<Quad>;
using QMatrix = MatrixX<Quad>;

// sympy's outputs keep their 30 digits; inputs are doubles.
struct Row {
  std::vector<std::string> cells;
  std::size_t k = 0;
  double number() { return std::stod(cells.at(k++)); }
  Quad quad() { return Quad(cells.at(k++)); }
  QVector inputs(int n) {
    QVector v(n);
    for (int i = 0; i < n; ++i) v[i] = Quad(number());
    return v;
  }
  QVector outputs(int n) {
    QVector v(n);
    for (int i = 0; i < n; ++i) v[i] = quad();
    return v;
  }
};

std::vector<Row> rows(const std::string& file) {
  std::ifstream in(std::string(CROSSDYN_SOURCE_DIR) + "/" + file);
  std::vector<Row> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    Row r;
    std::stringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) r.cells.push_back(cell);
    out.push_back(r);
  }
  return out;
}

double relative(const QMatrix& x, const QMatrix& ref) {
  using std::abs;
  Quad worst = 0, scale = 0;
  for (Eigen::Index i = 0; i < ref.size(); ++i) {
    worst = std::max(worst, Quad(abs(x(i) - ref(i))));
    scale = std::max(scale, Quad(abs(ref(i))));
  }
  return static_cast<double>(scale > 0 ? worst / scale : worst);  // a zero term (no gravity): absolute
}

// Quad round-off is ~1e-33 per operation; measured worst cases are printed
// (~1e-31..1e-30, the 30 printed digits). 1e-25 is the bar, ~1e5
// above the measurement: a double anywhere in the chain (1e-16) fails it.
constexpr double kBar = 1e-25;

TEST(SympyQuad, PlanarTorquesAgreeTo1e25Relative) {
  const std::vector<Row> data = rows("tests/data/sympy_reference.csv");
  ASSERT_EQ(data.size(), 24u);
  double worst = 0;
  for (Row r : data) {
    const int n = static_cast<int>(r.number());
    Arm arm;
    for (int i = 0; i < n; ++i) {
      Link l;
      l.length = r.number(), l.width = r.number(), l.height = r.number(), l.mass = r.number();
      l.damping = r.number();
      arm.links.push_back(l);
    }
    arm.gravity[0] = r.number(), arm.gravity[1] = r.number(), arm.gravity[2] = 0.0;
    const QVector q = r.inputs(n), qd = r.inputs(n), qdd = r.inputs(n), tau = r.outputs(n);
    const double lag = relative(LagrangianT<Quad>(arm).inverse_dynamics(q, qd, qdd), tau);
    const double fast = relative(FastDynamicsT<Quad>(arm).inverse(q, qd, qdd), tau);
    EXPECT_LE(lag, kBar) << n << " links, quad Lagrangian";
    EXPECT_LE(fast, kBar) << n << " links, quad fast dynamics";
    worst = std::max({worst, lag, fast});
  }
  std::printf("planar: worst relative difference of the quad model to sympy: %.3g\n", worst);
}

TEST(SympyQuad, SpatialTorquesMassMatrixAndBiasAgreeTo1e25Relative) {
  const std::vector<Row> data = rows("tests/data/sympy_spatial_reference.csv");
  ASSERT_FALSE(data.empty());
  double worst = 0;
  for (Row r : data) {
    const int n = static_cast<int>(r.number());
    Arm arm;
    for (int i = 0; i < n; ++i) {
      Link l;
      l.length = r.number(), l.width = r.number(), l.height = r.number(), l.mass = r.number();
      l.damping = r.number();
      l.axis = {r.number(), r.number(), r.number()};
      arm.links.push_back(l);
    }
    arm.gravity = {r.number(), r.number(), r.number()};
    const QVector q = r.inputs(n), qd = r.inputs(n), qdd = r.inputs(n), tau = r.outputs(n);
    QMatrix M(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) M(i, j) = r.quad();
    const QVector h = r.outputs(n), G = r.outputs(n);
    const LagrangianT<Quad> lagrangian(arm);
    FastDynamicsT<Quad> fast(arm);
    const QVector zero = QVector::Zero(n);
    const double errors[] = {relative(lagrangian.inverse_dynamics(q, qd, qdd), tau),
                             relative(lagrangian.mass_matrix(q), M),
                             relative(lagrangian.bias(q, qd) - lagrangian.gravity_torque(q), h),
                             relative(lagrangian.gravity_torque(q), G),
                             relative(fast.inverse(q, qd, qdd), tau),
                             relative(fast.mass_matrix(q), M),
                             relative(fast.bias(q, qd) - fast.bias(q, zero), h),
                             relative(fast.bias(q, zero), G)};
    for (double e : errors) {
      EXPECT_LE(e, kBar) << n << " links";
      worst = std::max(worst, e);
    }
  }
  std::printf("spatial: worst relative difference of the quad model to sympy: %.3g\n", worst);
}

}  // namespace
}  // namespace crossdyn::analytic
