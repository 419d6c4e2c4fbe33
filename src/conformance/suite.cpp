#include "conformance/suite.hpp"

#include <sstream>

#include "analytic/lagrangian.hpp"
#include "conformance/checks.hpp"
#include "conformance/tolerances.hpp"

namespace crossdyn::conformance {
namespace {

// A check body: fills `r` (residual, bound, status) from the engine `e`
// built at dt 1e-3, the subject (for engines at other dt) and the reference.
using Body =
    std::function<void(CheckResult& r, Engine& e, const Subject& s, const analytic::Lagrangian& ref)>;

// Numeric checks: pass when the worst residual is below the bound.
void judge(CheckResult& r, const Residual& res, double bound, const char* kind) {
  r.residual = res.worst;
  r.state = res.state;
  r.bound = bound;
  r.kind = kind;
  r.status = res.worst < bound ? "pass" : "fail";
  if (r.status == "fail") {
    std::ostringstream m;
    m << "worst residual " << res.worst << " at state " << res.state << ", bound " << bound << " ("
      << r.engine_class << ", " << kind << ")";
    r.detail = m.str();
  }
}

// Yes/no checks: every complaint is collected; none means pass.
struct Complaints {
  std::vector<std::string> list;
  void expect(bool ok, const std::string& what) {
    if (!ok) list.push_back(what);
  }
  void apply(CheckResult& r) const {
    r.status = list.empty() ? "pass" : "fail";
    for (const std::string& c : list) r.detail += (r.detail.empty() ? "" : "; ") + c;
  }
};

// Skips unless the engine offers the capability; true if it does.
bool offered(CheckResult& r, const Capability& c, const char* what) {
  if (c.offered()) return true;
  r.status = "skip";
  r.detail = std::string("offers no ") + what + ": " + c.how;
  return false;
}

template <class F>
bool throws_input_error(F f) {
  try {
    f();
  } catch (const InputError&) {
    return true;
  } catch (...) {
  }
  return false;
}

void reports_itself(CheckResult& r, Engine& e, const Subject& s, const analytic::Lagrangian& ref) {
  const EngineInfo info = e.info();
  const Capabilities caps = e.capabilities();
  Complaints c;
  c.expect(e.dof() == ref.dof(), "dof() is " + std::to_string(e.dof()));
  c.expect(info.id() == s.id, "info().id() is '" + info.id() + "', built as '" + s.id + "'");
  c.expect(!info.version.empty(), "no version");
  c.expect(info.version_source == "library" || info.version_source == "build",
           "version_source '" + info.version_source + "' (library or build)");
  c.expect(info.precision == "float64" || info.precision == "float32", "precision '" + info.precision + "'");
  c.expect(info.coordinates == "reduced" || info.coordinates == "maximal",
           "coordinates '" + info.coordinates + "'");
  c.expect(info.integrator_order > 0, "integrator_order " + std::to_string(info.integrator_order));
  c.expect(info.matched_integrator.empty() || info.matched_integrator == "euler" ||
               info.matched_integrator == "rk4",
           "matched_integrator '" + info.matched_integrator + "' (euler, rk4 or empty)");
  const std::pair<const char*, const Capability*> all[] = {{"inverse_dynamics", &caps.inverse_dynamics},
                                                           {"forward_dynamics", &caps.forward_dynamics},
                                                           {"mass_matrix", &caps.mass_matrix},
                                                           {"bias", &caps.bias},
                                                           {"energy", &caps.energy},
                                                           {"joint_separation", &caps.joint_separation},
                                                           {"tip_position", &caps.tip_position},
                                                           {"tip_jacobian", &caps.tip_jacobian}};
  for (const auto& [name, cap] : all)
    c.expect(cap->support == Support::native || !cap->how.empty(),
             std::string(name) + " is " + to_string(cap->support) + " without saying how or why");
  c.apply(r);
}

void state_q(CheckResult& r, Engine& e, const Subject&, const analytic::Lagrangian&) {
  judge(r, state_residual(e).q, state_q_tolerance(e.info()), "round-off");
}
void state_qd(CheckResult& r, Engine& e, const Subject&, const analytic::Lagrangian&) {
  judge(r, state_residual(e).qd, state_qd_tolerance(e.info()), "round-off");
}

void inverse_dynamics(CheckResult& r, Engine& e, const Subject&, const analytic::Lagrangian& ref) {
  if (offered(r, e.capabilities().inverse_dynamics, "inverse dynamics"))
    judge(r, inverse_dynamics_residual(e, ref), dynamics_tolerance(Quantity::inverse_dynamics, e.info()),
          "round-off");
}
void forward_dynamics(CheckResult& r, Engine& e, const Subject&, const analytic::Lagrangian& ref) {
  if (offered(r, e.capabilities().forward_dynamics, "forward dynamics"))
    judge(r, forward_dynamics_residual(e, ref), dynamics_tolerance(Quantity::forward_dynamics, e.info()),
          "round-off");
}
void mass_matrix(CheckResult& r, Engine& e, const Subject&, const analytic::Lagrangian& ref) {
  if (offered(r, e.capabilities().mass_matrix, "mass matrix"))
    judge(r, mass_matrix_residual(e, ref), dynamics_tolerance(Quantity::mass_matrix, e.info()), "round-off");
}
void bias(CheckResult& r, Engine& e, const Subject&, const analytic::Lagrangian& ref) {
  if (offered(r, e.capabilities().bias, "bias"))
    judge(r, bias_residual(e, ref), dynamics_tolerance(Quantity::bias, e.info()), "round-off");
}

void energy(CheckResult& r, Engine& e, const Subject&, const analytic::Lagrangian& ref) {
  if (offered(r, e.capabilities().energy, "energy"))
    judge(r, energy_residual(e, ref), energy_tolerance(e.info()), "round-off");
}

void tip_position(CheckResult& r, Engine& e, const Subject&, const analytic::Lagrangian& ref) {
  if (offered(r, e.capabilities().tip_position, "tip position"))
    judge(r, tip_position_residual(e, ref), kinematics_tolerance(e.info()), "round-off");
}
void tip_jacobian(CheckResult& r, Engine& e, const Subject&, const analytic::Lagrangian& ref) {
  if (offered(r, e.capabilities().tip_jacobian, "tip Jacobian"))
    judge(r, tip_jacobian_residual(e, ref), kinematics_tolerance(e.info()), "round-off");
}

void joint_separation(CheckResult& r, Engine& e, const Subject&, const analytic::Lagrangian&) {
  if (offered(r, e.capabilities().joint_separation, "joint separation"))
    judge(r, joint_separation_residual(e), joint_separation_tolerance(), "round-off");
}

// Queries (inverse/forward dynamics, M, bias, energy) leave the stepping
// state exactly as it was.
void queries_leave_the_state(CheckResult& r, Engine& e, const Subject&, const analytic::Lagrangian&) {
  const Capabilities caps = e.capabilities();
  States s(e.dof(), 7);
  e.set_state(s.angles(), s.rates());
  const Vector q0 = e.q(), qd0 = e.qd();
  const Vector x = s.angles(), v = s.rates(), a = s.uniform(5.0);
  if (caps.inverse_dynamics.offered()) e.inverse_dynamics(x, v, a);
  if (caps.forward_dynamics.offered()) e.forward_dynamics(x, v, a);
  if (caps.mass_matrix.offered()) e.mass_matrix(x);
  if (caps.bias.offered()) e.bias(x, v);
  if (caps.energy.offered()) e.energy();
  if (caps.tip_position.offered()) e.tip_position(x);
  if (caps.tip_jacobian.offered()) e.tip_jacobian(x);
  Complaints c;
  c.expect(e.q() == q0, "q changed");
  c.expect(e.qd() == qd0, "qd changed");
  c.apply(r);
}

// One step from rest, dt and reference chosen by the engine's class
// (tolerances.hpp, one_step_plan).
void one_step(CheckResult& r, Engine& e, const Subject& s, const analytic::Lagrangian& ref) {
  const OneStepPlan plan = one_step_plan(e.info());
  judge(r, one_step_residual(s.make, ref, plan), plan.tolerance, plan.kind);
  r.detail = "one step of " + std::to_string(plan.dt) + " s against " +
             (plan.scheme.empty() ? std::string("dt qdd(q0)") : "analytic " + plan.scheme) +
             (r.detail.empty() ? "" : ": " + r.detail);
}

// Two engines given identical input step to identical states (bit for bit).
void deterministic(CheckResult& r, Engine&, const Subject& s, const analytic::Lagrangian&) {
  auto a = s.make(1e-3), b = s.make(1e-3);
  States st(a->dof(), 11);
  const Vector q = st.angles(), qd = st.rates(), tau = st.uniform(5.0);
  a->set_state(q, qd);
  b->set_state(q, qd);
  for (int k = 0; k < 10; ++k) a->step(tau), b->step(tau);
  Complaints c;
  c.expect(a->q() == b->q() && a->qd() == b->qd(), "two engines given identical input differ after 10 steps");
  c.apply(r);
}

// Wrong sizes, NaN and infinity are InputErrors, never accepted or crashes;
// a capability not offered is Unsupported.
void refuses_bad_input(CheckResult& r, Engine& e, const Subject& s, const analytic::Lagrangian&) {
  const Capabilities caps = e.capabilities();
  const int n = e.dof();
  const Vector good = Vector::Zero(n), short_v = Vector::Zero(n - 1), long_v = Vector::Zero(n + 1);
  Vector nan_v = good, inf_v = good;
  nan_v[0] = NAN;
  inf_v[n - 1] = INFINITY;
  Complaints c;
  const std::pair<const char*, const Vector*> bad[] = {
      {"short", &short_v}, {"long", &long_v}, {"NaN", &nan_v}, {"infinite", &inf_v}};
  for (const auto& [what, v] : bad) {
    const std::string w = what;
    c.expect(throws_input_error([&] { e.set_state(*v, good); }), "set_state accepts a " + w + " q");
    c.expect(throws_input_error([&] { e.set_state(good, *v); }), "set_state accepts a " + w + " qd");
    c.expect(throws_input_error([&] { e.step(*v); }), "step accepts a " + w + " tau");
    if (caps.inverse_dynamics.offered())
      c.expect(throws_input_error([&] { e.inverse_dynamics(good, good, *v); }),
               "inverse_dynamics accepts a " + w + " qdd");
    if (caps.forward_dynamics.offered())
      c.expect(throws_input_error([&] { e.forward_dynamics(*v, good, good); }),
               "forward_dynamics accepts a " + w + " q");
    if (caps.mass_matrix.offered())
      c.expect(throws_input_error([&] { e.mass_matrix(*v); }), "mass_matrix accepts a " + w + " q");
  }
  for (double dt : {0.0, -1e-3, double(NAN), double(INFINITY)})
    c.expect(throws_input_error([&] { s.make(dt); }), "builds with dt = " + std::to_string(dt));
  if (!caps.inverse_dynamics.offered()) {
    bool unsupported = false;
    try {
      e.inverse_dynamics(good, good, good);
    } catch (const Unsupported&) {
      unsupported = true;
    } catch (...) {
    }
    c.expect(unsupported, "inverse_dynamics not offered but not refused as Unsupported");
  }
  c.apply(r);
}

struct Check {
  const char* name;
  Body body;
};

const std::vector<Check>& checks() {
  static const std::vector<Check> all = {
      {"reports_itself", reports_itself},
      {"state_q", state_q},
      {"state_qd", state_qd},
      {"inverse_dynamics", inverse_dynamics},
      {"forward_dynamics", forward_dynamics},
      {"mass_matrix", mass_matrix},
      {"bias", bias},
      {"energy", energy},
      {"joint_separation", joint_separation},
      {"tip_position", tip_position},
      {"tip_jacobian", tip_jacobian},
      {"queries_leave_the_state", queries_leave_the_state},
      {"one_step", one_step},
      {"deterministic", deterministic},
      {"refuses_bad_input", refuses_bad_input},
  };
  return all;
}

}  // namespace

const std::vector<std::string>& check_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const Check& c : checks()) n.push_back(c.name);
    return n;
  }();
  return names;
}

CheckResult run_check(const std::string& name, const Subject& subject, const Arm& nominal) {
  CheckResult r;
  r.name = name;
  const Check* check = nullptr;
  for (const Check& c : checks())
    if (name == c.name) check = &c;
  if (!check) throw std::invalid_argument("no conformance check '" + name + "'");
  try {
    auto engine = subject.make(1e-3);
    r.engine_class = to_string(engine_class(engine->info()));
    const analytic::Lagrangian reference(nominal);
    check->body(r, *engine, subject, reference);
  } catch (const Unsupported& e) {
    r.status = "skip";
    r.detail = e.what();
  } catch (const std::exception& e) {
    r.status = "fail";
    r.detail = std::string("threw: ") + e.what();
  }
  return r;
}

const std::vector<std::string>& conformance_models() {
  // Planar (only Izz matters), damped, and spatial (every inertia component,
  // gyroscopic coupling; arm4_oblique has axes off the coordinate axes).
  static const std::vector<std::string> models = {"arm3", "arm2", "arm3_damped", "arm3d", "arm4_oblique"};
  return models;
}

bool deliberately_wrong(const std::string& engine_id) { return engine_id == "analytic:handout"; }

}  // namespace crossdyn::conformance
