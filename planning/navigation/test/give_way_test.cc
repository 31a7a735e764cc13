// GiveWay (global_planner.give_way): a person coming head-on down a
// corridor too narrow to pass them in sends the robot into the niche, and
// lets it go again once they are by; nobody, a person walking away, a
// person standing, a corridor wide enough and a door leave the path alone.

#include "planning/navigation/give_way.h"

#include <optional>
#include <vector>

#include "gtest/gtest.h"

namespace aio {
namespace {

// A corridor of `width` (y from 1.0), x 0-16, with a 1.2 m wide, 1.0 m deep
// niche above it at x 7.4-8.6 (0.05 m cells).
OccupancyGrid Corridor(double width) {
  OccupancyGrid g;
  g.resolution_m = 0.05;
  g.width = 320;
  g.height = 120;
  g.occupied.assign(g.width * g.height, 0);
  const double y0 = 1.0, y1 = 1.0 + width;
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      const double cx = (x + 0.5) * g.resolution_m, cy = (y + 0.5) * g.resolution_m;
      const bool niche = cx >= 7.4 && cx <= 8.6 && cy <= y1 + 1.0;
      g.occupied[g.Index(x, y)] = cy < y0 || (cy > y1 && !niche);
    }
  }
  return g;
}

// The global path: straight down the corridor from x0 to x1 at height y.
Path2 Straight(double x0, double x1, double y) {
  Path2 path;
  for (double x = x0; x <= x1 + 1e-9; x += 0.1) path.push_back({x, y, 0.0});
  return path;
}

DynamicObstacle Person(double x, double y, double vx) {
  DynamicObstacle p;
  p.position = Vec2(x, y);
  p.velocity = Vec2(vx, 0.0);
  p.radius = 0.3;
  return p;
}

class GiveWayTest : public testing::Test {
 protected:
  void Make(double width) {
    auto costmap = Costmap::Create(Corridor(width), perception::PerceptionConfig());
    ASSERT_TRUE(costmap.ok()) << costmap.status();
    costmap_.emplace(*std::move(costmap));
    auto made = GiveWay::Create(config_, &*costmap_);
    ASSERT_TRUE(made.ok()) << made.status();
    give_way_.emplace(*std::move(made));
  }

  planning::GiveWayConfig config_;
  std::optional<Costmap> costmap_;
  std::optional<GiveWay> give_way_;
  const Pose2 robot_{5.6, 1.8, 0.0};
};

TEST_F(GiveWayTest, PersonComingDownANarrowCorridorSendsTheRobotIntoTheNiche) {
  Make(1.6);
  const Path2 path = Straight(5.6, 15.0, 1.8);
  const Path2* way = give_way_->Update(0.0, robot_, path, {Person(13.0, 1.8, -0.3)});
  ASSERT_NE(way, nullptr);
  EXPECT_TRUE(give_way_->giving_way());
  EXPECT_EQ(give_way_->num_give_ways(), 1);
  // The refuge is in the niche, off the person's line by refuge_offset_m.
  const Vec2 refuge = give_way_->refuge();
  EXPECT_GE(refuge.x(), 7.4);
  EXPECT_LE(refuge.x(), 8.6);
  EXPECT_GE(refuge.y(), 1.8 + config_.refuge_offset_m());
  EXPECT_GE(costmap_->DistanceAt(refuge.x(), refuge.y()), config_.refuge_clearance_m() - 0.05);
  // The way starts at the robot and ends there.
  EXPECT_NEAR(way->front().x, robot_.x, 1e-9);
  EXPECT_NEAR(way->back().x, refuge.x(), 1e-9);

  // Waiting in the niche (the path now replanned from there) while the
  // person is still coming: the refuge is kept.
  const Pose2 in_niche{refuge.x(), refuge.y(), 0.0};
  Path2 from_niche = {in_niche, {refuge.x(), 1.8, 0.0}};
  for (const Pose2& p : Straight(refuge.x() + 0.1, 15.0, 1.8)) from_niche.push_back(p);
  EXPECT_NE(give_way_->Update(10.0, in_niche, from_niche, {Person(9.5, 1.8, -0.5)}), nullptr);
  // By: walking away behind the robot; the path leads again.
  EXPECT_EQ(give_way_->Update(20.0, in_niche, from_niche, {Person(6.5, 1.8, -0.5)}), nullptr);
  EXPECT_FALSE(give_way_->giving_way());
  EXPECT_EQ(give_way_->num_give_ways(), 1);
}

TEST_F(GiveWayTest, NobodyToGiveWayTo) {
  Make(1.6);
  const Path2 path = Straight(5.6, 15.0, 1.8);
  EXPECT_EQ(give_way_->Update(0.0, robot_, path, {}), nullptr);
  // Walking the same way as the robot, ahead of it.
  EXPECT_EQ(give_way_->Update(0.1, robot_, path, {Person(10.0, 1.8, 0.5)}), nullptr);
  // Standing in the corridor (the blockage memory's case, not this one's).
  EXPECT_EQ(give_way_->Update(0.2, robot_, path, {Person(10.0, 1.8, 0.0)}), nullptr);
  // Beyond the look-ahead.
  EXPECT_EQ(give_way_->Update(0.3, robot_, path, {Person(15.0, 1.8, -0.5)}), nullptr);
  EXPECT_EQ(give_way_->num_give_ways(), 0);
}

TEST_F(GiveWayTest, ACorridorWideEnoughToPassInIsShared) {
  Make(3.0);
  EXPECT_LT(give_way_->CrossSection(Vec2(6.0, 2.5), Vec2::UnitX()), 3.1);
  const Path2 path = Straight(5.6, 15.0, 2.5);
  EXPECT_EQ(give_way_->Update(0.0, {5.6, 2.5, 0.0}, path, {Person(12.0, 2.5, -0.5)}), nullptr);
}

TEST(GiveWayDoorTest, ADoorIsNoCorridor) {
  // Two rooms (x < 8, x > 8.2) joined by a 1 m door at y 2-3: the path
  // through it is narrow for the wall's 0.2 m only.
  OccupancyGrid g;
  g.resolution_m = 0.05;
  g.width = 320;
  g.height = 100;
  g.occupied.assign(g.width * g.height, 0);
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      const double cx = (x + 0.5) * 0.05, cy = (y + 0.5) * 0.05;
      g.occupied[g.Index(x, y)] = cx >= 8.0 && cx <= 8.2 && (cy < 2.0 || cy > 3.0);
    }
  }
  auto costmap = Costmap::Create(g, perception::PerceptionConfig());
  ASSERT_TRUE(costmap.ok());
  auto give_way = GiveWay::Create(planning::GiveWayConfig(), &*costmap);
  ASSERT_TRUE(give_way.ok());
  EXPECT_EQ(give_way->Update(0.0, {5.0, 2.5, 0.0}, Straight(5.0, 12.0, 2.5),
                             {Person(10.0, 2.5, -0.5)}),
            nullptr);
  EXPECT_EQ(give_way->num_give_ways(), 0);
  // Counting 0.1 m of narrow as a corridor, the robot would stand aside.
  planning::GiveWayConfig short_narrow;
  short_narrow.set_min_narrow_length_m(0.1);
  auto eager = GiveWay::Create(short_narrow, &*costmap);
  ASSERT_TRUE(eager.ok());
  EXPECT_NE(eager->Update(0.0, {5.0, 2.5, 0.0}, Straight(5.0, 12.0, 2.5),
                          {Person(10.0, 2.5, -0.5)}),
            nullptr);
}

TEST_F(GiveWayTest, CrossSectionIsWallToWall) {
  Make(1.6);
  EXPECT_NEAR(give_way_->CrossSection(Vec2(5.0, 1.8), Vec2::UnitX()), 1.6, 0.1);
  // Across the niche's mouth the passage is 1 m wider.
  config_.set_pass_width_m(5.0);
  Make(1.6);
  EXPECT_NEAR(give_way_->CrossSection(Vec2(8.0, 1.8), Vec2::UnitX()), 2.6, 0.1);
}

TEST(GiveWayConfigTest, BadFieldsAreNamed) {
  planning::GiveWayConfig config;
  config.set_pass_width_m(0.0);
  absl::Status s = CheckGiveWayConfig(config);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("give_way.pass_width_m = 0"), std::string::npos) << s;
  config = planning::GiveWayConfig();
  config.set_margin_s(-1.0);
  s = CheckGiveWayConfig(config);
  EXPECT_NE(s.message().find("give_way.margin_s = -1"), std::string::npos) << s;
}

}  // namespace
}  // namespace aio
