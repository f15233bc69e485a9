#include "ompl_baseline.hpp"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>

#include "core/timer.hpp"

namespace asymov::bench {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

// A RealVectorStateSpace whose metric, interpolation, bounds and segment count are ours.
class ForwardingSpace final : public ob::RealVectorStateSpace {
 public:
  ForwardingSpace(const motion::ConfigurationSpace& space, double resolution)
      : RealVectorStateSpace(static_cast<unsigned>(space.dimension())), space_(&space), resolution_(resolution) {
    ob::RealVectorBounds b(static_cast<unsigned>(space.dimension()));
    for (int i = 0; i < space.dimension(); ++i) {
      b.setLow(i, space.coordinateBounds(i).lower);
      b.setHigh(i, space.coordinateBounds(i).upper);
    }
    setBounds(b);
  }
  double distance(const ob::State* a, const ob::State* b) const override { return space_->distance(view(a), view(b)); }
  void interpolate(const ob::State* from, const ob::State* to, double t, ob::State* out) const override {
    scratch_.resize(space_->dimension());
    space_->interpolate(view(from), view(to), t, scratch_);
    for (int i = 0; i < space_->dimension(); ++i) values(out)[i] = scratch_[i];
  }
  unsigned int validSegmentCount(const ob::State* a, const ob::State* b) const override {
    return static_cast<unsigned>(std::max(1.0, std::ceil(distance(a, b) / resolution_)));
  }
  double getMaximumExtent() const override { return space_->maxExtent(); }
  void enforceBounds(ob::State* s) const override {
    motion::Config q = view(s);
    space_->enforceBounds(q);
    for (int i = 0; i < space_->dimension(); ++i) values(s)[i] = q[i];
  }
  bool satisfiesBounds(const ob::State* s) const override { return space_->satisfiesBounds(view(s)); }

  Eigen::Map<const Eigen::VectorXd> view(const ob::State* s) const {
    return {s->as<StateType>()->values, space_->dimension()};
  }
  static double* values(ob::State* s) { return s->as<StateType>()->values; }

 private:
  const motion::ConfigurationSpace* space_;
  double resolution_;
  mutable motion::Config scratch_;
};

}  // namespace

const char* toString(OmplPlanner planner) { return planner == OmplPlanner::kPrm ? "OMPL PRM" : "OMPL RRTConnect"; }

void seedOmpl(std::uint32_t seed) {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(seed);
}

PlannerRun runOmpl(OmplPlanner planner, const motion::ConfigurationSpace& space, motion::ValidityChecker& checker,
                   double resolution, const motion::Config& start, const motion::Config& goal, double timeLimit) {
  auto ompSpace = std::make_shared<ForwardingSpace>(space, resolution);
  og::SimpleSetup setup(ompSpace);
  std::uint64_t checks = 0;
  const int n = space.dimension();
  motion::Config q(n);
  setup.setStateValidityChecker([&](const ob::State* s) {
    ++checks;
    const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
    for (int i = 0; i < n; ++i) q[i] = v[i];
    return checker.isValid(q);
  });
  ob::ScopedState<> s(ompSpace), g(ompSpace);
  for (int i = 0; i < n; ++i) {
    s[i] = start[i];
    g[i] = goal[i];
  }
  setup.setStartAndGoalStates(s, g);
  if (planner == OmplPlanner::kPrm)
    setup.setPlanner(std::make_shared<og::PRM>(setup.getSpaceInformation()));
  else
    setup.setPlanner(std::make_shared<og::RRTConnect>(setup.getSpaceInformation()));
  setup.setup();
  PlannerRun run;
  const Timer timer;
  const ob::PlannerStatus status = setup.solve(timeLimit);
  run.seconds = timer.seconds();
  run.solved = status == ob::PlannerStatus::EXACT_SOLUTION;
  run.stateChecks = checks;
  if (run.solved) {
    const og::PathGeometric& p = setup.getSolutionPath();
    for (std::size_t i = 0; i < p.getStateCount(); ++i) {
      motion::Config w(n);
      const double* v = p.getState(i)->as<ob::RealVectorStateSpace::StateType>()->values;
      for (int k = 0; k < n; ++k) w[k] = v[k];
      run.path.append(w);
    }
  }
  return run;
}

}  // namespace asymov::bench
