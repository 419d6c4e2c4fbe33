// crossdyn inverse | forward | simulate: one engine, one model, CSV out.
#include <cmath>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/engine_args.hpp"
#include "io/csv.hpp"

namespace crossdyn::cli {
namespace {

using Vector = Eigen::VectorXd;

// Runs `f` on every row of `input` (columns: three blocks of n) and writes
// one block of n per row.
template <class F>
void map_rows(const std::string& input, const std::string& output, int n,
              const std::vector<std::string>& in_blocks, const std::string& out_prefix, F f) {
  std::vector<std::string> header;
  for (const auto& b : in_blocks)
    for (const auto& name : io::numbered(b, n)) header.push_back(name);
  const io::CsvTable table = io::read_csv(input, header);
  // Compute everything before opening the output: a failing row leaves no file.
  std::vector<std::vector<double>> results;
  for (const auto& row : table.rows) {
    const Vector a = Eigen::Map<const Vector>(row.data(), n);
    const Vector b = Eigen::Map<const Vector>(row.data() + n, n);
    const Vector c = Eigen::Map<const Vector>(row.data() + 2 * n, n);
    const Vector r = f(a, b, c);
    results.emplace_back(r.data(), r.data() + r.size());
  }
  io::OutputFile out(output);
  out.write_row(io::numbered(out_prefix, n));
  for (const auto& r : results) out.write_row(r);
  out.commit();
}

struct DynamicsArgs {
  EngineArgs engine;
  std::string input, output;
};

}  // namespace

void add_inverse(CLI::App& app) {
  auto args = std::make_shared<DynamicsArgs>();
  CLI::App* cmd = app.add_subcommand("inverse", "joint torques tau from (q, qd, qdd), CSV in and out");
  args->engine.add_to(*cmd, false);
  cmd->add_option("--input,-i", args->input, "CSV with header q1..qN,qd1..qdN,qdd1..qddN ('-': stdin)")
      ->required();
  cmd->add_option("--output", args->output, "CSV tau1..tauN [N·m] (default: stdout)");
  cmd->callback([args] {
    Arm arm;
    auto engine = args->engine.create(arm);
    map_rows(args->input, args->output, arm.dof(), {"q", "qd", "qdd"}, "tau",
             [&](const Vector& q, const Vector& qd, const Vector& qdd) {
               return engine->inverse_dynamics(q, qd, qdd);
             });
  });
}

void add_forward(CLI::App& app) {
  auto args = std::make_shared<DynamicsArgs>();
  CLI::App* cmd = app.add_subcommand("forward", "joint accelerations qdd from (q, qd, tau), CSV in and out");
  args->engine.add_to(*cmd, false);
  cmd->add_option("--input,-i", args->input, "CSV with header q1..qN,qd1..qdN,tau1..tauN ('-': stdin)")
      ->required();
  cmd->add_option("--output", args->output, "CSV qdd1..qddN [rad/s²] (default: stdout)");
  cmd->callback([args] {
    Arm arm;
    auto engine = args->engine.create(arm);
    map_rows(args->input, args->output, arm.dof(), {"q", "qd", "tau"}, "qdd",
             [&](const Vector& q, const Vector& qd, const Vector& tau) {
               return engine->forward_dynamics(q, qd, tau);
             });
  });
}

void add_simulate(CLI::App& app) {
  struct Args {
    EngineArgs engine;
    double duration = 1.0;
    std::string q0, qd0, tau, output;
    long every = 1;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("simulate", "step an engine and write the trajectory as CSV");
  args->engine.add_to(*cmd, true);
  cmd->add_option("--duration,-T", args->duration, "simulated time [s]")->required();
  cmd->add_option("--q0", args->q0, "initial angles a,b,.. [rad]")->required();
  cmd->add_option("--qd0", args->qd0, "initial rates a,b,.. [rad/s] (default: 0)");
  cmd->add_option("--tau", args->tau, "constant joint torques a,b,.. [N·m] (default: 0)");
  cmd->add_option("--every", args->every, "write every S-th step (default: every step)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--output", args->output, "CSV t,q1..qN,qd1..qdN,T,U,E (default: stdout)");
  cmd->callback([args] {
    Arm arm;
    auto engine = args->engine.create(arm);
    const int n = arm.dof();
    if (!(args->duration >= 0.0) || !std::isfinite(args->duration))
      throw InputError("--duration must be a finite number >= 0 s");
    const Vector q0 = parse_vector(args->q0, n, "--q0");
    const Vector qd0 = args->qd0.empty() ? Vector::Zero(n) : parse_vector(args->qd0, n, "--qd0");
    const Vector tau = args->tau.empty() ? Vector::Zero(n) : parse_vector(args->tau, n, "--tau");
    engine->set_state(q0, qd0);
    if (!engine->capabilities().energy.offered())
      throw Unsupported(engine->info().id() + " reports no energy: " + engine->capabilities().energy.how);

    std::vector<std::string> header{"t"};
    for (const auto& b : {"q", "qd"})
      for (const auto& name : io::numbered(b, n)) header.push_back(name);
    for (const auto& name : {"T", "U", "E"}) header.push_back(name);

    // At most 1e9 steps: far beyond any sensible run, and lround stays defined.
    const double step_count = args->duration / engine->dt();
    if (!(step_count <= 1e9))
      throw InputError("--duration / --dt is " + std::to_string(step_count) + " steps (at most 1e9)");
    const long steps = std::lround(step_count);
    io::OutputFile out(args->output);
    out.write_row(header);
    auto write = [&](long step) {
      const Energy e = engine->energy();
      std::vector<double> row{static_cast<double>(step) * engine->dt()};
      const Vector q = engine->q(), qd = engine->qd();
      row.insert(row.end(), q.data(), q.data() + n);
      row.insert(row.end(), qd.data(), qd.data() + n);
      row.insert(row.end(), {e.kinetic, e.potential, e.total()});
      out.write_row(row);
    };
    // Steps are counted, never accumulated in floating point: t = k dt.
    write(0);
    for (long k = 1; k <= steps; ++k) {
      engine->step(tau);
      if (k % args->every == 0 || k == steps) write(k);
    }
    out.commit();
  });
}

}  // namespace crossdyn::cli
