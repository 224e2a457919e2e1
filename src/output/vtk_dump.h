#pragma once
// VTK XML PolyData (.vtp, ASCII) for ParaView:
//   particles_<step>.vtp: one point per disk (z = 0) with point arrays id, kind (0 small,
//     1 large, 2 intruder), radius (m), velocity (3 comp., m/s), omega (rad/s), force
//     (3 comp., contact + basal + drive, N); one vertex cell per point.
//   contacts_<step>.vtp: one line per contact, from the centre of i to the centre of j (to
//     the contact point for a wall), with cell arrays i, j (WallId for walls), normal_force,
//     tangential_force, force_magnitude (N), normal (3 comp.), load_bearing (0/1).
// A .pvd collection per series lists the frames with their times (ParaView opens it as a
// time series).
#include <string>
#include <utility>
#include <vector>

#include "core/snapshot.h"

namespace granbox {

std::string vtp_particles(const Snapshot& snapshot);
std::string vtp_contacts(const Snapshot& snapshot);

// Writes DIR/particles_<step, 9 digits>.vtp and DIR/contacts_<step>.vtp per frame and keeps
// DIR/particles.pvd and DIR/contacts.pvd up to date. Throws std::runtime_error on I/O failure.
class VtkDumpWriter {
 public:
  explicit VtkDumpWriter(std::string dir);
  void write(const Snapshot& snapshot);

 private:
  std::string dir_;
  std::vector<std::pair<double, std::string>> frames_;  // time (s), step suffix
};

}  // namespace granbox
