"""tools/clean_success_bound.py: its search finds the straight way at the
robot's speed when nobody is about, none through a gap narrower than the
robot's collision range or a door someone stands in, and a later one behind
a person walking through the door."""

import json
import os
import sys
import tempfile
import unittest

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import clean_success_bound as bound  # noqa: E402

RES = 0.05


def rooms(door):
    """12 x 8 m walled round, a wall at x 5.9-6.1 with a door of `door`
    centred at y = 4 (occupied[y, x], y up)."""
    h, w = 160, 240
    ys = (np.arange(h) + 0.5) * RES
    xs = (np.arange(w) + 0.5) * RES
    gx, gy = np.meshgrid(xs, ys)
    border = (gx < 0.1) | (gx > 11.9) | (gy < 0.1) | (gy > 7.9)
    wall = (gx > 5.9) & (gx < 6.1) & (np.abs(gy - 4.0) > door / 2)
    return border | wall


def walk(start, velocity, seconds, radius=0.3):
    """A person's positions at every step of `seconds`, as the recordings'
    by-step dictionary."""
    steps = int(round(seconds / bound.STEP_S))
    return {k: [(start[0] + velocity[0] * k * bound.STEP_S,
                 start[1] + velocity[1] * k * bound.STEP_S, radius)]
            for k in range(steps + 1)}


def search(occupied, agents, start=(2.0, 4.0), goal=(10.0, 4.0), limit=120.0):
    return bound.search(occupied, RES, 0.0, 0.0, start, goal, agents, limit,
                        speed=0.3, clearance=0.355, goal_radius=0.5)


class SearchTest(unittest.TestCase):
    def test_alone_the_way_is_straight_and_at_speed(self):
        arrival = search(rooms(1.2), {})
        self.assertIsNotNone(arrival)
        self.assertAlmostEqual(arrival, (8.0 - 0.5) / 0.3, delta=1.0)

    def test_no_way_through_a_gap_narrower_than_the_collision_range(self):
        self.assertIsNone(search(rooms(0.6), {}))  # 0.6 < 2 x 0.355

    def test_no_way_past_someone_standing_in_the_door(self):
        self.assertIsNone(search(rooms(1.2), walk((6.0, 4.0), (0.0, 0.0), 120.0)))

    def test_a_later_way_behind_someone_walking_through(self):
        alone = search(rooms(1.2), {})
        # Coming through the door towards the robot (in it from 10 s to 14
        # s, when the robot would get there), then on past it.
        agents = walk((9.6, 4.0), (-0.3, 0.0), 120.0)
        arrival = search(rooms(1.2), agents)
        self.assertIsNotNone(arrival)
        self.assertGreater(arrival, alone)

    def test_worlds_of_one_name_are_kept_apart_in_spec_order(self):
        spec = """
        worlds { name: "eval_indoor" arena_scenario { json_path: "a/eval_indoor_obs05.json" } }
        worlds { name: "eval_indoor" arena_scenario { json_path: "a/eval_indoor_obs20.json" } }
        worlds {
          name: "generated"
          generated { size_m: 16 }
        }
        worlds { name: "door" arena_scenario { json_path: "d.json" force_factor_robot: 2 } }
        """
        self.assertEqual(bound.parse_spec_worlds(spec),
                         [("eval_indoor", "a/eval_indoor_obs05.json", 0.0),
                          ("eval_indoor", "a/eval_indoor_obs20.json", 0.0),
                          ("generated", None, 0.0),
                          ("door", "d.json", 2.0)])

    def test_a_map_named_on_another_machine_is_found_by_the_file_name(self):
        with tempfile.TemporaryDirectory() as root:
            os.makedirs(os.path.join(root, "maps", "hall"))
            os.makedirs(os.path.join(root, "scenarios"))
            with open(os.path.join(root, "scenarios", "hall_obs10.json"), "w") as f:
                json.dump({"map_path": "/home/someone/maps/hall/map.yaml"}, f)
            with open(os.path.join(root, "maps", "hall", "map.yaml"), "w") as f:
                f.write("image: map.pgm\nresolution: 0.05\norigin: [1.0, 2.0, 0.0]\n")
            with open(os.path.join(root, "maps", "hall", "map.pgm"), "wb") as f:
                f.write(b"P5\n2 1\n255\n" + bytes([0, 255]))  # black (a wall), white
            occupied, res, ox, oy = bound.load_map(root, "scenarios/hall_obs10.json")
        self.assertEqual((res, ox, oy), (0.05, 1.0, 2.0))
        self.assertEqual(occupied.tolist(), [[True, False]])

    def test_a_coarse_map_is_split_into_search_cells(self):
        with tempfile.TemporaryDirectory() as root:
            with open(os.path.join(root, "s.json"), "w") as f:
                json.dump({"map_path": "m.yaml"}, f)
            with open(os.path.join(root, "m.yaml"), "w") as f:
                f.write("image: m.pgm\nresolution: 0.15\norigin: [0.0, 0.0, 0.0]\n")
            with open(os.path.join(root, "m.pgm"), "wb") as f:
                f.write(b"P5\n2 1\n255\n" + bytes([255, 0]))  # free, a wall
            occupied, res, _, _ = bound.load_map(root, "s.json")
        self.assertAlmostEqual(res, 0.05)
        self.assertEqual(occupied.tolist(), [[False] * 3 + [True] * 3] * 3)

    def test_wilson_interval(self):
        lo, hi = bound.wilson(20, 20)
        self.assertAlmostEqual(lo, 0.839, places=3)
        self.assertEqual(hi, 1.0)


if __name__ == "__main__":
    unittest.main()
