// Tests of the relaxed reachability of grounding (task/ground_reach.hpp) on small PDDL written
// here: which fluent atoms it reaches and which action instances it fires, how static facts,
// negative literals, equalities, quantifiers, disjunctions and conditional effects take part,
// when an atom can be false, and the input errors it raises.
#include "task/ground_reach.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "pddl/parser.hpp"
#include "task/normalize.hpp"

namespace asymov::task::grounding {
namespace {

using Names = std::set<std::string>;

// A domain and problem parsed, normalised and explored; atoms are named "(predicate object ...)".
class Reach {
 public:
  Reach(const std::string& domainText, const std::string& problemText)
      : domain_(pddl::parseDomain(domainText, "d.pddl")),
        problem_(pddl::parseProblem(problemText, "p.pddl", domain_)),
        task_(normal::normalize(domain_, problem_)),
        exploration_(task_) {
    exploration_.run();
  }

  // The atom's id, or -1 when nothing ever named it.
  std::int32_t atom(const std::string& name) const {
    std::istringstream in(name.substr(1, name.size() - 2));
    std::string word;
    in >> word;
    const auto predicate = std::find(task_.predicates.begin(), task_.predicates.end(), word);
    EXPECT_NE(predicate, task_.predicates.end()) << "no predicate " << word;
    std::vector<std::int32_t> args;
    while (in >> word) {
      const auto object = std::find(task_.objects.begin(), task_.objects.end(), word);
      EXPECT_NE(object, task_.objects.end()) << "no object " << word;
      args.push_back(static_cast<std::int32_t>(object - task_.objects.begin()));
    }
    return task_.atoms.find(static_cast<std::int32_t>(predicate - task_.predicates.begin()), args);
  }
  bool reached(const std::string& name) const {
    const std::int32_t id = atom(name);
    return id >= 0 && exploration_.reached(id);
  }
  bool canBeFalse(const std::string& name) const {
    const std::int32_t id = atom(name);
    return id < 0 || exploration_.complementReached(id);
  }

  // Every reached atom (fluent ones only: static facts are looked up, never reached).
  Names reachedAtoms() const {
    Names out;
    for (std::int32_t id = 0; id < task_.atoms.size(); ++id)
      if (exploration_.reached(id)) out.insert(nameOf(task_.predicates, task_.atoms.key(id), task_.atoms.values(id)));
    return out;
  }
  // "(action object ...)" of every instance with a fired candidate.
  Names firedInstances() const {
    Names out;
    for (const Candidate& c : exploration_.candidates())
      if (c.fired) out.insert(instanceName(c.instance));
    return out;
  }
  // The cost of the fired instance named `name` (-1 when there is none).
  std::int64_t cost(const std::string& name) const {
    for (std::int32_t i = 0; i < static_cast<std::int32_t>(exploration_.instances().size()); ++i) {
      const Instance& inst = exploration_.instances()[static_cast<std::size_t>(i)];
      if (inst.expanded && instanceName(i) == name) return inst.cost;
    }
    return -1;
  }
  const Exploration& exploration() const { return exploration_; }

 private:
  std::string nameOf(const std::vector<std::string>& heads, std::int32_t head,
                     std::span<const std::int32_t> args) const {
    std::string s = "(" + heads[static_cast<std::size_t>(head)];
    for (std::int32_t o : args) s += " " + task_.objects[static_cast<std::size_t>(o)];
    return s + ")";
  }
  std::string instanceName(std::int32_t instance) const {
    const Instance& inst = exploration_.instances()[static_cast<std::size_t>(instance)];
    std::vector<std::string> actions;
    for (const normal::Action& a : task_.actions) actions.push_back(a.name);
    return nameOf(actions, inst.action, exploration_.instanceArguments(instance));
  }

  pddl::Domain domain_;
  pddl::Problem problem_;
  normal::Normalized task_;
  Exploration exploration_;
};

std::string problem(const std::string& domain, const std::string& objects, const std::string& init,
                    const std::string& extra = "") {
  return "(define (problem p) (:domain " + domain + ") (:objects " + objects + ") (:init " + init + ") (:goal (and))" +
         extra + ")";
}

const std::string kRoads = R"((define (domain roads) (:requirements :strips)
  (:predicates (road ?x ?y) (at ?x) (visited ?x))
  (:action drive :parameters (?from ?to)
    :precondition (and (at ?from) (road ?from ?to))
    :effect (and (at ?to) (visited ?to) (not (at ?from))))))";

TEST(GroundReach, KeepsWhatTheInitReachesAndPrunesTheRest) {
  // a -> b -> c is reachable from a; d -> e -> a is not entered.
  const Reach r(kRoads, problem("roads", "a b c d e", "(at a) (road a b) (road b c) (road d e) (road e a)"));
  EXPECT_EQ(r.reachedAtoms(), (Names{"(at a)", "(at b)", "(at c)", "(visited b)", "(visited c)"}));
  EXPECT_EQ(r.exploration().numReached(), 5);
  EXPECT_EQ(r.firedInstances(), (Names{"(drive a b)", "(drive b c)"}));
  EXPECT_FALSE(r.reached("(at d)"));
  EXPECT_FALSE(r.reached("(visited a)"));  // nothing drives into a
}

TEST(GroundReach, StaticFactsAreLookedUpAndNeverReached) {
  const Reach r(kRoads, problem("roads", "a b", "(at a) (road a b)"));
  EXPECT_GE(r.atom("(road a b)"), 0);  // in the table: true
  EXPECT_FALSE(r.reached("(road a b)"));
  EXPECT_LT(r.atom("(road b a)"), 0);  // not in it: false, and no instance drives back
  EXPECT_EQ(r.firedInstances(), (Names{"(drive a b)"}));
}

TEST(GroundReach, NegativeStaticLiteralsAndInequalitiesPruneInstances) {
  const std::string domain = R"((define (domain look) (:requirements :strips :negative-preconditions :equality)
    (:predicates (wall ?x ?y) (at ?x) (seen ?x))
    (:action look :parameters (?x ?y)
      :precondition (and (at ?x) (not (wall ?x ?y)) (not (= ?x ?y)))
      :effect (seen ?y))))";
  const Reach r(domain, problem("look", "a b c", "(at a) (wall a b)"));
  EXPECT_EQ(r.firedInstances(), (Names{"(look a c)"}));
  EXPECT_EQ(r.reachedAtoms(), (Names{"(seen c)"}));  // (at a) is static here: no action changes it
}

const std::string kDoor = R"((define (domain door) (:requirements :strips :negative-preconditions)
  (:predicates (locked) (open) (has-key) (key-here))
  (:action take :parameters () :precondition (key-here) :effect (has-key))
  (:action unlock :parameters () :precondition (has-key) :effect (not (locked)))
  (:action enter :parameters () :precondition (not (locked)) :effect (open))))";

TEST(GroundReach, ANegativeFluentLiteralHoldsOnceItsAtomCanBeFalse) {
  // The door stays locked: nothing reachable deletes (locked), so (not (locked)) never holds.
  const Reach locked(kDoor, problem("door", "", "(locked)"));
  EXPECT_FALSE(locked.canBeFalse("(locked)"));
  EXPECT_FALSE(locked.reached("(open)"));
  EXPECT_EQ(locked.firedInstances(), Names{});
  // With the key, unlocking deletes (locked): entering fires after it.
  const Reach withKey(kDoor, problem("door", "", "(locked) (key-here)"));
  EXPECT_TRUE(withKey.canBeFalse("(locked)"));
  EXPECT_TRUE(withKey.reached("(open)"));
  EXPECT_EQ(withKey.firedInstances(), (Names{"(take)", "(unlock)", "(enter)"}));
  // An atom not in the init is false there.
  EXPECT_TRUE(withKey.canBeFalse("(open)"));
  // Not locked at first: entering needs nothing else.
  const Reach unlocked(kDoor, problem("door", "", ""));
  EXPECT_TRUE(unlocked.reached("(open)"));
}

TEST(GroundReach, APreconditionWithALiteralAndItsNegationNeverFires) {
  const std::string domain = R"((define (domain flip) (:requirements :strips :negative-preconditions)
    (:predicates (p) (weird))
    (:action on :parameters () :precondition (not (p)) :effect (p))
    (:action off :parameters () :precondition (p) :effect (not (p)))
    (:action odd :parameters () :precondition (and (p) (not (p))) :effect (weird))))";
  const Reach r(domain, problem("flip", "", ""));
  EXPECT_TRUE(r.reached("(p)"));
  EXPECT_TRUE(r.canBeFalse("(p)"));
  EXPECT_FALSE(r.reached("(weird)"));  // each half is reachable, the pair is not
  EXPECT_EQ(r.firedInstances(), (Names{"(on)", "(off)"}));
}

TEST(GroundReach, ADeleteUndoneByAnAddOfTheSameAtomChangesNothing) {
  const std::string domain = R"((define (domain keep) (:requirements :strips)
    (:predicates (fresh) (tick))
    (:action refresh :parameters () :precondition (fresh) :effect (and (not (fresh)) (fresh) (tick)))))";
  const Reach r(domain, problem("keep", "", "(fresh)"));
  EXPECT_TRUE(r.reached("(tick)"));
  EXPECT_FALSE(r.canBeFalse("(fresh)"));
}

TEST(GroundReach, AConditionalEffectReachesOnceItsConditionIsReached) {
  // press fires at once, before (powered) is reached; its effect waits for the condition.
  const std::string domain = R"((define (domain lamp) (:requirements :strips :conditional-effects)
    (:predicates (powered) (lit) (have-cable))
    (:action press :parameters () :precondition (and) :effect (when (powered) (lit)))
    (:action connect :parameters () :precondition (have-cable) :effect (powered))))";
  const Reach dark(domain, problem("lamp", "", ""));
  EXPECT_EQ(dark.firedInstances(), (Names{"(press)"}));
  EXPECT_FALSE(dark.reached("(lit)"));
  const Reach lit(domain, problem("lamp", "", "(have-cable)"));
  EXPECT_TRUE(lit.reached("(powered)"));
  EXPECT_TRUE(lit.reached("(lit)"));
}

TEST(GroundReach, ForallEffectsCoverTheObjectsOfTheirType) {
  const std::string domain = R"((define (domain sweep) (:requirements :typing :conditional-effects)
    (:types box room)
    (:predicates (in ?b - box ?r - room) (at ?r - room) (seen ?b - box) (clean ?b - box))
    (:action sweep :parameters (?r - room) :precondition (at ?r)
      :effect (and (forall (?b - box) (seen ?b)) (forall (?b - box) (when (in ?b ?r) (clean ?b)))))))";
  const Reach r(domain, problem("sweep", "b1 b2 b3 - box r1 r2 - room", "(at r1) (in b1 r1) (in b2 r1) (in b3 r2)"));
  EXPECT_EQ(r.reachedAtoms(), (Names{"(seen b1)", "(seen b2)", "(seen b3)", "(clean b1)", "(clean b2)"}));
  EXPECT_EQ(r.firedInstances(), (Names{"(sweep r1)"}));
}

const std::string kMarks = R"((define (domain marks)
  (:requirements :strips :disjunctive-preconditions :existential-preconditions :universal-preconditions)
  (:predicates (p ?x) (q ?x) (r ?x) (some) (all-marked))
  (:action mark :parameters (?x) :precondition (or (p ?x) (q ?x)) :effect (r ?x))
  (:action spread :parameters (?x) :precondition (r ?x) :effect (and (p ?x) (q ?x)))
  (:action any :parameters () :precondition (exists (?x) (r ?x)) :effect (some))
  (:action every :parameters () :precondition (forall (?x) (r ?x)) :effect (all-marked))))";

TEST(GroundReach, DisjunctiveExistentialAndUniversalPreconditions) {
  const Reach r(kMarks, problem("marks", "a b c", "(p a) (q b)"));
  EXPECT_TRUE(r.reached("(r a)"));
  EXPECT_TRUE(r.reached("(r b)"));
  EXPECT_FALSE(r.reached("(r c)"));
  EXPECT_TRUE(r.reached("(some)"));
  EXPECT_FALSE(r.reached("(all-marked)"));  // c is never marked
  EXPECT_EQ(r.firedInstances(), (Names{"(mark a)", "(mark b)", "(spread a)", "(spread b)", "(any)"}));
  const Reach all(kMarks, problem("marks", "a b c", "(p a) (q b) (q c)"));
  EXPECT_TRUE(all.reached("(all-marked)"));
}

TEST(GroundReach, AComplexConjunctIsExpandedPerValueOfItsOwnVariables) {
  // The disjunction depends on ?x only: its expansion is shared between the instances with the
  // same ?x, and differs between values of ?x.
  const std::string domain = R"((define (domain parts) (:requirements :strips :disjunctive-preconditions)
    (:predicates (p ?x) (q ?y) (r ?x) (s ?x) (done ?x ?y))
    (:action grow :parameters (?x) :precondition (p ?x) :effect (p ?x))
    (:action both :parameters (?x ?y) :precondition (and (p ?x) (q ?y) (or (r ?x) (s ?x))) :effect (done ?x ?y))
    (:action mark :parameters (?x) :precondition (q ?x) :effect (r ?x))))";
  const Reach r(domain, problem("parts", "a b c d", "(p a) (p b) (q c) (q d) (s a)"));
  Names done;
  for (const std::string& atom : r.reachedAtoms())
    if (atom.rfind("(done ", 0) == 0) done.insert(atom);
  EXPECT_EQ(done, (Names{"(done a c)", "(done a d)"}));  // (r b) and (s b) never hold
}

TEST(GroundReach, AJoinSeesItsAtomsInWhicheverOrderTheyAreReached) {
  // (left a) is in the init, (right b) one step away, (left b) two, (right a) three: each pair
  // is complete only when its later atom arrives, once for each literal order.
  const std::string domain = R"((define (domain pairs) (:requirements :strips)
    (:predicates (left ?x) (right ?x) (seed ?x) (link ?x ?y) (pair ?x ?y))
    (:action grow :parameters (?x) :precondition (seed ?x) :effect (right ?x))
    (:action to-left :parameters (?x) :precondition (right ?x) :effect (left ?x))
    (:action to-right :parameters (?x) :precondition (left ?x) :effect (right ?x))
    (:action join :parameters (?x ?y) :precondition (and (left ?x) (right ?y) (link ?x ?y)) :effect (pair ?x ?y))))";
  const Reach r(domain, problem("pairs", "a b c", "(left a) (seed b) (link a b) (link b a) (link c c)"));
  Names pairs;
  for (const std::string& atom : r.reachedAtoms())
    if (atom.rfind("(pair ", 0) == 0) pairs.insert(atom);
  EXPECT_EQ(pairs, (Names{"(pair a b)", "(pair b a)"}));
  EXPECT_FALSE(r.reached("(left c)"));
}

const std::string kTolls = R"((define (domain tolls) (:requirements :strips :action-costs)
  (:predicates (at ?x) (road ?x ?y))
  (:functions (total-cost) - number (toll ?x ?y) - number)
  (:action drive :parameters (?x ?y) :precondition (and (at ?x) (road ?x ?y))
    :effect (and (at ?y) (not (at ?x)) (increase (total-cost) (toll ?x ?y))))))";

TEST(GroundReach, CostsOfFiredInstancesComeFromTheInit) {
  const std::string metric = " (:metric minimize (total-cost))";
  const Reach r(kTolls,
                problem("tolls", "a b c", "(at a) (road a b) (road b c) (= (toll a b) 4) (= (toll b c) 0)", metric));
  EXPECT_EQ(r.cost("(drive a b)"), 4);
  EXPECT_EQ(r.cost("(drive b c)"), 0);
  // Without a metric every action costs one, and no value is looked up.
  const Reach unit(kTolls, problem("tolls", "a b", "(at a) (road a b)"));
  EXPECT_EQ(unit.cost("(drive a b)"), 1);
}

TEST(GroundReach, AMissingCostValueIsAnErrorOnlyForAReachedInstance) {
  const std::string metric = " (:metric minimize (total-cost))";
  // (drive c a) has no toll, but c is never reached: no error.
  const Reach r(kTolls, problem("tolls", "a b c", "(at a) (road a b) (road c a) (= (toll a b) 4)", metric));
  EXPECT_EQ(r.firedInstances(), (Names{"(drive a b)"}));
  try {
    const Reach reached(kTolls, problem("tolls", "a b c", "(at c) (road a b) (road c a) (= (toll a b) 4)", metric));
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_FALSE(e.unsupported());
    EXPECT_NE(e.message().find("no value for (toll c a)"), std::string::npos) << e.message();
    EXPECT_NE(e.message().find("action 'drive'"), std::string::npos) << e.message();
  }
}

TEST(GroundReach, APreconditionTooLargeForDisjunctiveNormalFormIsUnsupported) {
  const std::string domain = R"((define (domain wide) (:requirements :adl)
    (:predicates (p ?x) (q ?x) (g))
    (:action make :parameters (?x) :precondition (and) :effect (and (p ?x) (q ?x)))
    (:action check :parameters () :precondition (forall (?x) (or (p ?x) (q ?x))) :effect (g))))";
  std::string objects;
  for (int i = 0; i < 20; ++i) objects += " o" + std::to_string(i);  // 2^20 conjunctions
  try {
    const Reach r(domain, problem("wide", objects, ""));
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_TRUE(e.unsupported());
    EXPECT_NE(e.message().find("action 'check'"), std::string::npos) << e.message();
  }
}

}  // namespace
}  // namespace asymov::task::grounding
