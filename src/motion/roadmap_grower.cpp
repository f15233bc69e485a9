#include "motion/roadmap_grower.hpp"

#include <fmt/core.h>

#include <stdexcept>

#include "core/timer.hpp"
#include "motion/graph_search.hpp"

namespace asymov::motion {

double GrowthStats::samplingSuccessRate() const {
  return steps == 0 ? 0.0 : static_cast<double>(samplesFree) / static_cast<double>(steps);
}

double GrowthStats::usefulSampleRate() const {
  return steps == 0 ? 0.0 : static_cast<double>(nodesAdded) / static_cast<double>(steps);
}

GrowthStats& GrowthStats::operator+=(const GrowthStats& o) {
  steps += o.steps;
  samplesFree += o.samplesFree;
  nodesAdded += o.nodesAdded;
  edgesAdded += o.edgesAdded;
  connectionAttempts += o.connectionAttempts;
  stateChecks += o.stateChecks;
  uncertified += o.uncertified;
  clearanceQueries += o.clearanceQueries;
  seconds += o.seconds;
  if (!o.stopReason.empty()) stopReason = o.stopReason;
  return *this;
}

RoadmapGrower::RoadmapGrower(Roadmap& roadmap, MotionValidator& validator, std::unique_ptr<Sampler> sampler,
                             GrowerOptions options)
    : roadmap_(&roadmap),
      validator_(&validator),
      sampler_(std::move(sampler)),
      options_(std::move(options)),
      rng_(options_.seed) {
  if (validator.space().dimension() != roadmap.space().dimension())
    throw std::invalid_argument("roadmap grower: validator and roadmap use different spaces");
  if (!sampler_) sampler_ = std::make_unique<UniformSampler>(roadmap.space());
  if (!(options_.maxConnectionDistance > 0.0))
    throw std::invalid_argument("roadmap grower: maxConnectionDistance must be positive");
  for (LabelId l : options_.labels) roadmap.labelName(l);  // checks the ids
}

GrowthStats RoadmapGrower::step() {
  GrowthStats s;
  const Timer timer;
  const std::uint64_t checksBefore = validator_->stateChecks(), queriesBefore = certifierQueries();
  ++s.steps;
  doStep(s);
  s.stateChecks = validator_->stateChecks() - checksBefore;
  s.clearanceQueries = certifierQueries() - queriesBefore;
  s.seconds = timer.seconds();
  total_ += s;
  return s;
}

GrowthStats RoadmapGrower::grow(const StopCondition& stop) {
  GrowthStats s;
  const Timer timer;
  const std::uint64_t checksBefore = validator_->stateChecks(), queriesBefore = certifierQueries();
  while (!stop(s.steps)) {
    ++s.steps;
    doStep(s);
  }
  s.stopReason = stop.reason();
  s.stateChecks = validator_->stateChecks() - checksBefore;
  s.clearanceQueries = certifierQueries() - queriesBefore;
  s.seconds = timer.seconds();
  total_ += s;
  return s;
}

bool RoadmapGrower::drawFreeSample(Config& out, GrowthStats& stats) {
  if (!sampler_->sample(rng_, out)) return false;
  if (!roadmap_->space().satisfiesBounds(out)) return false;
  if (!validator_->isValid(out)) return false;
  ++stats.samplesFree;
  return true;
}

bool RoadmapGrower::tryConnect(NodeId a, NodeId b, GrowthStats& stats) {
  ++stats.connectionAttempts;
  const Config& qa = roadmap_->config(a);
  const Config& qb = roadmap_->config(b);
  if (!validator_->checkMotion(qa, qb)) return false;
  if (!certified(qa, qb, stats)) return false;
  const std::size_t before = roadmap_->edgeCount();
  roadmap_->addEdge(a, b, roadmap_->space().distance(qa, qb));
  stats.edgesAdded += roadmap_->edgeCount() - before;
  return true;
}

bool RoadmapGrower::usefulCycle(NodeId a, NodeId b, double through) const {
  if (options_.usefulCycleFactor <= 0.0) return false;
  return !pathCostWithin(*roadmap_, a, b, options_.usefulCycleFactor * through).has_value();
}

bool RoadmapGrower::certified(const Config& a, const Config& b, GrowthStats& stats) {
  if (!options_.certifier || options_.certifier->certify(a, b)) return true;
  ++stats.uncertified;
  return false;
}

NodeId RoadmapGrower::addNode(const Config& q, NodeRole role, GrowthStats& stats) {
  const NodeId n = roadmap_->addNode(q, role);
  for (LabelId l : options_.labels) roadmap_->addLabel(n, l);
  ++stats.nodesAdded;
  return n;
}

AddResult RoadmapGrower::addConfiguration(const Config& q, std::span<const LabelId> labels) {
  AddResult result;
  GrowthStats s;
  const Timer timer;
  const std::uint64_t checksBefore = validator_->stateChecks(), queriesBefore = certifierQueries();
  const ConfigurationSpace& space = roadmap_->space();
  try {
    space.checkConfig(q, "configuration");
  } catch (const std::invalid_argument& e) {
    result.failure = fmt::format("out of bounds: {}", e.what());
    return result;
  }
  Config stored = q;
  space.enforceBounds(stored);
  if (!validator_->isValid(stored)) {
    result.failure = "in collision";
  } else {
    ++s.samplesFree;
    const NodeId n = roadmap_->addNode(stored, NodeRole::kSpecific);
    ++s.nodesAdded;
    for (LabelId l : labels) roadmap_->addLabel(n, l);
    result.node = n;
    for (ComponentId c : roadmap_->components()) {
      if (!roadmap_->isComponentAlive(c) || c == roadmap_->componentOf(n)) continue;
      for (const auto& near : roadmap_->nearestInComponent(stored, c, options_.attemptsPerComponent)) {
        if (near.distance > options_.maxConnectionDistance) break;
        if (roadmap_->node(near.node).role == NodeRole::kApproach) continue;  // joined along its way only
        if (tryConnect(n, near.node, s)) {
          ++result.edges;
          break;
        }
      }
    }
    // A way around through the nearest nodes of its own component, where the roadmap's is long.
    if (options_.usefulCycleFactor > 0.0 && result.edges > 0) {
      std::size_t tried = 0;
      for (const auto& near :
           roadmap_->nearestInComponent(stored, roadmap_->componentOf(n), options_.usefulCycleAttempts + 1)) {
        if (near.node == n || roadmap_->findEdge(n, near.node).valid()) continue;
        if (roadmap_->node(near.node).role == NodeRole::kApproach) continue;
        if (near.distance > options_.maxConnectionDistance || tried++ >= options_.usefulCycleAttempts) break;
        if (usefulCycle(n, near.node, near.distance) && tryConnect(n, near.node, s)) ++result.edges;
      }
    }
  }
  s.stateChecks = validator_->stateChecks() - checksBefore;
  s.clearanceQueries = certifierQueries() - queriesBefore;
  s.seconds = timer.seconds();
  total_ += s;
  return result;
}

}  // namespace asymov::motion
