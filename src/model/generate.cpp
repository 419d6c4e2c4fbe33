#include "model/generate.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

#include "crossdyn/engine.hpp"
#include "model/model_file.hpp"

namespace crossdyn {
namespace {

double round4(double v) { return std::round(v * 1e4) / 1e4; }

std::string name_of(const GeneratedArm& g) {
  const bool planar = g.axes.size() == 1 && g.axes[0] == "z";
  return g.name.empty() ? "arm" + std::to_string(g.links) + (planar ? "" : "d") : g.name;
}

}  // namespace

std::vector<std::string> generated_axes(const std::string& spec, const std::string& what) {
  if (spec == "planar") return {"z"};
  if (spec == "spatial") return {"y", "z", "x"};
  std::vector<std::string> out;
  std::stringstream in(spec);
  for (std::string a; std::getline(in, a, ',');) {
    if (a != "x" && a != "y" && a != "z")
      throw InputError(what + " " + spec + ": '" + a +
                       "' is not x, y or z (give planar, spatial or a list such as y,z,x)");
    out.push_back(a);
  }
  if (out.empty()) throw InputError(what + ": empty");
  return out;
}

std::string generated_arm_yaml(const GeneratedArm& g, const std::string& header) {
  if (g.links < 1 || g.links > Arm::kMaxLinks)
    throw InputError("model --links " + std::to_string(g.links) + ": must be in 1.." +
                     std::to_string(Arm::kMaxLinks) + " (the model loader's limit)");
  const int n = g.links;
  std::mt19937_64 rng(static_cast<std::uint64_t>(g.seed));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::ostringstream y;
  y << "# " << header << "\n"
    << "# Units: length/width/height [m], mass [kg]; axes in each link's own frame.\n"
    << "name: " << name_of(g) << "\n"
    << "gravity: [0.0, -9.81, 0.0]\n"
    << "links:\n";
  y.precision(10);
  const double nominal = 2.0 / n;  // 2 m of arm whatever N [m]
  for (int i = 0; i < n; ++i) {
    // Without a seed: equal cuboids, width 0.1 and height 0.05 of a 1 m
    // link scaled with the length, 2 kg per metre. With one: length
    // 0.5..1.5 x nominal, width and height 0.05..0.15 and 0.03..0.08 of
    // the length (width != height, so Ixx, Iyy, Izz all differ), density
    // 1.5..2.5 kg per metre.
    double length = nominal, width = 0.1 * nominal, height = 0.05 * nominal, mass = 2.0 * nominal;
    if (g.seed >= 0) {
      length = nominal * (0.5 + unit(rng));
      width = length * (0.05 + 0.1 * unit(rng));
      height = length * (0.03 + 0.05 * unit(rng));
      mass = length * (1.5 + unit(rng));
    }
    y << "  - {length: " << round4(length) << ", width: " << round4(std::max(width, 1e-4))
      << ", height: " << round4(std::max(height, 1e-4)) << ", mass: " << round4(std::max(mass, 1e-4))
      << ", axis: " << g.axes[static_cast<std::size_t>(i) % g.axes.size()] << "}\n";
  }
  return y.str();
}

Arm generated_arm(const GeneratedArm& g) {
  return parse_arm_yaml(generated_arm_yaml(g, "generated"), "<generated>", name_of(g));
}

}  // namespace crossdyn
