#include "sim/map_generator.h"

#include <gtest/gtest.h>

#include "sim/start_goal_sampler.h"
#include "sim/wall_boxes.h"

namespace aio {
namespace {

int CountOccupied(const OccupancyGrid& g) {
  int n = 0;
  for (uint8_t c : g.occupied) n += c;
  return n;
}

TEST(MapGeneratorTest, IndoorIsDeterministicPerSeed) {
  proto::IndoorMapSpec spec;
  auto a = GenerateIndoorMap(spec, 0.5, 7);
  auto b = GenerateIndoorMap(spec, 0.5, 7);
  auto c = GenerateIndoorMap(spec, 0.5, 8);
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  EXPECT_EQ(a->occupied, b->occupied);
  EXPECT_NE(a->occupied, c->occupied);
  EXPECT_EQ(a->width, 200);
  EXPECT_EQ(a->height, 200);
}

TEST(MapGeneratorTest, IndoorCorridorsNarrowWithDifficulty) {
  proto::IndoorMapSpec spec;
  // Largest clearance anywhere: half the corridor width in straight
  // corridors, up to cw / sqrt(2) + half a cell at corners and junctions.
  auto max_clearance = [&](double difficulty) {
    auto g = GenerateIndoorMap(spec, difficulty, 3);
    EXPECT_TRUE(g.ok());
    const DistanceField f(*g);
    double best = 0.0;
    for (int y = 0; y < g->height; ++y) {
      for (int x = 0; x < g->width; ++x)
        best = std::max(best, f.CellClearance(x, y));
    }
    return best;
  };
  const double easy = max_clearance(0.0), hard = max_clearance(1.0);
  const double cw_easy = spec.corridor_width_easy_m();
  const double cw_hard = spec.corridor_width_hard_m();
  EXPECT_GE(easy, 0.5 * cw_easy - 0.05);
  EXPECT_LE(easy, cw_easy / std::sqrt(2.0) + 0.05);
  EXPECT_GE(hard, 0.5 * cw_hard - 0.05);
  EXPECT_LE(hard, cw_hard / std::sqrt(2.0) + 0.05);
  EXPECT_LT(hard, 0.5 * cw_easy);
}

TEST(MapGeneratorTest, OutdoorIsDeterministicAndGrowsWithDifficulty) {
  proto::OutdoorMapSpec spec;
  auto a = GenerateOutdoorMap(spec, 0.3, 11);
  auto b = GenerateOutdoorMap(spec, 0.3, 11);
  auto c = GenerateOutdoorMap(spec, 0.3, 12);
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  EXPECT_EQ(a->occupied, b->occupied);
  EXPECT_NE(a->occupied, c->occupied);
  // Border walls close the field.
  EXPECT_TRUE(a->Occupied(0, 50));
  EXPECT_TRUE(a->Occupied(a->width - 1, 50));
  EXPECT_TRUE(a->Occupied(50, 0));
  int easy = 0, hard = 0;
  spec.set_border_walls(false);  // count the obstacles only
  for (uint64_t seed = 0; seed < 10; ++seed) {
    easy += CountOccupied(*GenerateOutdoorMap(spec, 0.0, seed));
    hard += CountOccupied(*GenerateOutdoorMap(spec, 1.0, seed));
  }
  EXPECT_GT(easy, 0);
  EXPECT_GT(hard, 5 * easy);
}

TEST(MapGeneratorTest, ImpossibleSizesAreErrors) {
  proto::IndoorMapSpec indoor;
  indoor.set_width_m(2.0);
  indoor.set_height_m(2.0);
  EXPECT_EQ(GenerateIndoorMap(indoor, 0.0, 1).status().code(),
            absl::StatusCode::kInvalidArgument);
  proto::OutdoorMapSpec outdoor;
  outdoor.set_width_m(1.0);
  EXPECT_EQ(GenerateOutdoorMap(outdoor, 0.0, 1).status().code(),
            absl::StatusCode::kInvalidArgument);
}

void ExpectConnectedStartGoals(const OccupancyGrid& g, uint64_t seed) {
  proto::EpisodeSpec episode;
  const FreeSpace space(g, 0.3);
  std::mt19937_64 rng(seed);
  auto sg = SampleStartGoal(space, episode, 0.3, &rng);
  ASSERT_TRUE(sg.ok()) << sg.status();
  EXPECT_GE((sg->start.position() - sg->goal).norm(),
            episode.min_start_goal_distance_m());
  EXPECT_GE(space.field().Clearance(sg->start.position()),
            episode.start_clearance_m() - 1e-9);
  EXPECT_GE(space.field().Clearance(sg->goal),
            episode.start_clearance_m() - 1e-9);
  // Independent check: BFS over robot-free cells from start reaches goal.
  int sx, sy, gx, gy;
  g.WorldToCell(sg->start.x, sg->start.y, &sx, &sy);
  g.WorldToCell(sg->goal.x(), sg->goal.y(), &gx, &gy);
  std::vector<bool> seen(g.occupied.size(), false);
  std::vector<int> stack = {g.Index(sx, sy)};
  seen[stack[0]] = true;
  bool reached = false;
  while (!stack.empty() && !reached) {
    const int c = stack.back();
    stack.pop_back();
    reached = c == g.Index(gx, gy);
    const int cx = c % g.width, cy = c / g.width;
    for (auto [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
      const int nx = cx + dx, ny = cy + dy;
      if (!g.InBounds(nx, ny) || seen[g.Index(nx, ny)]) continue;
      if (space.field().CellClearance(nx, ny) < 0.3) continue;
      seen[g.Index(nx, ny)] = true;
      stack.push_back(g.Index(nx, ny));
    }
  }
  EXPECT_TRUE(reached) << "seed " << seed;
}

TEST(MapGeneratorTest, StartAndGoalAlwaysConnectedIndoor) {
  proto::IndoorMapSpec spec;
  for (uint64_t seed = 0; seed < 40; ++seed) {
    auto g = GenerateIndoorMap(spec, (seed % 5) / 4.0, seed);
    ASSERT_TRUE(g.ok());
    ExpectConnectedStartGoals(*g, seed);
  }
}

TEST(MapGeneratorTest, StartAndGoalAlwaysConnectedOutdoor) {
  proto::OutdoorMapSpec spec;
  for (uint64_t seed = 0; seed < 40; ++seed) {
    auto g = GenerateOutdoorMap(spec, (seed % 5) / 4.0, seed);
    ASSERT_TRUE(g.ok());
    ExpectConnectedStartGoals(*g, seed);
  }
}

TEST(StartGoalSamplerTest, DisconnectedMapGivesError) {
  // Two rooms separated by a wall: no start/goal pair 8 m apart connects.
  OccupancyGrid g;
  g.width = 100;
  g.height = 20;
  g.resolution_m = 0.1;
  g.occupied.assign(g.width * g.height, 0);
  for (int y = 0; y < g.height; ++y) g.occupied[g.Index(50, y)] = 1;
  proto::EpisodeSpec episode;
  episode.set_min_start_goal_distance_m(6.0);
  episode.set_max_sampling_attempts(200);
  const FreeSpace space(g, 0.3);
  std::mt19937_64 rng(1);
  auto sg = SampleStartGoal(space, episode, 0.3, &rng);
  ASSERT_EQ(sg.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_NE(sg.status().message().find("max_sampling_attempts = 200"),
            std::string::npos)
      << sg.status();
}

TEST(WallBoxesTest, BoxesCoverExactlyTheOccupiedCells) {
  proto::IndoorMapSpec spec;
  auto g = GenerateIndoorMap(spec, 0.7, 5);
  ASSERT_TRUE(g.ok());
  const std::vector<WallBox> boxes = MergeOccupiedCells(*g);
  std::vector<int> cover(g->occupied.size(), 0);
  for (const WallBox& b : boxes) {
    int x0, y0, x1, y1;
    g->WorldToCell(b.center_x_m - b.half_x_m + 1e-6,
                   b.center_y_m - b.half_y_m + 1e-6, &x0, &y0);
    g->WorldToCell(b.center_x_m + b.half_x_m - 1e-6,
                   b.center_y_m + b.half_y_m - 1e-6, &x1, &y1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) ++cover[g->Index(x, y)];
  }
  for (size_t i = 0; i < cover.size(); ++i)
    ASSERT_EQ(cover[i], g->occupied[i]) << i;
  EXPECT_LT(boxes.size(), static_cast<size_t>(CountOccupied(*g) / 10));
}

}  // namespace
}  // namespace aio
