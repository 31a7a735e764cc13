#!/usr/bin/env python3
"""Writes the stress suite: ROS map_server maps (YAML + PGM) and arena-tools
scenario JSONs for the hard indoor scenes of data/stress/README.md.

    /usr/bin/python3 data/stress/make_scenes.py          # rewrites data/stress/{maps,scenarios}
    /usr/bin/python3 data/stress/make_scenes.py --plot   # and data/stress/scenes.png

Every scene is drawn from rectangles of wall on a 0.05 m grid; the people
are pedsim agents (position, vmax, waypoints, waypoint_mode, force factors),
ignoring the robot (force_factor_robot 0, as the arena files); the
experiment spec can make them avoid it (arena_scenario.force_factor_robot).
Deterministic (the halls draw their people from a fixed seed); the
episodes' variation comes from the experiment spec's seed.
"""

import json
import os
import random
import sys

RES = 0.05  # m per cell
HERE = os.path.dirname(os.path.abspath(__file__))


class Scene:
    def __init__(self, name, width_m, height_m, doc):
        self.name = name
        self.doc = doc
        self.w = int(round(width_m / RES))
        self.h = int(round(height_m / RES))
        self.occ = [[False] * self.w for _ in range(self.h)]  # [row from bottom][col]
        self.agents = []
        self.start = None
        self.goal = None
        self.wall(0, 0, width_m, RES * 2)  # border, 0.1 m thick
        self.wall(0, height_m - RES * 2, width_m, height_m)
        self.wall(0, 0, RES * 2, height_m)
        self.wall(width_m - RES * 2, 0, width_m, height_m)

    def wall(self, x0, y0, x1, y1):
        """Occupies every cell whose centre lies in [x0, x1] x [y0, y1]."""
        for r in range(self.h):
            y = (r + 0.5) * RES
            if y < y0 or y > y1:
                continue
            row = self.occ[r]
            for c in range(self.w):
                x = (c + 0.5) * RES
                if x0 <= x <= x1:
                    row[c] = True

    def clear(self, x0, y0, x1, y1):
        for r in range(self.h):
            y = (r + 0.5) * RES
            if y < y0 or y > y1:
                continue
            for c in range(self.w):
                x = (c + 0.5) * RES
                if x0 <= x <= x1:
                    self.occ[r][c] = False

    def person(self, pos, waypoints, vmax=0.8, mode=0):
        self.agents.append({
            "name": str(len(self.agents) + 1),
            "id": len(self.agents),
            "pos": [round(pos[0], 3), round(pos[1], 3)],
            "type": "adult",
            "number_of_peds": 1,
            "vmax": vmax,
            "waypoint_mode": mode,
            "force_factor_desired": 1.0,
            "force_factor_obstacle": 1.0,
            "force_factor_social": 5.0,
            "force_factor_robot": 0.0,
            "waypoints": [[round(x, 3), round(y, 3)] for x, y in waypoints],
        })

    def write(self):
        mdir = os.path.join(HERE, "maps", self.name)
        sdir = os.path.join(HERE, "scenarios")
        os.makedirs(mdir, exist_ok=True)
        os.makedirs(sdir, exist_ok=True)
        pgm = os.path.join(mdir, self.name + ".pgm")
        with open(pgm, "wb") as f:
            f.write(b"P5\n# %s\n%d %d\n255\n" % (self.name.encode(), self.w, self.h))
            # Top image row = largest y.
            for r in range(self.h - 1, -1, -1):
                f.write(bytes(0 if o else 254 for o in self.occ[r]))
        with open(os.path.join(mdir, "map.yaml"), "w") as f:
            f.write("# %s\n# Written by data/stress/make_scenes.py.\n" % self.doc)
            f.write("image: %s.pgm\nresolution: %.2f\norigin: [0.0, 0.0, 0.0]\n"
                    "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n" % (self.name, RES))
        scenario = {
            "description": self.doc,
            "map_path": "data/stress/maps/%s/map.yaml" % self.name,
            "robot_position": [round(self.start[0], 3), round(self.start[1], 3)],
            "robot_goal": [round(self.goal[0], 3), round(self.goal[1], 3)],
            "pedsim_agents": self.agents,
            "static_obstacles": [],
        }
        with open(os.path.join(sdir, self.name + ".json"), "w") as f:
            json.dump(scenario, f, indent=2)
            f.write("\n")


def doors(width):
    """Two 6 x 8 m rooms joined by one door of `width` in a 0.2 m wall."""
    s = Scene("door_%03d" % round(width * 100), 12.0, 8.0,
              "Two rooms joined by a %.1f m door; one person walks through it, "
              "one walks each room." % width)
    s.wall(5.9, 0, 6.1, 8.0)
    s.clear(5.8, 4.0 - width / 2, 6.2, 4.0 + width / 2)
    s.start, s.goal = (2.0, 2.0), (10.0, 6.0)
    s.person((9.0, 4.0), [(9.0, 4.0), (3.0, 4.0)], vmax=0.7)  # through the door
    s.person((3.0, 6.5), [(3.0, 6.5), (3.0, 1.5)], vmax=0.6)
    s.person((9.5, 1.5), [(9.5, 1.5), (9.5, 6.5)], vmax=0.6)
    return s


def corridor(width):
    """A 16 m corridor of `width` with a 1.2 x 1.0 m niche half way; two
    people walk it head-on towards the robot and back."""
    h = width + 2.4  # room for the niche above the corridor, walls below
    y0 = 1.0
    y1 = y0 + width
    s = Scene("corridor_%03d" % round(width * 100), 17.0, h,
              "A %.1f m corridor, 16 m long, with a 1.2 m wide, 1.0 m deep niche "
              "at its middle; two people walk it head-on." % width)
    s.wall(0, 0, 17.0, y0)
    s.wall(0, y1, 17.0, h)
    s.clear(7.9, y1 - 0.05, 9.1, y1 + 1.0)  # the niche
    mid = (y0 + y1) / 2
    s.start, s.goal = (1.0, mid), (16.0, mid)
    s.person((14.0, mid), [(1.0, mid), (16.0, mid)], vmax=0.6)
    s.person((15.5, mid), [(1.0, mid), (16.0, mid)], vmax=0.5)
    return s


def niche():
    """A 1.6 m corridor off a lobby with a 1.2 x 1.0 m niche 2.4 m ahead of
    the robot; two people come down it head-on and go on into the lobby
    behind the robot (they do not come back): the robot has to wait in the
    niche for them to pass."""
    s = Scene("niche_160", 19.0, 4.4,
              "A 1.6 m corridor with a 1.2 m wide, 1.0 m deep niche 2.4 m ahead of "
              "the robot; two people come down it head-on, into the lobby behind.")
    y0, y1 = 1.0, 2.6
    mid = (y0 + y1) / 2
    s.wall(4.0, 0, 19.0, y0)     # the corridor, x 4-19, off a lobby at x < 4
    s.wall(4.0, y1, 19.0, 4.4)
    s.clear(7.4, y1 - 0.05, 8.6, y1 + 1.0)  # the niche
    s.start, s.goal = (5.6, mid), (18.0, mid)
    lobby = [(2.0, mid), (1.0, 3.6), (1.0, 0.8)]
    s.person((15.0, mid), lobby, vmax=0.5)
    s.person((17.0, mid), lobby, vmax=0.5)
    return s


def dead_end():
    """The short way to the goal is a 1.6 m corridor where a person stands
    talking; the long way round is open."""
    s = Scene("dead_end", 14.0, 10.0,
              "The short way is a 1.6 m corridor a person stands in; the long "
              "way round is free.")
    # A block between start and goal leaves a 1.6 m corridor at y 4.2-5.8
    # through it and an open passage above (y > 8.0).
    s.wall(4.0, 0.0, 10.0, 4.2)
    s.wall(4.0, 5.8, 10.0, 8.0)
    s.start, s.goal = (1.5, 5.0), (12.5, 5.0)
    # Standing (a few centimetres back and forth) in the corridor's middle.
    s.person((7.0, 5.0), [(6.9, 5.0), (7.1, 5.0)], vmax=0.05)
    return s


def u_trap():
    """A U of wall open towards the robot straight between start and goal."""
    s = Scene("u_trap", 14.0, 10.0,
              "A U-shaped wall, open towards the robot, on the straight line "
              "from start to goal; two people cross behind it.")
    s.wall(7.0, 3.0, 7.2, 7.0)   # the U's bottom
    s.wall(4.5, 2.8, 7.2, 3.0)   # its arms, open towards x < 4.5
    s.wall(4.5, 7.0, 7.2, 7.2)
    s.start, s.goal = (2.0, 5.0), (12.0, 5.0)
    s.person((10.0, 1.5), [(10.0, 1.5), (10.0, 8.5)], vmax=0.7)
    s.person((11.0, 8.5), [(11.0, 8.5), (11.0, 1.5)], vmax=0.7)
    return s


def hall(people):
    """A 20 x 14 m hall the robot crosses while `people` cross it on
    random lines between its walls."""
    s = Scene("hall_%02d" % people, 20.0, 14.0,
              "An open 20 x 14 m hall; %d people walk between random points "
              "by its walls." % people)
    s.start, s.goal = (2.0, 7.0), (18.0, 7.0)
    rng = random.Random(people)  # fixed: the same hall every time

    def by_a_wall():
        side = rng.randrange(4)
        t = rng.uniform(0.1, 0.9)
        return [(1.0 + 18.0 * t, 1.0), (1.0 + 18.0 * t, 13.0),
                (1.0, 1.0 + 12.0 * t), (19.0, 1.0 + 12.0 * t)][side]

    for _ in range(people):
        while True:  # not within 2 m of the robot's start or goal
            pos = (rng.uniform(1.5, 18.5), rng.uniform(1.5, 12.5))
            if min(abs(pos[0] - 2.0), abs(pos[0] - 18.0)) > 2.0 or abs(pos[1] - 7.0) > 2.0:
                break
        s.person(pos, [by_a_wall() for _ in range(4)], vmax=round(rng.uniform(0.5, 1.0), 2),
                 mode=1)
    return s


def office():
    """Rooms off a 2.4 m hallway, 1.2 m doors; people walk the hallway."""
    s = Scene("office", 24.0, 11.0,
              "Rooms off a 2.4 m hallway through 1.2 m doors; three people "
              "walk the hallway, one goes in and out of a room.")
    hy0, hy1 = 4.3, 6.7  # the hallway
    s.wall(0, hy0 - 0.1, 24.0, hy0)
    s.wall(0, hy1, 24.0, hy1 + 0.1)
    for x in (6.0, 12.0, 18.0):  # room partitions, 6 m rooms
        s.wall(x - 0.1, 0, x + 0.1, hy0)
        s.wall(x - 0.1, hy1, x + 0.1, 11.0)
    for cx in (3.0, 9.0, 15.0, 21.0):  # one door per room, each side
        s.clear(cx - 0.6, hy0 - 0.15, cx + 0.6, hy0 + 0.05)
        s.clear(cx - 0.6, hy1 - 0.05, cx + 0.6, hy1 + 0.15)
    s.start, s.goal = (2.0, 2.0), (21.5, 9.0)
    mid = (hy0 + hy1) / 2
    s.person((8.0, mid), [(1.0, mid), (23.0, mid)], vmax=0.8)
    s.person((20.0, mid - 0.5), [(23.0, mid - 0.5), (1.0, mid - 0.5)], vmax=0.7)
    s.person((14.0, mid + 0.5), [(1.0, mid + 0.5), (23.0, mid + 0.5)], vmax=0.6)
    s.person((9.0, 2.0), [(9.0, 2.0), (9.0, mid), (9.0, 8.5), (9.0, mid)], vmax=0.6)
    return s


def plot(scenes, path):
    """One panel per scene: walls, start (green), goal (red), each person's
    start and waypoints."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    cols = 5
    rows = (len(scenes) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(4 * cols, 3.4 * rows))
    for ax, s in zip(axes.flat, scenes):
        img = [[0.15 if o else 1.0 for o in row] for row in s.occ]
        ax.imshow(img, origin="lower", cmap="gray", vmin=0, vmax=1,
                  extent=(0, s.w * RES, 0, s.h * RES))
        for a in s.agents:
            xs = [a["pos"][0]] + [w[0] for w in a["waypoints"]]
            ys = [a["pos"][1]] + [w[1] for w in a["waypoints"]]
            ax.plot(xs[1:], ys[1:], ":", color="tab:orange", lw=0.8)
            ax.add_patch(plt.Circle(a["pos"], 0.3, color="tab:orange"))
        ax.add_patch(plt.Circle(s.start, 0.3, color="tab:green"))
        ax.plot(*s.goal, "x", color="tab:red", ms=10, mew=2)
        ax.set_title("%s (%d people)" % (s.name, len(s.agents)), fontsize=10)
        ax.set_aspect("equal")
        ax.tick_params(labelsize=7)
    for ax in list(axes.flat)[len(scenes):]:
        ax.axis("off")
    fig.tight_layout()
    fig.savefig(path, dpi=90)


def main():
    scenes = [doors(0.9), doors(1.0), doors(1.2), corridor(1.6), corridor(2.0), niche(),
              dead_end(), u_trap(), hall(15), hall(30), office()]
    for s in scenes:
        s.write()
        print("%-14s %5.1f x %4.1f m  %2d people  %s" %
              (s.name, s.w * RES, s.h * RES, len(s.agents), s.doc))
    if "--plot" in sys.argv:
        plot(scenes, os.path.join(HERE, "scenes.png"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
