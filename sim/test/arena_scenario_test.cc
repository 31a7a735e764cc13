#include "formats/arena_scenario.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "sim/episode.h"
#include "sim/episode_layout.h"
#include "sim/test/sim_test_util.h"
#include "sim/world.h"
#include "sim/world_map.h"

namespace aio {
namespace {

const char* const kScenarios[] = {"eval_indoor_obs05",  "eval_indoor_obs10",
                                  "eval_indoor_obs20",  "eval_outdoor_obs05",
                                  "eval_outdoor_obs10", "eval_outdoor_obs20"};
const int kAgents[] = {5, 10, 20, 5, 9, 20};

std::string ScenarioPath(const std::string& name) {
  return "data/arena_eval/scenarios/" + name + ".json";
}

TEST(ArenaScenarioTest, ParsesFieldsAndResolvesMapByName) {
  auto s = LoadArenaScenario(ScenarioPath("eval_indoor_obs05"), "");
  ASSERT_TRUE(s.ok()) << s.status();
  EXPECT_EQ(s->name, "eval_indoor_obs05");
  EXPECT_EQ(s->map_name, "eval_indoor");
  EXPECT_EQ(s->map_yaml_path,
            "data/arena_eval/scenarios/../maps/eval_indoor/map.yaml");
  ASSERT_EQ(s->agents.size(), 5u);
  const ArenaAgent& a = s->agents[0];
  EXPECT_DOUBLE_EQ(a.position.x(), 8.51);
  EXPECT_DOUBLE_EQ(a.position.y(), 7.55);
  EXPECT_DOUBLE_EQ(a.vmax_mps, 1.0);
  ASSERT_EQ(a.waypoints.size(), 2u);
  EXPECT_DOUBLE_EQ(a.waypoints[0].x(), 11.5);
  EXPECT_DOUBLE_EQ(a.waypoints[1].y(), 7.54);
  EXPECT_EQ(a.waypoint_mode, 0);
  EXPECT_DOUBLE_EQ(a.force_factor_social, 5.0);
  EXPECT_DOUBLE_EQ(a.force_factor_robot, 0.0);
  auto custom = LoadArenaScenario(ScenarioPath("eval_outdoor_obs10"), "/maps");
  ASSERT_TRUE(custom.ok());
  EXPECT_EQ(custom->map_yaml_path, "/maps/eval_outdoor/map.yaml");
}

class AllScenariosTest : public testing::NoMujocoWarnings {};

TEST_F(AllScenariosTest, AllSixLoadAndRun100Steps) {
  proto::ExperimentSpec spec;
  for (int i = 0; i < 6; ++i) {
    SCOPED_TRACE(kScenarios[i]);
    proto::WorldSpec ws;
    ws.mutable_arena_scenario()->set_json_path(ScenarioPath(kScenarios[i]));
    auto map = BuildWorldMap(ws, spec, 1);
    ASSERT_TRUE(map.ok()) << map.status();
    ASSERT_TRUE(map->scenario.has_value());
    EXPECT_EQ(map->name,
              std::string(kScenarios[i]).substr(0, map->name.size()));
    EXPECT_EQ(static_cast<int>(map->scenario->agents.size()), kAgents[i]);
    auto layout = SampleEpisodeLayout(*map, spec, 3);
    ASSERT_TRUE(layout.ok()) << layout.status();
    auto world = World::Create(spec, map->grid, *layout, 3);
    ASSERT_TRUE(world.ok()) << world.status();
    EpisodeTracker tracker(spec, *layout);
    const std::vector<DynamicObstacle> before = (*world)->obstacles();
    for (int k = 0; k < 100; ++k) {
      (*world)->Step({0.2, 0.3});
      tracker.Update(**world);
    }
    ASSERT_TRUE((*world)->status().ok()) << (*world)->status();
    EXPECT_NEAR((*world)->time_s(), 10.0, 1e-9);
    EXPECT_GT(tracker.path_length_m(), 0.5);
    // Pedestrians with waypoints walk (those without only yield to others).
    const std::vector<DynamicObstacle> after = (*world)->obstacles();
    for (size_t k = 0; k < after.size(); ++k) {
      if (map->scenario->agents[k].waypoints.empty()) continue;
      EXPECT_GT((after[k].position - before[k].position).norm(), 1.0)
          << "agent " << k;
    }
    // Nobody walked into a wall.
    for (const DynamicObstacle& o : after) {
      EXPECT_GE((*world)->distance_field().Clearance(o.position),
                0.5 * o.radius);
    }
  }
}

std::string WriteJson(const std::string& name, const std::string& text) {
  const char* d = std::getenv("TEST_TMPDIR");
  const std::string path = std::string(d != nullptr ? d : "/tmp") + "/" + name;
  std::ofstream(path) << text;
  return path;
}

void ExpectError(const std::string& json,
                 const std::vector<std::string>& frags) {
  const std::string path = WriteJson("bad_obs05.json", json);
  auto s = LoadArenaScenario(path, "");
  ASSERT_FALSE(s.ok()) << json;
  EXPECT_NE(s.status().message().find("bad_obs05.json"), std::string::npos)
      << s.status();
  for (const std::string& f : frags) {
    EXPECT_NE(s.status().message().find(f), std::string::npos)
        << "'" << f << "' not in: " << s.status();
  }
}

TEST(ArenaScenarioTest, MalformedJsonNamesFileAndField) {
  const std::string agent =
      R"({"pos": [1, 2], "vmax": 1.0, "waypoints": [[3, 4]],
          "waypoint_mode": 0, "force_factor_desired": 1,
          "force_factor_obstacle": 1, "force_factor_social": 5,
          "force_factor_robot": 0})";
  ExpectError("{\"robot_position\": [1, 2", {"malformed JSON"});
  ExpectError("[1, 2]", {"top level"});
  ExpectError(R"({"robot_goal": [1, 2], "pedsim_agents": []})",
              {"robot_position", "missing"});
  ExpectError(
      R"({"robot_position": [1], "robot_goal": [1, 2], "pedsim_agents": []})",
      {"robot_position", "[x, y]"});
  ExpectError(R"({"robot_position": [1, 2], "robot_goal": [1, 2],
                  "pedsim_agents": [)" +
                  agent + "," + R"({"pos": [1, 2], "vmax": "fast"}]})",
              {"pedsim_agents[1].vmax", "number"});
  std::string bad_wp = agent;
  bad_wp.replace(bad_wp.find("[[3, 4]]"), 8, "[[3, 4], [5]]");
  ExpectError(R"({"robot_position": [1, 2], "robot_goal": [1, 2],
                  "pedsim_agents": [)" +
                  bad_wp + "]}",
              {"pedsim_agents[0].waypoints[1]"});
  std::string bad_mode = agent;
  bad_mode.replace(bad_mode.find("\"waypoint_mode\": 0"), 18,
                   "\"waypoint_mode\": 7");
  ExpectError(R"({"robot_position": [1, 2], "robot_goal": [1, 2],
                  "pedsim_agents": [)" +
                  bad_mode + "]}",
              {"pedsim_agents[0].waypoint_mode"});
  EXPECT_EQ(LoadArenaScenario("no/such/file.json", "").status().code(),
            absl::StatusCode::kNotFound);
}

}  // namespace
}  // namespace aio
