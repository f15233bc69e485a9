#pragma once
// The hybrid layer's ids: an entity (a PDDL robot, object or composition that has `on` facts;
// HybridProblem::entities), a symbolic position (HybridProblem::positions) and a learning unit
// (GeometricModel::learningUnits()). Invalid ids stand for "none".
#include "core/strong_id.hpp"

namespace asymov::hybrid {

using EntityId = StrongId<struct EntityTag>;
using PositionId = StrongId<struct PositionTag>;
using LearningUnitId = StrongId<struct LearningUnitTag>;

}  // namespace asymov::hybrid
