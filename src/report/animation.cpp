#include "report/animation.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "analytic/lagrangian.hpp"
#include "report/plots.hpp"

namespace crossdyn::report {
namespace {

// Layout [px]: square views side by side, the legend to their right.
constexpr double kView = 320;       // a view's width and height
constexpr double kMargin = 12;      // inside a view, around the arm's reach
constexpr double kTop = 44;         // title and view labels above the views
constexpr double kGap = 10;         // between views, and around the drawing
constexpr double kRow = 16;         // legend row height
constexpr double kCharWidth = 6.6;  // legend text at 11 px, a generous average

// Dash patterns by engine family (EngineGroups panel), as the plots tell
// families apart by panel.
const char* kDashes[] = {"", "6 3", "2 2", "8 3 2 3"};

struct View {
  std::string label;
  int right, down;   // world axes drawn to the right and downwards (0 x, 1 y, 2 z)
  double down_sign;  // +1: the world axis points down the page, −1: up
};

std::vector<View> views_of(const Arm& arm) {
  if (arm.is_planar()) return {{"x–y plane (x →, y ↑)", 0, 1, -1}};
  return {{"front: x–y (x →, y ↑)", 0, 1, -1}, {"top: x–z, from +y (x →, z ↓)", 0, 2, +1}};
}

// v rounded to 0.1, shortest text: "12.3", "-.5", "7", "0".
std::string tenths(double v) {
  long n = std::lround(v * 10.0);
  if (n == 0) return "0";
  std::string s = n < 0 ? "-" : "";
  n = std::labs(n);
  if (n >= 10) s += std::to_string(n / 10);
  if (n % 10 != 0) s += "." + std::to_string(n % 10);
  return s;
}

// A fraction in [0, 1] to 4 decimals, shortest: "0", ".0204", "1".
std::string fraction(double f) {
  const long n = std::lround(std::clamp(f, 0.0, 1.0) * 1e4);
  if (n == 0) return "0";
  if (n == 10000) return "1";
  std::string d = std::to_string(n);
  d = std::string(4 - d.size(), '0') + d;
  while (d.back() == '0') d.pop_back();
  return "." + d;
}

std::string seconds_text(double s) {
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, s, std::chars_format::general, 4);
  return std::string(buf, r.ptr);
}

// One frame of one arm in one view: "0,0 x1,y1 … xN,yN" [px from the base].
std::string frame_points(const analytic::Lagrangian& fk, const Eigen::VectorXd& q, const View& v,
                         double scale) {
  std::string s;
  for (int i = 0; i <= fk.dof(); ++i) {
    const Eigen::Vector3d p = fk.joint_position(q, i);
    s += (i ? " " : "") + tenths(scale * p[v.right]) + "," + tenths(v.down_sign * scale * p[v.down]);
  }
  return s;
}

bool is_q_column(const Json& series, const std::string& key, std::size_t n) {
  if (!series.contains(key) || !series[key].is_array() || series[key].size() != n) return false;
  for (const Json& x : series[key])
    if (!x.is_number() || !std::isfinite(x.get<double>())) return false;
  return true;
}

// q at every sample from columns q1..qN of `series`, or empty if a column
// is missing, of another length, or not finite throughout.
std::vector<Eigen::VectorXd> q_samples(const Json& series, int dof, std::size_t n) {
  if (!series.is_object() || n == 0) return {};
  for (int j = 0; j < dof; ++j)
    if (!is_q_column(series, "q" + std::to_string(j + 1), n)) return {};
  std::vector<Eigen::VectorXd> q(n, Eigen::VectorXd(dof));
  for (int j = 0; j < dof; ++j) {
    const Json& col = series["q" + std::to_string(j + 1)];
    for (std::size_t k = 0; k < n; ++k) q[k][j] = col[k].get<double>();
  }
  return q;
}

bool has_q_columns(const Json& series, int dof) {
  if (!series.is_object()) return false;
  for (int j = 0; j < dof; ++j)
    if (!series.contains("q" + std::to_string(j + 1))) return false;
  return true;
}

}  // namespace

Arm arm_of_model(const Json& model) {
  Arm arm;
  arm.name = model.value("name", "");
  if (model.contains("gravity") && model["gravity"].is_array() && model["gravity"].size() == 3)
    for (int i = 0; i < 3; ++i) arm.gravity[i] = model["gravity"][i].get<double>();
  for (const Json& l : model["links"]) {
    Link link;
    link.length = l.value("length", 0.0);
    link.width = l.value("width", 0.0);
    link.height = l.value("height", 0.0);
    link.mass = l.value("mass", 0.0);
    link.damping = l.value("damping", 0.0);
    if (l.contains("axis") && l["axis"].is_array() && l["axis"].size() == 3)
      for (int i = 0; i < 3; ++i) link.axis[i] = l["axis"][i].get<double>();
    arm.links.push_back(link);
  }
  return arm;
}

std::optional<ArmAnimation> arm_animation(const Json& results, const Json& scenario, const std::string& title,
                                          const EngineGroups& groups) {
  const std::string model_name = scenario.value("model", "");
  const Json* model = nullptr;
  for (const Json& m : results["models"])
    if (m.value("name", "") == model_name) model = &m;
  if (!model || !scenario.contains("references") || !scenario["references"].is_array()) return std::nullopt;

  ArmAnimation a;
  a.title = title;
  a.arm = arm_of_model(*model);
  const int dof = a.arm.dof();
  if (dof == 0) return std::nullopt;
  for (const Json& ref : scenario["references"]) {
    if (!ref.is_object() || !ref.contains("t") || !ref["t"].is_array()) continue;
    const std::size_t n = ref["t"].size();
    std::vector<Eigen::VectorXd> q = q_samples(ref, dof, n);
    if (q.size() < 2 || !is_q_column(ref, "t", n)) continue;
    a.t = ref["t"].get<std::vector<double>>();
    a.reference = {"reference (" + ref.value("engine", std::string("analytic")) + ")", -1, 0, std::move(q)};
    break;
  }
  if (a.t.empty()) return std::nullopt;
  for (const Json& run : scenario["runs"]) {
    if (run.value("status", "") != "ok" || !run.contains("series")) continue;
    const std::string engine = run["engine"].get<std::string>();
    std::vector<Eigen::VectorXd> q = q_samples(run["series"], dof, a.t.size());
    if (q.empty()) {
      // Recorded but not drawable (a diverged run's NaN, another sampling):
      // said in the caption rather than dropped silently.
      if (has_q_columns(run["series"], dof)) a.left_out.push_back(engine);
      continue;
    }
    a.engines.push_back({engine, groups.color_of(engine), groups.panel_of(engine), std::move(q)});
  }
  if (a.engines.empty()) return std::nullopt;
  return a;
}

std::vector<std::size_t> animation_frames(std::size_t samples, std::size_t cap) {
  std::vector<std::size_t> f;
  if (samples == 0) return f;
  cap = std::max<std::size_t>(cap, 2);
  // Every stride-th sample, the last added when the stride skips it: at
  // most ceil((samples − 1) / stride) + 1 <= cap frames.
  std::size_t stride = 1;
  while ((samples - 1 + stride - 1) / stride + 1 > cap) ++stride;
  for (std::size_t k = 0; k < samples; k += stride) f.push_back(k);
  if (f.back() != samples - 1) f.push_back(samples - 1);
  return f;
}

double pixels_per_metre(const Arm& arm) {
  double reach = 0;
  for (const Link& l : arm.links) reach += l.length;
  return (kView / 2 - kMargin) / std::max(reach, 1e-9);
}

std::string animation_svg(const ArmAnimation& a) {
  const analytic::Lagrangian fk(a.arm);
  const std::vector<View> views = views_of(a.arm);
  const std::vector<std::size_t> frames = animation_frames(a.t.size());
  const double scale = pixels_per_metre(a.arm);
  const double t0 = a.t.front(), span = std::max(a.t.back() - t0, 1e-9);

  std::vector<const ArmMotion*> arms{&a.reference};
  for (const ArmMotion& e : a.engines) arms.push_back(&e);
  std::size_t longest = 0;
  for (const ArmMotion* m : arms) longest = std::max(longest, m->label.size());

  const double views_w = kGap + static_cast<double>(views.size()) * (kView + kGap);
  const double legend_w = 40 + kCharWidth * static_cast<double>(std::min<std::size_t>(longest, 60));
  const double width = views_w + legend_w + kGap;
  const double bar_y = kTop + kView + 14;
  const double height = std::max(bar_y + 30, kTop + 6 + kRow * static_cast<double>(arms.size() + 1) + kGap);

  std::string key_times;
  for (std::size_t i = 0; i < frames.size(); ++i)
    key_times += (i ? ";" : "") + fraction((a.t[frames[i]] - t0) / span);
  const std::string dur = seconds_text(span) + "s";
  const std::string timing = "dur=\"" + dur + "\" repeatCount=\"indefinite\" keyTimes=\"" + key_times + "\"";

  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << tenths(width) << "\" height=\""
    << tenths(height) << "\" viewBox=\"0 0 " << tenths(width) << " " << tenths(height)
    << "\" font-family=\"sans-serif\">\n"
    << "<title>" << html_escape(a.title) << ": arm motion</title>\n"
    << "<desc>" << frames.size() << " frames of " << a.t.size() << " samples over " << dur
    << ", looping. Thick grey: the reference; thin: one arm per engine.</desc>\n"
    << "<style>polyline{fill:none;stroke-linecap:round;stroke-linejoin:round}"
       ".r{stroke:#999999;stroke-width:7}.e{stroke-width:1.6}text{font-size:11px;fill:#1b1f24}</style>\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n"
    << "<text x=\"" << kGap << "\" y=\"18\" style=\"font-size:14px;font-weight:bold\">"
    << html_escape(a.title) << ": arm motion</text>\n";

  for (std::size_t v = 0; v < views.size(); ++v) {
    const double x0 = kGap + static_cast<double>(v) * (kView + kGap);
    const double cx = x0 + kView / 2, cy = kTop + kView / 2;
    o << "<text x=\"" << tenths(x0) << "\" y=\"" << tenths(kTop - 6) << "\">" << html_escape(views[v].label)
      << "</text>\n"
      << "<rect x=\"" << tenths(x0) << "\" y=\"" << tenths(kTop) << "\" width=\"" << tenths(kView)
      << "\" height=\"" << tenths(kView) << "\" fill=\"none\" stroke=\"#d0d7de\"/>\n"
      << "<g class=\"view\" transform=\"translate(" << tenths(cx) << " " << tenths(cy) << ")\">\n"
      << "<path d=\"M-6 0H6M0 -6V6\" stroke=\"#444c56\"/>\n";  // the base, at the world origin
    for (const ArmMotion* m : arms) {
      const bool ref = m == &a.reference;
      std::string values;
      for (std::size_t i = 0; i < frames.size(); ++i)
        values += (i ? ";" : "") + frame_points(fk, m->q[frames[i]], views[v], scale);
      o << "<polyline class=\"" << (ref ? "r" : "e") << "\"";
      if (!ref) {
        o << " stroke=\"" << palette_colour(m->color) << "\"";
        if (const char* d = kDashes[static_cast<std::size_t>(std::max(m->panel, 0)) % 4]; *d)
          o << " stroke-dasharray=\"" << d << "\"";
      }
      o << " points=\"" << frame_points(fk, m->q[frames.front()], views[v], scale) << "\">"
        << "<animate attributeName=\"points\" " << timing << " values=\"" << values << "\"/></polyline>\n";
    }
    o << "</g>\n";
  }

  // Where in the run the picture is: a bar that fills over the run.
  const double bar_w = views_w - 2 * kGap;
  o << "<rect x=\"" << kGap << "\" y=\"" << tenths(bar_y) << "\" width=\"" << tenths(bar_w)
    << "\" height=\"6\" fill=\"#eaeef2\"/>\n"
    << "<rect class=\"time\" x=\"" << kGap << "\" y=\"" << tenths(bar_y) << "\" width=\"0\" height=\"6\" "
    << "fill=\"#57606a\"><animate attributeName=\"width\" dur=\"" << dur
    << "\" repeatCount=\"indefinite\" values=\"0;" << tenths(bar_w) << "\"/></rect>\n"
    << "<text x=\"" << kGap << "\" y=\"" << tenths(bar_y + 20) << "\">t = " << seconds_text(t0)
    << " s</text>\n"
    << "<text x=\"" << tenths(kGap + bar_w) << "\" y=\"" << tenths(bar_y + 20)
    << "\" text-anchor=\"end\">t = " << seconds_text(a.t.back()) << " s (real speed, looping)</text>\n";

  // Legend: the reference, then each engine in its colour and dash.
  const double lx = views_w + 4;
  o << "<g class=\"legend\">\n";
  for (std::size_t i = 0; i < arms.size(); ++i) {
    const ArmMotion* m = arms[i];
    const bool ref = m == &a.reference;
    const double y = kTop + 6 + kRow * static_cast<double>(i);
    o << "<polyline class=\"" << (ref ? "r" : "e") << "\"";
    if (!ref) {
      o << " stroke=\"" << palette_colour(m->color) << "\"";
      if (const char* d = kDashes[static_cast<std::size_t>(std::max(m->panel, 0)) % 4]; *d)
        o << " stroke-dasharray=\"" << d << "\"";
    }
    o << " points=\"" << tenths(lx) << "," << tenths(y) << " " << tenths(lx + 28) << "," << tenths(y)
      << "\"/>"
      << "<text x=\"" << tenths(lx + 34) << "\" y=\"" << tenths(y + 4) << "\">" << html_escape(m->label)
      << "</text>\n";
  }
  o << "</g>\n</svg>\n";
  return o.str();
}

Figure animation_figure(const ArmAnimation& a, const std::string& image) {
  const std::size_t frames = animation_frames(a.t.size()).size();
  const double mm = pixels_per_metre(a.arm) / 1000;
  std::string caption =
      "The arm over the run, looping at real speed (" + seconds_text(a.t.back() - a.t.front()) + " s; " +
      std::to_string(frames) + " of the " + std::to_string(a.t.size()) +
      " recorded samples, interpolated linearly between them), drawn from the base at the world origin by "
      "the "
      "analytic forward kinematics of each recorded q. Thick grey: the reference; thin: each engine, in its "
      "plot colour (dashed by family as the plot panels). " +
      std::string(a.arm.is_planar() ? "One view, the arm's x–y plane."
                                    : "Two orthographic views: front (x–y, y up) and top (x–z, from +y).") +
      " At this scale 1 mm is " + seconds_text(mm) +
      " px: arms that agree to a few millimetres coincide; the error plots give the differences.";
  if (!a.left_out.empty()) {
    caption += " Not drawn (a joint angle not finite at some sample):";
    for (const std::string& e : a.left_out) caption += " " + e;
    caption += ".";
  }
  return Figure{"arm motion", caption, {image}, {}, {}};
}

}  // namespace crossdyn::report
