// granbox render RUN_DIR: movie frames drawn from a run's saved snapshots.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app/command_support.h"
#include "app/commands.h"
#include "core/error.h"
#include "output/output_record.h"
#include "output/run_output.h"
#include "output/snapshot_io.h"
#include "prep/packing_prep.h"
#include "run/frames.h"
#include "run/run_snapshots.h"
#include "scene/scene_io.h"

namespace granbox {

int render_command(const RenderArgs& args) {
  namespace fs = std::filesystem;
  Scene scene;
  std::vector<std::string> files;
  FrameSettings settings;
  const std::string source = resolved_path(args.run_dir).string();
  try {
    if (!fs::is_directory(args.run_dir))
      throw InputError(args.run_dir, 0, "", "no such run directory");
    scene = read_scene_file(args.run_dir + "/scene.toml");
    if (list_snapshot_files(args.run_dir).empty())
      throw InputError(args.run_dir, 0, "", "no snapshot files under snapshots/");
    // Every snapshot is checked against the run, and read whole, before a frame is drawn.
    files = checked_run_snapshots(args.run_dir, scene,
                                  load_packing(args.run_dir + "/packing.txt", scene));
    settings = frame_settings_from_scene(scene, args.run_dir);
    settings.directory = args.out_dir.empty() ? args.run_dir + "/render" : args.out_dir;
    settings.movie = args.movie;
    if (args.every > 0) settings.every = args.every;
    if (settings.every <= 0) settings.every = scene.run.sample_interval;
    if (!args.size.empty()) {
      int w = 0, h = 0;
      char tail = 0;
      if (std::sscanf(args.size.c_str(), "%dx%d%c", &w, &h, &tail) != 2 || w < 1 || h < 1 ||
          w > 16384 || h > 16384)
        throw InputError("--size", 0, "", "expected WIDTHxHEIGHT in pixels, e.g. 1920x1080");
      settings.width = w;
      settings.height = h;
    }
    if (args.follow) scene.output.frame_follow = true;
    refuse_symlinked_output(settings.directory);
    std::optional<OutputRecord> record;
    if (fs::exists(settings.directory) && !fs::is_empty(settings.directory)) {
      if (!args.force)
        throw InputError(settings.directory, 0, "", "frame directory is not empty; pass --force");
      // --force replaces an earlier render's frames of this run, and nothing else.
      refuse_foreign_entries(settings.directory, OutputLayout::frames,
                             "--force replaces only the frames an earlier granbox render wrote");
      record = read_output_record(settings.directory);
      if (record && record->source != source)
        throw InputError(settings.directory, 0, "",
                         "holds the frames of another run (" + record->source +
                             "); --force replaces only an earlier render of " + source +
                             ": nothing was removed, choose another directory with -o");
    }
    if (!settings.movie.empty()) {
      std::error_code ec;
      const fs::file_status st = fs::symlink_status(settings.movie, ec);
      if (fs::exists(st)) {
        if (!args.force)
          throw InputError(settings.movie, 0, "",
                           "the movie file exists; choose another or pass --force");
        // Only a movie this frame directory's render wrote, unchanged since.
        const std::string movie = fs::absolute(settings.movie).lexically_normal().string();
        std::uint64_t size = 0, sum = 0;
        const bool ours =
            fs::is_regular_file(st) && record &&
            std::any_of(record->files.begin(), record->files.end(), [&](const RecordedFile& f) {
              return f.external && f.path == movie && file_checksum(movie, size, sum) &&
                     size == f.size && sum == f.checksum;
            });
        if (!ours)
          throw InputError(settings.movie, 0, "",
                           "exists and is not a movie an earlier render into " +
                               settings.directory +
                               " wrote (or it changed since): --force replaces only that; "
                               "nothing was removed, choose another --movie");
      }
    }
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  try {
    if (args.force && fs::is_directory(settings.directory))
      remove_granbox_outputs(settings.directory, OutputLayout::frames);
    fs::create_directories(settings.directory);
    open_output_record(settings.directory, "render", source);
    FrameRecorder recorder(scene, settings);
    for (const std::string& f : files) recorder.on_sample(read_snapshot_file(f));
    recorder.finish();
    std::vector<std::string> external;
    if (!settings.movie.empty()) external.push_back(settings.movie);
    close_layout_record(settings.directory, OutputLayout::frames, source, external);
    std::cerr << recorder.frames() << " frames from " << files.size() << " snapshots in "
              << settings.directory << (settings.movie.empty() ? "" : "; movie " + settings.movie)
              << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace granbox
