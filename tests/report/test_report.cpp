// crossdyn report from a committed results fixture: every file the report
// references exists, index.html stands alone and fetches nothing, every plot
// has axis labels and a legend, and bad input exits 2 naming the file.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <regex>
#include <set>
#include <stdexcept>

#include "report/document.hpp"
#include "report/gnuplot.hpp"
#include "report/report.hpp"
#include "support/run_command.hpp"

namespace fs = std::filesystem;
using crossdyn::testing::run_crossdyn;
using crossdyn::testing::slurp;

namespace {

const std::string kFixture = std::string(CROSSDYN_SOURCE_DIR) + "/tests/report/data/results.json";

bool have_gnuplot() {
  try {
    crossdyn::report::find_gnuplot();
    return true;
  } catch (const std::runtime_error&) {
    return false;
  }
}

// One report of the fixture per test binary, rendered by the real command.
const fs::path& rendered() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("crossdyn-report-test-" + std::to_string(::getpid()));
    fs::remove_all(d);
    const auto r = run_crossdyn("report --results " + kFixture + " --out " + d.string());
    if (r.status != 0) throw std::runtime_error("crossdyn report failed: " + r.err);
    return d;
  }();
  return dir;
}

#define REQUIRE_GNUPLOT() \
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot not installed (apt-get install gnuplot-nox)"

// Every value of src="..." and href="..." (either quote). A scanner, not
// std::regex: that recurses per character and overflows on a data: URI.
std::vector<std::string> html_links(const std::string& html) {
  std::string lower = html;
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  std::vector<std::string> out;
  for (const std::string attr : {"src", "href"}) {
    for (std::size_t at = lower.find(attr); at != std::string::npos; at = lower.find(attr, at + 1)) {
      if (at > 0 && (std::isalnum(static_cast<unsigned char>(lower[at - 1])) || lower[at - 1] == '-'))
        continue;
      std::size_t k = at + attr.size();
      while (k < lower.size() && lower[k] == ' ') ++k;
      if (k >= lower.size() || lower[k] != '=') continue;
      ++k;
      while (k < lower.size() && lower[k] == ' ') ++k;
      if (k >= lower.size() || (lower[k] != '"' && lower[k] != '\'')) continue;
      const std::size_t end = html.find(html[k], k + 1);
      if (end == std::string::npos) continue;
      out.push_back(html.substr(k + 1, end - k - 1));
    }
  }
  return out;
}

// Every target of a Markdown link or image: [text](target), ![alt](target).
std::vector<std::string> markdown_links(const std::string& md) {
  std::vector<std::string> out;
  const std::regex link(R"(\]\(([^)\s]+)\))");
  for (auto it = std::sregex_iterator(md.begin(), md.end(), link); it != std::sregex_iterator(); ++it)
    out.push_back((*it)[1].str());
  for (const std::string& l : html_links(md)) out.push_back(l);
  return out;
}

bool is_remote(const std::string& url) {
  return url.starts_with("http:") || url.starts_with("https:") || url.starts_with("//") ||
         url.find("://") != std::string::npos;
}

void expect_fetches_nothing(const std::string& text, const std::string& name) {
  EXPECT_EQ(text.find("<script src"), std::string::npos) << name;
  EXPECT_FALSE(
      std::regex_search(text, std::regex(R"(@import\s+url\(\s*['"]?(https?:)?//)", std::regex::icase)))
      << name;
  EXPECT_FALSE(std::regex_search(text, std::regex(R"(url\(\s*['"]?(https?:)?//)", std::regex::icase)))
      << name;
}

std::vector<fs::path> files(const fs::path& dir, const std::string& ext) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ext) out.push_back(e.path());
  return out;
}

}  // namespace

TEST(Report, WritesEveryOutput) {
  REQUIRE_GNUPLOT();
  const fs::path& d = rendered();
  for (const char* f : {"index.html", "report.md", "results.json"}) EXPECT_TRUE(fs::exists(d / f)) << f;
  // The fixture has one scenario of each type: at least its required plots.
  EXPECT_GE(files(d / "plots", ".svg").size(), 11u);
  EXPECT_EQ(files(d / "plots", ".svg").size(), files(d / "plots", ".gp").size());
  EXPECT_FALSE(files(d / "data", ".csv").empty());
  // results.json is the document rendered.
  EXPECT_EQ(crossdyn::report::load_results((d / "results.json").string()),
            crossdyn::report::load_results(kFixture));
}

TEST(Report, MarkdownReferencesOnlyFilesThatExist) {
  REQUIRE_GNUPLOT();
  const fs::path& d = rendered();
  const std::string md = slurp((d / "report.md").string());
  const auto links = markdown_links(md);
  ASSERT_FALSE(links.empty());
  // In-page links (the overview's cells) go to a heading's GitHub anchor.
  std::set<std::string> anchors;
  for (std::size_t at = 0; (at = md.find("\n#", at)) != std::string::npos; ++at) {
    const std::size_t start = md.find(' ', at), end = md.find('\n', at + 1);
    anchors.insert(crossdyn::report::markdown_anchor(md.substr(start + 1, end - start - 1)));
  }
  for (const std::string& l : links) {
    EXPECT_FALSE(is_remote(l)) << l;
    EXPECT_FALSE(l.starts_with("/")) << "absolute path " << l;
    if (l.starts_with("#"))
      EXPECT_TRUE(anchors.count(l.substr(1))) << "report.md links to a missing heading: " << l;
    else
      EXPECT_TRUE(fs::exists(d / l)) << "report.md links to a missing file: " << l;
  }
  // Every plot image is linked from report.md.
  for (const fs::path& svg : files(d / "plots", ".svg"))
    EXPECT_NE(md.find("](plots/" + svg.filename().string() + ")"), std::string::npos) << svg;
  expect_fetches_nothing(md, "report.md");
}

// The first screen answers: the verdict matrix comes before the setup, one
// row per engine, each cell linking to its scenario's section; the headline
// plots follow it; the defaults audit is one table.
TEST(Report, OverviewComesFirstAndLinksToTheDetails) {
  REQUIRE_GNUPLOT();
  const fs::path& d = rendered();
  const std::string html = slurp((d / "index.html").string());
  const std::size_t overview = html.find("<h2 id=\"Overview\">"), setup = html.find("<h2 id=\"Setup\">");
  ASSERT_NE(overview, std::string::npos);
  ASSERT_NE(setup, std::string::npos);
  EXPECT_LT(overview, setup);
  const std::size_t headline = html.find("Headline plots");
  EXPECT_LT(headline, setup);
  // Every in-page link has its target.
  int cells = 0;
  for (const std::string& l : html_links(html)) {
    if (!l.starts_with("#")) continue;
    ++cells;
    EXPECT_NE(html.find("id=\"" + l.substr(1) + "\""), std::string::npos) << l;
  }
  EXPECT_GE(cells, 5 * 6);  // 5 engines x 6 scenarios in the fixture, a few not run
  // The fixture's MuJoCo gravity reads back in its shortest form, and
  // joint_damping "0 0 0" against "0" is not marked overridden.
  const std::string md = slurp((d / "report.md").string());
  EXPECT_EQ(md.find("9.8100000000000005"), std::string::npos);
  const std::size_t damping = md.find("| joint_damping |");
  ASSERT_NE(damping, std::string::npos);
  const std::string row = md.substr(damping, md.find('\n', damping) - damping);
  EXPECT_NE(row.find("| 0 0 0 |"), std::string::npos) << row;
  EXPECT_EQ(row.find("**0 0 0"), std::string::npos) << row;
  EXPECT_EQ(md.find("#### mujoco:euler"), std::string::npos) << "the audit is one table, not one per engine";
}

TEST(Report, HtmlIsSelfContained) {
  REQUIRE_GNUPLOT();
  const fs::path& d = rendered();
  const std::string html = slurp((d / "index.html").string());
  const auto links = html_links(html);
  std::size_t images = 0;
  for (const std::string& l : links) {
    EXPECT_FALSE(is_remote(l)) << l;
    // No relative file references at all: data: URIs and in-page anchors only.
    EXPECT_TRUE(l.starts_with("data:") || l.starts_with("#")) << "index.html refers to a file: " << l;
    images += l.starts_with("data:image/svg+xml;base64,");
  }
  EXPECT_EQ(images, files(d / "plots", ".svg").size()) << "every plot embedded";
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  expect_fetches_nothing(html, "index.html");
}

TEST(Report, EveryPlotHasAxisLabelsAndALegend) {
  REQUIRE_GNUPLOT();
  const fs::path& d = rendered();
  for (const fs::path& gp : files(d / "plots", ".gp")) {
    const std::string script = slurp(gp.string());
    const std::string svg = slurp((d / "plots" / gp.stem()).string() + ".svg");
    std::smatch m;
    for (const char* axis : {"xlabel", "ylabel"}) {
      ASSERT_TRUE(std::regex_search(script, m, std::regex(std::string("set ") + axis + " '([^']+)'")))
          << gp << " has no " << axis;
      EXPECT_NE(m[1].str().find('('), std::string::npos) << gp << ": " << axis << " without units: " << m[1];
      EXPECT_NE(svg.find(m[1].str()), std::string::npos) << gp << ": " << axis << " not drawn";
    }
    EXPECT_EQ(script.find("unset key"), std::string::npos) << gp;
    EXPECT_EQ(script.find("notitle"), std::string::npos) << gp;
    // Every plotted item has a legend entry, and the legend is drawn.
    const std::string plot = script.substr(script.find("\nplot "));
    int items = 0;
    const std::regex title(" title '((?:[^']|'')+)'");  // gnuplot doubles a quote inside quotes
    for (auto it = std::sregex_iterator(plot.begin(), plot.end(), title); it != std::sregex_iterator();
         ++it, ++items)
      EXPECT_NE(svg.find(">" + std::regex_replace((*it)[1].str(), std::regex("''"), "'") + "<"),
                std::string::npos)
          << gp << ": legend entry not drawn: " << (*it)[1];
    EXPECT_GT(items, 0) << gp;
    if (script.find("set logscale y") != std::string::npos) {
      EXPECT_NE(script.find("fl("), std::string::npos) << gp << ": log axis without the zero floor";
    }
  }
}

TEST(Report, CaptionsSayWhereZerosGo) {
  REQUIRE_GNUPLOT();
  const std::string md = slurp((rendered() / "report.md").string());
  EXPECT_NE(md.find("exact zeros included) are drawn at 1e-17"), std::string::npos);
  EXPECT_NE(md.find("Defaults audit"), std::string::npos);
  EXPECT_NE(md.find("Reproducibility"), std::string::npos);
  EXPECT_NE(md.find("_n/a_"), std::string::npos) << "ode:step offers no inverse dynamics: n/a in the table";
}

TEST(ReportInput, MissingResultsFileExits2NamingIt) {
  const fs::path out = fs::temp_directory_path() / ("crossdyn-report-bad-" + std::to_string(::getpid()));
  const auto r = run_crossdyn("report --results /nonexistent/results.json --out " + out.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("/nonexistent/results.json"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "index.html"));
}

TEST(ReportInput, InvalidResultsExit2NamingTheFile) {
  const fs::path dir = fs::temp_directory_path() / ("crossdyn-report-bad-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::pair<const char*, const char*> cases[] = {
      {"notjson.json", "{ this is not json"},
      {"wrongformat.json", R"({"format": "something/2"})"},
      {"oldformat.json", R"({"format": "crossdyn-results/1"})"},
      {"noscenarios.json", R"({"format": "crossdyn-results/2"})"}};
  for (const auto& [name, text] : cases) {
    const std::string path = (dir / name).string();
    std::ofstream(path) << text;
    const auto r = run_crossdyn("report --results " + path + " --out " + (dir / "out").string());
    EXPECT_EQ(r.status, 2) << name;
    EXPECT_NE(r.err.find(path), std::string::npos) << name << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one message: " << r.err;
    EXPECT_FALSE(fs::exists(dir / "out" / "index.html")) << name;
    if (std::string(name) == "oldformat.json") {
      EXPECT_NE(r.err.find("run the suite again"), std::string::npos) << r.err;
    }
  }
  fs::remove_all(dir);
}

TEST(ReportInput, NeitherSuiteNorResultsExits2) {
  const auto r = run_crossdyn("report --out /tmp/crossdyn-report-none");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--results"), std::string::npos) << r.err;
}

namespace crossdyn::report {
namespace {

// The verdict matrix and every check table colour a cell by mark_of: a
// failed check drawn as passed would turn the report's answer around.
TEST(ReportMarks, EachStatusHasItsMark) {
  EXPECT_EQ(mark_of("pass"), Mark::pass);
  EXPECT_EQ(mark_of("fail"), Mark::fail);
  EXPECT_EQ(mark_of("skip"), Mark::skip);
  EXPECT_EQ(mark_of("missing"), Mark::skip);
  EXPECT_EQ(mark_of("unresolved"), Mark::unresolved);
  EXPECT_EQ(mark_of("anything else"), Mark::none);
}

}  // namespace
}  // namespace crossdyn::report
