// granbox compare SCENE: one packing, the scene on box2d and on dem (two `granbox run`
// processes, at once on two cores by default), then the comparison (app/compare.h): a table on
// stdout, compare.md, compare.json, a plot of both drag series, and frames side by side.
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

#include "app/command_support.h"
#include "app/commands.h"
#include "app/install_paths.h"
#include "compare/compare.h"
#include "core/atomic_file.h"
#include "core/bounded_read.h"
#include "core/error.h"
#include "output/output_record.h"
#include "output/run_output.h"
#include "output/snapshot_io.h"
#include "prep/packing_prep.h"
#include "process/process.h"
#include "run/frames.h"
#include "scene/scene_io.h"

namespace granbox {
namespace {

namespace fs = std::filesystem;

std::string toml_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

struct Child {
  std::string engine;
  pid_t pid = -1;
  bool done = false;
  int exit_code = 0;
  double cpu_s = 0.0;
};

// Starts `granbox run` for one engine, output to DIR/ENGINE, log to DIR/ENGINE.log.
Child start_run(const CompareArgs& args, const std::string& engine, const std::string& dir,
                const std::string& packing, bool one_thread) {
  std::vector<std::string> argv = {self_executable(), "run", args.scene.scene_path};
  for (const std::string& o : args.scene.overrides) argv.insert(argv.end(), {"--set", o});
  argv.insert(argv.end(), {"--set", "prep.packing_file=" + toml_string(packing)});
  // Results do not depend on the dem thread count (bit-identical), only the wall time does.
  if (one_thread && engine == "dem") argv.insert(argv.end(), {"--set", "run.threads=1"});
  argv.insert(argv.end(), {"--engine", engine, "-o", dir + "/" + engine, "--force", "--quiet"});
  const std::string log = dir + "/" + engine + ".log";
  Child c;
  c.engine = engine;
  c.pid = spawn(self_exec_file(), argv, ChildOutput::to_file(log));
  return c;
}

// Reaps a child that ended; true when it has.
bool poll_child(Child& c, bool block) {
  if (c.done) return true;
  int status = 0;
  struct rusage usage = {};
  const pid_t r = wait4(c.pid, &status, block ? 0 : WNOHANG, &usage);
  if (r != c.pid) return false;
  c.done = true;
  c.exit_code = exit_code(status);
  c.cpu_s = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
            1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  return true;
}

// The simulated time of the last row of a run's intruders.csv (progress), s.
double last_sample_time(const std::string& csv) {
  std::string tail;
  try {
    const InputFile in(csv, "a run's intruders.csv");
    const std::uint64_t from = in.size() > 4096 ? in.size() - 4096 : 0;
    tail = in.read_range(from, in.size() - from);
  } catch (const std::exception&) {
    return 0.0;
  }
  std::size_t end = tail.find_last_of('\n');
  if (end == std::string::npos || end == 0) return 0.0;
  const std::size_t start = tail.find_last_of('\n', end - 1);
  const std::string line = tail.substr(start == std::string::npos ? 0 : start + 1);
  try {
    return std::stod(line);
  } catch (...) {
    return 0.0;
  }
}

nlohmann::json read_summary(const std::string& dir) {
  try {
    return nlohmann::json::parse(
        read_bounded(dir + "/summary.json", "a run summary", kJsonFileLimit, "a summary.json"));
  } catch (const std::exception&) {
    return nullptr;
  }
}

// Runs the engines (both at once when jobs > 1), with a progress line; forwards SIGINT/SIGTERM.
std::vector<Child> run_engines(const CompareArgs& args, const std::string& dir,
                               const std::string& packing, double duration) {
  catch_stop_signals();
  const std::vector<std::string> engines = {"box2d", "dem"};
  std::vector<Child> children;
  const auto start = std::chrono::steady_clock::now();
  const bool together = args.jobs > 1;
  std::size_t next = 0;
  bool forwarded = false;
  while (true) {
    std::size_t running = 0;
    for (Child& c : children) running += poll_child(c, false) ? 0 : 1;
    if (stop_signal().load() != 0 && !forwarded) {
      for (Child& c : children)
        if (!c.done) kill(c.pid, stop_signal().load());
      forwarded = true;
    }
    while (!forwarded && next < engines.size() && running < (together ? 2u : 1u)) {
      children.push_back(start_run(args, engines[next++], dir, packing, together));
      ++running;
    }
    if (running == 0 && (next == engines.size() || forwarded)) break;
    if (!args.quiet) {
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::string line;
      for (const Child& c : children) {
        char b[96];
        const double t = last_sample_time(dir + "/" + c.engine + "/intruders.csv");
        std::snprintf(b, sizeof b, "%s t = %.4g s%s   ", c.engine.c_str(), t,
                      c.done ? (c.exit_code == 0 ? " (done)" : " (ended)") : "");
        line += b;
      }
      std::fprintf(stderr, "%scompare: %s(of %.4g s at most)  elapsed %.0f s%s",
                   isatty(2) ? "\r" : "", line.c_str(), duration, elapsed,
                   isatty(2) ? "   " : "\n");
    }
    for (int k = 0; k < (isatty(2) ? 10 : 100) && stop_signal().load() == 0; ++k) {
      bool any_ended = false;
      for (Child& c : children) any_ended = any_ended || (!c.done && poll_child(c, false));
      if (any_ended) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }
  if (!args.quiet && isatty(2)) std::fprintf(stderr, "\n");
  return children;
}

// The snapshot file of a run nearest to time t, or "".
std::string nearest_snapshot(const std::vector<std::pair<double, std::string>>& files, double t) {
  std::string best;
  double best_gap = INFINITY;
  for (const auto& [time, path] : files)
    if (std::abs(time - t) < best_gap) {
      best_gap = std::abs(time - t);
      best = path;
    }
  return best;
}

std::vector<std::pair<double, std::string>> snapshot_times(const std::string& run_dir) {
  std::vector<std::pair<double, std::string>> out;
  for (const std::string& f : list_snapshot_files(run_dir)) {
    try {
      out.emplace_back(read_snapshot_file(f).time, f);
    } catch (const std::exception&) {
    }
  }
  return out;
}

// Frames of the two engines side by side at `count` times over the shorter run; returns a note
// when they cannot be drawn.
std::string write_side_by_side(const Scene& scene, const std::string& dir, double end_time,
                               int count) {
  const auto box2d = snapshot_times(dir + "/box2d");
  const auto dem = snapshot_times(dir + "/dem");
  if (box2d.empty() || dem.empty()) return "no snapshots to draw (output.contacts = false?)";
  fs::create_directories(dir + "/frames");
  for (int k = 1; k <= count; ++k) {
    const double t = end_time * k / count;
    const std::string a = nearest_snapshot(box2d, t), b = nearest_snapshot(dem, t);
    char name[64];
    std::snprintf(name, sizeof name, "/frames/side_by_side_%d.png", k);
    try {
      write_frame_pair(scene, read_snapshot_file(a), read_snapshot_file(b), "box2d  ", "dem  ",
                       dir + name, 900);
    } catch (const std::exception& e) {
      return std::string("frames not drawn: ") + e.what();
    }
  }
  return "";
}

std::string run_plot(const std::string& dir, const std::string& title) {
  const std::string python = "/usr/bin/python3";
  std::string script;
  try {
    script = granbox_data_dir() + "/scripts/plot_compare.py";
  } catch (const std::exception& e) {
    return std::string("no plot: ") + e.what();
  }
  if (!fs::exists(python)) return "no plot: Debian's /usr/bin/python3 is missing";
  if (!fs::exists(script)) return "no plot: " + script + " is missing";
  int rc = 0;
  try {
    rc = wait_child(
        spawn(python, {python, script, dir, title}, ChildOutput::to_file(dir + "/plot.log")));
  } catch (const std::exception& e) {
    return std::string("no plot: ") + e.what();
  }
  if (rc != 0)
    return "no plot (" + dir +
           "/plot.log; is python3-matplotlib installed? "
           "apt-get install python3-matplotlib)";
  return "";
}

}  // namespace

int compare_command(const CompareArgs& args) {
  Scene scene;
  std::string dir;
  RunDirectoryLock lock;
  // Everything that can be bad input is checked (for both engines) before anything is written.
  const int refused = check_input([&] {
    if (args.jobs < 1) throw InputError("--jobs", 0, "", "must be 1 or more");
    for (const char* engine : {"dem", "box2d"}) {
      SceneArgs a = args.scene;
      a.engine = engine;
      scene = load_scene(a);  // the reader applies the engine's scene checks (registry)
    }
    dir = args.out_dir.empty() ? "runs/" + scene.name + "-compare" : args.out_dir;
    if (!scene.prep.packing_file.empty())
      check_packing_for_scene(scene, load_packing(scene.prep.packing_file, scene),
                              scene.prep.packing_file);
    lock = prepare_run_directory(dir, args.force, OutputLayout::compare);
  });
  if (refused != 0) return refused;
  try {
    write_file_atomic(dir + "/scene.toml", write_scene_toml(scene));
    std::string packing_path = scene.prep.packing_file;
    if (packing_path.empty()) {
      if (!args.quiet) std::fprintf(stderr, "compare: preparing one packing for both engines\n");
      packing_path = dir + "/packing.txt";
      save_packing(prepare_packing(scene), packing_path);
    }
    packing_path = fs::absolute(packing_path).string();
    std::vector<Child> children = run_engines(args, dir, packing_path, scene.run.duration);
    if (stop_signal().load() != 0) {
      std::cerr << "compare interrupted; the runs can be continued with granbox run --resume "
                << dir << "/box2d (and /dem)\n";
      return 128 + stop_signal().load();
    }
    EngineRun test, reference;
    for (const Child& c : children) {
      EngineRun& r = c.engine == "box2d" ? test : reference;
      r.engine = c.engine;
      r.directory = dir + "/" + c.engine;
      r.summary = read_summary(r.directory);
      r.cpu_s = c.cpu_s;
      r.exit_code = c.exit_code;
      if (c.exit_code != 0)
        std::cerr << "compare: the " << c.engine << " run ended with exit code " << c.exit_code
                  << " (" << dir << "/" << c.engine << ".log)\n";
    }
    Comparison comparison = compare_runs(test, reference, scene.compare);
    double end_time = INFINITY;
    for (const EngineRun* r : {&test, &reference})
      end_time = std::min(end_time,
                          r->summary.is_object() ? r->summary.value("simulated_time_s", 0.0) : 0.0);
    if (const std::string note = run_plot(dir, scene.name); !note.empty()) {
      std::cerr << "warning: " << note << "\n";
      comparison.notes.push_back(note);
    }
    if (end_time > 0 && args.frames > 0)
      if (const std::string note = write_side_by_side(scene, dir, end_time, args.frames);
          !note.empty()) {
        std::cerr << "warning: " << note << "\n";
        comparison.notes.push_back(note);
      }
    const std::string md = comparison_markdown(comparison, test, reference, scene.name);
    write_file_atomic(dir + "/compare.md", md);
    nlohmann::json j = comparison_json(comparison, test, reference);
    j["scene"] = scene.name;
    j["scene_file"] = scene.source_path;
    j["packing_file"] = packing_path;
    write_file_atomic(dir + "/compare.json", j.dump(2) + "\n");
    close_layout_record(dir, OutputLayout::compare);
    std::cout << md;
    if (!args.quiet) std::cerr << "compare: outputs in " << dir << "\n";
    if (comparison.verdict == "incomplete") return 1;
    return comparison.verdict == "agree" ? 0 : 3;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace granbox
