#include "output/run_output.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include "core/csv.h"
#include "core/error.h"

namespace granbox {

namespace fs = std::filesystem;

namespace {

// One entry granbox writes in a directory: a file or a folder, by exact name or by a pattern
// in which '#' stands for one or more digits (snap_#.gbs: snap_000012345.gbs).
struct Owned {
  std::string pattern;
  const std::vector<Owned>* inside = nullptr;  // a folder: what granbox writes in it
  std::string starts_with;  // a file granbox writes beginning so: only such a one is its own
};

Owned file(const char* pattern, const char* starts_with = "") {
  return {pattern, nullptr, starts_with};
}
Owned folder(const char* name, const std::vector<Owned>& inside) { return {name, &inside, ""}; }

// The resolved scene's first line (scene/scene_writer.cpp write_scene_toml): a scene.toml of
// the user's own (a hand-written scene kept beside its runs) is not granbox's to replace.
constexpr const char* kResolvedSceneHeader = "# granbox scene, fully resolved";

bool file_starts_with(const fs::path& path, const std::string& prefix) {
  std::ifstream in(path, std::ios::binary);
  std::string head(prefix.size(), '\0');
  return in.read(head.data(), static_cast<std::streamsize>(head.size())) && head == prefix;
}

bool matches(const std::string& pattern, const std::string& name) {
  const std::size_t hash = pattern.find('#');
  if (hash == std::string::npos) return name == pattern;
  const std::string prefix = pattern.substr(0, hash), suffix = pattern.substr(hash + 1);
  if (name.size() <= prefix.size() + suffix.size()) return false;
  if (name.compare(0, prefix.size(), prefix) != 0 ||
      name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
    return false;
  return std::all_of(name.begin() + static_cast<std::ptrdiff_t>(prefix.size()),
                     name.end() - static_cast<std::ptrdiff_t>(suffix.size()),
                     [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; });
}

// Every name below is grepped from its writer: run_loop.cpp (summary.json, DONE,
// checkpoint.bin, failed_state.gbs, NOTE.txt: what a run that could not end says),
// run_command.cpp (scene.toml, packing.txt), intruder_table (intruders.csv), engine_table
// (engine.csv),
// MeasureObserver::table_names() and fields.cpp (field_<step>.gbf), snapshot_io.cpp
// (snap_<step>.gbs), frames.cpp and render/frame_sink.cpp (frames/frame_<6 digits>.png,
// frames.mp4, the write probe), lammps_dump.h and vtk_dump.cpp (dumps/), analyze_command.cpp
// (analysis/), render_command.cpp (render/), compare_command.cpp and scripts/plot_compare.py
// (a comparison's own files). A file written with write_file_atomic also has its NAME.tmp
// while it is written. A new output file needs its name here, or --force refuses its runs
// (DataSafety.RunForceReplacesWhatGranboxWroteAndOnlyThat runs every output).
const std::vector<Owned> kSnapshots = {file("snap_#.gbs")};
const std::vector<Owned> kFields = {file("field_#.gbf")};
const std::vector<Owned> kFrames = {file("frame_#.png"), file("side_by_side_#.png"),
                                    file(".granbox_write_probe")};
const std::vector<Owned> kVtk = {file("particles_#.vtp"), file("contacts_#.vtp"),
                                 file("particles.pvd"), file("contacts.pvd")};
const std::vector<Owned> kDumps = {file("particles.dump"), file("contacts.dump"),
                                   folder("vtk", kVtk)};
const std::vector<Owned> kAnalysis = {
    file("summary.json"),     file("drag.csv"),   file("network.csv"),      file("chains.csv"),
    file("trajectories.csv"), file("cavity.csv"), folder("fields", kFields)};
const std::vector<Owned> kRenderFrames = {file("frame_#.png"), file(".granbox_write_probe")};
// One run (granbox run), with what analyze and render write into it by default.
const std::vector<Owned> kRun = {file("scene.toml", kResolvedSceneHeader),
                                 file("packing.txt"),
                                 file("intruders.csv"),
                                 file("engine.csv"),
                                 file("summary.json"),
                                 file("DONE"),
                                 file("checkpoint.bin"),
                                 file("network.csv"),
                                 file("chains.csv"),
                                 file("trajectories.csv"),
                                 file("cavity.csv"),
                                 file("drag.csv"),
                                 file("failed_state.gbs"),
                                 file("frames.mp4"),
                                 file("NOTE.txt"),
                                 file(".granbox_write_probe"),
                                 folder("snapshots", kSnapshots),
                                 folder("fields", kFields),
                                 folder("frames", kFrames),
                                 folder("dumps", kDumps),
                                 folder("analysis", kAnalysis),
                                 folder("render", kRenderFrames)};
// A run directory, or a comparison's (granbox compare: both engines' runs beside its own
// files; compare_command.cpp prepares it with prepare_run_directory as well).
const std::vector<Owned> kRunOrCompare = [] {
  std::vector<Owned> v = kRun;
  for (const char* name : {"compare.md", "compare.json", "box2d.log", "dem.log", "plot.log",
                           "drag.png", "trajectories.png"})
    v.push_back(file(name));
  v.push_back(folder("box2d", kRun));
  v.push_back(folder("dem", kRun));
  return v;
}();

const std::vector<Owned>& layout_entries(OutputLayout layout) {
  switch (layout) {
    case OutputLayout::run:
      return kRunOrCompare;
    case OutputLayout::analysis:
      return kAnalysis;
    case OutputLayout::frames:
      break;
  }
  return kRenderFrames;
}

// The entry of `owned` that `name` is (a file also as its atomic write's NAME.tmp), or null.
const Owned* find_owned(const std::vector<Owned>& owned, const std::string& name, bool is_dir) {
  const std::string tmp = ".tmp";
  const bool temp =
      name.size() > tmp.size() && name.compare(name.size() - tmp.size(), tmp.size(), tmp) == 0;
  for (const Owned& o : owned) {
    if (is_dir != (o.inside != nullptr)) continue;
    if (matches(o.pattern, name)) return &o;
    if (!is_dir && temp && matches(o.pattern, name.substr(0, name.size() - tmp.size()))) return &o;
  }
  return nullptr;
}

struct Listed {
  fs::path path;
  std::string name;
  bool is_dir = false;   // a directory, not a link to one
  bool is_file = false;  // a regular file, not a link to one
};

// Whether the entry e, which `o` names, is granbox's: a file with a known beginning only when
// it begins so (its NAME.tmp whatever it holds).
bool written_by_granbox(const Owned& o, const Listed& e) {
  return o.starts_with.empty() || e.name != o.pattern || file_starts_with(e.path, o.starts_with);
}

// The entries of dir, symbolic links not followed; `readable` false when it cannot be read.
std::vector<Listed> list_entries(const fs::path& dir, bool& readable) {
  std::vector<Listed> out;
  std::error_code ec;
  fs::directory_iterator it(dir, ec);
  for (; !ec && it != fs::directory_iterator(); it.increment(ec)) {
    Listed l;
    l.path = it->path();
    l.name = l.path.filename().string();
    std::error_code status_ec;
    const fs::file_status st = it->symlink_status(status_ec);
    l.is_dir = !status_ec && fs::is_directory(st);
    l.is_file = !status_ec && fs::is_regular_file(st);
    out.push_back(std::move(l));
  }
  readable = !ec;
  return out;
}

void collect_foreign(const fs::path& dir, const std::vector<Owned>& owned,
                     const std::string& prefix, std::vector<std::string>& foreign) {
  bool readable = true;
  const std::vector<Listed> entries = list_entries(dir, readable);
  if (!readable) {  // what cannot be read cannot be known to be granbox's
    foreign.push_back(prefix.empty() ? "." : prefix);
    return;
  }
  for (const Listed& e : entries) {
    const Owned* o = e.is_dir || e.is_file ? find_owned(owned, e.name, e.is_dir) : nullptr;
    if (o == nullptr)
      foreign.push_back(prefix + e.name + (e.is_dir ? "/" : ""));
    else if (!written_by_granbox(*o, e))
      foreign.push_back(prefix + e.name + " (not written by granbox)");
    else if (e.is_dir)
      collect_foreign(e.path, *o->inside, prefix + e.name + "/", foreign);
  }
}

void remove_owned(const fs::path& dir, const std::vector<Owned>& owned) {
  bool readable = true;
  std::vector<Listed> entries = list_entries(dir, readable);
  // DONE first, then summary.json: a removal cut short never looks like a complete run.
  const auto rank = [](const Listed& e) {
    return e.name == "DONE" ? 0 : e.name == "summary.json" ? 1 : 2;
  };
  std::stable_sort(entries.begin(), entries.end(),
                   [&](const Listed& a, const Listed& b) { return rank(a) < rank(b); });
  for (const Listed& e : entries) {
    if (!e.is_dir && !e.is_file) continue;
    const Owned* o = find_owned(owned, e.name, e.is_dir);
    if (o == nullptr || !written_by_granbox(*o, e)) continue;
    std::error_code ec;
    if (e.is_dir) {
      remove_owned(e.path, *o->inside);
      fs::remove(e.path, ec);  // only once empty: whatever else appeared there since stays
    } else if (!fs::remove(e.path, ec) && ec) {
      throw std::runtime_error("cannot remove '" + e.path.string() + "': " + ec.message());
    }
  }
}

}  // namespace

bool granbox_writes_entry(OutputLayout layout, const std::string& name) {
  return find_owned(layout_entries(layout), name, false) != nullptr ||
         find_owned(layout_entries(layout), name, true) != nullptr;
}

std::vector<std::string> foreign_entries(const std::string& dir, OutputLayout layout) {
  std::vector<std::string> foreign;
  std::error_code ec;
  if (!fs::exists(dir, ec)) return foreign;
  collect_foreign(dir, layout_entries(layout), "", foreign);
  std::sort(foreign.begin(), foreign.end());
  return foreign;
}

void refuse_foreign_entries(const std::string& dir, OutputLayout layout, const std::string& what) {
  const std::vector<std::string> foreign = foreign_entries(dir, layout);
  if (foreign.empty()) return;
  constexpr std::size_t kNamed = 5;
  std::string names;
  for (std::size_t k = 0; k < foreign.size() && k < kNamed; ++k)
    names.append(k == 0 ? "" : ", ").append(foreign[k]);
  if (foreign.size() > kNamed)
    names.append(" and ").append(std::to_string(foreign.size() - kNamed)).append(" more");
  throw InputError(dir, 0, "",
                   what + ", and this directory also holds " + std::to_string(foreign.size()) +
                       (foreign.size() == 1 ? " entry" : " entries") + " granbox did not write (" +
                       names + "); nothing was removed: move " +
                       (foreign.size() == 1 ? "it" : "them") + " out of " + dir +
                       ", or choose another directory with -o");
}

void remove_granbox_outputs(const std::string& dir, OutputLayout layout) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return;
  remove_owned(dir, layout_entries(layout));
}

namespace {

// A directory that does not exist yet must be creatable: its nearest existing ancestor a
// directory this process can write into (said before any work, not after the packing).
void check_creatable(const std::string& dir) {
  std::error_code ec;
  fs::path at = fs::absolute(dir, ec).lexically_normal();
  while (!at.empty() && !fs::exists(at, ec) && at != at.parent_path()) at = at.parent_path();
  if (!fs::is_directory(at, ec))
    throw std::invalid_argument(dir + ": cannot create the output directory: " + at.string() +
                                " is not a directory");
  if (::access(at.c_str(), W_OK | X_OK) != 0)
    throw std::invalid_argument(dir + ": cannot create the output directory: " + at.string() +
                                " is not writable");
}

}  // namespace

void check_run_directory(const std::string& dir, bool force) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) return check_creatable(dir);
  if (!fs::is_directory(dir, ec))
    throw std::invalid_argument(dir + ": output path exists and is not a directory");
  if (fs::is_empty(dir, ec)) return;
  if (!force)
    throw std::invalid_argument(dir +
                                ": output directory is not empty; choose another with -o "
                                "or pass --force to replace an earlier run there");
  if (!fs::exists(fs::path(dir) / "scene.toml"))
    throw std::invalid_argument(dir +
                                ": output directory is not empty and holds no earlier "
                                "granbox run (no scene.toml); --force only replaces runs");
  refuse_foreign_entries(dir, OutputLayout::run,
                         "--force replaces only what an earlier granbox run wrote");
}

RunDirectoryLock::RunDirectoryLock(const std::string& dir) {
  fd_ = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd_ < 0) return;  // the directory is checked and created by the callers
  if (::flock(fd_, LOCK_EX | LOCK_NB) == 0) return;
  const int err = errno;
  ::close(fd_);
  fd_ = -1;
  if (err == EWOULDBLOCK)
    throw InputError(dir, 0, "",
                     "another granbox process is writing this run directory now; wait for it "
                     "to end, or choose another with -o");
  // No locks on this file system: go on unlocked.
}

RunDirectoryLock& RunDirectoryLock::operator=(RunDirectoryLock&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = other.fd_;
    other.fd_ = -1;
  }
  return *this;
}

RunDirectoryLock::~RunDirectoryLock() {
  if (fd_ >= 0) ::close(fd_);
}

RunDirectoryLock prepare_run_directory(const std::string& dir, bool force) {
  check_run_directory(dir, force);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create output directory '" + dir + "': " + ec.message());
  RunDirectoryLock lock(dir);
  check_run_directory(dir, force);  // again, now that no other granbox process can write it
  if (!fs::is_empty(dir, ec)) remove_granbox_outputs(dir, OutputLayout::run);
  return lock;
}

CsvWriter::CsvWriter(const std::string& path, const std::vector<std::string>& columns)
    : file_(path), columns_(columns.size()) {
  pending_ = csv_header_line(columns);
  flush();
}

CsvWriter::CsvWriter(const std::string& path, std::size_t column_count, long long valid_bytes)
    : file_(path, valid_bytes), columns_(column_count) {}

CsvWriter::~CsvWriter() {
  try {
    flush();
  } catch (const std::exception&) {
    // Destructors must not throw; the error was reported by the last explicit flush.
  }
}

void CsvWriter::row(const std::vector<double>& values) {
  if (values.size() != columns_) throw std::logic_error("CSV row width mismatch in " + path());
  append_csv_row(pending_, values);
}

void CsvWriter::flush() {
  if (pending_.empty()) return;
  file_.append(pending_);  // throws with the file cut back to its last whole row
  pending_.clear();
}

}  // namespace granbox
