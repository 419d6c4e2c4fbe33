// `crossdyn inverse` with the mujoco engine on the spatial headline arm:
// the contract's cross-checked torque through the command line, and the
// same rows through the analytic engine.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "support/run_command.hpp"

namespace crossdyn {
namespace {

using crossdyn::testing::run_crossdyn;

// Rows of numbers after the header line.
std::vector<std::vector<double>> parse_csv(const std::string& text) {
  std::vector<std::vector<double>> rows;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

class Arm3dInverseCli : public ::testing::Test {
 protected:
  void SetUp() override {
    namespace fs = std::filesystem;
    input = (fs::temp_directory_path() / ("crossdyn-mujoco-arm3d-" + std::to_string(::getpid()) + ".csv"))
                .string();
    // The contract's state, then a second row that moves every joint.
    std::ofstream(input) << "q1,q2,q3,qd1,qd2,qd3,qdd1,qdd2,qdd3\n"
                         << "0.1,0.2,0.3,0.5,-0.7,0.9,1,2,3\n"
                         << "-1.3,2.1,0.7,1.5,2.5,-3,4,-5,6\n";
  }
  void TearDown() override { std::filesystem::remove(input); }
  testing::CommandResult inverse(const std::string& engine) const {
    return run_crossdyn("inverse --model " + std::string(CROSSDYN_SOURCE_DIR) +
                        "/models/arm3d.yaml --engine " + engine + " --input " + input);
  }
  std::string input;
};

TEST_F(Arm3dInverseCli, MujocoGivesTheContractTorque) {
  const testing::CommandResult r = inverse("mujoco");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.substr(0, r.out.find('\n')), "tau1,tau2,tau3");
  const auto rows = parse_csv(r.out);
  ASSERT_EQ(rows.size(), 2u);
  ASSERT_EQ(rows[0].size(), 3u);
  const double want[3] = {8.447160151150133, 19.626820806346117, 0.0012020188654464081};
  // 1e-13 N·m, as for the engine call itself (spatial_test.cpp): the CSV's
  // 17 digits read back exactly, so the command line adds nothing.
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(rows[0][i], want[i], 1e-13) << "tau" << i + 1;
}

TEST_F(Arm3dInverseCli, MujocoAgreesWithTheAnalyticEngine) {
  const testing::CommandResult analytic = inverse("analytic");
  ASSERT_EQ(analytic.status, 0) << analytic.err;
  const testing::CommandResult mujoco = inverse("mujoco");
  ASSERT_EQ(mujoco.status, 0) << mujoco.err;
  const auto a = parse_csv(analytic.out), m = parse_csv(mujoco.out);
  ASSERT_EQ(a.size(), m.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a[k].size(), m[k].size());
    // Round-off of torques up to ~20 N·m: measured 1.4e-14 N·m (the two
    // rows here); bound ~70x.
    for (std::size_t i = 0; i < a[k].size(); ++i)
      EXPECT_NEAR(m[k][i], a[k][i], 1e-12) << "row " << k + 1 << " tau" << i + 1;
  }
}

}  // namespace
}  // namespace crossdyn
