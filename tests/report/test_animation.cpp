// The arm-motion animation (src/report/animation.hpp): a well-formed SVG,
// one animated arm per engine plus the reference in each view, no more
// frames than the cap, the first frame at the forward kinematics of the
// first recorded q (computed here from the contract's frame rules, not by
// the analytic model the report uses), two views for a spatial arm, and
// names that stay inert text.
#include <gtest/gtest.h>

#include <unistd.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "report/animation.hpp"

namespace crossdyn::report {
namespace {

namespace fs = std::filesystem;

struct LinkSpec {
  double length;
  std::array<double, 3> axis;
};

const std::vector<LinkSpec> kPlanar = {{1.0, {0, 0, 1}}, {0.8, {0, 0, 1}}, {0.6, {0, 0, 1}}};
// models/arm3d.yaml: yaw about y, pitch about z, roll about x.
const std::vector<LinkSpec> kSpatial = {{1.0, {0, 1, 0}}, {0.8, {0, 0, 1}}, {0.6, {1, 0, 0}}};

// q_j(t) of arm `which` (0: the reference): smooth, different per joint and arm.
double q_of(int which, int j, double t) { return 0.3 * (j + 1) + 0.8 * std::sin(2.0 * t + j) + 0.05 * which; }

// A results document with one trajectory entry: `samples` samples over 2 s,
// the reference and `engines` runs recording q1..qN.
Json results_with(const std::vector<LinkSpec>& links, int engines, std::size_t samples,
                  const std::string& name = "e") {
  Json model{{"name", "arm " + name}, {"gravity", {0.0, -9.81, 0.0}}, {"links", Json::array()}};
  for (const LinkSpec& l : links)
    model["links"].push_back({{"length", l.length},
                              {"width", 0.05},
                              {"height", 0.04},
                              {"mass", 1.0},
                              {"axis", {l.axis[0], l.axis[1], l.axis[2]}}});
  std::vector<double> t(samples);
  for (std::size_t k = 0; k < samples; ++k)
    t[k] = 2.0 * static_cast<double>(k) / static_cast<double>(samples - 1);
  auto with_q = [&](Json j, int which) {
    j["t"] = t;
    for (std::size_t i = 0; i < links.size(); ++i) {
      std::vector<double> q(samples);
      for (std::size_t k = 0; k < samples; ++k) q[k] = q_of(which, static_cast<int>(i), t[k]);
      j["q" + std::to_string(i + 1)] = q;
    }
    return j;
  };
  Json sc{{"name", "swing " + name}, {"model", "arm " + name}, {"params", Json::object()}};
  sc["references"] = Json::array({with_q({{"dt", 1e-3}, {"engine", "analytic " + name}}, 0)});
  sc["runs"] = Json::array();
  Json engine_list = Json::array();
  for (int e = 1; e <= engines; ++e) {
    const std::string label = name + " engine " + std::to_string(e);
    sc["runs"].push_back({{"engine", label}, {"status", "ok"}, {"series", with_q(Json::object(), e)}});
    engine_list.push_back({{"label", label}});
  }
  return {{"models", {model}}, {"engines", engine_list}, {"scenarios", {sc}}};
}

std::string svg_of(const Json& r, const std::string& title = "swing") {
  const auto a = arm_animation(r, r["scenarios"][0], title, engine_groups(r["engines"]));
  if (!a) return "";
  return animation_svg(*a);
}

// The animated polylines: class (r or e), first points, keyTimes, values.
struct Animated {
  std::string cls, points, key_times, values;
};
std::vector<Animated> animated(const std::string& svg) {
  static const std::regex re(
      R"re(<polyline class="(r|e)"[^>]* points="([^"]*)"><animate attributeName="points" dur="[^"]*" )re"
      R"re(repeatCount="indefinite" keyTimes="([^"]*)" values="([^"]*)"/>)re");
  std::vector<Animated> out;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), re); it != std::sregex_iterator(); ++it)
    out.push_back({(*it)[1], (*it)[2], (*it)[3], (*it)[4]});
  return out;
}

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (auto at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

std::vector<std::pair<double, double>> parse_points(const std::string& points) {
  std::vector<std::pair<double, double>> p;
  std::istringstream in(points);
  std::string xy;
  while (in >> xy) {
    const auto comma = xy.find(',');
    p.emplace_back(std::stod(xy.substr(0, comma)), std::stod(xy.substr(comma + 1)));
  }
  return p;
}

// Joint positions p_1 = 0 .. p_{N+1} = tip from the contract's "Spatial
// arms": R_i = R_{i-1} Rot(k_i, q_i), p_{i+1} = p_i + R_i (a_i, 0, 0).
std::vector<Eigen::Vector3d> joints(const std::vector<LinkSpec>& links, const std::vector<double>& q) {
  std::vector<Eigen::Vector3d> p{Eigen::Vector3d::Zero()};
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  for (std::size_t i = 0; i < links.size(); ++i) {
    const Eigen::Vector3d k(links[i].axis[0], links[i].axis[1], links[i].axis[2]);
    R = R * Eigen::AngleAxisd(q[i], k).toRotationMatrix();
    p.push_back(p.back() + R * Eigen::Vector3d(links[i].length, 0, 0));
  }
  return p;
}

// python3's XML parser on the text: "" when well-formed, else its message.
// nullopt when there is no python3 (the test skips, saying so).
std::optional<std::string> xml_error(const std::string& xml) {
  if (std::system("command -v python3 >/dev/null 2>&1") != 0) return std::nullopt;
  const fs::path file = fs::temp_directory_path() / ("crossdyn-anim-" + std::to_string(::getpid()) + ".svg");
  std::ofstream(file) << xml;
  const std::string cmd = "python3 -c 'import sys, xml.dom.minidom; xml.dom.minidom.parse(sys.argv[1])' '" +
                          file.string() + "' 2>&1";
  std::string out;
  if (FILE* p = ::popen(cmd.c_str(), "r")) {
    char buf[512];
    while (std::fgets(buf, sizeof buf, p)) out += buf;
    if (::pclose(p) != 0 && out.empty()) out = "python3 failed";
  }
  fs::remove(file);
  return out;
}

TEST(Animation, WellFormedXml) {
  for (const auto* links : {&kPlanar, &kSpatial}) {
    const auto err = xml_error(svg_of(results_with(*links, 4, 201)));
    if (!err) GTEST_SKIP() << "python3 not found: cannot parse the SVG";
    EXPECT_EQ(*err, "");
  }
}

TEST(Animation, OneArmPerEnginePlusTheReferenceInEachView) {
  for (int engines : {1, 5, 17}) {
    const std::string planar = svg_of(results_with(kPlanar, engines, 101));
    const auto arms = animated(planar);
    ASSERT_EQ(arms.size(), static_cast<std::size_t>(engines + 1));
    EXPECT_EQ(arms[0].cls, "r");
    for (std::size_t i = 1; i < arms.size(); ++i) EXPECT_EQ(arms[i].cls, "e");
    EXPECT_EQ(count(planar, "<g class=\"view\""), 1u);
    // The legend names every engine once.
    for (int e = 1; e <= engines; ++e)
      EXPECT_EQ(count(planar, ">e engine " + std::to_string(e) + "<"), 1u) << planar;

    const std::string spatial = svg_of(results_with(kSpatial, engines, 101));
    EXPECT_EQ(animated(spatial).size(), 2u * static_cast<std::size_t>(engines + 1));
    EXPECT_EQ(count(spatial, "<g class=\"view\""), 2u) << "a spatial arm gets two orthographic views";
    EXPECT_NE(spatial.find("front: x–y"), std::string::npos);
    EXPECT_NE(spatial.find("top: x–z"), std::string::npos);
  }
}

TEST(Animation, FramesAtMostTheCapFirstAndLastIncluded) {
  for (std::size_t n = 1; n <= 1000; ++n) {
    const auto f = animation_frames(n);
    ASSERT_LE(f.size(), kMaxAnimationFrames) << n;
    EXPECT_EQ(f.front(), 0u);
    EXPECT_EQ(f.back(), n - 1);
    for (std::size_t i = 1; i < f.size(); ++i) EXPECT_LT(f[i - 1], f[i]);
  }
  EXPECT_EQ(animation_frames(201).size(), 51u);  // 2 s at 0.01 s: every 4th sample
  EXPECT_EQ(animation_frames(101).size(), 51u);  // 1 s at 0.01 s: every 2nd
  EXPECT_EQ(animation_frames(30).size(), 30u);   // under the cap: all

  for (const Animated& a : animated(svg_of(results_with(kSpatial, 3, 201)))) {
    const std::size_t values = count(a.values, ";") + 1, keys = count(a.key_times, ";") + 1;
    EXPECT_EQ(values, 51u);
    EXPECT_EQ(keys, values);
    EXPECT_EQ(a.key_times.substr(0, 2), "0;");
    EXPECT_EQ(a.key_times.substr(a.key_times.size() - 2), ";1");
    EXPECT_EQ(a.values.substr(0, a.points.size()), a.points) << "the still picture is the first frame";
  }
}

// The first frame of the reference and of each engine: the joint positions
// of its first recorded q, in pixels from the base (x right; y up, or z down
// in a top view), rounded to 0.1 px.
void expect_first_frame_is_forward_kinematics(const std::vector<LinkSpec>& links) {
  const Json r = results_with(links, 3, 201);
  const auto a = arm_animation(r, r["scenarios"][0], "swing", engine_groups(r["engines"]));
  ASSERT_TRUE(a);
  const double scale = pixels_per_metre(a->arm);
  const auto arms = animated(animation_svg(*a));
  const std::size_t per_view = 4, views = arms.size() / per_view;
  ASSERT_EQ(arms.size() % per_view, 0u);
  for (std::size_t v = 0; v < views; ++v)
    for (std::size_t which = 0; which < per_view; ++which) {
      std::vector<double> q0;
      for (std::size_t j = 0; j < links.size(); ++j)
        q0.push_back(q_of(static_cast<int>(which), static_cast<int>(j), 0.0));
      const auto expected = joints(links, q0);
      const auto drawn = parse_points(arms[v * per_view + which].points);
      ASSERT_EQ(drawn.size(), expected.size());
      for (std::size_t i = 0; i < drawn.size(); ++i) {
        const double down = v == 0 ? -expected[i].y() : expected[i].z();
        // Round-off bound: coordinates are written to 0.1 px, so at most
        // 0.05 px off (plus double rounding of the product).
        EXPECT_NEAR(drawn[i].first, scale * expected[i].x(), 0.05 + 1e-9)
            << "view " << v << " arm " << which << " joint " << i;
        EXPECT_NEAR(drawn[i].second, scale * down, 0.05 + 1e-9)
            << "view " << v << " arm " << which << " joint " << i;
      }
    }
}

TEST(Animation, FirstFrameIsTheForwardKinematicsOfTheFirstQPlanar) {
  expect_first_frame_is_forward_kinematics(kPlanar);
}

TEST(Animation, FirstFrameIsTheForwardKinematicsOfTheFirstQSpatial) {
  expect_first_frame_is_forward_kinematics(kSpatial);
}

TEST(Animation, HostileNamesStayInertText) {
  const std::string hostile =
      "<script>alert(1)</script> & \"q\" 'x' ]]> <!-- \x01\x1f\r\n <img src=x onerror=a>";
  const Json r = results_with(kSpatial, 2, 41, hostile);
  const std::string svg = svg_of(r, "swing " + hostile);
  ASSERT_FALSE(svg.empty());
  EXPECT_EQ(svg.find("<script"), std::string::npos);
  EXPECT_EQ(svg.find("<img"), std::string::npos);
  EXPECT_EQ(svg.find("<!--"), std::string::npos);
  EXPECT_NE(svg.find("&lt;script&gt;alert(1)&lt;/script&gt; &amp; &quot;q&quot; &apos;x&apos;"),
            std::string::npos);
  EXPECT_EQ(svg.find('\x01'), std::string::npos) << "a control character is not XML";
  const auto err = xml_error(svg);
  if (!err) GTEST_SKIP() << "python3 not found: cannot parse the SVG";
  EXPECT_EQ(*err, "");
}

TEST(Animation, NothingToAnimateWithoutRecordedAngles) {
  Json r = results_with(kPlanar, 2, 21);
  for (Json& run : r["scenarios"][0]["runs"]) run["series"].erase("q2");
  EXPECT_FALSE(arm_animation(r, r["scenarios"][0], "s", engine_groups(r["engines"])));

  r = results_with(kPlanar, 2, 21);
  r["scenarios"][0]["references"][0].erase("q1");
  EXPECT_FALSE(arm_animation(r, r["scenarios"][0], "s", engine_groups(r["engines"])));
}

TEST(Animation, ARunWithAnAngleNotFiniteIsNamedNotDrawn) {
  Json r = results_with(kPlanar, 2, 21);
  r["scenarios"][0]["runs"][1]["series"]["q3"][7] = nullptr;  // how results.json writes a NaN
  const auto a = arm_animation(r, r["scenarios"][0], "s", engine_groups(r["engines"]));
  ASSERT_TRUE(a);
  ASSERT_EQ(a->engines.size(), 1u);
  ASSERT_EQ(a->left_out, std::vector<std::string>{"e engine 2"});
  EXPECT_NE(animation_figure(*a, "plots/x.svg")
                .caption.find("Not drawn (a joint angle not finite at some "
                              "sample): e engine 2."),
            std::string::npos);
}

}  // namespace
}  // namespace crossdyn::report
