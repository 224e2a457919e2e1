// DragMeasure, the one drag figure of a run: per-step sums, interval means, the drag_skip
// window, the summary entries and the checkpoint state.
#include "measure/drag_measure.h"

#include <gtest/gtest.h>

namespace granbox {
namespace {

// One intruder at constant velocity whose medium force is -f along x: drag f.
std::vector<BodyState> intruder_with_drag(double f) {
  BodyState b;
  b.id = 0;
  b.kind = BodyKind::intruder;
  b.contact_force = Vec2(-f, 0.0);
  return {b};
}

struct Feeder {
  DragMeasure& drag;
  std::int64_t step = 0;
  double dt = 0.1;
  void step_with(double f) {
    const auto bodies = intruder_with_drag(f);
    ++step;
    StepView v;
    v.step = step;
    v.time = dt * static_cast<double>(step);
    v.dt = dt;
    v.intruders = &bodies;
    drag.on_step(v);
  }
  void sample_with(double f) {
    const auto bodies = intruder_with_drag(f);
    Snapshot s;
    SampleView v;
    v.step = step;
    v.time = dt * static_cast<double>(step);
    v.dt = dt;
    v.snapshot = &s;
    v.intruders = &bodies;
    drag.on_sample(v);
  }
};

DrivingSpec velocity_driving() {
  DrivingSpec d;
  d.mode = DrivingMode::velocity;
  return d;
}

TEST(DragMeasure, IntervalMeansOverTheStepsEnterTheWindowAfterDragSkip) {
  DragMeasure drag(velocity_driving(), 1, 0.2);
  Feeder feed{drag};
  feed.sample_with(5.0);  // t = 0: no step yet, the mean is the instantaneous drag
  EXPECT_DOUBLE_EQ(drag.interval_means()[0], 5.0);
  feed.step_with(1.0);
  feed.step_with(3.0);
  feed.sample_with(3.0);  // interval [0, 0.2): before the window
  EXPECT_DOUBLE_EQ(drag.drags()[0], 3.0);
  EXPECT_DOUBLE_EQ(drag.interval_means()[0], 2.0);
  feed.step_with(4.0);
  feed.step_with(6.0);
  feed.sample_with(6.0);  // interval [0.2, 0.4): in the window
  EXPECT_DOUBLE_EQ(drag.interval_means()[0], 5.0);
  feed.step_with(7.0);
  feed.step_with(7.0);
  feed.sample_with(7.0);
  EXPECT_EQ(drag.group_series(), (std::vector<double>{5.0, 7.0}));

  nlohmann::json summary;
  drag.on_end(summary);
  EXPECT_DOUBLE_EQ(summary["intruder"][0]["drag_mean_N"].get<double>(), 6.0);
  EXPECT_EQ(summary["intruder"][0]["samples"].get<int>(), 2);
  EXPECT_DOUBLE_EQ(summary["drag_mean_over_intruders_N"].get<double>(), 6.0);
  EXPECT_DOUBLE_EQ(summary["drag_window_start_s"].get<double>(), 0.2);
  EXPECT_NE(drag.end_text().find("6 +- "), std::string::npos) << drag.end_text();
}

TEST(DragMeasure, ARestoredStateContinuesAsTheOriginal) {
  DragMeasure a(velocity_driving(), 1, 0.0);
  Feeder fa{a};
  fa.step_with(1.0);
  fa.sample_with(1.0);
  fa.step_with(2.0);  // a partial interval at the checkpoint
  DragMeasure b(velocity_driving(), 1, 0.0);
  b.restore_state(a.save_state());
  Feeder fb{b, fa.step};
  for (Feeder* f : {&fa, &fb}) {
    f->step_with(4.0);
    f->sample_with(4.0);
  }
  EXPECT_EQ(a.group_series(), b.group_series());
  EXPECT_EQ(b.group_series(), (std::vector<double>{1.0, 3.0}));
  DragMeasure two(velocity_driving(), 2, 0.0);
  EXPECT_THROW(two.restore_state(a.save_state()), std::runtime_error);
}

}  // namespace
}  // namespace granbox
