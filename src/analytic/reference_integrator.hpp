// The reference's integration: the fast forward dynamics (FastDynamicsT)
// integrated by error-controlled RKF78 (Rkf78Sequence) in a chosen
// precision, from the initial state through a sequence of held-torque
// intervals, recording the state at the interval ends asked for. Step sizes
// are set by the tolerance alone, never capped by the intervals: an interval
// end shortens one step, and the step size carries on into the next
// interval. The interface is double so that only this library sees the
// extended-precision types.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "crossdyn/arm.hpp"

namespace crossdyn::analytic {

enum class Precision { double_precision, long_double, quad };

// "double", "long double", "quad" (IEEE binary128, analytic/quad.hpp).
std::string to_string(Precision p);
std::optional<Precision> parse_precision(const std::string& name);
// The next more precise type (quad stays quad): the own-error check's.
Precision more_precise(Precision p);
// Unit roundoff of the type [1]: 2^-53, 2^-64, 2^-113.
double unit_roundoff(Precision p);

struct ReferenceProblem {
  Arm arm;
  Eigen::VectorXd q0, qd0;              // [rad], [rad/s]
  std::vector<double> interval;         // lengths of the held-torque intervals [s]
  std::vector<Eigen::VectorXd> torque;  // held over each interval [N·m]
  std::vector<bool> record;             // record the state at the interval's end
  Precision precision = Precision::long_double;
  double tolerance = 1e-18;  // abs and rel, per step
};

struct ReferenceRun {
  std::vector<Eigen::VectorXd> q, qd;  // at the initial state, then each recorded interval end
  std::vector<double> work;            // ∫ qdᵀ tau dt to each recorded point, tauᵀ Δq per interval [J]
  long evaluations = 0, accepted = 0, rejected = 0;
};

ReferenceRun integrate_reference(const ReferenceProblem& problem);

}  // namespace crossdyn::analytic
