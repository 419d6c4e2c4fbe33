// Hostile input into reports (docs/reliability.md, "Hostile input"): names
// that carry HTML, Markdown, shell and gnuplot metacharacters, path
// traversal and newlines, in the model, the suite, the scenario and the
// engine label, render inert in index.html and report.md; nothing is
// written outside --out; gnuplot runs the plot scripts without running
// anything the labels say.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>

#include "support/run_command.hpp"

namespace crossdyn {
namespace {

namespace fs = std::filesystem;
using crossdyn::testing::slurp;

// Every trick at once; PWNED_* files appear if any shell or gnuplot
// command substitution runs. YAML double-quoted: \n is a newline.
const char* const kHostile =
    R"(<script>alert(1)</script> | a|b `touch PWNED_backtick` $(touch PWNED_dollar); touch PWNED_semicolon )"
    R"(../../../escape \"q\" 'single' @macro {\\bf x} *em* _u_ [link](javascript:alert(1)) <img src=x onerror=alert(1)>)"
    R"(\nsystem(\"touch PWNED_system\")\nsecond line # heading)";

class HostileInput : public ::testing::Test {
 protected:
  fs::path work = fs::temp_directory_path() / ("crossdyn-hostile-" + std::to_string(::getpid()));
  void SetUp() override {
    fs::remove_all(work);
    fs::create_directories(work / "in");
    std::ofstream(work / "in" / "model.yaml")
        << "name: \"arm " << kHostile << "\"\ngravity: [0.0, -9.81, 0.0]\nlinks:\n"
        << "  - {length: 1.0, width: 0.05, height: 0.05, mass: 2.0}\n"
        << "  - {length: 0.8, width: 0.05, height: 0.05, mass: 1.5}\n";
    std::ofstream(work / "in" / "suite.yaml")
        << "name: \"suite " << kHostile << "\"\nmodel: model.yaml\nengines:\n"
        << "  - {id: analytic:rk4, label: \"engine " << kHostile << "\"}\n"
        << "  - analytic:euler\nscenarios:\n"
        << "  - name: \"swing " << kHostile << "\"\n    type: free_swing\n    q0: [0.3, -0.2]\n"
        << "    dt: 1.0e-3\n    duration: 0.05\n    sample_interval: 0.01\n"
        << "    thresholds: {trajectory_max_error: 1.0}\n"
        << "  - {name: \"ids " << kHostile << "\", type: inverse_dynamics, states: 3}\n";
  }
  void TearDown() override { fs::remove_all(work); }

  // Runs crossdyn in `work` (so relative escapes would land beside it).
  int crossdyn(const std::string& args) {
    const std::string cmd = "cd '" + work.string() + "' && " + CROSSDYN_EXE + " " + args + " >" +
                            (work / "stdout").string() + " 2>" + (work / "stderr").string();
    const int raw = std::system(cmd.c_str());
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  }

  void expect_no_pwned() {
    for (const fs::path& d : {work, work.parent_path(), fs::current_path()})
      for (const auto& e : fs::directory_iterator(d))
        EXPECT_THAT(e.path().filename().string(), ::testing::Not(::testing::StartsWith("PWNED")))
            << "a command in a name ran: " << e.path();
    for (const auto& e : fs::recursive_directory_iterator(work))
      EXPECT_THAT(e.path().filename().string(), ::testing::Not(::testing::StartsWith("PWNED"))) << e.path();
  }
};

// Table rows of report.md: the unescaped '|' per row equal the header's.
void expect_tables_intact(const std::string& md) {
  std::istringstream in(md);
  std::string line;
  int columns = -1, line_no = 0;
  auto pipes = [](const std::string& l) {
    int n = 0;
    for (std::size_t i = 0; i < l.size(); ++i)
      if (l[i] == '|' && (i == 0 || l[i - 1] != '\\')) ++n;
    return n;
  };
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] != '|') {
      columns = -1;
      continue;
    }
    if (columns < 0) columns = pipes(line);
    EXPECT_EQ(pipes(line), columns) << "report.md:" << line_no << ": " << line;
  }
}

TEST_F(HostileInput, ReportRendersNamesInertAndWritesOnlyUnderOut) {
  ASSERT_EQ(crossdyn("report in/suite.yaml --out out --jobs 1"), 0) << slurp((work / "stderr").string());
  const std::string html = slurp((work / "out" / "index.html").string());
  const std::string md = slurp((work / "out" / "report.md").string());
  ASSERT_FALSE(html.empty());
  ASSERT_FALSE(md.empty());

  // HTML: no element or attribute from the names; the names are there, escaped.
  std::string lower = html;
  std::transform(lower.begin(), lower.end(), lower.begin(), ::tolower);
  EXPECT_EQ(lower.find("<script"), std::string::npos);
  EXPECT_EQ(lower.find("<img src=x"), std::string::npos);
  EXPECT_THAT(html, ::testing::HasSubstr("&lt;script&gt;alert(1)&lt;/script&gt;"));
  EXPECT_THAT(html, ::testing::Not(::testing::HasSubstr("href=\"javascript")));

  // Markdown: no raw HTML, no code span or link opened by a name, tables whole.
  EXPECT_EQ(md.find("<script"), std::string::npos);
  EXPECT_EQ(md.find("<img"), std::string::npos);
  for (auto at = md.find("](javascript"); at != std::string::npos; at = md.find("](javascript", at + 1))
    EXPECT_EQ(md[at - 1], '\\') << "a name opened a link: " << md.substr(at - 20, 40);
  EXPECT_EQ(md.find(" `touch"), std::string::npos) << "a backtick opened a code span";
  EXPECT_THAT(md, ::testing::HasSubstr("\\`touch PWNED_backtick\\`"));
  expect_tables_intact(md);

  // Files: everything crossdyn wrote is inside out/ (plus our inputs and
  // the captured output); data and plot names are file-safe stems.
  const fs::path out = fs::canonical(work / "out");
  int plots = 0;
  for (const auto& e : fs::recursive_directory_iterator(work)) {
    if (!e.is_regular_file()) continue;
    const fs::path p = fs::canonical(e.path());
    const std::string rel = p.lexically_relative(work).string();
    if (rel == "in/model.yaml" || rel == "in/suite.yaml" || rel == "stdout" || rel == "stderr") continue;
    EXPECT_EQ(p.string().rfind(out.string() + "/", 0), 0u) << "written outside --out: " << p;
    EXPECT_THAT(p.filename().string(), ::testing::MatchesRegex("[A-Za-z0-9._-]+")) << p;
    if (p.extension() == ".svg") ++plots;
  }
  EXPECT_GT(plots, 0) << "gnuplot drew nothing: the injection test would prove nothing";
  for (const auto& e : fs::directory_iterator(work.parent_path()))
    EXPECT_THAT(e.path().filename().string(), ::testing::Not(::testing::StartsWith("escape"))) << e.path();

  // Arm animations (the SVGs with animated points, drawn when the results
  // record q1..qN; a long name's file stem is cut and hashed, so they are
  // told by content): the scenario and engine names are escaped text there too.
  int animations = 0;
  for (const auto& e : fs::directory_iterator(out / "plots")) {
    if (e.path().extension() != ".svg") continue;
    const std::string svg = slurp(e.path().string());
    if (svg.find("<animate attributeName=\"points\"") == std::string::npos) continue;
    ++animations;
    std::string svg_lower = svg;
    std::transform(svg_lower.begin(), svg_lower.end(), svg_lower.begin(), ::tolower);
    EXPECT_EQ(svg_lower.find("<script"), std::string::npos) << e.path();
    EXPECT_EQ(svg_lower.find("<img"), std::string::npos) << e.path();
    EXPECT_THAT(svg, ::testing::HasSubstr("engine &lt;script&gt;alert(1)&lt;/script&gt;")) << e.path();
  }
  EXPECT_EQ(animations, 1) << "one trajectory entry, its q1..qN recorded";

  // Plot scripts: a name's newline never starts a line of its own (a
  // gnuplot command: system("...") would run), and every label is one
  // single-quoted literal ('' is a quote inside one), so quotes balance.
  for (const auto& e : fs::directory_iterator(out / "plots")) {
    if (e.path().extension() != ".gp") continue;
    std::istringstream in(slurp(e.path().string()));
    std::string line;
    while (std::getline(in, line)) {
      EXPECT_FALSE(line.starts_with("system(") || line.starts_with("second line"))
          << e.path() << ": " << line;
      if (!line.starts_with("#") && line.find("PWNED") != std::string::npos) {
        EXPECT_EQ(std::count(line.begin(), line.end(), '\'') % 2, 0) << e.path() << ": " << line;
      }
    }
  }
  expect_no_pwned();
}

TEST_F(HostileInput, ValidateJunitAndTableStayWellFormed) {
  const int status = crossdyn("validate in/suite.yaml --out out --junit out/junit.xml --jobs 1");
  EXPECT_EQ(status, 0) << slurp((work / "stderr").string());
  const std::string xml = slurp((work / "out" / "junit.xml").string());
  EXPECT_EQ(xml.find("<script"), std::string::npos);
  EXPECT_THAT(xml, ::testing::HasSubstr("&lt;script&gt;"));
  // No attribute is closed early by a name's quote.
  EXPECT_EQ(xml.find("\"q\""), std::string::npos);
  expect_no_pwned();
}

// --out itself: crossdyn writes where it is pointed, and only there.
TEST_F(HostileInput, OutPathWithDotDotStaysWhereItResolves) {
  fs::create_directories(work / "a" / "b");
  ASSERT_EQ(crossdyn("validate in/suite.yaml --out a/b/../c"), 0) << slurp((work / "stderr").string());
  EXPECT_TRUE(fs::exists(work / "a" / "c" / "results.json"));
  EXPECT_TRUE(fs::is_empty(work / "a" / "b"));
}

}  // namespace
}  // namespace crossdyn
