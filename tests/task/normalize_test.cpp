// Tests of the normalisation step (task/normalize.hpp): types and domains, negation normal form,
// quantifier simplification, schema splitting and effect flattening.
#include "task/normalize.hpp"

#include <gtest/gtest.h>

#include "ast_builder.hpp"

namespace asymov::task::normal {
namespace {

using namespace asymov::test;
using Kind = Cond::Kind;

std::vector<std::string> domainObjects(const Normalized& n, int domain) {
  std::vector<std::string> out;
  for (std::int32_t o : n.domains[static_cast<std::size_t>(domain)].objects)
    out.push_back(n.objects[static_cast<std::size_t>(o)]);
  return out;
}

TEST(Normalize, ObjectsAreConstantsThenProblemObjectsWithoutDuplicates) {
  auto d = DomainBuilder("d")
               .type("t")
               .constant("c - t")
               .predicate("p", {"?x - t"})
               .action("a", {"?x - t"}, atom("p", {"?x"}), del("p", {"?x"}))
               .build();
  auto p = ProblemBuilder("p").objects({"o1 - t", "c - t", "o2 - t"}).build();
  Normalized n = normalize(d, p);
  EXPECT_EQ(n.objects, (std::vector<std::string>{"c", "o1", "o2"}));
}

TEST(Normalize, TypeHierarchyAndEitherGiveDomains) {
  auto d = DomainBuilder("d")
               .type("vehicle")
               .type("truck - vehicle")
               .type("car - vehicle")
               .type("place")
               .predicate("at", {"?v - vehicle", "?p - place"})
               .action("a", {"?v - vehicle", "?w - (either truck place)", "?c - car", "?o"}, and_({}),
                       add("at", {"?v", "?w"}))
               .build();
  auto p = ProblemBuilder("p").objects({"t1 - truck", "c1 - car", "x - place", "y"}).build();
  Normalized n = normalize(d, p);
  const Action& a = n.actions.at(0);
  ASSERT_EQ(a.varDomain.size(), 4u);
  EXPECT_EQ(domainObjects(n, a.varDomain[0]), (std::vector<std::string>{"t1", "c1"}));
  EXPECT_EQ(domainObjects(n, a.varDomain[1]), (std::vector<std::string>{"t1", "x"}));
  EXPECT_EQ(domainObjects(n, a.varDomain[2]), (std::vector<std::string>{"c1"}));
  EXPECT_EQ(a.varDomain[3], 0);  // object: every object
  EXPECT_TRUE(n.domains[0].all);
}

TEST(Normalize, StaticPredicatesAreThoseNoActionChanges) {
  auto d = DomainBuilder("d")
               .predicate("s", {"?x"})
               .predicate("f", {"?x"})
               .action("a", {"?x"}, atom("s", {"?x"}), add("f", {"?x"}))
               .build();
  auto p = ProblemBuilder("p").objects({"o"}).init("s", {"o"}).init("f", {"o"}).build();
  Normalized n = normalize(d, p);
  EXPECT_TRUE(n.isStatic[0]);
  EXPECT_FALSE(n.isStatic[1]);
  EXPECT_EQ(n.staticInitAtoms, 1);
  EXPECT_EQ(n.init.size(), 1u);  // only the fluent init atom
}

TEST(Normalize, NegationNormalFormPushesNotThroughImplyAndQuantifiers) {
  // not (forall ?y (imply (p ?x ?y) (q ?y)))  ==  exists ?y (p ?x ?y and not q ?y)
  auto d = DomainBuilder("d")
               .predicate("p", {"?x", "?y"})
               .predicate("q", {"?y"})
               .action("a", {"?x"}, not_(forall({"?y"}, imply(atom("p", {"?x", "?y"}), atom("q", {"?y"})))),
                       all({add("p", {"?x", "?x"}), add("q", {"?x"})}))
               .build();
  auto p = ProblemBuilder("p").objects({"o"}).build();
  Normalized n = normalize(d, p);
  // The existential becomes a parameter of the only schema; the body a conjunction of literals.
  ASSERT_EQ(n.schemas.size(), 1u);
  const Schema& s = n.schemas[0];
  EXPECT_EQ(s.parameters.size(), 2u);
  ASSERT_EQ(s.positive.size(), 1u);
  ASSERT_EQ(s.negative.size(), 1u);
  EXPECT_EQ(s.positive[0].args, (std::vector<Term>{variableTerm(0), variableTerm(1)}));
  EXPECT_EQ(s.negative[0].args, (std::vector<Term>{variableTerm(1)}));
  EXPECT_TRUE(s.complex.empty());
}

TEST(Normalize, GroundStaticAtomsAndEqualitiesAreDecided) {
  auto d = DomainBuilder("d")
               .predicate("s", {"?x"})
               .predicate("f", {"?x"})
               .action("yes", {"?x"}, and_({atom("s", {"a"}), not_(eq("a", "b")), eq("?x", "?x")}), add("f", {"?x"}))
               .action("no", {"?x"}, or_({atom("s", {"b"}), eq("a", "b")}), add("f", {"?x"}))
               .build();
  auto p = ProblemBuilder("p").objects({"a", "b"}).init("s", {"a"}).build();
  Normalized n = normalize(d, p);
  ASSERT_EQ(n.schemas.size(), 1u);  // "no" has a false precondition: no schema at all
  const Schema& s = n.schemas[0];
  EXPECT_EQ(s.action, 0);
  EXPECT_TRUE(s.positive.empty());
  EXPECT_TRUE(s.negative.empty());
  EXPECT_TRUE(s.equal.empty());
  EXPECT_TRUE(s.complex.empty());
}

TEST(Normalize, DisjunctionIsSplitOnlyWhereAJoinNeedsIt) {
  auto d = DomainBuilder("d")
               .predicate("p", {"?x"})
               .predicate("q", {"?x"})
               .predicate("r", {"?x"})
               // ?x bound by (r ?x): the disjunction stays a complex conjunct.
               .action("bound", {"?x"}, and_({atom("r", {"?x"}), or_({atom("p", {"?x"}), atom("q", {"?x"})})}),
                       del("r", {"?x"}))
               // ?x bound only inside the disjunction: one schema per disjunct.
               .action("unbound", {"?x"}, or_({atom("p", {"?x"}), atom("q", {"?x"})}), add("r", {"?x"}))
               .build();
  auto p = ProblemBuilder("p").objects({"o"}).build();
  Normalized n = normalize(d, p);
  int bound = 0, unbound = 0;
  for (const Schema& s : n.schemas) {
    if (s.action == 0) {
      ++bound;
      EXPECT_EQ(s.positive.size(), 1u);
      ASSERT_EQ(s.complex.size(), 1u);
      EXPECT_EQ(s.complex[0].kind, Kind::kOr);
    } else {
      ++unbound;
      EXPECT_EQ(s.positive.size(), 1u);
      EXPECT_TRUE(s.complex.empty());
    }
  }
  EXPECT_EQ(bound, 1);
  EXPECT_EQ(unbound, 2);
}

TEST(Normalize, ExistentialInsideADisjunctBecomesThatSchemasParameter) {
  auto d = DomainBuilder("d")
               .predicate("p", {"?x", "?y"})
               .predicate("q", {"?x"})
               .predicate("r", {"?x"})
               .action("a", {"?x"}, or_({exists({"?y"}, atom("p", {"?x", "?y"})), atom("q", {"?x"})}), add("r", {"?x"}))
               .build();
  auto p = ProblemBuilder("p").objects({"o"}).build();
  Normalized n = normalize(d, p);
  ASSERT_EQ(n.schemas.size(), 2u);
  EXPECT_EQ(n.schemas[0].parameters.size() + n.schemas[1].parameters.size(), 3u);
}

TEST(Normalize, QuantifierOverEmptyTypeIsDecided) {
  auto d =
      DomainBuilder("d")
          .type("ghost")
          .predicate("p", {"?x"})
          .predicate("f")
          .action("a", {},
                  and_({forall({"?g - ghost"}, atom("p", {"?g"})), not_(exists({"?g - ghost"}, atom("p", {"?g"})))}),
                  add("f"))
          .action("b", {}, exists({"?g - ghost"}, atom("p", {"?g"})), add("f"))
          .build();
  auto p = ProblemBuilder("p").objects({"o"}).build();
  Normalized n = normalize(d, p);
  ASSERT_EQ(n.schemas.size(), 1u);
  EXPECT_EQ(n.schemas[0].action, 0);
  EXPECT_TRUE(n.schemas[0].complex.empty());
}

TEST(Normalize, EffectsAreFlattenedIntoGroups) {
  auto d =
      DomainBuilder("d")
          .type("t")
          .predicate("p", {"?x"})
          .predicate("q", {"?x"})
          .action("a", {"?x - t"}, and_({}),
                  all({add("p", {"?x"}),
                       forallEffect({"?y - t"}, when(atom("p", {"?y"}), all({del("p", {"?y"}), add("q", {"?y"})}))),
                       when(and_({}), del("q", {"?x"}))}))
          .build();
  auto p = ProblemBuilder("p").objects({"o - t"}).build();
  Normalized n = normalize(d, p);
  const Action& a = n.actions.at(0);
  ASSERT_EQ(a.effects.size(), 3u);
  EXPECT_EQ(a.effects[0].adds.size(), 1u);
  EXPECT_TRUE(a.effects[0].vars.empty());
  EXPECT_EQ(a.effects[1].vars.size(), 1u);
  EXPECT_EQ(a.effects[1].condition.kind, Kind::kAtom);
  EXPECT_EQ(a.effects[1].adds.size(), 1u);
  EXPECT_EQ(a.effects[1].deletes.size(), 1u);
  EXPECT_EQ(a.effects[2].condition.kind, Kind::kTrue);  // (when (and) ...) is unconditional
}

TEST(Normalize, CostTermsAndTheirErrors) {
  auto base = [] { return DomainBuilder("d").predicate("f").function("total-cost").function("c", {"?x"}); };
  auto p = ProblemBuilder("p").objects({"o"}).minimizeCost().build();
  {
    auto d = base().action("a", {"?x"}, and_({}), all({add("f"), increase(3), increaseBy("c", {"?x"})})).build();
    Normalized n = normalize(d, p);
    ASSERT_EQ(n.actions[0].cost.size(), 2u);
    EXPECT_EQ(n.actions[0].cost[0].number, 3);
    EXPECT_EQ(n.actions[0].cost[1].function, 1);
  }
  {
    auto d = base().action("a", {}, and_({}), all({add("f"), increase(-1)})).build();
    EXPECT_THROW(normalize(d, p), InputError);
  }
  {
    auto d = base().action("a", {}, and_({}), all({add("f"), increase(1.5)})).build();
    EXPECT_THROW(normalize(d, p), InputError);
  }
  {
    auto d = base().action("a", {"?x"}, and_({}), when(atom("f"), all({add("f"), increase(1)}))).build();
    try {
      normalize(d, p);
      FAIL() << "expected an unsupported-feature error";
    } catch (const InputError& e) {
      EXPECT_TRUE(e.unsupported());
    }
  }
  {
    // Trivially unconditional: accepted.
    auto d = base().action("a", {}, and_({}), when(and_({}), all({add("f"), increase(2)}))).build();
    Normalized n = normalize(d, p);
    ASSERT_EQ(n.actions[0].cost.size(), 1u);
    EXPECT_EQ(n.actions[0].cost[0].number, 2);
  }
}

}  // namespace
}  // namespace asymov::task::normal
