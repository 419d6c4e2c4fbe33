// Shared by the Bullet adapters (btMultiBody and btRigidBody + hinges).
//
// Bullet headers stay in adapters/bullet/. This header is compiled against
// the float64 build (BT_USE_DOUBLE_PRECISION, engines `bullet` and
// `bullet-rigid`) and, for the multibody adapter only, a second time against
// the float build (CROSSDYN_BULLET_F32, engine `bullet-f32`): never both in
// one binary.
#pragma once

#include <btBulletDynamicsCommon.h>

#include <cstdio>
#include <memory>
#include <string>

#include "crossdyn/engine.hpp"

namespace crossdyn::bullet {

#ifdef CROSSDYN_BULLET_F32
static_assert(sizeof(btScalar) == sizeof(float), "bullet-f32 must be built against the float Bullet");
inline constexpr const char* kMultiBodyName = "bullet-f32";
inline constexpr const char* kPrecision = "float32";
#else
static_assert(sizeof(btScalar) == sizeof(double), "bullet needs BT_USE_DOUBLE_PRECISION (bullet-float64)");
inline constexpr const char* kMultiBodyName = "bullet";
inline constexpr const char* kPrecision = "float64";
#endif
inline constexpr const char* kRigidName = "bullet-rigid";

// "3.24" from btGetVersion() (324). In Bullet 3.24 btGetVersion is an inline
// function in LinearMath/btScalar.h returning the macro BT_BULLET_VERSION, and
// no Bullet library exports a version query (nm -D finds none): the version
// is the headers' the plugin was compiled against, hence "build".
inline std::string version() {
  const int v = btGetVersion();
  return std::to_string(v / 100) + "." + std::to_string(v % 100);
}
inline constexpr const char* kVersionSource = "build";

inline std::string format(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

inline std::string format_vector(const std::array<double, 3>& v) {
  return "(" + format(v[0]) + ", " + format(v[1]) + ", " + format(v[2]) + ")";
}

inline btVector3 to_bt(const std::array<double, 3>& v) {
  return btVector3(btScalar(v[0]), btScalar(v[1]), btScalar(v[2]));
}

// Factories, one per engine (defined in multibody_engine.cpp and
// rigid_engine.cpp). config.variant is never empty.
std::unique_ptr<Engine> make_multibody_engine(const Arm& arm, const EngineConfig& config);
std::unique_ptr<Engine> make_rigid_engine(const Arm& arm, const EngineConfig& config);

}  // namespace crossdyn::bullet
