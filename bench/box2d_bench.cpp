// box2d engine benchmark. Runs a scene (default scenes/single_velocity.toml) for a fixed
// number of steps, `repeats` times from the same packing, and prints per run: ms/step,
// simulated seconds per wall second, mean drag on intruder 0 over the timed steps, and the
// share of Box2D's phases; then the medians.
//   box2d_bench [--scene PATH] [--steps N] [--warmup N] [--repeats R] [--packing FILE]
//               [--set key=value]... [--sleep 0|1] [--blocks B]
// --blocks B: also print ms/step, awake bodies and mean drag for each of B equal blocks of
// the timed steps (how the cost grows as the disturbed region grows).
// --packing FILE: load the packing from FILE, or prepare it once and save it there.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include "engines/box2d/box2d_engine.h"
#include "engines/box2d/box2d_settings.h"
#include "prep/packing_prep.h"
#include "scene/scene_io.h"

namespace {

struct Options {
  std::string scene = std::string(GRANBOX_SOURCE_DIR) + "/scenes/single_velocity.toml";
  std::string packing;  // cache file ("" = prepare every time)
  int steps = 1000;     // timed steps per run
  int warmup = 200;     // untimed steps first (contacts form, warm starting settles)
  int repeats = 3;
  std::vector<std::string> overrides;
  int blocks = 1;  // the timed steps split into this many blocks, each reported
  int sleep = -1;  // -1: the scene's run.box2d.allow_sleeping; 0 / 1: off / on
};

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i], value = argv[i + 1];
    if (key == "--scene")
      o.scene = value;
    else if (key == "--packing")
      o.packing = value;
    else if (key == "--steps")
      o.steps = std::atoi(value.c_str());
    else if (key == "--warmup")
      o.warmup = std::atoi(value.c_str());
    else if (key == "--repeats")
      o.repeats = std::max(1, std::atoi(value.c_str()));
    else if (key == "--set")
      o.overrides.push_back(value);
    else if (key == "--sleep")
      o.sleep = std::atoi(value.c_str());
    else if (key == "--blocks")
      o.blocks = std::max(1, std::atoi(value.c_str()));
    else {
      std::fprintf(stderr, "unknown option %s\n", key.c_str());
      std::exit(2);
    }
  }
  return o;
}

granbox::Packing packing_for(const granbox::Scene& scene, const std::string& cache) {
  if (!cache.empty() && std::filesystem::exists(cache)) return granbox::load_packing(cache);
  const auto t0 = std::chrono::steady_clock::now();
  granbox::Packing packing = granbox::prepare_packing(scene);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("prepared %zu disks (phi %.4f) in %.1f s\n", packing.disks.size(),
              packing.packing_fraction(), s);
  if (!cache.empty()) granbox::save_packing(packing, cache);
  return packing;
}

struct RunResult {
  double ms_per_step = 0;      // wall clock
  double cpu_ms_per_step = 0;  // process CPU time (the machine is shared)
  double mean_drag = 0;        // N, x-force the drive supplies (velocity) or F_D (thrust)
};

RunResult run_once(const granbox::Scene& scene, const granbox::Packing& packing, const Options& o) {
  auto engine = granbox::make_box2d_with_diagnostics(scene, packing);
  for (int k = 0; k < o.warmup; ++k) engine->step();
  const granbox::Box2dProfile p0 = engine->profile();
  std::vector<granbox::BodyState> intruders;
  const bool thrust = scene.driving.mode == granbox::DrivingMode::thrust;
  double drag = 0, block_drag = 0;
  const int block = std::max(1, o.steps / o.blocks);
  const std::clock_t cpu0 = std::clock();
  const auto t0 = std::chrono::steady_clock::now();
  std::clock_t block_cpu = cpu0;
  for (int k = 0; k < o.steps; ++k) {
    engine->step();
    engine->intruders(intruders);
    const granbox::BodyState& b = intruders.at(0);
    // The medium's force on the intruder: contacts + plate. Velocity drive: its component
    // against the motion; thrust: its magnitude, F_D = |F - F_T|.
    const granbox::Vec2 medium = b.contact_force + b.basal_force;
    const double d = thrust ? medium.norm() : -medium.x();
    drag += d;
    block_drag += d;
    if (o.blocks > 1 && (k + 1) % block == 0) {
      const std::clock_t now = std::clock();
      const granbox::Box2dWorldStats st = engine->world_stats();
      std::printf(
          "    t = %.3f s: %.3f CPU ms/step, awake %d (static regime %d, held %d), frozen %d, "
          "touching %d, mean drag %.5f N, "
          "intruder speed %.4f m/s, near-cap steps %lld\n",
          engine->time(), 1e3 * (now - block_cpu) / CLOCKS_PER_SEC / block, st.awake_bodies,
          st.awake_static, st.awake_held, st.frozen_bodies, st.touching_contacts,
          block_drag / block, b.velocity.norm(),
          static_cast<long long>(engine->cap_counters().near_cap_steps));
      for (const auto& [key, value] : engine->diagnostics())
        if (key == "freezes" || key == "thaws_by_load" || key == "thaws_by_approach")
          std::printf("      %s %.0f\n", key.c_str(), value);
      std::fflush(stdout);
      block_cpu = now;
      block_drag = 0;
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpu = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  const granbox::Box2dProfile p = engine->profile();
  const double step_ms = p.step - p0.step;
  auto share = [&](double a, double b) { return 100.0 * (a - b) / step_ms; };
  RunResult r{1e3 * wall / o.steps, 1e3 * cpu / o.steps, drag / o.steps};
  const granbox::Box2dWorldStats stats = engine->world_stats();
  std::printf(
      "  %.3f ms/step wall (%.3f CPU), %.4f simulated s per wall s, mean drag %.5f N, "
      "contacts %d (touching %d), awake %d, near-cap steps %lld | collide %.0f%% "
      "solve-init %.0f%% velocity %.0f%% position %.0f%% broadphase %.0f%%\n",
      r.ms_per_step, r.cpu_ms_per_step, engine->dt() * o.steps / wall, r.mean_drag, stats.contacts,
      stats.touching_contacts, stats.awake_bodies,
      static_cast<long long>(engine->cap_counters().near_cap_steps), share(p.collide, p0.collide),
      share(p.solve_init, p0.solve_init), share(p.solve_velocity, p0.solve_velocity),
      share(p.solve_position, p0.solve_position), share(p.broadphase, p0.broadphase));
  std::fflush(stdout);
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  granbox::Scene scene = granbox::read_scene_file(o.scene, o.overrides);
  if (o.sleep >= 0) box2d_settings(scene.run).allow_sleeping = o.sleep != 0;
  const granbox::Packing packing = packing_for(scene, o.packing);
  const granbox::Box2dSettings& b = box2d_settings(scene.run);
  std::printf(
      "%s: %zu disks, dt %.3g s, %d velocity / %d position iterations, sleeping %s, "
      "%d warm-up + %d timed steps\n",
      scene.name.c_str(), packing.disks.size(), b.dt, b.velocity_iterations, b.position_iterations,
      b.allow_sleeping ? "on" : "off", o.warmup, o.steps);
  std::vector<double> ms, cpu;
  for (int r = 0; r < o.repeats; ++r) {
    const RunResult result = run_once(scene, packing, o);
    ms.push_back(result.ms_per_step);
    cpu.push_back(result.cpu_ms_per_step);
  }
  std::sort(ms.begin(), ms.end());
  std::sort(cpu.begin(), cpu.end());
  const double median = ms[ms.size() / 2];
  std::printf(
      "median %.3f ms/step wall (%.3f CPU) = %.4f simulated s per wall s; 100 s would take "
      "%.1f min\n",
      median, cpu[cpu.size() / 2], b.dt / (1e-3 * median), 100.0 / b.dt * median * 1e-3 / 60.0);
  return 0;
}
