// Viewer dumps: format checks here, and reading back with the real readers (LAMMPS
// read_dump, VTK's vtkXMLPolyDataReader) where they are installed.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "lattices.h"
#include "output/lammps_dump.h"
#include "output/vtk_dump.h"
#include "support/file_size_limit.h"
#include "support/readers.h"

namespace granbox {
namespace {

namespace fs = std::filesystem;

// Five disks (one intruder) and four contacts, one with a wall. |f| = 1, 2, 3, 6: mean 3.
Snapshot small_snapshot() {
  Snapshot s;
  s.time = 0.25;
  s.step = 1234;
  s.intruder_count = 1;
  s.bodies = {test::disk(0, 0.05, 0.05, 0.008, BodyKind::intruder),
              test::disk(1, 0.06, 0.05, 0.002),
              test::disk(2, 0.064, 0.05, 0.0025, BodyKind::large_grain),
              test::disk(3, 0.07, 0.06, 0.002), test::disk(4, 0.3, 0.398, 0.002)};
  for (int k = 0; k < 5; ++k) {
    s.bodies[k].velocity = Vec2(0.001 * k, -0.002 * k);
    s.bodies[k].omega = 0.5 * k;
    s.bodies[k].contact_force = Vec2(0.1 * k, 0.2);
  }
  s.contacts = {test::contact(0, 1, {1, 0}, 1.0), test::contact(1, 2, {1, 0}, 2.0),
                test::contact(2, 3, {0.6, 0.8}, 3.0), test::contact(4, wall_top, {0, 1}, 6.0)};
  s.contacts[3].point = Vec2(0.3, 0.4);
  return s;
}

std::string run(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return out;
  char buf[4096];
  while (std::fgets(buf, sizeof(buf), pipe)) out += buf;
  pclose(pipe);
  return out;
}

fs::path fresh_dir(const char* name) {
  const fs::path dir = fs::path(GRANBOX_BINARY_DIR) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(Dumps, LammpsFramesHaveTheDocumentedLayout) {
  const std::string atoms = lammps_particle_frame(small_snapshot(), CellSpec{});
  EXPECT_EQ(
      atoms.rfind("ITEM: TIMESTEP\n1234\nITEM: NUMBER OF ATOMS\n5\nITEM: BOX BOUNDS ff ff pp\n", 0),
      0u);
  EXPECT_NE(
      atoms.find("ITEM: ATOMS id type x y z vx vy vz omegaz fx fy fz radius\n1 3 0.05 0.05 0 "),
      std::string::npos);
  const std::string local = lammps_contact_frame(small_snapshot(), CellSpec{});
  EXPECT_NE(local.find("ITEM: NUMBER OF ENTRIES\n4\n"), std::string::npos);
  EXPECT_NE(local.find("ITEM: ENTRIES id1 id2 x y z nx ny nz fn ft load_bearing\n"),
            std::string::npos);
  EXPECT_NE(local.find("\n5 -4 0.3 0.4 0 0 1 0 6 0 1\n"), std::string::npos);  // wall, strong
  EXPECT_NE(local.find("\n2 3 0 0 0 1 0 0 2 0 0\n"), std::string::npos);       // weak
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A dump grows by whole frames: a frame that cannot be written (full disk) is cut back, and
// the files hold the earlier frames exactly.
TEST(Dumps, LammpsFrameThatFailsIsCutBackToTheLastWholeFrame) {
  const fs::path dir = fresh_dir("measure_lammps_full_disk_test");
  LammpsDumpWriter writer(dir.string(), CellSpec{});
  Snapshot s = small_snapshot();
  writer.write(s);
  const std::string particles = read_file(writer.particles_path());
  const std::string contacts = read_file(writer.contacts_path());
  ASSERT_EQ(particles, lammps_particle_frame(s, CellSpec{}));
  s.step += 100;
  try {
    const test::FileSizeLimit full_disk(particles.size() + 100);  // less than a frame
    writer.write(s);
    ADD_FAILURE() << "the frame was written past the limit";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("particles.dump"), std::string::npos) << e.what();
  }
  EXPECT_EQ(read_file(writer.particles_path()), particles);
  EXPECT_EQ(read_file(writer.contacts_path()), contacts);
  writer.write(s);  // room again: the next frame follows the last whole one
  EXPECT_EQ(read_file(writer.particles_path()), particles + lammps_particle_frame(s, CellSpec{}));
}

TEST(Dumps, LammpsReadDumpReadsTheParticles) {
  if (std::system("command -v lmp > /dev/null 2>&1") != 0)
    GRANBOX_READER_MISSING("LAMMPS (lmp) not installed: apt-get install lammps");
  const fs::path dir = fresh_dir("measure_lammps_test");
  LammpsDumpWriter writer(dir.string(), CellSpec{});
  Snapshot s = small_snapshot();
  writer.write(s);
  s.step = 2000;
  writer.write(s);
  std::ofstream(dir / "in.read") << "units si\ndimension 2\natom_style sphere\nboundary f f p\n"
                                    "region box block 0 0.4 0 0.4 -0.01 0.01\ncreate_box 3 box\n"
                                    "read_dump particles.dump 2000 x y vx vy add yes\n"
                                    "compute sx all reduce sum x vx vy\n"
                                    "thermo_style custom step atoms c_sx[1] c_sx[2] c_sx[3]\n"
                                    "thermo_modify format float %.9g\nrun 0\n";
  const std::string out =
      run("cd " + dir.string() + " && lmp -in in.read -log none -echo none 2>&1");
  // Thermo line "2000 5 sum_x sum_vx sum_vy" of the second frame: sums over the five disks
  // (forces are not checked: run 0 recomputes them).
  const double sum_x = 0.05 + 0.06 + 0.064 + 0.07 + 0.3, sum_vx = 0.001 * 10, sum_vy = -0.002 * 10;
  char expected[128];
  std::snprintf(expected, sizeof(expected), "2000 5 %.9g %.9g %.9g", sum_x, sum_vx, sum_vy);
  std::string squeezed;
  for (std::size_t k = 0; k < out.size(); ++k)
    if (!(out[k] == ' ' && (squeezed.empty() || squeezed.back() == ' ' || squeezed.back() == '\n')))
      squeezed += out[k];
  EXPECT_NE(squeezed.find(expected), std::string::npos) << out;
}

TEST(Dumps, VtkReaderReadsParticlesAndContacts) {
  // Debian's python3-vtk9, or ParaView's pvpython (the two packages conflict).
  std::string python;
  for (const char* candidate : {"/usr/bin/python3", "pvpython"})
    if (python.empty() &&
        std::system((std::string(candidate) +
                     " -c 'from vtkmodules.vtkIOXML import vtkXMLPolyDataReader' > /dev/null 2>&1")
                        .c_str()) == 0)
      python = candidate;
  if (python.empty())
    GRANBOX_READER_MISSING(
        "no VTK reader: apt-get install python3-vtk9 (or paraview for pvpython)");
  const fs::path dir = fresh_dir("measure_vtk_test");
  VtkDumpWriter writer(dir.string());
  writer.write(small_snapshot());
  std::ofstream(dir / "read.py")
      << "import sys\n"
         "from vtkmodules.vtkIOXML import vtkXMLPolyDataReader\n"
         "def read(p):\n"
         "    r = vtkXMLPolyDataReader(); r.SetFileName(p); r.Update()\n"
         "    if r.GetErrorCode(): sys.exit('error')\n"
         "    return r.GetOutput()\n"
         "p = read('particles_000001234.vtp')\n"
         "rad = p.GetPointData().GetArray('radius')\n"
         "vel = p.GetPointData().GetArray('velocity')\n"
         "print('points', p.GetNumberOfPoints(), 'verts', p.GetNumberOfVerts())\n"
         "print('radius_sum %.6g' % sum(rad.GetValue(k) for k in range(rad.GetNumberOfTuples())))\n"
         "print('v4 %.6g %.6g' % vel.GetTuple3(4)[:2])\n"
         "c = read('contacts_000001234.vtp')\n"
         "fn = c.GetCellData().GetArray('normal_force')\n"
         "lb = c.GetCellData().GetArray('load_bearing')\n"
         "print('lines', c.GetNumberOfLines(), 'fn_sum %.6g' % sum(fn.GetValue(k) for k in "
         "range(4)),"
         " 'lb', [int(lb.GetValue(k)) for k in range(4)])\n"
         "print('wall_end %.6g %.6g' % c.GetPoint(7)[:2])\n";
  const std::string out = run("cd " + dir.string() + " && " + python + " read.py 2>&1");
  EXPECT_NE(out.find("points 5 verts 5"), std::string::npos) << out;
  EXPECT_NE(out.find("radius_sum 0.0165"), std::string::npos) << out;
  EXPECT_NE(out.find("v4 0.004 -0.008"), std::string::npos) << out;
  EXPECT_NE(out.find("lines 4 fn_sum 12 lb [0, 0, 0, 1]"), std::string::npos) << out;
  EXPECT_NE(out.find("wall_end 0.3 0.4"), std::string::npos) << out;
  EXPECT_TRUE(fs::exists(dir / "particles.pvd"));
}

}  // namespace
}  // namespace granbox
