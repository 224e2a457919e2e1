#include "output/lammps_dump.h"

#include <charconv>
#include <cstdio>
#include <stdexcept>

#include "core/contact_forces.h"
#include "output/append_file.h"

namespace granbox {
namespace {

constexpr double kHalfThickness = 0.01;  // z half-extent of the dump box, m

// Shortest text that reads back to the same double (std::to_chars), then a separator.
void put(std::string& out, double v, char sep = ' ') {
  char buf[32];
  const auto end = std::to_chars(buf, buf + sizeof(buf), v).ptr;
  out.append(buf, end);
  out += sep;
}

void put(std::string& out, int v, char sep = ' ') {
  char buf[16];
  const auto end = std::to_chars(buf, buf + sizeof(buf), v).ptr;
  out.append(buf, end);
  out += sep;
}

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

}  // namespace

std::string lammps_particle_frame(const Snapshot& s, const CellSpec& cell) {
  std::string out = header("NUMBER OF ATOMS", s.bodies.size(), s, cell);
  out += "ITEM: ATOMS id type x y z vx vy vz omegaz fx fy fz radius\n";
  out.reserve(out.size() + s.bodies.size() * 120);
  for (const BodyState& b : s.bodies) {
    const Vec2 f = b.contact_force + b.basal_force + b.drive_force;
    put(out, b.id + 1);
    put(out, lammps_type(b.kind));
    put(out, b.position.x());
    put(out, b.position.y());
    out += "0 ";
    put(out, b.velocity.x());
    put(out, b.velocity.y());
    out += "0 ";
    put(out, b.omega);
    put(out, f.x());
    put(out, f.y());
    out += "0 ";
    put(out, b.radius, '\n');
  }
  return out;
}

std::string lammps_contact_frame(const Snapshot& s, const CellSpec& cell) {
  std::string out = header("NUMBER OF ENTRIES", s.contacts.size(), s, cell);
  out += "ITEM: ENTRIES id1 id2 x y z nx ny nz fn ft load_bearing\n";
  const std::vector<char> strong = load_bearing_flags(s.contacts);
  out.reserve(out.size() + s.contacts.size() * 100);
  for (std::size_t k = 0; k < s.contacts.size(); ++k) {
    const ContactRecord& c = s.contacts[k];
    put(out, c.i + 1);
    put(out, lammps_partner_id(c.j));
    put(out, c.point.x());
    put(out, c.point.y());
    out += "0 ";
    put(out, c.normal.x());
    put(out, c.normal.y());
    out += "0 ";
    put(out, c.normal_force);
    put(out, c.tangential_force);
    put(out, int(strong[k]), '\n');
  }
  return out;
}

LammpsDumpWriter::LammpsDumpWriter(std::string dir, CellSpec cell)
    : dir_(std::move(dir)), cell_(cell) {}

LammpsDumpWriter::~LammpsDumpWriter() = default;

void LammpsDumpWriter::write(const Snapshot& s) {
  if (!particles_) {
    particles_ = std::make_unique<AppendFile>(particles_path());
    contacts_ = std::make_unique<AppendFile>(contacts_path());
  }
  particles_->append(lammps_particle_frame(s, cell_));
  contacts_->append(lammps_contact_frame(s, cell_));
}

}  // namespace granbox
