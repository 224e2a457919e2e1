#pragma once
// Movie frames of a run or of saved snapshots: which samples become frames, what they show
// (from the scene's [output] frame keys), rendering (render/) and writing off-thread.
#include <memory>
#include <string>

#include "core/run_observer.h"
#include "core/scene.h"
#include "core/snapshot.h"

namespace granbox {

struct FrameSettings {
  double every = 0.5;     // simulated time between frames, s
  int width = 1280;       // px
  int height = 1280;      // px
  std::string directory;  // PNG frames go here
  std::string movie;      // "" or an .mp4 path (needs ffmpeg)
};

// Settings from the scene's [output] keys, frames under run_dir/frames.
FrameSettings frame_settings_from_scene(const Scene& scene, const std::string& run_dir);

// Two snapshots of one scene drawn side by side (e.g. box2d left, dem right, at one time),
// each `width` px wide with the cell's aspect ratio, separated by a white gap, into one PNG;
// each titled before its time stamp. Throws std::runtime_error without a renderer.
void write_frame_pair(const Scene& scene, const Snapshot& left, const Snapshot& right,
                      const std::string& left_title, const std::string& right_title,
                      const std::string& png_path, int width);

class FrameRecorder {
 public:
  // Throws std::runtime_error (with what to do) when no renderer is available (built without
  // render/, no OSMesa context) or the directory cannot be written.
  FrameRecorder(const Scene& scene, const FrameSettings& settings);
  ~FrameRecorder();
  // Renders the snapshot when a frame is due at its time.
  void on_sample(const Snapshot& snapshot);
  // Writes what is queued, closes the movie; rethrows a writer error.
  void finish();
  int frames() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The run observer of the frames: optional, so a renderer that is missing or a frame that
// cannot be written stops the frames (with a warning on stderr and frames_note in
// summary.json), never the run. Frames are not continued after a resume.
class FrameObserver : public RunObserver {
 public:
  FrameObserver(const Scene& scene, const FrameSettings& settings);
  ~FrameObserver() override;

  std::string name() const override { return "frames"; }
  void on_sample(const SampleView& sample) override;
  void on_end(nlohmann::json& summary) override;  // frames_written, frames_note
  void restore_state(const std::string& bytes) override;

 private:
  void stop(const std::string& note);
  std::unique_ptr<FrameRecorder> recorder_;  // null: stopped or never started
  std::string note_;                         // why frames stopped or never started
};

}  // namespace granbox
