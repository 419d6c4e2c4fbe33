// The report's inputs as a reader wants them: the shortest round-trip form
// of a number, and "overridden" decided by value (issue 16).
#include <gtest/gtest.h>

#include <cstdlib>

#include "report/values.hpp"

using namespace crossdyn::report;

TEST(ReportValues, ShortestFormReadsBackExactly) {
  EXPECT_EQ(shortest_number(-9.81), "-9.81");
  EXPECT_EQ(shortest_number(0.04), "0.04");
  EXPECT_EQ(shortest_number(1e-10), "1e-10");
  for (double v : {-9.81, 0.1 + 0.2, 1.0 / 3.0, 6.02214076e23, 5e-324})
    EXPECT_EQ(std::strtod(shortest_number(v).c_str(), nullptr), v) << shortest_number(v);
}

TEST(ReportValues, TidyRewritesOnlyLongDecimals) {
  EXPECT_EQ(tidy_numbers("0 -9.8100000000000005 0"), "0 -9.81 0");
  EXPECT_EQ(tidy_numbers("(0, -9.8100000000000005, 0) m/s^2"), "(0, -9.81, 0) m/s^2");
  EXPECT_EQ(tidy_numbers("0.040000000000000001"), "0.04");
  // Integers, words with digits and already short numbers stay as written.
  EXPECT_EQ(tidy_numbers("1000000 steps on arm3, 1e+30, 1/60 s"), "1000000 steps on arm3, 1e+30, 1/60 s");
}

TEST(ReportValues, OverriddenIsDecidedByValue) {
  // The case: the same value spelled per joint.
  EXPECT_FALSE(overridden_by_value("0 0 0", "0", true));
  EXPECT_FALSE(overridden_by_value("0 -9.8100000000000005 0", "0 -9.81 0", true));
  EXPECT_FALSE(overridden_by_value("(0, -9.81, 0) m/s^2", "(0, -9.8100000000000005, 0) m/s^2", true));
  EXPECT_TRUE(overridden_by_value("0 -9.81 0", "0 0 -9.81", false));
  EXPECT_TRUE(overridden_by_value("0.1 0 0", "0", false));
  EXPECT_TRUE(overridden_by_value("1e+30", "100", false));
  EXPECT_TRUE(overridden_by_value("0 0", "0 0 0", false));  // a different count
  EXPECT_TRUE(overridden_by_value("0 m", "0 s", true));     // different units: the adapter says
  // Text that is not a list of numbers: the adapter's own judgement.
  EXPECT_TRUE(overridden_by_value("none (d = 0)", "none", true));
  EXPECT_FALSE(overridden_by_value("none (d = 0)", "none", false));
  EXPECT_FALSE(overridden_by_value("Euler", "Euler", true));
}
