// One trajectory scenario's arm motion, watchable: a looping animated SVG
// (SMIL <animate> of polyline points; no script, so it animates inside an
// <img> and the report stays static and self-contained). The reference arm
// is drawn thick and grey, each engine's arm thin in its plot colour, all
// from the base at the world origin. A planar arm gets one view (x–y), a
// spatial arm two orthographic views side by side: front (x–y, y up) and top
// (x–z, looking down −y, z towards the bottom of the page).
//
// Input: the joint angles the results record per sample, series "q1".."qN"
// of each ok run and of the entry's reference (docs/results-format.md);
// link end points from the analytic forward kinematics of the results'
// model entry (analytic::Lagrangian::joint_position, the harness's too).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "crossdyn/arm.hpp"
#include "report/document.hpp"
#include "report/figures.hpp"
#include "report/format.hpp"

namespace crossdyn::report {

// At most this many frames per animation (the first and last sample always
// among them): 2 s at 0.01 s (201 samples) becomes 51 frames, a keyframe
// every 0.04 s, which SMIL interpolates linearly. Measured on
// suites/ci.yaml (docs/results-format.md, "Arm motion"): this keeps a spatial
// arm's file with 18 arms in two views under 100 kB.
constexpr std::size_t kMaxAnimationFrames = 60;

// One arm's motion: its joint angles at every recorded sample [rad].
struct ArmMotion {
  std::string label;  // the engine, or the reference's description
  int color = -1;     // the engine's plot colour (EngineGroups), -1 for the reference (grey)
  int panel = 0;      // its family's panel in the plots: sets the dash pattern
  std::vector<Eigen::VectorXd> q;
};

struct ArmAnimation {
  std::string title;      // the scenario's label ("free_swing on arm3d")
  Arm arm;                // geometry from the results' model entry
  std::vector<double> t;  // sample times [s], shared by every motion
  ArmMotion reference;
  std::vector<ArmMotion> engines;     // ok runs that recorded q, in the results' order
  std::vector<std::string> left_out;  // ok runs whose q1..qN are recorded but not drawable
};

// The arm of a results "models" entry (lengths, sizes, masses, axes).
Arm arm_of_model(const Json& model);

// The animation of one scenario entry, or nullopt when there is nothing to
// animate: no reference with q1..qN, or no ok run whose q1..qN are as long
// as the reference's t (sweeps and matched-integrator entries record none).
std::optional<ArmAnimation> arm_animation(const Json& results, const Json& scenario, const std::string& title,
                                          const EngineGroups& groups);

// Indices of the samples drawn: all of them when there are at most `cap`,
// else every k-th with k the smallest stride giving at most cap frames,
// plus the last sample if the stride skips it.
std::vector<std::size_t> animation_frames(std::size_t samples, std::size_t cap = kMaxAnimationFrames);

// Drawing scale [px/m]: the arm's full reach fills a view's half-width.
double pixels_per_metre(const Arm& arm);

// The SVG document. Coordinates in pixels relative to the base, rounded to
// 0.1 px; times as fractions of dur to 4 digits. dur = the simulated time
// span (the arm moves at real speed), looping forever.
std::string animation_svg(const ArmAnimation& a);

// The report's figure for it: `image` (plots/NAME.svg) and a caption saying
// what is drawn, frames, duration and scale.
Figure animation_figure(const ArmAnimation& a, const std::string& image);

}  // namespace crossdyn::report
