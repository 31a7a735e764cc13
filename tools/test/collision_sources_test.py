"""tools/collision_sources.py: a person who walks straight into the robot
from behind is counted as a person, seen coming from behind, and predicted
by constant velocity to within centimetres; one who turned towards it is
far from that prediction; a wall is no person."""

import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import collision_sources as sources  # noqa: E402

STEP = "time_s,x_m,y_m,yaw_rad,v_mps,collisions,min_range_m\n"
AGENT = "time_s,agent,x_m,y_m,vx_mps,vy_mps,radius_m\n"


def episode(folder, robot, person, hit_at):
    """Writes a trajectory: the robot at robot(t) heading +x at 0.3 m/s, one
    person at person(t) -> (x, y, vx, vy); a collision from step hit_at."""
    path = os.path.join(folder, "p_w0_w_1_e000.csv")
    with open(path, "w") as f, open(path[:-4] + "_agents.csv", "w") as g:
        f.write(STEP)
        g.write(AGENT)
        for k in range(1, 60):
            t = k * 0.1
            rx, ry = robot(t)
            px, py, vx, vy = person(t)
            gap = ((px - rx) ** 2 + (py - ry) ** 2) ** 0.5 - 0.3
            f.write(f"{t:.2f},{rx},{ry},0.0,0.3,{1 if k >= hit_at else 0},{gap:.3f}\n")
            g.write(f"{t:.2f},0,{px},{py},{vx},{vy},0.3\n")
    return path


class PersonOnsetsTest(unittest.TestCase):
    def test_someone_walking_straight_in_from_behind(self):
        with tempfile.TemporaryDirectory() as d:
            # The robot at 0.3 m/s, a person 4 m behind it at 1 m/s: they
            # meet (0.6 m apart) at t = 4.86 s.
            path = episode(d, lambda t: (4.0 + 0.3 * t, 0.0),
                           lambda t: (t, 0.0, 1.0, 0.0), hit_at=49)
            onsets = sources.person_onsets(path)
            self.assertEqual(sources.onsets(path), (0, 1))
        self.assertEqual(len(onsets), 1)
        o = onsets[0]
        self.assertAlmostEqual(o["time_s"], 4.9)
        self.assertAlmostEqual(abs(o["bearing_deg"]), 180.0, delta=1.0)
        self.assertAlmostEqual(o["speed_mps"], 1.0)
        for e in o["cv_error_m"]:
            self.assertLess(e, 1e-6)

    def test_someone_who_turned_is_far_from_the_prediction(self):
        def person(t):  # walks +y until 3 s, then straight at the robot (-x)
            if t < 3.0:
                return (6.0, -3.0 + t, 0.0, 1.0)
            return (6.0 - (t - 3.0), 0.0, -1.0, 0.0)
        with tempfile.TemporaryDirectory() as d:
            path = episode(d, lambda t: (4.0, 0.0), person, hit_at=44)
            onsets = sources.person_onsets(path)
        self.assertEqual(len(onsets), 1)
        self.assertAlmostEqual(onsets[0]["bearing_deg"], 0.0, delta=1.0)
        self.assertGreater(onsets[0]["cv_error_m"][1], 1.0)  # from 2 s before

    def test_anatomy_counts_behind_driving_and_turned(self):
        rows = [
            {"bearing_deg": 170.0, "robot_v_mps": 0.3, "cv_error_m": [0.0, 0.1, 0.2]},
            {"bearing_deg": -150.0, "robot_v_mps": 0.3, "cv_error_m": [0.2, 1.4, 2.0]},
            {"bearing_deg": 10.0, "robot_v_mps": -0.15, "cv_error_m": [0.1, float("nan"), float("nan")]},
            {"bearing_deg": 90.0, "robot_v_mps": 0.0, "cv_error_m": [0.0, 0.5, 0.9]},
        ]
        self.assertEqual(sources.anatomy(rows), (4, 0.5, 0.5, 0.5))
        self.assertEqual(sources.anatomy([])[0], 0)

    def test_a_wall_is_no_person(self):
        with tempfile.TemporaryDirectory() as d:
            path = episode(d, lambda t: (4.0, 0.0), lambda t: (9.0, 0.0, 0.0, 0.0), hit_at=30)
            with open(path) as f:
                rows = f.read().replace(",4.700\n", ",0.300\n")  # a wall 0.3 m off
            with open(path, "w") as f:
                f.write(rows)
            self.assertEqual(sources.person_onsets(path), [])
            self.assertEqual(sources.onsets(path), (1, 0))


if __name__ == "__main__":
    unittest.main()
