#include "output/lammps_dump.h"

#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "measure/chains.h"

namespace granbox {
namespace {

constexpr double kHalfThickness = 0.01;  // z half-extent of the dump box, m

int lammps_type(BodyKind kind) { return static_cast<int>(kind) + 1; }

std::string header(const char* count_label, std::size_t count, const Snapshot& s,
                   const CellSpec& cell) {
  char buf[512];
  std::snprintf(buf, sizeof(buf),
                "ITEM: TIMESTEP\n%lld\nITEM: %s\n%zu\nITEM: BOX BOUNDS %s ff pp\n"
                "0 %.17g\n0 %.17g\n%.17g %.17g\n",
                static_cast<long long>(s.step), count_label, count, cell.periodic_x ? "pp" : "ff",
                cell.length_x, cell.length_y, -kHalfThickness, kHalfThickness);
  return buf;
}

void append(const std::string& path, const std::string& text, bool truncate) {
  std::ofstream out(path, truncate ? std::ios::trunc : std::ios::app);
  out << text;
  out.flush();
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
}

}  // namespace

std::string lammps_particle_frame(const Snapshot& s, const CellSpec& cell) {
  std::string out = header("NUMBER OF ATOMS", s.bodies.size(), s, cell);
  out += "ITEM: ATOMS id type x y z vx vy vz omegaz fx fy fz radius\n";
  char buf[400];
  for (const BodyState& b : s.bodies) {
    const Vec2 f = b.contact_force + b.basal_force + b.drive_force;
    std::snprintf(buf, sizeof(buf), "%d %d %.9g %.9g 0 %.9g %.9g 0 %.9g %.9g %.9g 0 %.9g\n",
                  b.id + 1, lammps_type(b.kind), b.position.x(), b.position.y(), b.velocity.x(),
                  b.velocity.y(), b.omega, f.x(), f.y(), b.radius);
    out += buf;
  }
  return out;
}

std::string lammps_contact_frame(const Snapshot& s, const CellSpec& cell) {
  std::string out = header("NUMBER OF ENTRIES", s.contacts.size(), s, cell);
  out += "ITEM: ENTRIES id1 id2 x y z nx ny nz fn ft load_bearing\n";
  const std::vector<char> strong = load_bearing_flags(s.contacts);
  char buf[400];
  for (std::size_t k = 0; k < s.contacts.size(); ++k) {
    const ContactRecord& c = s.contacts[k];
    std::snprintf(buf, sizeof(buf), "%d %d %.9g %.9g 0 %.9g %.9g 0 %.9g %.9g %d\n", c.i + 1,
                  lammps_partner_id(c.j), c.point.x(), c.point.y(), c.normal.x(), c.normal.y(),
                  c.normal_force, c.tangential_force, strong[k]);
    out += buf;
  }
  return out;
}

LammpsDumpWriter::LammpsDumpWriter(std::string dir, CellSpec cell)
    : dir_(std::move(dir)), cell_(cell) {}

void LammpsDumpWriter::write(const Snapshot& s) {
  append(particles_path(), lammps_particle_frame(s, cell_), !started_);
  append(contacts_path(), lammps_contact_frame(s, cell_), !started_);
  started_ = true;
}

}  // namespace granbox
