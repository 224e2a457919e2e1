// Hooks into a running dem engine for tests, tools and benchmarks
// (dem_engine.h): initial motion, the peer-comparison switch for the basal
// torque, and the engine's facts.
#include <stdexcept>

#include "engines/dem/dem_engine_impl.h"

namespace granbox {
namespace dem {

void DemEngine::set_velocity(int body_id, const Vec2 &velocity, double omega) {
  const int body = index_of_.at(body_id);
  const double half = 0.5 * dt_;
  p_.vx.at(body) = velocity.x() + half * p_.fx[body] * p_.inv_mass[body];
  p_.vy.at(body) = velocity.y() + half * p_.fy[body] * p_.inv_mass[body];
  p_.omega.at(body) = omega + half * p_.torque[body] * p_.inv_inertia[body];
  predict_all();
  full_pass_ = true;
}

}  // namespace dem

DemEngineInfo dem_engine_info(const Engine &engine) {
  const auto *dem_engine = dynamic_cast<const dem::DemEngine *>(&engine);
  if (!dem_engine) throw std::invalid_argument("not a dem engine");
  return dem_engine->info();
}

void set_dem_body_velocity(Engine &engine, int body, const Vec2 &velocity, double omega) {
  auto *dem_engine = dynamic_cast<dem::DemEngine *>(&engine);
  if (!dem_engine) throw std::invalid_argument("not a dem engine");
  dem_engine->set_velocity(body, velocity, omega);
}

void set_dem_basal_torque(Engine &engine, bool enabled) {
  auto *dem_engine = dynamic_cast<dem::DemEngine *>(&engine);
  if (!dem_engine) throw std::invalid_argument("not a dem engine");
  dem_engine->set_basal_torque(enabled);
}

}  // namespace granbox
