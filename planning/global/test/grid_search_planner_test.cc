#include "planning/global/grid_search_planner.h"

#include <cmath>
#include <limits>
#include <random>

#include "gtest/gtest.h"
#include "planning/global/global_planner.h"
#include "planning/global/test/test_maps.h"

namespace aio {
namespace {

using testing_maps::Empty;
using testing_maps::FillBox;
using testing_maps::MakeCostmap;
using testing_maps::Ring;

constexpr double kInf = std::numeric_limits<double>::infinity();

std::unique_ptr<GlobalPlanner> Make(bool astar, double cost_weight,
                                    bool diagonal = true) {
  planning::GlobalPlannerConfig config;
  planning::GridSearchConfig* grid =
      astar ? config.mutable_astar() : config.mutable_dijkstra();
  grid->set_cost_weight(cost_weight);
  grid->set_allow_diagonal(diagonal);
  auto planner = GlobalPlanner::Create(config);
  EXPECT_TRUE(planner.ok()) << planner.status();
  return *std::move(planner);
}

// Optimal cost between two non-lethal cells by Bellman-Ford relaxation over
// the documented edge rule, written independently of the planner.
double BruteForceCost(const Costmap& map, int s, int t, double w,
                      bool diagonal) {
  const OccupancyGrid& g = map.grid();
  std::vector<double> d(g.width * g.height, kInf);
  d[s] = 0.0;
  for (bool changed = true; changed;) {
    changed = false;
    for (int y = 0; y < g.height; ++y) {
      for (int x = 0; x < g.width; ++x) {
        if (d[g.Index(x, y)] == kInf) continue;
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            if ((dx == 0 && dy == 0) || (!diagonal && dx != 0 && dy != 0)) {
              continue;
            }
            const int nx = x + dx, ny = y + dy;
            if (!g.InBounds(nx, ny) || map.LethalCell(nx, ny)) continue;
            if (dx != 0 && dy != 0 &&
                (map.LethalCell(nx, y) || map.LethalCell(x, ny))) {
              continue;
            }
            const double c =
                d[g.Index(x, y)] + std::hypot(dx, dy) * g.resolution_m *
                                       (1 + w * map.CellCost(nx, ny));
            if (c < d[g.Index(nx, ny)] - 1e-12) {
              d[g.Index(nx, ny)] = c;
              changed = true;
            }
          }
        }
      }
    }
  }
  return d[t];
}

void ExpectPathIsValid(const Costmap& map, const Path2& path) {
  ASSERT_GE(path.size(), 2u);
  for (size_t i = 1; i + 1 < path.size(); ++i) {
    EXPECT_FALSE(map.LethalAt(path[i].x, path[i].y)) << "pose " << i;
  }
  // Cell centres are neighbours; the exact start and goal lie within their
  // cells, up to half a diagonal further.
  for (size_t i = 1; i < path.size(); ++i) {
    const bool end = i == 1 || i + 1 == path.size();
    EXPECT_LE(Distance(path[i - 1], path[i]),
              map.resolution_m() * std::sqrt(2.0) * (end ? 1.5 : 1.0) + 1e-9);
  }
}

TEST(GridSearchPlannerTest, AStarAndDijkstraAreOptimalOnRandomGrids) {
  std::mt19937 rng(17);
  int compared = 0, unreachable = 0;
  for (int trial = 0; trial < 60; ++trial) {
    OccupancyGrid g = Empty(11, 9, 0.1);
    std::bernoulli_distribution occ(0.25);
    for (auto& c : g.occupied) c = occ(rng);
    const double w = trial % 3 == 0 ? 0.0 : 2.0;
    const bool diagonal = trial % 4 != 3;
    const Costmap map = MakeCostmap(g, 0.05, 0.25);
    std::uniform_int_distribution<int> ux(0, 10), uy(0, 8);
    int s, t;
    do s = g.Index(ux(rng), uy(rng));
    while (map.LethalCell(s % 11, s / 11));
    do t = g.Index(ux(rng), uy(rng));
    while (map.LethalCell(t % 11, t / 11));
    const Vec2 ps = g.CellCenter(s % 11, s / 11),
               pt = g.CellCenter(t % 11, t / 11);
    const double expected = BruteForceCost(map, s, t, w, diagonal);
    for (bool astar : {true, false}) {
      auto planner = Make(astar, w, diagonal);
      const GlobalPlanResult r = planner->Plan(map, Pose2{ps.x(), ps.y(), 0},
                                               Pose2{pt.x(), pt.y(), 0});
      if (expected == kInf) {
        EXPECT_EQ(r.status, GlobalPlanStatus::kNoPath) << "trial " << trial;
        EXPECT_TRUE(r.path.empty());
        ++unreachable;
        continue;
      }
      ASSERT_EQ(r.status, GlobalPlanStatus::kOk) << r.detail;
      EXPECT_NEAR(r.cost, expected, 1e-9)
          << "trial " << trial << " astar " << astar;
      if (s != t) ExpectPathIsValid(map, r.path);
      ++compared;
    }
  }
  // The random grids produce both reachable and unreachable pairs.
  EXPECT_GT(compared, 40);
  EXPECT_GT(unreachable, 0);
}

TEST(GridSearchPlannerTest, EmptyGridCostsAreOctileAndManhattan) {
  const Costmap map = MakeCostmap(Empty(20, 20, 0.5), 0.3, 0.2);
  const Pose2 s{0.25, 0.25, 0}, t{0.25 + 7 * 0.5, 0.25 + 3 * 0.5, 0};
  EXPECT_NEAR(Make(true, 1.0)->Plan(map, s, t).cost,
              (4 + 3 * std::sqrt(2.0)) * 0.5, 1e-9);
  EXPECT_NEAR(Make(true, 1.0, false)->Plan(map, s, t).cost, 10 * 0.5, 1e-9);
  const GlobalPlanResult r = Make(true, 1.0)->Plan(map, s, t);
  EXPECT_EQ(r.path.front().x, s.x);
  EXPECT_EQ(r.path.back().y, t.y);
  // Headings follow the path.
  EXPECT_NEAR(r.path[0].theta,
              std::atan2(r.path[1].y - r.path[0].y, r.path[1].x - r.path[0].x),
              1e-12);
}

TEST(GridSearchPlannerTest, PathGoesThroughTheDoorAndAvoidsLethalCells) {
  // A wall across the map at x = 5 m with a 1.2 m door near the top.
  OccupancyGrid g = Empty(100, 60, 0.1);
  FillBox(&g, 50, 0, 51, 44);
  FillBox(&g, 50, 57, 51, 59);
  const Costmap map = MakeCostmap(g, 0.3, 0.2);
  for (bool astar : {true, false}) {
    const GlobalPlanResult r =
        Make(astar, 1.0)->Plan(map, Pose2{2.0, 1.0, 0}, Pose2{8.0, 1.0, 0});
    ASSERT_TRUE(r.ok()) << r.detail;
    ExpectPathIsValid(map, r.path);
    double max_y = 0;
    for (const Pose2& p : r.path) max_y = std::max(max_y, p.y);
    EXPECT_GT(max_y, 4.5);  // it had to go up to the door
    EXPECT_GT(r.plan_ms, 0.0);
  }
}

TEST(GridSearchPlannerTest, CostWeightKeepsThePathAwayFromWalls) {
  // Two routes past a pillar: a tight 0.4 m gap along the bottom wall and a
  // wide one above. Length prefers the tight gap, inflation the wide one.
  OccupancyGrid g = Empty(60, 40, 0.1);
  FillBox(&g, 0, 0, 59, 0);    // bottom wall, y < 0.1
  FillBox(&g, 0, 39, 59, 39);  // top wall
  FillBox(&g, 28, 5, 31, 19);  // pillar, y in [0.5, 2.0)
  const Costmap map = MakeCostmap(g, 0.1, 1.0);
  const Pose2 s{1.05, 0.35, 0}, t{5.05, 0.35, 0};  // cell centres
  auto max_y = [](const Path2& path) {
    double m = -1;
    for (const Pose2& p : path) m = std::max(m, p.y);
    return m;
  };
  const GlobalPlanResult plain = Make(true, 0.0)->Plan(map, s, t);
  ASSERT_TRUE(plain.ok());
  EXPECT_LT(max_y(plain.path), 0.5);
  const GlobalPlanResult weighted = Make(true, 50.0)->Plan(map, s, t);
  ASSERT_TRUE(weighted.ok());
  EXPECT_GT(max_y(weighted.path), 2.0);
  EXPECT_NEAR(Make(false, 50.0)->Plan(map, s, t).cost, weighted.cost, 1e-9);
  EXPECT_NEAR(weighted.cost,
              BruteForceCost(map, g.Index(10, 3), g.Index(50, 3), 50.0, true),
              1e-9);
}

TEST(GridSearchPlannerTest, UnreachableGoalIsNoPath) {
  OccupancyGrid g = Empty(40, 40, 0.1);
  Ring(&g, 20, 20, 30, 30);
  const Costmap map = MakeCostmap(g, 0.1, 0.2);
  for (bool astar : {true, false}) {
    const GlobalPlanResult r =
        Make(astar, 1.0)->Plan(map, Pose2{0.5, 0.5, 0}, Pose2{2.55, 2.55, 0});
    EXPECT_EQ(r.status, GlobalPlanStatus::kNoPath);
    EXPECT_TRUE(r.path.empty());
    EXPECT_FALSE(r.detail.empty());
  }
}

TEST(GridSearchPlannerTest, InvalidEndpoints) {
  OccupancyGrid g = Empty(20, 20, 0.1);
  FillBox(&g, 5, 5, 6, 6);
  const Costmap map = MakeCostmap(g, 0.1, 0.2);
  auto p = Make(true, 1.0);
  EXPECT_EQ(p->Plan(map, Pose2{0.55, 0.55, 0}, Pose2{1.5, 1.5, 0}).status,
            GlobalPlanStatus::kInvalidStart);
  EXPECT_EQ(p->Plan(map, Pose2{-1, 0.5, 0}, Pose2{1.5, 1.5, 0}).status,
            GlobalPlanStatus::kInvalidStart);
  EXPECT_EQ(p->Plan(map, Pose2{NAN, 0.5, 0}, Pose2{1.5, 1.5, 0}).status,
            GlobalPlanStatus::kInvalidStart);
  EXPECT_EQ(p->Plan(map, Pose2{1.5, 1.5, 0}, Pose2{0.65, 0.65, 0}).status,
            GlobalPlanStatus::kInvalidGoal);
  EXPECT_EQ(p->Plan(map, Pose2{1.5, 1.5, 0}, Pose2{1.0, 2.5, 0}).status,
            GlobalPlanStatus::kInvalidGoal);
}

TEST(GridSearchPlannerTest, StartInTheLethalBandEscapesFirst) {
  // Robot pressed against a wall: start 0.15 m from it, lethal band 0.4 m.
  OccupancyGrid g = Empty(50, 50, 0.1);
  FillBox(&g, 0, 0, 49, 9);  // floor wall up to y = 1.0
  const Costmap map = MakeCostmap(g, 0.4, 0.2);
  const Pose2 start{2.05, 1.15, 0}, goal{2.05, 4.0, 0};
  ASSERT_TRUE(map.LethalAt(start.x, start.y));
  for (bool astar : {true, false}) {
    const GlobalPlanResult r = Make(astar, 1.0)->Plan(map, start, goal);
    ASSERT_TRUE(r.ok()) << r.detail;
    // Lethal poses only at the beginning, then never again.
    size_t i = 0;
    while (i < r.path.size() && map.LethalAt(r.path[i].x, r.path[i].y)) ++i;
    EXPECT_GT(i, 0u);
    for (; i < r.path.size(); ++i) {
      EXPECT_FALSE(map.LethalAt(r.path[i].x, r.path[i].y)) << i;
    }
    for (const Pose2& p : r.path) EXPECT_FALSE(g.OccupiedAt(p.x, p.y));
  }
  // Goal in the band: approached the same way, path ends at the goal.
  const GlobalPlanResult back = Make(true, 1.0)->Plan(map, goal, start);
  ASSERT_TRUE(back.ok()) << back.detail;
  EXPECT_EQ(back.path.back().x, start.x);
  EXPECT_EQ(back.path.back().y, start.y);
}

TEST(GridSearchPlannerTest, RejectsBadConfigs) {
  planning::GlobalPlannerConfig config;
  EXPECT_FALSE(GlobalPlanner::Create(config).ok());
  config.mutable_astar()->set_cost_weight(-1);
  auto bad = GlobalPlanner::Create(config);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("astar.cost_weight"),
            std::string::npos);
  config.mutable_dijkstra()->set_cost_weight(1);
  auto ok = GlobalPlanner::Create(config);
  ASSERT_TRUE(ok.ok());
  EXPECT_EQ((*ok)->name(), "dijkstra");
}

}  // namespace
}  // namespace aio
