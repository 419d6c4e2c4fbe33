// `crossdyn inverse | forward | simulate` against the contract: columns,
// 17 significant digits, exit status 2 with one message naming the file,
// line or field, and no half-written output.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "support/run_command.hpp"

namespace crossdyn::testing {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

const std::string kModel = std::string(CROSSDYN_SOURCE_DIR) + "/models/arm3.yaml";
const std::string kHeader = "q1,q2,q3,qd1,qd2,qd3,qdd1,qdd2,qdd3\n";

class Cli : public ::testing::Test {
 protected:
  fs::path dir = fs::temp_directory_path() / ("crossdyn-cli-test-" + std::to_string(::getpid()));
  void SetUp() override { fs::create_directories(dir); }
  void TearDown() override { fs::remove_all(dir); }
  std::string file(const std::string& name, const std::string& text) {
    const fs::path p = dir / name;
    std::ofstream(p) << text;
    return p.string();
  }
  // Exactly one line on stderr, starting "crossdyn: ".
  static void expect_one_message(const CommandResult& r) {
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.err.rfind("crossdyn: ", 0), 0u) << r.err;
  }
};

TEST_F(Cli, InverseMatchesTheReferenceTorquesToSeventeenDigits) {
  // engine-notes.md: DART and Simbody give these digits for this state.
  const CommandResult r = run_crossdyn("inverse --model " + kModel + " --engine analytic --input -",
                                       kHeader + "0.1,0.2,0.3,0.5,-0.7,0.9,1,2,3\n");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "tau1,tau2,tau3\n65.869089899031479,22.924211349240579,4.1401236647959951\n");
}

TEST_F(Cli, NewtonEulerVariantAgrees) {
  const CommandResult r = run_crossdyn("inverse -m " + kModel + " -e analytic:rnea -i -",
                                       kHeader + "0.1,0.2,0.3,0.5,-0.7,0.9,1,2,3\n");
  ASSERT_EQ(r.status, 0) << r.err;
  double t1, t2, t3;
  ASSERT_EQ(std::sscanf(r.out.c_str(), "tau1,tau2,tau3\n%lf,%lf,%lf", &t1, &t2, &t3), 3);
  EXPECT_NEAR(t1, 65.869089899031479, 1e-13);
  EXPECT_NEAR(t2, 22.924211349240579, 1e-13);
  EXPECT_NEAR(t3, 4.1401236647959951, 1e-13);
}

TEST_F(Cli, ForwardInvertsInverseThroughTheCsvText) {
  const std::string in =
      file("in.csv", kHeader + "0.1,0.2,0.3,0.5,-0.7,0.9,1,2,3\n-1,2,0.5,0,0,0,-3,0.25,7\n");
  const std::string tau = (dir / "tau.csv").string();
  ASSERT_EQ(run_crossdyn("inverse -m " + kModel + " -i " + in + " --output " + tau).status, 0);
  // Paste q, qd from the input beside tau and ask for qdd back.
  std::ifstream ti(tau);
  std::string line;
  std::getline(ti, line);
  std::string fwd = "q1,q2,q3,qd1,qd2,qd3,tau1,tau2,tau3\n";
  const char* states[] = {"0.1,0.2,0.3,0.5,-0.7,0.9,", "-1,2,0.5,0,0,0,"};
  for (const char* s : states) {
    std::getline(ti, line);
    fwd += s + line + "\n";
  }
  const CommandResult r = run_crossdyn("forward -m " + kModel + " -i -", fwd);
  ASSERT_EQ(r.status, 0) << r.err;
  double a, b, c, d, e, f;
  ASSERT_EQ(std::sscanf(r.out.c_str(), "qdd1,qdd2,qdd3\n%lf,%lf,%lf\n%lf,%lf,%lf", &a, &b, &c, &d, &e, &f),
            6);
  // Round trip through 17-digit text and LDLT: ~1e-14 measured.
  const double got[] = {a, b, c, d, e, f}, want[] = {1, 2, 3, -3, 0.25, 7};
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(got[i], want[i], 1e-12) << i;
}

TEST_F(Cli, WrongHeaderNamesTheFileAndLine) {
  const std::string in = file("bad.csv", "q1,q2,qd1,qd2,qdd1,qdd2\n0,0,0,0,0,0\n");
  const CommandResult r = run_crossdyn("inverse -m " + kModel + " -i " + in);
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr(in + ":1: header is"));
  expect_one_message(r);
}

TEST_F(Cli, WrongColumnCountNamesTheLine) {
  const std::string in = file("bad.csv", kHeader + "0,0,0,0,0,0,0,0,0\n0,0,0,0,0,0,0,0\n");
  const CommandResult r = run_crossdyn("inverse -m " + kModel + " -i " + in);
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr(in + ":3: 8 columns, expected 9"));
  expect_one_message(r);
}

TEST_F(Cli, NonFiniteNumberNamesTheColumn) {
  for (const char* bad : {"nan", "inf", "1e999", "abc", ""}) {
    const std::string in = file("bad.csv", kHeader + "0,0,0,0,0,0,0," + std::string(bad) + ",0\n");
    const CommandResult r = run_crossdyn("inverse -m " + kModel + " -i " + in);
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_THAT(r.err, HasSubstr(in + ":2: column qdd2:")) << bad;
    expect_one_message(r);
  }
}

TEST_F(Cli, FailedRunLeavesNoOutputFile) {
  const std::string in = file("bad.csv", kHeader + "0,0,0,0,0,0,0,0,0\n0,0,0,0,0,0,0,nan,0\n");
  const fs::path out = dir / "out.csv";
  const CommandResult r = run_crossdyn("inverse -m " + kModel + " -i " + in + " --output " + out.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_FALSE(fs::exists(out));
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos);
}

TEST_F(Cli, BadModelFileNamesTheField) {
  const std::string model = file("m.yaml", "links:\n  - {length: 1, width: 0.1, height: 0.1, mass: -1}\n");
  const CommandResult r = run_crossdyn("inverse -m " + model + " -i -", "q1,qd1,qdd1\n0,0,0\n");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr(model + ":2: links[0].mass: must be > 0"));
  expect_one_message(r);
}

TEST_F(Cli, UnknownEngineListsTheAvailableOnes) {
  const CommandResult r = run_crossdyn("inverse -m " + kModel + " -e nosuch -i -", kHeader);
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("unknown engine 'nosuch' (available: analytic"));
  expect_one_message(r);
  const CommandResult v = run_crossdyn("inverse -m " + kModel + " -e analytic:nosuch -i -", kHeader);
  EXPECT_EQ(v.status, 2);
  EXPECT_THAT(v.err, HasSubstr("engine 'analytic' has no variant 'nosuch'"));
}

TEST_F(Cli, UsageErrorsExitTwo) {
  EXPECT_EQ(run_crossdyn("").status, 2);
  EXPECT_EQ(run_crossdyn("inverse").status, 2);
  EXPECT_EQ(run_crossdyn("frobnicate").status, 2);
  EXPECT_EQ(run_crossdyn("simulate -m " + kModel + " --dt 0 -T 1 --q0 0,0,0").status, 2);
  EXPECT_EQ(run_crossdyn("simulate -m " + kModel + " --dt 1e-3 -T 1 --q0 0,0").status, 2);
  const CommandResult huge = run_crossdyn("simulate -m " + kModel + " --dt 1e-300 -T 1e10 --q0 0,0,0");
  EXPECT_EQ(huge.status, 2);
  EXPECT_EQ(huge.out, "") << "no partial CSV before the error";
  EXPECT_THAT(huge.err, HasSubstr("steps (at most 1e9)"));
  EXPECT_EQ(run_crossdyn("inverse --help").status, 0);
}

TEST_F(Cli, SimulateWritesTimeStateAndEnergy) {
  const CommandResult r = run_crossdyn("simulate -m " + kModel +
                                       " -e analytic:rk4 --dt 1e-3 -T 0.01 --every 5 --q0 0.3,-0.2,0.1");
  ASSERT_EQ(r.status, 0) << r.err;
  std::istringstream lines(r.out);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "t,q1,q2,q3,qd1,qd2,qd3,T,U,E");
  int rows = 0;
  while (std::getline(lines, line)) ++rows;
  EXPECT_EQ(rows, 3);  // t = 0, 0.005, 0.01
}

}  // namespace
}  // namespace crossdyn::testing

namespace crossdyn::testing {
namespace {

// `crossdyn inverse --engine analytic` itself (model file in, CSV through
// 17-digit text, CSV out) against the independent sympy derivation
// (tools/sympy_reference.py): <= 1e-12 relative on 24 random arms.
TEST(CliSympy, InverseAgreesWithTheSymbolicDerivation) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("crossdyn-cli-sympy-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ifstream in(std::string(CROSSDYN_SOURCE_DIR) + "/tests/data/sympy_reference.csv");
  std::string line;
  int cases = 0;
  double worst = 0.0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cell;
    std::stringstream cells(line);
    for (std::string c; std::getline(cells, c, ',');) cell.push_back(c);
    const int n = std::stoi(cell[0]);
    std::size_t k = 1;
    std::string model = "gravity: [" + cell[1 + 5 * n] + ", " + cell[2 + 5 * n] + ", 0]\nlinks:\n";
    for (int i = 0; i < n; ++i, k += 5)
      model += "  - {length: " + cell[k] + ", width: " + cell[k + 1] + ", height: " + cell[k + 2] +
               ", mass: " + cell[k + 3] + ", damping: " + cell[k + 4] + "}\n";
    k += 2;
    std::string header, row;
    for (const char* block : {"q", "qd", "qdd"})
      for (int i = 1; i <= n; ++i, ++k) {
        header += (header.empty() ? "" : ",") + std::string(block) + std::to_string(i);
        row += (row.empty() ? "" : ",") + cell[k];
      }
    const fs::path model_file = dir / ("arm" + std::to_string(cases) + ".yaml");
    std::ofstream(model_file) << model;
    const CommandResult r =
        run_crossdyn("inverse -m " + model_file.string() + " -e analytic -i -", header + "\n" + row + "\n");
    ASSERT_EQ(r.status, 0) << r.err;
    std::istringstream out(r.out);
    std::string out_header, out_row;
    std::getline(out, out_header);
    std::getline(out, out_row);
    std::stringstream values(out_row);
    double scale = 0.0, err = 0.0;
    for (int i = 0; i < n; ++i, ++k) {
      std::string v;
      std::getline(values, v, ',');
      const double want = std::stod(cell[k]);
      scale = std::max(scale, std::abs(want));
      err = std::max(err, std::abs(std::stod(v) - want));
    }
    worst = std::max(worst, err / scale);
    EXPECT_LT(err / scale, 1e-12) << n << " links: " << line;
    ++cases;
  }
  fs::remove_all(dir);
  EXPECT_EQ(cases, 24);
  std::printf("worst relative difference, crossdyn inverse vs sympy: %.3g\n", worst);
}

}  // namespace
}  // namespace crossdyn::testing
