#include "fuzz/readers.h"

#include <stdexcept>

#include "core/byte_codec.h"
#include "core/error.h"
#include "engines/engine.h"
#include "output/snapshot_io.h"
#include "prep/grain_counts.h"
#include "prep/packing_prep.h"
#include "run/checkpoint.h"
#include "run/run_loop.h"

namespace granbox::fuzz {
namespace {

// A 5 cm walled cell, one intruder and six grains: cheap to build for every input.
Scene tiny_scene(const std::string& engine) {
  Scene s;
  s.name = "fuzz";
  s.cell.length_x = 0.05;
  s.cell.length_y = 0.05;
  s.intruders.start = Vec2(0.0125, 0.025);
  s.grains.packing_fraction.reset();
  s.grains.count = 6;
  s.run.engine = engine;
  s.run.duration = 0.01;
  s.run.sample_interval = 0.001;
  return s;
}

Packing tiny_packing(const Scene& s) {
  Packing p;
  p.length_x = s.cell.length_x;
  p.length_y = s.cell.length_y;
  p.seed = s.run.seed;
  p.intruder_count = 1;
  p.disks.push_back({s.intruders.start, 0.5 * s.intruders.diameter, BodyKind::intruder});
  const prep::GrainCounts counts = prep::grain_counts(s);
  int k = 0;
  for (int n = 0; n < counts.small + counts.large; ++n, ++k) {
    const bool small = n < counts.small;
    const Vec2 at(0.027 + 0.006 * (k % 4), 0.008 + 0.008 * (k / 4));
    p.disks.push_back({at, 0.5 * (small ? s.grains.small_diameter : s.grains.large_diameter),
                       small ? BodyKind::small_grain : BodyKind::large_grain});
  }
  return p;
}

std::string sealed(std::string_view body) {
  ByteWriter w;
  w.raw(body);
  std::string bytes;
  seal(w, bytes);
  return bytes;
}

}  // namespace

void checkpoint_input(std::string_view body) {
  RunLoopState state;
  std::string engine_state;
  try {
    decode_checkpoint(sealed(body), "fuzz", state, engine_state);
  } catch (const std::runtime_error&) {
    return;  // refused: the expected answer to a damaged checkpoint
  }
  for (const char* name : {"dem", "box2d"}) {
    const Scene scene = tiny_scene(name);
    const Packing packing = tiny_packing(scene);
    std::unique_ptr<Engine> engine = make_engine(scene, packing);
    try {
      engine->restore_state(engine_state);
    } catch (const std::runtime_error&) {
      continue;
    }
    for (int k = 0; k < 3; ++k) engine->step();
    Snapshot s;
    engine->snapshot(s, true);
  }
}

void packing_input(std::string_view text) {
  try {
    const Packing p = read_packing_text(std::string(text), "fuzz.packing");
    check_packing_for_scene(tiny_scene("dem"), p, "fuzz.packing");
    (void)p.packing_fraction();
  } catch (const InputError&) {
  }
}

void snapshot_input(std::string_view bytes) {
  for (const std::string& input : {std::string(bytes), sealed(bytes)}) {
    try {
      // The header alone (what the checks of a run's snapshots read first), then the whole
      // file with its identity; the two must agree on what they both read.
      const SnapshotHeader h = decode_snapshot_header(input, "fuzz.gbs");
      SnapshotIdentity id;
      const Snapshot s = decode_snapshot(input, "fuzz.gbs", &id);
      if (!(id == h.identity) || s.step != h.step ||
          s.bodies.size() != static_cast<std::size_t>(h.body_count) ||
          s.contacts.size() != static_cast<std::size_t>(h.contact_count) ||
          input.size() != h.file_size)
        __builtin_trap();  // a finding: the header and the file disagree
      // ... and against the identity of the seed's run: a mismatch is a reason, never a crash.
      static const SnapshotIdentity run =
          snapshot_identity(run_identity(tiny_scene("dem"), tiny_packing(tiny_scene("dem"))));
      (void)snapshot_identity_mismatch(id, run);
    } catch (const std::runtime_error&) {
    }
  }
}

std::string seed_checkpoint_body(const std::string& name) {
  const Scene scene = tiny_scene(name);
  const Packing packing = tiny_packing(scene);
  std::unique_ptr<Engine> engine = make_engine(scene, packing);
  for (int k = 0; k < 200; ++k) engine->step();
  RunLoopState state;
  state.step = engine->steps();
  state.time = engine->time();
  state.identity = {"name = \"fuzz\"\n", packing_fingerprint(packing), name,
                    checkpoint_build_format()};
  state.observers = {{"drag", "x"}};
  const std::string bytes = encode_checkpoint(state, engine->save_state());
  return bytes.substr(0, bytes.size() - sizeof(std::uint64_t));
}

std::string seed_packing() {
  const Scene scene = tiny_scene("dem");
  const Packing packing = tiny_packing(scene);
  std::string text = "granbox-packing 1 0.05 0.05 0 1 1 ";
  int small = 0, large = 0;
  for (const Disk& d : packing.disks) {
    small += d.kind == BodyKind::small_grain;
    large += d.kind == BodyKind::large_grain;
  }
  text += std::to_string(small) + " " + std::to_string(large) + "\n";
  for (const Disk& d : packing.disks) {
    const char* kind = d.kind == BodyKind::intruder      ? "intruder"
                       : d.kind == BodyKind::small_grain ? "small"
                                                         : "large";
    text += std::string(kind) + " " + std::to_string(d.position.x()) + " " +
            std::to_string(d.position.y()) + " " + std::to_string(d.radius) + "\n";
  }
  return text;
}

std::string seed_snapshot() {
  const Scene scene = tiny_scene("dem");
  const Packing packing = tiny_packing(scene);
  std::unique_ptr<Engine> engine = make_engine(scene, packing);
  for (int k = 0; k < 200; ++k) engine->step();
  Snapshot s;
  engine->snapshot(s, true);
  const std::string bytes =
      encode_snapshot(s, snapshot_identity(run_identity(scene, packing)));  // as a run writes it
  return bytes.substr(0, bytes.size() - sizeof(std::uint64_t));
}

}  // namespace granbox::fuzz
