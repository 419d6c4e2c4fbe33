// The Bullet plugins. Built twice from this file:
//  - crossdyn-bullet.so against the float64 Bullet: engines `bullet`
//    (btMultiBody) and `bullet-rigid` (btRigidBody + hinges). They share one
//    plugin because they share one library build: one dlopen, one copy of
//    Bullet's globals, and no way to pair them with different Bullet builds.
//  - crossdyn-bullet-f32.so (CROSSDYN_BULLET_F32) against the float Bullet:
//    engine `bullet-f32` (btMultiBody only), the same multibody source
//    compiled a second time.
#include "bullet_common.hpp"

namespace crossdyn::bullet {
namespace {

class BulletPlugin final : public Plugin {
 public:
  std::vector<EngineEntry> engines() const override {
    std::vector<EngineEntry> e;
    e.push_back({kMultiBodyName,
                 "euler",
                 {"euler", "rk4"},
                 std::string("Bullet ") + version() + " btMultiBody (Featherstone, reduced coordinates, " +
                     kPrecision + ")"});
#ifndef CROSSDYN_BULLET_F32
    e.push_back(
        {kRigidName,
         "sequential-impulse",
         {"sequential-impulse"},
         "Bullet " + version() + " btRigidBody links + btHingeConstraint (maximal coordinates, float64)"});
#endif
    return e;
  }
  std::unique_ptr<Engine> create(const std::string& name, const Arm& arm,
                                 const EngineConfig& config) const override {
    if (name == kMultiBodyName) return make_multibody_engine(arm, config);
#ifndef CROSSDYN_BULLET_F32
    if (name == kRigidName) return make_rigid_engine(arm, config);
#endif
    throw InputError("the Bullet plugin has no engine '" + name + "'");
  }
};

}  // namespace
}  // namespace crossdyn::bullet

CROSSDYN_DEFINE_PLUGIN(crossdyn::bullet::BulletPlugin)
