#include "planning/global/ompl_planner.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <mutex>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "ompl/base/PlannerTerminationCondition.h"
#include "ompl/base/ProblemDefinition.h"
#include "ompl/base/SpaceInformation.h"
#include "ompl/base/spaces/RealVectorStateSpace.h"
#include "ompl/geometric/PathGeometric.h"
#include "ompl/geometric/PathSimplifier.h"
#include "ompl/geometric/planners/prm/PRM.h"
#include "ompl/geometric/planners/rrt/RRTConnect.h"
#include "ompl/geometric/planners/rrt/RRTstar.h"
#include "ompl/util/Console.h"
#include "ompl/util/Exception.h"
#include "planning/global/grid_reachability.h"

namespace aio {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using Algorithm = planning::OmplConfig::Algorithm;

// OMPL planners keep their RNG protected; these expose a reseed.
template <class Base>
class Seeded : public Base {
 public:
  using Base::Base;
  void SeedRng(std::uint_fast32_t seed) { this->rng_.setLocalSeed(seed); }
};

class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint_fast32_t seed)
      : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

class SeededSimplifier : public og::PathSimplifier {
 public:
  SeededSimplifier(const ob::SpaceInformationPtr& si, std::uint_fast32_t seed)
      : og::PathSimplifier(si) {
    rng_.setLocalSeed(seed);
  }
};

std::string AlgorithmLabel(Algorithm a) {
  switch (a) {
    case planning::OmplConfig::RRT_CONNECT:
      return "ompl_rrt_connect";
    case planning::OmplConfig::RRT_STAR:
      return "ompl_rrt_star";
    case planning::OmplConfig::PRM:
      return "ompl_prm";
    default:
      return "ompl";
  }
}

ob::PlannerPtr MakePlanner(const planning::OmplConfig& config,
                           const ob::SpaceInformationPtr& si,
                           std::uint_fast32_t seed) {
  switch (config.algorithm()) {
    case planning::OmplConfig::RRT_CONNECT: {
      auto p = std::make_shared<Seeded<og::RRTConnect>>(si);
      p->SeedRng(seed);
      if (config.range_m() > 0.0) p->setRange(config.range_m());
      return p;
    }
    case planning::OmplConfig::RRT_STAR: {
      auto p = std::make_shared<Seeded<og::RRTstar>>(si);
      p->SeedRng(seed);
      if (config.range_m() > 0.0) p->setRange(config.range_m());
      return p;
    }
    default: {
      auto p = std::make_shared<Seeded<og::PRM>>(si);
      p->SeedRng(seed);
      return p;
    }
  }
}

// Appends the centres of chain[1..] (skipping the first cell) to `path`.
void AppendCellCentres(const OccupancyGrid& g, const std::vector<int>& chain,
                       Path2* path) {
  for (size_t i = 1; i < chain.size(); ++i) {
    const Vec2 c = g.CellCenter(chain[i] % g.width, chain[i] / g.width);
    path->push_back(Pose2{c.x(), c.y(), 0.0});
  }
}

// Inserts points so that consecutive poses are at most `step` apart.
Path2 Densify(const Path2& path, double step) {
  Path2 out;
  for (size_t i = 0; i < path.size(); ++i) {
    if (i > 0) {
      const Pose2& a = path[i - 1];
      const Pose2& b = path[i];
      const int pieces = static_cast<int>(std::ceil(Distance(a, b) / step));
      for (int k = 1; k < pieces; ++k) {
        const double f = static_cast<double>(k) / pieces;
        out.push_back(Pose2{a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), 0.0});
      }
    }
    out.push_back(path[i]);
  }
  return out;
}

}  // namespace

absl::StatusOr<std::unique_ptr<GlobalPlanner>> OmplPlanner::Create(
    const planning::OmplConfig& config, uint64_t seed) {
  const auto bad = [](const char* field, double value, const char* why) {
    return absl::InvalidArgumentError(
        absl::StrCat("global_planner.ompl.", field, " = ", value, ": ", why));
  };
  if (config.algorithm() != planning::OmplConfig::RRT_CONNECT &&
      config.algorithm() != planning::OmplConfig::RRT_STAR &&
      config.algorithm() != planning::OmplConfig::PRM) {
    return bad("algorithm", config.algorithm(),
               "must be RRT_CONNECT, RRT_STAR or PRM");
  }
  if (!(config.time_limit_s() > 0.0)) {
    return bad("time_limit_s", config.time_limit_s(), "must be > 0");
  }
  if (!(config.range_m() >= 0.0)) {
    return bad("range_m", config.range_m(), "must be >= 0");
  }
  if (!(config.validity_resolution_m() > 0.0)) {
    return bad("validity_resolution_m", config.validity_resolution_m(),
               "must be > 0");
  }
  if (!(config.goal_tolerance_m() > 0.0)) {
    return bad("goal_tolerance_m", config.goal_tolerance_m(), "must be > 0");
  }
  static std::once_flag quiet;
  std::call_once(quiet, [] { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); });
  return std::unique_ptr<GlobalPlanner>(new OmplPlanner(config, seed));
}

OmplPlanner::OmplPlanner(const planning::OmplConfig& config, uint64_t seed)
    : GlobalPlanner(AlgorithmLabel(config.algorithm())),
      config_(config),
      seed_(static_cast<uint32_t>(seed ^ (seed >> 32))) {}

GlobalPlanResult OmplPlanner::DoPlan(const Costmap& costmap, const Vec2& start,
                                     const Vec2& goal) {
  const OccupancyGrid& g = costmap.grid();
  GlobalPlanResult result;
  int sx, sy, gx, gy;
  g.WorldToCell(start.x(), start.y(), &sx, &sy);
  g.WorldToCell(goal.x(), goal.y(), &gx, &gy);
  const std::vector<int> head = EscapeLethalBand(costmap, g.Index(sx, sy));
  std::vector<int> tail = EscapeLethalBand(costmap, g.Index(gx, gy));
  if (head.empty() || tail.empty()) {
    result.detail = head.empty() ? "start is enclosed by the lethal band"
                                 : "goal is enclosed by the lethal band";
    return result;
  }
  if (config_.reachability_precheck() &&
      !NonLethalConnected(costmap, head.back(), tail.back())) {
    result.detail = "goal unreachable through non-lethal cells (grid check)";
    return result;
  }
  const Vec2 from = head.size() > 1 ? g.CellCenter(head.back() % g.width,
                                                   head.back() / g.width)
                                    : start;
  const Vec2 to = tail.size() > 1 ? g.CellCenter(tail.back() % g.width,
                                                 tail.back() / g.width)
                                  : goal;
  GlobalPlanResult core;
  Solve(costmap, from, to, &core);
  if (!core.ok()) return core;
  Path2 path = {Pose2{start.x(), start.y(), 0.0}};
  AppendCellCentres(g, head, &path);
  // core.path starts at `from`, already in `path` (start or head's end).
  path.insert(path.end(), core.path.begin() + 1, core.path.end());
  std::reverse(tail.begin(), tail.end());
  AppendCellCentres(g, tail, &path);
  if (tail.size() > 1) path.back() = Pose2{goal.x(), goal.y(), 0.0};
  result.path = Densify(path, g.resolution_m);
  result.status = GlobalPlanStatus::kOk;
  result.cost = PathLength(result.path);
  return result;
}

namespace {

// R^2 bounded by the map, valid where the costmap is not lethal; samplers
// seeded from *next_seed (which must outlive the returned object's use).
ob::SpaceInformationPtr MakeSpaceInformation(const Costmap& costmap,
                                             double resolution_m,
                                             std::uint_fast32_t* next_seed) {
  const OccupancyGrid& g = costmap.grid();
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, g.origin_x_m);
  bounds.setHigh(0, g.origin_x_m + g.width_m());
  bounds.setLow(1, g.origin_y_m);
  bounds.setHigh(1, g.origin_y_m + g.height_m());
  space->setBounds(bounds);
  space->setStateSamplerAllocator([next_seed](const ob::StateSpace* s) {
    return std::make_shared<SeededSampler>(s, (*next_seed)++);
  });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([&costmap](const ob::State* state) {
    const double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
    return !costmap.LethalAt(v[0], v[1]);
  });
  si->setStateValidityCheckingResolution(resolution_m /
                                         space->getMaximumExtent());
  si->setup();
  return si;
}

Path2 ToPath(const og::PathGeometric& path, const Vec2& to) {
  Path2 out;
  for (size_t i = 0; i < path.getStateCount(); ++i) {
    const ob::State* s = path.getState(i);
    const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
    out.push_back(Pose2{v[0], v[1], 0.0});
  }
  if (out.empty() ||
      std::hypot(out.back().x - to.x(), out.back().y - to.y()) > 1e-9) {
    out.push_back(Pose2{to.x(), to.y(), 0.0});
  }
  return out;
}

}  // namespace

void OmplPlanner::Solve(const Costmap& costmap, const Vec2& from,
                        const Vec2& to, GlobalPlanResult* result) {
  try {
    std::uint_fast32_t next_seed = seed_;
    const ob::SpaceInformationPtr si = MakeSpaceInformation(
        costmap, config_.validity_resolution_m(), &next_seed);
    ob::ScopedState<> start_state(si->getStateSpace());
    ob::ScopedState<> goal_state(si->getStateSpace());
    start_state[0] = from.x();
    start_state[1] = from.y();
    goal_state[0] = to.x();
    goal_state[1] = to.y();
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->setStartAndGoalStates(start_state, goal_state,
                                config_.goal_tolerance_m());
    ob::PlannerPtr planner = MakePlanner(config_, si, seed_ + 1000003u);
    planner->setProblemDefinition(pdef);
    planner->setup();
    const ob::PlannerStatus status = planner->solve(
        ob::timedPlannerTerminationCondition(config_.time_limit_s()));
    if (!pdef->hasExactSolution()) {
      const bool timeout = status == ob::PlannerStatus::TIMEOUT ||
                           status == ob::PlannerStatus::APPROXIMATE_SOLUTION;
      result->status =
          timeout ? GlobalPlanStatus::kTimeout : GlobalPlanStatus::kNoPath;
      result->detail = absl::StrCat(name(), ": ", status.asString());
      return;
    }
    auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
    if (config_.simplify()) {
      SeededSimplifier simplifier(si, seed_ + 2000003u);
      simplifier.reduceVertices(*path);
      simplifier.shortcutPath(*path);
      simplifier.reduceVertices(*path);
    }
    result->path = ToPath(*path, to);
    result->status = GlobalPlanStatus::kOk;
  } catch (const ompl::Exception& e) {
    result->status = GlobalPlanStatus::kNoPath;
    result->detail = absl::StrCat(name(), ": OMPL exception: ", e.what());
  } catch (const std::exception& e) {
    result->status = GlobalPlanStatus::kNoPath;
    result->detail = absl::StrCat(name(), ": exception: ", e.what());
  }
}

}  // namespace aio
