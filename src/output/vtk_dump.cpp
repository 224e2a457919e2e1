#include "output/vtk_dump.h"

#include <charconv>
#include <cstdio>

#include "core/atomic_file.h"
#include "core/contact_forces.h"

namespace granbox {
namespace {

// One <DataArray> of ncomp components with values from value(k, c).
template <typename F>
std::string data_array(const char* type, const char* name, int ncomp, std::size_t count, F value) {
  std::string out = std::string("<DataArray type=\"") + type + "\" Name=\"" + name +
                    "\" NumberOfComponents=\"" + std::to_string(ncomp) + "\" format=\"ascii\">\n";
  out.reserve(out.size() + count * ncomp * 12);
  char buf[32];
  for (std::size_t k = 0; k < count; ++k) {
    for (int c = 0; c < ncomp; ++c) {
      const auto v = value(k, c);
      char* end = std::to_chars(buf, buf + sizeof(buf), v).ptr;  // shortest round-trip text
      out.append(buf, end);
      out += ' ';
    }
    out += '\n';
  }
  return out + "</DataArray>\n";
}

std::string piece_open(std::size_t points, std::size_t verts, std::size_t lines) {
  return "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
         "<PolyData>\n<Piece NumberOfPoints=\"" +
         std::to_string(points) + "\" NumberOfVerts=\"" + std::to_string(verts) +
         "\" NumberOfLines=\"" + std::to_string(lines) +
         "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";
}

const char* kClose = "</Piece>\n</PolyData>\n</VTKFile>\n";

// Connectivity 0..n*per-1 and offsets per, 2 per, ...
std::string cells(const char* tag, std::size_t n, int per) {
  std::string out = std::string("<") + tag + ">\n";
  out += data_array("Int32", "connectivity", 1, n * per, [](std::size_t k, int) { return k; });
  out += data_array("Int32", "offsets", 1, n, [per](std::size_t k, int) { return (k + 1) * per; });
  return out + "</" + tag + ">\n";
}

std::string suffix(std::int64_t step) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%09lld", static_cast<long long>(step));
  return buf;
}

std::string collection(const std::vector<std::pair<double, std::string>>& frames,
                       const char* series) {
  std::string out =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  char buf[200];
  for (const auto& [time, step] : frames) {
    std::snprintf(buf, sizeof(buf), "<DataSet timestep=\"%.9g\" file=\"%s_%s.vtp\"/>\n", time,
                  series, step.c_str());
    out += buf;
  }
  return out + "</Collection>\n</VTKFile>\n";
}

}  // namespace

std::string vtp_particles(const Snapshot& s) {
  const std::vector<BodyState>& b = s.bodies;
  const std::size_t n = b.size();
  std::string out = piece_open(n, n, 0);
  out += "<PointData Scalars=\"radius\" Vectors=\"velocity\">\n";
  out += data_array("Int32", "id", 1, n, [&](std::size_t k, int) { return b[k].id; });
  out += data_array("Int32", "kind", 1, n, [&](std::size_t k, int) { return int(b[k].kind); });
  out += data_array("Float64", "radius", 1, n, [&](std::size_t k, int) { return b[k].radius; });
  out += data_array("Float64", "velocity", 3, n,
                    [&](std::size_t k, int c) { return c < 2 ? b[k].velocity[c] : 0.0; });
  out += data_array("Float64", "omega", 1, n, [&](std::size_t k, int) { return b[k].omega; });
  out += data_array("Float64", "force", 3, n, [&](std::size_t k, int c) {
    return c < 2 ? (b[k].contact_force + b[k].basal_force + b[k].drive_force)[c] : 0.0;
  });
  out += "</PointData>\n<Points>\n";
  out += data_array("Float64", "points", 3, n,
                    [&](std::size_t k, int c) { return c < 2 ? b[k].position[c] : 0.0; });
  out += "</Points>\n" + cells("Verts", n, 1);
  return out + kClose;
}

std::string vtp_contacts(const Snapshot& s) {
  const std::vector<ContactRecord>& c = s.contacts;
  const std::size_t n = c.size();
  const std::vector<char> strong = load_bearing_flags(c);
  auto end = [&](std::size_t k, int which) -> Vec2 {
    const int body = which == 0 ? c[k].i : c[k].j;
    return is_wall(body) ? c[k].point : s.bodies[body].position;
  };
  std::string out = piece_open(2 * n, 0, n);
  out += "<CellData Scalars=\"force_magnitude\">\n";
  out += data_array("Int32", "i", 1, n, [&](std::size_t k, int) { return c[k].i; });
  out += data_array("Int32", "j", 1, n, [&](std::size_t k, int) { return c[k].j; });
  out += data_array("Float64", "normal_force", 1, n,
                    [&](std::size_t k, int) { return c[k].normal_force; });
  out += data_array("Float64", "tangential_force", 1, n,
                    [&](std::size_t k, int) { return c[k].tangential_force; });
  out += data_array("Float64", "force_magnitude", 1, n,
                    [&](std::size_t k, int) { return contact_force_magnitude(c[k]); });
  out += data_array("Float64", "normal", 3, n,
                    [&](std::size_t k, int d) { return d < 2 ? c[k].normal[d] : 0.0; });
  out +=
      data_array("Int32", "load_bearing", 1, n, [&](std::size_t k, int) { return int(strong[k]); });
  out += "</CellData>\n<Points>\n";
  out += data_array("Float64", "points", 3, 2 * n,
                    [&](std::size_t p, int d) { return d < 2 ? end(p / 2, int(p % 2))[d] : 0.0; });
  out += "</Points>\n" + cells("Lines", n, 2);
  return out + kClose;
}

VtkDumpWriter::VtkDumpWriter(std::string dir) : dir_(std::move(dir)) {}

void VtkDumpWriter::write(const Snapshot& s) {
  const std::string step = suffix(s.step);
  write_file_atomic(dir_ + "/particles_" + step + ".vtp", vtp_particles(s));
  write_file_atomic(dir_ + "/contacts_" + step + ".vtp", vtp_contacts(s));
  frames_.emplace_back(s.time, step);
  write_file_atomic(dir_ + "/particles.pvd", collection(frames_, "particles"));
  write_file_atomic(dir_ + "/contacts.pvd", collection(frames_, "contacts"));
}

}  // namespace granbox
