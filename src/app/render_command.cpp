// granbox render RUN_DIR: movie frames drawn from a run's saved snapshots.
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app/commands.h"
#include "core/error.h"
#include "output/run_output.h"
#include "output/snapshot_io.h"
#include "run/frames.h"
#include "scene/scene_io.h"

namespace granbox {

int render_command(const RenderArgs& args) {
  namespace fs = std::filesystem;
  Scene scene;
  std::vector<std::string> files;
  FrameSettings settings;
  try {
    if (!fs::is_directory(args.run_dir))
      throw InputError(args.run_dir, 0, "", "no such run directory");
    scene = read_scene_file(args.run_dir + "/scene.toml");
    files = list_snapshot_files(args.run_dir);
    if (files.empty()) throw InputError(args.run_dir, 0, "", "no snapshot files under snapshots/");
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
    if (fs::exists(settings.directory) && !fs::is_empty(settings.directory)) {
      if (!args.force)
        throw InputError(settings.directory, 0, "", "frame directory is not empty; pass --force");
      // --force replaces an earlier render's frames, and nothing else.
      refuse_foreign_entries(settings.directory, OutputLayout::frames,
                             "--force replaces only the frames an earlier granbox render wrote");
    }
    if (!settings.movie.empty() && fs::exists(settings.movie) && !args.force)
      throw InputError(settings.movie, 0, "",
                       "the movie file exists; choose another or pass --force");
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
    FrameRecorder recorder(scene, settings);
    for (const std::string& f : files) recorder.on_sample(read_snapshot_file(f));
    recorder.finish();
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
