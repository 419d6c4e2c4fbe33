// N-link arms written, not hand-edited: what `crossdyn model` prints and
// what the `scaling` scenario times (docs/conventions.md for the frames).
// Without a seed: equal cuboids, 2 m of arm in all whatever N; with one,
// each link's size and mass drawn from it. Every number is rounded to
// 1e-4 so that the YAML states the model exactly in short decimals.
#pragma once

#include <string>
#include <vector>

#include "crossdyn/arm.hpp"

namespace crossdyn {

struct GeneratedArm {
  int links = 3;                       // 1..Arm::kMaxLinks
  std::vector<std::string> axes{"z"};  // cycled over the links: "x", "y" or "z"
  long seed = -1;                      // < 0: equal links
  std::string name;                    // empty: armN, armNd when not planar
};

// "planar" -> {z}; "spatial" -> {y, z, x} (arm3d's); else a list "y,z,x".
// Throws InputError naming `what` (the option or key) for anything else.
std::vector<std::string> generated_axes(const std::string& spec, const std::string& what);

// The model file's text; `header` is a comment line (without "# ") saying
// what wrote it. Throws InputError for links outside 1..Arm::kMaxLinks.
std::string generated_arm_yaml(const GeneratedArm& g, const std::string& header);
// The same arm, loaded back through the model loader's validation.
Arm generated_arm(const GeneratedArm& g);

}  // namespace crossdyn
