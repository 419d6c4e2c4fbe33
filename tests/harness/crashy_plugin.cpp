// A deliberately misbehaving engine plugin for the harness's isolation
// tests: on its first step it aborts, dereferences null, calls exit(),
// hangs, or throws, by variant; `build_throw` throws while building the arm
// (as an engine rejecting a model would), `build_unsupported` declares the
// arm unsupported. Never installed; tests load it through
// CROSSDYN_PLUGIN_PATH.
#include <chrono>
#include <cstdlib>
#include <thread>

#include "crossdyn/engine.hpp"

namespace {

using crossdyn::Arm;
using crossdyn::EngineConfig;
using Vector = Eigen::VectorXd;

class CrashyEngine final : public crossdyn::Engine {
 public:
  CrashyEngine(const Arm& arm, const EngineConfig& config) : Engine(arm, config), variant_(config.variant) {
    if (variant_ == "build_throw") throw crossdyn::EngineError("crashy: the engine rejected the model");
    if (variant_ == "build_unsupported") throw crossdyn::Unsupported("crashy: declines every arm on purpose");
    q_ = qd_ = Vector::Zero(arm.dof());
  }
  crossdyn::EngineInfo info() const override {
    crossdyn::EngineInfo i;
    i.name = "crashy";
    i.variant = variant_;
    i.library = "test plugin";
    i.version = "0";
    i.precision = "float64";
    i.coordinates = "reduced";
    i.integrator = "none";
    i.integrator_order = 1;
    return i;
  }
  crossdyn::Capabilities capabilities() const override {
    crossdyn::Capabilities c;
    c.inverse_dynamics = c.forward_dynamics = c.mass_matrix = c.bias = c.energy = c.joint_separation =
        c.tip_position = c.tip_jacobian = {crossdyn::Support::none, "test plugin"};
    return c;
  }

 protected:
  // A real invalid write, the kernel's SIGSEGV. Not checked by UBSan: in
  // the sanitizer tree its null-pointer check would report the store and
  // exit 1 first, and the test is of a job killed by a signal.
  __attribute__((no_sanitize("undefined"))) static void segfault() {
    volatile int* p = nullptr;
    *p = 1;
  }
  void do_set_state(const Vector& q, const Vector& qd) override { q_ = q, qd_ = qd; }
  Vector do_q() const override { return q_; }
  Vector do_qd() const override { return qd_; }
  void do_step(const Vector&) override {
    if (variant_ == "abort") std::abort();
    if (variant_ == "segv") segfault();
    if (variant_ == "exit") std::exit(3);
    if (variant_ == "hang") std::this_thread::sleep_for(std::chrono::hours(1));
    if (variant_ == "throw") throw crossdyn::EngineError("crashy: thrown on purpose");
  }

 private:
  std::string variant_;
  Vector q_, qd_;
};

class CrashyPlugin final : public crossdyn::Plugin {
 public:
  std::vector<crossdyn::EngineEntry> engines() const override {
    return {{"crashy",
             "abort",
             {"abort", "segv", "exit", "hang", "throw", "build_throw", "build_unsupported"},
             "misbehaves on purpose (tests)"}};
  }
  std::unique_ptr<crossdyn::Engine> create(const std::string&, const Arm& arm,
                                           const EngineConfig& config) const override {
    return std::make_unique<CrashyEngine>(arm, config);
  }
};

}  // namespace

CROSSDYN_DEFINE_PLUGIN(CrashyPlugin)
