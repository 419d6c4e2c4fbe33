#include "harness/references.hpp"

#include <chrono>
#include <stdexcept>

#include "harness/kinematics.hpp"
#include "harness/metrics.hpp"

namespace crossdyn::harness {

using Vector = Eigen::VectorXd;

const Reference& ReferenceSet::at(double dt) const {
  const auto it = by_dt.find(dt);
  if (it == by_dt.end()) throw std::logic_error("no reference at dt " + std::to_string(dt));
  return it->second;
}

Trajectory reference_trajectory(const TrajectorySpec& spec, const ReferenceSettings& settings,
                                long* evaluations) {
  const int n = spec.arm.dof();
  const long steps = spec.steps(), stride = spec.stride();
  const bool driven = !spec.torque.amplitude.empty();
  // The intervals over which nothing changes: every dt when driven (the
  // torque is held over each step, as the engines hold it), else from
  // sample to sample. Sample k is at k dt, as run_trajectory records them.
  analytic::ReferenceProblem p;
  p.arm = spec.arm;
  p.q0 = spec.q0;
  p.qd0 = spec.qd0;
  p.precision = settings.precision;
  p.tolerance = settings.tolerance;
  std::vector<long> recorded{0};
  long from = 0;
  for (long k = 0; k < steps; ++k) {
    const bool sample = (k + 1) % stride == 0 || k + 1 == steps;
    if (!driven && !sample) continue;
    // (k + 1 − from) steps of dt, in settings.splits equal parts.
    const double part = static_cast<double>(k + 1 - from) * spec.dt / settings.splits;
    const Vector tau = driven ? spec.torque.at(static_cast<double>(k) * spec.dt, n) : Vector::Zero(n);
    for (int j = 1; j <= settings.splits; ++j) {
      p.interval.push_back(part);
      p.torque.push_back(tau);
      p.record.push_back(sample && j == settings.splits);
    }
    if (sample) recorded.push_back(k + 1);
    from = k + 1;
  }
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const analytic::ReferenceRun run = analytic::integrate_reference(p);
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  if (evaluations) *evaluations = run.evaluations;

  const analytic::Lagrangian model(spec.arm);
  Trajectory out;
  out.energy_source = "analytic energy of the reference's joint state";
  for (std::size_t i = 0; i < recorded.size(); ++i) {
    const Energy e = model.energy(run.q[i], run.qd[i]);
    out.t.push_back(static_cast<double>(recorded[i]) * spec.dt);
    out.q.push_back(run.q[i]);
    out.qd.push_back(run.qd[i]);
    out.kinetic.push_back(e.kinetic);
    out.potential.push_back(e.potential);
    out.work.push_back(run.work[i]);
    out.momentum.push_back(angular_momentum(model, run.q[i], run.qd[i]));
  }
  out.wall_seconds = wall;
  out.steps = steps;  // the engines' steps it stands for
  return out;
}

Reference compute_reference(const TrajectorySpec& spec, const ReferenceSettings& settings) {
  Reference r;
  r.precision = analytic::to_string(settings.precision);
  r.tolerance = settings.tolerance;
  r.trajectory = reference_trajectory(spec, settings, &r.evaluations);
  // The check changes everything that can limit the reference: truncation
  // (100x tighter tolerance, and every interval halved, for where the
  // interval rather than the tolerance sets the step: a loose tolerance
  // that takes one step per sample would otherwise be checked against the
  // same steps) and round-off (the next more precise type).
  const ReferenceSettings check{analytic::more_precise(settings.precision), settings.tolerance / 100, 2};
  r.check_precision = analytic::to_string(check.precision);
  const Trajectory tight = reference_trajectory(spec, check, nullptr);
  r.self_error = max_of(angle_errors(r.trajectory, tight));
  r.self_tip_error = max_of(tip_distances(analytic::Lagrangian(spec.arm), r.trajectory, tight));
  return r;
}

std::string reference_engine_name(const Reference& r) {
  return "analytic RKF78 (fast dynamics, " + r.precision + ")";
}

results::Json to_json(const Reference& r) {
  const Trajectory& t = r.trajectory;
  results::Json q = results::Json::array(), qd = results::Json::array();
  for (std::size_t k = 0; k < t.t.size(); ++k) {
    q.push_back(std::vector<double>(t.q[k].data(), t.q[k].data() + t.q[k].size()));
    qd.push_back(std::vector<double>(t.qd[k].data(), t.qd[k].data() + t.qd[k].size()));
  }
  return {{"precision", r.precision},
          {"tolerance", r.tolerance},
          {"check_precision", r.check_precision},
          {"evaluations", r.evaluations},
          {"self_error", r.self_error},
          {"self_tip_error", r.self_tip_error},
          {"t", t.t},
          {"q", q},
          {"qd", qd},
          {"kinetic", t.kinetic},
          {"potential", t.potential},
          {"work", t.work},
          {"momentum", t.momentum},
          {"wall_seconds", t.wall_seconds},
          {"steps", t.steps}};
}

Reference reference_from_json(const results::Json& j) {
  Reference r;
  r.precision = j["precision"];
  r.tolerance = j["tolerance"];
  r.check_precision = j["check_precision"];
  r.evaluations = j["evaluations"];
  r.self_error = j["self_error"];
  r.self_tip_error = j["self_tip_error"];
  Trajectory& t = r.trajectory;
  t.t = j["t"].get<std::vector<double>>();
  for (const auto& row : j["q"]) {
    const auto v = row.get<std::vector<double>>();
    t.q.push_back(Eigen::Map<const Vector>(v.data(), static_cast<Eigen::Index>(v.size())));
  }
  for (const auto& row : j["qd"]) {
    const auto v = row.get<std::vector<double>>();
    t.qd.push_back(Eigen::Map<const Vector>(v.data(), static_cast<Eigen::Index>(v.size())));
  }
  t.kinetic = j["kinetic"].get<std::vector<double>>();
  t.potential = j["potential"].get<std::vector<double>>();
  t.work = j["work"].get<std::vector<double>>();
  t.momentum = j["momentum"].get<std::vector<double>>();
  t.wall_seconds = j["wall_seconds"];
  t.steps = j["steps"];
  t.energy_source = "analytic energy of the reference's joint state";
  return r;
}

}  // namespace crossdyn::harness
