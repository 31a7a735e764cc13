#pragma once
// LatticePlanner: the quickest way through the people, searched in space
// and time (LatticeConfig).
//
// Every call searches sequences of commands (v, w), each held step_s, for
// the horizon_s ahead: A* over states of position, heading and time from
// the robot's pose and velocity, each command simulated in substeps with
// the robot's acceleration limits. A state's cost is the time it took plus
// what it spent close to walls and people; a state that reaches the target
// (the global path's point target_ahead_m ahead) ends the search with its
// cost, one at the horizon with its cost plus the time the shortest way
// round the walls from there to the target takes at full speed (the
// heuristic, from a Dijkstra field over the map near the robot;
// route_around_standing: people standing still block it as walls do). People
// are where PeoplePrediction puts them at each substep, so the way it
// finds may wait, slow down or step aside for someone who will pass, and
// pass behind them when they have. Walls and people are hard limits
// (their margins are never entered, except to get out of one already
// entered) with a soft band beyond. The command sent is the first of the
// best sequence; the next call searches again from where the robot is,
// and when its budget runs out before it finds a way, drives the last
// call's way if that still holds (follow_last_plan). When every way runs
// into a margin within the horizon (escape_dead_ends), or every command
// does now, the search runs again with the margins as costs. Held up
// (nudge_after_s), it comes closer to people standing still, who may have
// stopped for it. With traffic_weight, time spent where people have been
// lately (TrafficMap) costs more, in the search and in the route field.
// Idle in a switch it keeps watching the people (Observe).

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "absl/status/statusor.h"
#include "planning/local/common/people_prediction.h"
#include "planning/local/common/traffic_map.h"
#include "planning/local/lattice/lattice_config.pb.h"
#include "planning/local/local_planner.h"
#include "proto/local_planner_config.pb.h"

namespace aio {

class LatticePlanner : public LocalPlanner {
 public:
  static absl::StatusOr<std::unique_ptr<LocalPlanner>> Create(
      const proto::LocalPlannerConfig& config, const RobotModel& robot);
  std::unique_ptr<LocalPlanner> Clone() const override {
    return std::make_unique<LatticePlanner>(*this);
  }
  void Reset() override {
    prediction_.Reset();
    traffic_.Reset();
    warned_unforeseen_ = false;
    TakeOver();
  }
  // Handed the robot by a switch: the people's walks seen meanwhile
  // (Observe) are kept.
  void TakeOver() override {
    has_last_command_ = false;
    last_plan_.clear();
    held_up_.reset();
  }
  void Observe(const LocalPlanInput& input) override {
    prediction_.Remember(*input.obstacles, input.time_s);
    ObserveTraffic(input);
  }

  // Termination: kEvasive when every command broke a person's margin (or,
  // escape_dead_ends, every way ran into one within the horizon) and the
  // least bad way out was taken, kApproximate when the budget ran out (the
  // last call's way followed, follow_last_plan, or the most promising
  // state); iterations: the states expanded.

 private:
  struct Node {
    double x, y, theta, v, w;  // state at the end of the step
    double wall;               // Costmap::DistanceAt there, or a lower bound beyond the band
    double g;                  // cost so far (s)
    double f;                  // g + heuristic
    int k;                     // steps from now
    int parent;                // -1: the root
    float v_cmd, w_cmd;        // the command held to get here
    bool terminal;             // reached the target, or at the horizon
  };
  struct Person {
    double radius;
    double speed;
    double margin;        // person_margin_m, or nudge_margin_m when nudging
    double weight = 1.0;  // of the band's cost
    bool doubt = false;   // a second guess at where they go: never a limit
  };

  LatticePlanner(std::string name, const RobotModel& robot,
                 const planning::LatticeConfig& config)
      : LocalPlanner(std::move(name), robot),
        config_(config),
        prediction_(config.prediction_s(), config.remember_turns(), config.replay_history()),
        traffic_(config.cell_m(), config.traffic_memory_s(),
                 robot.radius_m + config.person_margin_m()),
        commands_(Commands(robot, config)) {}

  // traffic_weight: marks where the people are on traffic_.
  void ObserveTraffic(const LocalPlanInput& input) {
    if (config_.traffic_weight() > 0.0 && input.costmap != nullptr) {
      traffic_.Observe(*input.obstacles, input.time_s, input.costmap->grid());
    }
  }

  // The commands tried from every state (v, w).
  static std::vector<std::pair<double, double>> Commands(const RobotModel& robot,
                                                         const planning::LatticeConfig& config);

  LocalPlanResult DoPlan(const LocalPlanInput& input) override;

  // The global path's point target_ahead_m ahead of the robot, or the goal.
  Vec2 Target(const LocalPlanInput& input) const;
  // Fills the route field (metres to the target round the walls).
  void BuildRoute(const Costmap& costmap, const Vec2& from, const Vec2& target);
  double Heuristic(double x, double y) const;
  // cos and sin of a node's heading: once for all the commands tried from it.
  struct Heading {
    explicit Heading(double theta) : cos(std::cos(theta)), sin(std::sin(theta)) {}
    double cos, sin;
  };
  // cos and sin of the half turn 0.5 w h (h: the substep, fixed), kept
  // in turns_: w takes few values (the commands, and the ones on the way
  // to them under the acceleration limit).
  // An entry not yet filled holds w = 0's turn (cos 1, sin 0), which is
  // CosSin's there: it is never wrong, only not yet kept.
  struct TurnEntry {
    double w = 0.0, c = 1.0, s = 0.0;
  };
  const TurnEntry& HalfTurn(double w, double h) const {
    uint64_t bits;
    std::memcpy(&bits, &w, sizeof bits);
    TurnEntry& e = turns_[((bits ^ (bits >> 32)) * 0x9E3779B97F4A7C15ull) >> (64 - kTurnBits)];
    return e.w == w ? e : FillTurn(e, w, h);
  }
  const TurnEntry& FillTurn(TurnEntry& e, double w, double h) const;
  // Simulates `command` from `from` (heading: of from.theta); false when it
  // breaks a hard limit (escaping: a person's margin is a cost,
  // escape_weight, not a limit).
  bool Simulate(const Costmap& costmap, const Node& from, const Heading& heading, double v_cmd,
                double w_cmd, const std::vector<int>& near, bool escaping, Node* to) const;
  struct SearchResult {
    int best = -1;         // -1: none, 0: the root alone
    int expansions = 0;
    bool complete = false;      // best reached the target or the horizon
    bool budget_spent = false;  // stopped at max_expansions
  };
  // A* over nodes_ from the robot's state.
  SearchResult Search(const Costmap& costmap, const LocalPlanInput& input, int steps,
                      bool escaping);
  // The last call's commands (last_plan_) from the robot's state, appended
  // to nodes_: the last node when the way holds to the target or the
  // horizon (a shorter way runs on with its last command), else -1.
  // Its steps are kept on the grid of step_s from when it was made (the
  // ones gone by dropped; last_plan_s_ moves on by the steps dropped).
  int FollowLastPlan(const Costmap& costmap, double time_s, int steps);

  planning::LatticeConfig config_;
  PeoplePrediction prediction_;
  TrafficMap traffic_;
  std::vector<std::pair<double, double>> commands_;

  // Scratch of one call (kept to reuse the memory).
  Vec2 target_ = Vec2::Zero();
  std::vector<Person> people_;
  std::vector<PeoplePrediction::Track> tracks_;  // people_'s predicted walks
  struct Standing {
    Vec2 at;
    double radius;
  };
  std::vector<Standing> standing_;  // people nearly still: blocked in the route
  std::vector<Vec2> predicted_;  // [sample * people + q]: where q is then
  double route_x0_ = 0.0, route_y0_ = 0.0;
  int route_w_ = 0, route_h_ = 0;
  std::vector<float> route_;     // metres to the target; < 0: unreachable
  std::vector<Node> nodes_;
  static constexpr int kTurnBits = 10;
  mutable std::array<TurnEntry, 1 << kTurnBits> turns_{};  // HalfTurn's
  mutable std::vector<double> gap_scratch_;  // Simulate's, per near person (squared distance)
  // The last call's command (for switch_weight), none after Reset().
  bool has_last_command_ = false;
  bool escaping_ = false;  // the last call's search had margins as costs
  Twist last_command_;
  // The last call's way (v, w per step) when it reached the target or the
  // horizon with the margins as limits; empty otherwise.
  std::vector<std::pair<float, float>> last_plan_;
  double last_plan_s_ = 0.0;  // when its first step began
  // Where and when the robot last got nudge_move_m on (nudge_after_s);
  // none after Reset() or TakeOver().
  struct HeldUp {
    Vec2 at;
    double since_s;
  };
  std::optional<HeldUp> held_up_;
  bool nudging_ = false;  // this call: held up for nudge_after_s
  bool warned_unforeseen_ = false;  // foresee_people failed this episode (said once)
};

}  // namespace aio
