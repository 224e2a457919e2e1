"""granbox_report.motion: how a group moves under thrust, against tracks whose answers are
known by hand (no runs needed)."""

import math
import unittest

from granbox_report.motion import motion


def track(times, xs, speeds=None, ids=1):
    """An intruders.csv Table of `ids` intruders side by side at the given x(t)."""
    from granbox_report.load import Table
    cols = {"t_s": [], "id": [], "x_m": [], "y_m": [], "vx_m_s": [], "vy_m_s": []}
    for k, (t, x) in enumerate(zip(times, xs)):
        v = speeds[k] if speeds else 0.0
        for i in range(ids):
            cols["t_s"].append(t)
            cols["id"].append(i)
            cols["x_m"].append(x)
            cols["y_m"].append(0.1 * i)
            cols["vx_m_s"].append(v)
            cols["vy_m_s"].append(0.0)
    return Table(cols)


class ThrustMotionTest(unittest.TestCase):
    """motion.py against tracks whose answers are known by hand."""

    def test_steady_motion_to_the_far_wall(self):
        times = [0.01 * k for k in range(101)]
        t = track(times, [0.1 + 0.2 * s for s in times], [0.2] * 101, ids=2)
        m = motion(t, "far_wall", 5e-4, 0.368)
        self.assertAlmostEqual(m["travel_m"], 0.2, places=12)
        self.assertAlmostEqual(m["mean_speed_m_s"], 0.2, places=12)
        self.assertAlmostEqual(m["median_speed_m_s"], 0.2, places=9)
        self.assertEqual(m["moving_share"], 1.0)
        self.assertAlmostEqual(m["creep_speed_m_s"], 0.2, places=9)
        self.assertAlmostEqual(m["creep_speed_stderr_m_s"], 0.0, places=9)
        self.assertEqual(m["crossing"], "reached")
        self.assertAlmostEqual(m["crossing_s"], 1.0, places=12)

    def test_stick_slip_capped_run_implies_a_crossing(self):
        # 1 mm slips every second (one sample in ten moves), 40 s, capped.
        times = [0.1 * k for k in range(401)]
        xs, vs = [], []
        x = 0.1
        for k in range(401):
            moving = k % 10 == 1
            x += 1e-3 if moving else 0.0
            xs.append(x)
            vs.append(1e-2 if moving else 0.0)
        m = motion(track(times, xs, vs), "duration", 5e-4, 0.368)
        self.assertAlmostEqual(m["travel_m"], 0.040, places=12)
        self.assertAlmostEqual(m["mean_speed_m_s"], 1e-3, places=12)
        self.assertEqual(m["median_speed_m_s"], 0.0)
        # An interval moves when a sample at either end moves: 2 in 10.
        self.assertAlmostEqual(m["moving_share"], 0.2, places=12)
        self.assertAlmostEqual(m["last_motion_s"], 39.2, places=9)
        self.assertAlmostEqual(m["creep_speed_m_s"], 1e-3, delta=1e-4)
        left = 0.368 - xs[-1]
        self.assertEqual(m["crossing"], "implied")
        self.assertAlmostEqual(m["crossing_s"], 40.0 + left / m["creep_speed_m_s"], places=9)
        self.assertGreater(m["crossing_stderr_s"], 0.0)

    def test_a_stalled_run_has_no_crossing(self):
        times = [0.1 * k for k in range(61)]
        xs = [0.1 + min(t, 1.0) * 0.02 for t in times]
        vs = [0.02 if t < 1.0 else 0.0 for t in times]
        m = motion(track(times, xs, vs), "stalled", 5e-4, 0.368)
        self.assertEqual(m["crossing"], "stalled")
        self.assertTrue(math.isnan(m["crossing_s"]))
        self.assertAlmostEqual(m["travel_m"], 0.02, places=12)
        self.assertAlmostEqual(m["last_motion_s"], 1.0, places=9)
        self.assertEqual(m["creep_speed_m_s"], 0.0)

    def test_a_table_without_the_columns_gives_no_values(self):
        from granbox_report.load import Table
        m = motion(Table({}), "far_wall", 5e-4, 0.368)
        self.assertTrue(math.isnan(m["travel_m"]))
        self.assertEqual(m["crossing"], "")


if __name__ == "__main__":
    unittest.main()
