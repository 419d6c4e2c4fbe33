#include "harness/references.hpp"

#include <cstdio>
#include <stdexcept>

#include "engine/registry.hpp"
#include "harness/kinematics.hpp"
#include "harness/metrics.hpp"

namespace crossdyn::harness {
namespace {

using Vector = Eigen::VectorXd;

// The reference's per-step tolerance. Its own error is estimated against a
// second run at a 100x tighter tolerance with steps of at most dt/2, so
// that truncation and round-off both change (docs/metrics.md, "reference").
constexpr double kReferenceTolerance = 1e-13;
constexpr double kReferenceCheckTolerance = 1e-15;

std::unique_ptr<Engine> reference_engine(const TrajectorySpec& spec, double tolerance, int substeps) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", tolerance);
  EngineConfig config;
  config.dt = spec.dt;
  config.options = {{"abs_tol", buf}, {"rel_tol", buf}, {"substeps", std::to_string(substeps)}};
  return Registry::instance().create(EngineId::parse("analytic:lagrange"), spec.arm, config);
}

}  // namespace

const Reference& ReferenceSet::at(double dt) const {
  const auto it = by_dt.find(dt);
  if (it == by_dt.end()) throw std::logic_error("no reference at dt " + std::to_string(dt));
  return it->second;
}

Reference compute_reference(const TrajectorySpec& spec) {
  Reference r;
  r.tolerance = kReferenceTolerance;
  r.trajectory = run_trajectory(*reference_engine(spec, kReferenceTolerance, 1), spec);
  const Trajectory tight = run_trajectory(*reference_engine(spec, kReferenceCheckTolerance, 2), spec);
  r.self_error = max_of(angle_errors(r.trajectory, tight));
  r.self_tip_error = max_of(tip_distances(analytic::Lagrangian(spec.arm), r.trajectory, tight));
  return r;
}

results::Json to_json(const Reference& r) {
  const Trajectory& t = r.trajectory;
  results::Json q = results::Json::array(), qd = results::Json::array();
  for (std::size_t k = 0; k < t.t.size(); ++k) {
    q.push_back(std::vector<double>(t.q[k].data(), t.q[k].data() + t.q[k].size()));
    qd.push_back(std::vector<double>(t.qd[k].data(), t.qd[k].data() + t.qd[k].size()));
  }
  return {{"tolerance", r.tolerance},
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
  r.tolerance = j["tolerance"];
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
  t.energy_source = "engine, from its joint state";  // analytic:lagrange
  return r;
}

}  // namespace crossdyn::harness
