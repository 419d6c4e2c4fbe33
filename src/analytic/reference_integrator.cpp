#include "analytic/reference_integrator.hpp"

#include <stdexcept>

#include "analytic/fast_dynamics.hpp"
#include "analytic/integrators.hpp"
#include "analytic/quad.hpp"

namespace crossdyn::analytic {
namespace {

template <class Scalar>
VectorX<Scalar> to(const Eigen::VectorXd& v) {
  return v.template cast<Scalar>();
}

template <class Scalar>
Eigen::VectorXd from(const VectorX<Scalar>& v) {
  Eigen::VectorXd out(v.size());
  for (Eigen::Index i = 0; i < v.size(); ++i) out[i] = static_cast<double>(v[i]);
  return out;
}

template <class Scalar>
ReferenceRun integrate(const ReferenceProblem& p) {
  const std::size_t count = p.interval.size();
  if (p.torque.size() != count || p.record.size() != count)
    throw std::invalid_argument("integrate_reference: interval, torque and record differ in length");
  FastDynamicsT<Scalar> model(p.arm);
  const Scalar tolerance(p.tolerance);
  Rkf78Sequence<Scalar> stepper(tolerance, tolerance, Scalar(count ? p.interval[0] : 1.0));
  VectorX<Scalar> q = to<Scalar>(p.q0), qd = to<Scalar>(p.qd0), tau, qdd;
  Scalar work = 0;
  ReferenceRun out;
  auto record = [&] {
    out.q.push_back(from(q));
    out.qd.push_back(from(qd));
    out.work.push_back(static_cast<double>(work));
  };
  record();
  const AccelerationT<Scalar> f = [&](const VectorX<Scalar>& x, const VectorX<Scalar>& v) {
    model.forward(x, v, tau, qdd);
    return qdd;
  };
  for (std::size_t k = 0; k < count; ++k) {
    tau = to<Scalar>(p.torque[k]);
    const VectorX<Scalar> q_before = q;
    stepper.advance(f, q, qd, Scalar(p.interval[k]));
    work += tau.dot(q - q_before);  // held torque: exact
    if (p.record[k]) record();
  }
  out.evaluations = stepper.evaluations();
  out.accepted = stepper.accepted();
  out.rejected = stepper.rejected();
  return out;
}

}  // namespace

std::string to_string(Precision p) {
  switch (p) {
    case Precision::double_precision: return "double";
    case Precision::long_double: return "long double";
    case Precision::quad: return "quad";
  }
  return "?";
}

std::optional<Precision> parse_precision(const std::string& name) {
  for (Precision p : {Precision::double_precision, Precision::long_double, Precision::quad})
    if (name == to_string(p)) return p;
  return std::nullopt;
}

Precision more_precise(Precision p) {
  return p == Precision::double_precision ? Precision::long_double : Precision::quad;
}

double unit_roundoff(Precision p) {
  switch (p) {
    case Precision::double_precision: return 0x1p-53;
    case Precision::long_double: return 0x1p-64;
    case Precision::quad: return 0x1p-113;
  }
  return 0.0;
}

ReferenceRun integrate_reference(const ReferenceProblem& problem) {
  switch (problem.precision) {
    case Precision::double_precision: return integrate<double>(problem);
    case Precision::long_double: return integrate<long double>(problem);
    case Precision::quad: return integrate<Quad>(problem);
  }
  throw std::logic_error("integrate_reference: unknown precision");
}

}  // namespace crossdyn::analytic
