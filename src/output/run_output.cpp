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

#include "core/bounded_read.h"
#include "core/csv.h"
#include "core/error.h"
#include "output/output_record.h"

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
  try {  // the one reader rule: a FIFO is never waited on
    return InputFile(path.string(), "an output").read_prefix(prefix.size()) == prefix;
  } catch (const std::exception&) {
    return false;
  }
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

const std::vector<Owned> kReport = {};  // a report's names are its own: the record alone

const std::vector<Owned>& layout_entries(OutputLayout layout) {
  switch (layout) {
    case OutputLayout::run:
      return kRun;
    case OutputLayout::compare:
      return kRunOrCompare;
    case OutputLayout::analysis:
      return kAnalysis;
    case OutputLayout::report:
      return kReport;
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

// What each layout's command writes in its record, and the records a folder inside it may
// hold (another command's outputs that go with it: a run's analysis/, render/ and report/;
// a comparison's two runs).
OutputLayout layout_of_command(const std::string& command, bool& known) {
  known = true;
  if (command == "run") return OutputLayout::run;
  if (command == "compare") return OutputLayout::compare;
  if (command == "analyze") return OutputLayout::analysis;
  if (command == "render") return OutputLayout::frames;
  if (command == "report") return OutputLayout::report;
  known = false;
  return OutputLayout::run;
}

bool may_hold(OutputLayout outer, OutputLayout inner) {
  switch (outer) {
    case OutputLayout::run:
      return inner == OutputLayout::analysis || inner == OutputLayout::frames ||
             inner == OutputLayout::report;
    case OutputLayout::compare:
      return inner != OutputLayout::compare;
    case OutputLayout::report:  // the frame strip's frames (granbox render)
      return inner == OutputLayout::frames;
    case OutputLayout::analysis:
    case OutputLayout::frames:
      break;
  }
  return false;
}

// The ownership of one directory tree under its record: what is granbox's (files, folders
// in removal order) and what is not (foreign, relative paths with the reason).
struct Ownership {
  std::vector<std::string> foreign;
  std::vector<fs::path> files;    // to remove
  std::vector<fs::path> folders;  // to remove once empty, innermost first
  std::vector<fs::path> records;  // the records themselves, removed last
};

void own_tree(const fs::path& root, OutputLayout layout, const std::string& prefix, Ownership& out);

// dir (relative `rel` under the record's root) under `record`: listed files unchanged, and,
// while the record is open, the names `owned` gives.
void own_folder(const fs::path& root, const OutputRecord& record, OutputLayout layout,
                const std::string& rel, const std::vector<Owned>* owned, const std::string& prefix,
                Ownership& out) {
  bool readable = true;
  const std::vector<Listed> entries = list_entries(root / rel, readable);
  if (!readable) {  // what cannot be read cannot be known to be granbox's
    out.foreign.push_back(prefix + (rel.empty() ? "." : rel));
    return;
  }
  for (const Listed& e : entries) {
    const std::string path = rel + e.name;
    if (rel.empty() && e.name == kOutputRecordName && e.is_file) continue;
    if (!e.is_dir && !e.is_file) {
      out.foreign.push_back(prefix + path + " (a symbolic link or special file)");
      continue;
    }
    const Owned* o = owned ? find_owned(*owned, e.name, e.is_dir) : nullptr;
    if (e.is_dir) {
      std::error_code ec;
      if (fs::exists(fs::symlink_status(e.path / kOutputRecordName, ec))) {
        const std::optional<OutputRecord> inner = read_output_record(e.path.string());
        bool known = false;
        const OutputLayout inner_layout =
            inner ? layout_of_command(inner->command, known) : OutputLayout::run;
        if (!inner || !known || !may_hold(layout, inner_layout)) {
          out.foreign.push_back(prefix + path + "/ (" +
                                (inner ? "the outputs of granbox " + inner->command
                                       : std::string("a damaged output record")) +
                                ")");
          continue;
        }
        own_tree(e.path, inner_layout, prefix + path + "/", out);
        continue;
      }
      const std::string inside = path + "/";
      const bool listed =
          std::any_of(record.files.begin(), record.files.end(), [&](const RecordedFile& f) {
            return !f.external &&
                   (f.folder ? f.path == path : f.path.compare(0, inside.size(), inside) == 0);
          });
      const bool named = record.open && o != nullptr && written_by_granbox(*o, e);
      if (!listed && !named) {
        out.foreign.push_back(prefix + path + "/");
        continue;
      }
      own_folder(root, record, layout, inside, named ? o->inside : nullptr, prefix, out);
      out.folders.push_back(e.path);
      continue;
    }
    const auto it = std::find_if(
        record.files.begin(), record.files.end(),
        [&](const RecordedFile& f) { return !f.external && !f.folder && f.path == path; });
    if (it != record.files.end()) {
      std::uint64_t size = 0, sum = 0;
      if (file_checksum(e.path.string(), size, sum) && size == it->size && sum == it->checksum)
        out.files.push_back(e.path);
      else
        out.foreign.push_back(prefix + path + " (changed since granbox wrote it)");
      continue;
    }
    if (record.open && o != nullptr && written_by_granbox(*o, e))
      out.files.push_back(e.path);
    else
      out.foreign.push_back(prefix + path);
  }
}

void own_tree(const fs::path& root, OutputLayout layout, const std::string& prefix,
              Ownership& out) {
  const std::optional<OutputRecord> record = read_output_record(root.string());
  bool known = false;
  if (!record || layout_of_command(record->command, known) != layout || !known) {
    out.foreign.push_back(prefix.empty() ? "." : prefix);
    return;
  }
  own_folder(root, *record, layout, "", &layout_entries(layout), prefix, out);
  out.records.push_back(root / kOutputRecordName);
}

const char* layout_noun(OutputLayout layout) {
  switch (layout) {
    case OutputLayout::run:
      return "a granbox run";
    case OutputLayout::compare:
      return "a granbox compare";
    case OutputLayout::analysis:
      return "a granbox analyze";
    case OutputLayout::frames:
      return "a granbox render";
    case OutputLayout::report:
      return "a granbox report";
  }
  return "granbox";
}

}  // namespace

bool granbox_writes_entry(OutputLayout layout, const std::string& name) {
  return find_owned(layout_entries(layout), name, false) != nullptr ||
         find_owned(layout_entries(layout), name, true) != nullptr;
}

std::vector<std::string> foreign_entries(const std::string& dir, OutputLayout layout) {
  Ownership own;
  std::error_code ec;
  if (!fs::exists(dir, ec)) return own.foreign;
  own_tree(dir, layout, "", own);
  std::sort(own.foreign.begin(), own.foreign.end());
  return own.foreign;
}

void refuse_foreign_entries(const std::string& dir, OutputLayout layout, const std::string& what) {
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    const std::optional<OutputRecord> record = read_output_record(dir);
    bool known = false;
    if (!record)
      throw InputError(
          dir, 0, "",
          what + ", and this directory holds no record of what granbox wrote there (" +
              kOutputRecordName +
              "; a granbox from before output records kept none): nothing was removed: remove it "
              "yourself, or choose another directory with -o");
    if (layout_of_command(record->command, known) != layout || !known)
      throw InputError(dir, 0, "",
                       what + ", and this directory holds the outputs of granbox " +
                           record->command + ", not of " + layout_noun(layout) +
                           ": nothing was removed: choose another directory with -o");
  }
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
                       (foreign.size() == 1 ? " entry" : " entries") +
                       " granbox did not write, or that changed since (" + names +
                       "); nothing was removed: move " + (foreign.size() == 1 ? "it" : "them") +
                       " out of " + dir + ", or choose another directory with -o");
}

void remove_granbox_outputs(const std::string& dir, OutputLayout layout) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return;
  Ownership own;
  own_tree(dir, layout, "", own);
  // DONE first, then summary.json: a removal cut short never looks like a complete run; the
  // records last, so that what is left is still known to be granbox's.
  const auto rank = [](const fs::path& p) {
    const std::string n = p.filename().string();
    return n == "DONE" ? 0 : n == "summary.json" ? 1 : 2;
  };
  std::stable_sort(own.files.begin(), own.files.end(),
                   [&](const fs::path& a, const fs::path& b) { return rank(a) < rank(b); });
  for (const fs::path& f : own.files)
    if (!fs::remove(f, ec) && ec)
      throw std::runtime_error("cannot remove '" + f.string() + "': " + ec.message());
  // The records, then every folder deepest first, each only once empty (a nested record's
  // folder too; the directory itself stays).
  for (const fs::path& r : own.records) {
    fs::remove(r, ec);
    if (r.parent_path() != fs::path(dir)) own.folders.push_back(r.parent_path());
  }
  std::sort(own.folders.begin(), own.folders.end(), [](const fs::path& a, const fs::path& b) {
    return a.string().size() > b.string().size();
  });
  for (const fs::path& d : own.folders) fs::remove(d, ec);
}

void close_layout_record(const std::string& dir, OutputLayout layout, const std::string& source,
                         const std::vector<std::string>& external) {
  static const char* const kCommands[] = {"run", "compare", "analyze", "render", "report"};
  const std::string command = kCommands[static_cast<int>(layout)];
  const auto named = [layout](const std::string& rel) {
    const std::vector<Owned>* owned = &layout_entries(layout);
    if (owned->empty()) return true;  // a report's names are all its own
    std::size_t at = 0;
    for (std::size_t slash; (slash = rel.find('/', at)) != std::string::npos; at = slash + 1) {
      const Owned* o = find_owned(*owned, rel.substr(at, slash - at), true);
      if (o == nullptr || o->inside == nullptr) return false;
      owned = o->inside;
    }
    return find_owned(*owned, rel.substr(at), false) != nullptr;
  };
  close_output_record(dir, command, source, external, named);
}

void refuse_symlinked_output(const std::string& dir) {
  std::string path = dir;
  while (path.size() > 1 && path.back() == '/') path.pop_back();
  std::error_code ec;
  if (fs::is_symlink(fs::symlink_status(path, ec)))
    throw InputError(dir, 0, "",
                     "is a symbolic link: granbox writes only into a directory of its own, never "
                     "through a link to another place; give the directory it points to with -o");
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

void check_run_directory(const std::string& dir, bool force, OutputLayout layout) {
  refuse_symlinked_output(dir);
  std::error_code ec;
  if (!fs::exists(dir, ec)) return check_creatable(dir);
  if (!fs::is_directory(dir, ec))
    throw std::invalid_argument(dir + ": output path exists and is not a directory");
  if (fs::is_empty(dir, ec)) return;
  const std::string noun = layout == OutputLayout::compare ? "comparison" : "run";
  if (!force)
    throw std::invalid_argument(dir + ": output directory is not empty; choose another with -o " +
                                "or pass --force to replace an earlier " + noun + " there");
  refuse_foreign_entries(dir, layout, "--force replaces only what an earlier " + noun + " wrote");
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

RunDirectoryLock prepare_run_directory(const std::string& dir, bool force, OutputLayout layout) {
  check_run_directory(dir, force, layout);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create output directory '" + dir + "': " + ec.message());
  RunDirectoryLock lock(dir);
  check_run_directory(dir, force, layout);  // again, now that no other granbox process can write it
  if (!fs::is_empty(dir, ec)) remove_granbox_outputs(dir, layout);
  open_output_record(dir, layout == OutputLayout::compare ? "compare" : "run");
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
