#pragma once
// LAMMPS/LIGGGHTS-style text dumps in the layout OVITO's LAMMPS readers parse (LAMMPS
// read_dump reads the particle dump back; tests/measure/dumps_test.cpp):
//   particles: `dump custom` frames with columns
//     id type x y z vx vy vz omegaz fx fy fz radius
//     (id = body id + 1; type 1 small grain, 2 large grain, 3 intruder; z = 0; f = contact +
//     basal + drive force, the resultant on the disk; SI units).
//   contacts: `dump local` frames with columns
//     id1 id2 x y z nx ny nz fn ft load_bearing
//     (id2 < 0 for a wall: the WallId, -1 left, -2 right, -3 bottom, -4 top; point = the
//     contact point; n from id1 to id2; fn >= 0; ft signed on id2 along t = (-ny, nx); load_bearing
//     1 when |f| exceeds the instant's mean |f|).
// Box: x and y from the cell (ff, or pp along x when periodic), z in [-0.01, 0.01] m, pp.
#include <memory>
#include <string>

#include "core/scene.h"
#include "core/snapshot.h"
#include "output/append_file.h"

namespace granbox {

// One frame of each dump, as text.
std::string lammps_particle_frame(const Snapshot& snapshot, const CellSpec& cell);
std::string lammps_contact_frame(const Snapshot& snapshot, const CellSpec& cell);

// The contact dump's id2: body id + 1, or the WallId itself for a wall.
inline int lammps_partner_id(int j) { return j < 0 ? j : j + 1; }

// Appends frames to DIR/particles.dump and DIR/contacts.dump (created on the first frame;
// an existing file is replaced when the writer starts). Throws std::runtime_error on I/O
// failure.
class LammpsDumpWriter {
 public:
  LammpsDumpWriter(std::string dir, CellSpec cell);
  ~LammpsDumpWriter();
  // Appends one frame to each file (the first call creates them). Frames are written whole:
  // on a failed write the file is cut back to its last whole frame and std::runtime_error
  // names it (output/append_file.h).
  void write(const Snapshot& snapshot);
  std::string particles_path() const { return dir_ + "/particles.dump"; }
  std::string contacts_path() const { return dir_ + "/contacts.dump"; }

 private:
  std::string dir_;
  CellSpec cell_;
  std::unique_ptr<AppendFile> particles_, contacts_;  // created by the first write
};

}  // namespace granbox
