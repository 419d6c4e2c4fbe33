// Plugins that are wrong in one way each, for the registry's tests
// (tests/reliability/test_plugins.cpp), built from this one file by
// ODD_PLUGIN_KIND:
//   good       a working engine "good" (every variant "still" holds the arm at rest)
//   twin       engine "twin"; built twice (twin-a, twin-b): the second is refused
//   other_abi  a factory that reports kPluginAbiVersion + 1 (built for another crossdyn)
//   no_symbol  a shared library without the crossdyn_plugin_v1 factory
// The corrupt .so is not built: CMake writes random-looking bytes.
#include "crossdyn/engine.hpp"

#ifndef ODD_PLUGIN_KIND_no_symbol
namespace {

using crossdyn::Arm;
using crossdyn::EngineConfig;
using Vector = Eigen::VectorXd;

// Holds its state: enough for `crossdyn engines` to build and describe it.
class StillEngine final : public crossdyn::Engine {
 public:
  StillEngine(std::string name, const Arm& arm, const EngineConfig& config)
      : Engine(arm, config), name_(std::move(name)), variant_(config.variant) {
    q_ = qd_ = Vector::Zero(arm.dof());
  }
  crossdyn::EngineInfo info() const override {
    crossdyn::EngineInfo i;
    i.name = name_;
    i.variant = variant_;
    i.library = ODD_PLUGIN_LIBRARY;
    i.version = "0";
    i.precision = "float64";
    i.coordinates = "reduced";
    i.integrator = "none";
    i.integrator_order = 1;
    return i;
  }
  crossdyn::Capabilities capabilities() const override { return {}; }

 private:
  void do_set_state(const Vector& q, const Vector& qd) override { q_ = q, qd_ = qd; }
  Vector do_q() const override { return q_; }
  Vector do_qd() const override { return qd_; }
  void do_step(const Vector&) override {}

  std::string name_, variant_;
  Vector q_, qd_;
};

class OddPlugin final : public crossdyn::Plugin {
 public:
  std::vector<crossdyn::EngineEntry> engines() const override {
    return {{ODD_PLUGIN_ENGINE, "still", {"still"}, "test plugin (" ODD_PLUGIN_LIBRARY ")"}};
  }
  std::unique_ptr<crossdyn::Engine> create(const std::string& name, const Arm& arm,
                                           const EngineConfig& config) const override {
    return std::make_unique<StillEngine>(name, arm, config);
  }
};

}  // namespace
#endif

#if defined(ODD_PLUGIN_KIND_good) || defined(ODD_PLUGIN_KIND_twin)
CROSSDYN_DEFINE_PLUGIN(OddPlugin)
#elif defined(ODD_PLUGIN_KIND_other_abi)
extern "C" __attribute__((visibility("default"))) const crossdyn::Plugin* crossdyn_plugin_v1(
    int* abi_version) {
  static const OddPlugin plugin;
  *abi_version = crossdyn::kPluginAbiVersion + 1;  // as a plugin built against a newer crossdyn would
  return &plugin;
}
#elif defined(ODD_PLUGIN_KIND_no_symbol)
extern "C" __attribute__((visibility("default"))) int crossdyn_not_a_plugin() { return 42; }
#endif
