#include "pddl/ast.hpp"

#include <gtest/gtest.h>

namespace asymov::pddl {
namespace {

Domain smallDomain() {
  Domain d;
  d.requirements = {"strips", "typing"};
  d.types = {{"vehicle", {"object"}, {}},
             {"truck", {"vehicle"}, {}},
             {"amphibian", {"truck", "boat"}, {}},
             {"boat", {"vehicle"}, {}},
             {"place", {"object"}, {}}};
  d.predicates = {{"at", {{"?v", {"vehicle"}, {}}, {"?p", {"place"}, {}}}, {}}};
  d.functions = {{"total-cost", {}, {}}};
  d.actions.push_back({});
  d.actions.back().name = "drive";
  return d;
}

TEST(PddlAst, FindsDeclarationsByName) {
  Domain d = smallDomain();
  EXPECT_TRUE(d.hasRequirement("typing"));
  EXPECT_FALSE(d.hasRequirement("adl"));
  ASSERT_NE(d.findPredicate("at"), nullptr);
  EXPECT_EQ(d.findPredicate("at")->parameters.size(), 2u);
  EXPECT_EQ(d.findPredicate("in"), nullptr);
  EXPECT_NE(d.findFunction("total-cost"), nullptr);
  EXPECT_EQ(d.findFunction("fuel"), nullptr);
  EXPECT_NE(d.findAction("drive"), nullptr);
  EXPECT_EQ(d.findAction("fly"), nullptr);
}

TEST(PddlAst, SubtypesFollowEveryParent) {
  Domain d = smallDomain();
  EXPECT_TRUE(d.isSubtype("truck", "truck"));
  EXPECT_TRUE(d.isSubtype("truck", "vehicle"));
  EXPECT_TRUE(d.isSubtype("amphibian", "boat"));     // second parent
  EXPECT_TRUE(d.isSubtype("amphibian", "vehicle"));  // through both
  EXPECT_TRUE(d.isSubtype("place", "object"));
  EXPECT_FALSE(d.isSubtype("vehicle", "truck"));
  EXPECT_FALSE(d.isSubtype("truck", "place"));
  EXPECT_FALSE(d.isSubtype("object", "vehicle"));
}

}  // namespace
}  // namespace asymov::pddl
