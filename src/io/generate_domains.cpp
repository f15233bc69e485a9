// The PDDL domains of generated problems (generate.hpp): the basic one, and the one with
// stacking, resting rules and spots.
#include <stdexcept>
#include <string>

#include "io/generate.hpp"

namespace asymov::io {

namespace {

// What both generated domains share: requirements, types, constants, the fixed predicates and
// `on` (the predicate list left open), and the goto action.
constexpr const char* kDomainHead = R"PDDL((:requirements :strips :typing)
  (:types robot position road-type pos-type - object
          obj - robot)
  (:constants transit transfer grasp-placement placement - road-type
              init goal - pos-type)
  (:predicates
    (compose ?r - robot ?o - obj ?c - robot)
    (belongs-to ?p - position ?r - robot ?t - road-type)
    (is-specific-pos ?p - position ?t - pos-type)
    (path ?p1 ?p2 - position)
    (connection ?p1 ?p2 - position)
    (on ?r - robot ?p - position))PDDL";

constexpr const char* kGotoAction = R"PDDL(  ; A motion of ?r within one of its roadmaps.
  (:action goto
    :parameters (?r - robot ?from ?to - position ?t - road-type)
    :precondition (and (on ?r ?from) (belongs-to ?to ?r ?t) (path ?from ?to))
    :effect (and (not (on ?r ?from)) (on ?r ?to)))
)PDDL";

constexpr const char* kSpotActions = R"PDDL(
  ; Composition of ?r and ?o, with nothing on ?o, resting on spot ?s, which is then free...
  (:action pick-at-spot
    :parameters (?r - robot ?o - obj ?c - robot ?pr ?po ?pc - position ?s - spot)
    :precondition (and (compose ?r ?o ?c) (on ?r ?pr) (on ?o ?po) (clear ?o) (at-spot ?po ?s)
                       (belongs-to ?pc ?c transfer)
                       (connection ?pr ?pc) (connection ?po ?pc))
    :effect (and (not (on ?r ?pr)) (not (on ?o ?po)) (on ?c ?pc) (spot-free ?s)))

  ; ... and decomposition onto the free spot ?s.
  (:action place-at-spot
    :parameters (?r - robot ?o - obj ?c - robot ?pc ?pr ?po - position ?s - spot)
    :precondition (and (compose ?r ?o ?c) (on ?c ?pc) (at-spot ?po ?s) (spot-free ?s)
                       (belongs-to ?pr ?r grasp-placement) (belongs-to ?po ?o placement)
                       (connection ?pc ?pr) (connection ?pc ?po))
    :effect (and (not (on ?c ?pc)) (on ?r ?pr) (on ?o ?po) (not (spot-free ?s))))
)PDDL";

}  // namespace

std::string basicDomainText() {
  return std::string(R"PDDL(; The domain of aSyMov's "basic" problems (geometry-only goals), written by asymov generate.
; Only the fixed predicates of the paper (section 3) and the fluent `on`: the hybrid planner
; derives from the `on` facts an action deletes and adds whether it is a motion in one roadmap
; (goto), a composition (pick) or a decomposition (place).
(define (domain asymov-basic)
  )PDDL" + std::string(kDomainHead) + R"PDDL()

)PDDL" + std::string(kGotoAction) + R"PDDL(
  ; Composition: ?r, at a grasp-placement position, takes ?o where it rests; the composed
  ; robot ?c is then at a position ?pc of its transfer roadmap (the same configuration).
  (:action pick
    :parameters (?r - robot ?o - obj ?c - robot ?pr ?po ?pc - position)
    :precondition (and (compose ?r ?o ?c) (on ?r ?pr) (on ?o ?po)
                       (belongs-to ?pc ?c transfer)
                       (connection ?pr ?pc) (connection ?po ?pc))
    :effect (and (not (on ?r ?pr)) (not (on ?o ?po)) (on ?c ?pc)))

  ; Decomposition: the inverse of pick, from a grasp-placement position of ?c (a transfer
  ; configuration where the load rests), so that a goto of ?c lies between a pick and a place.
  (:action place
    :parameters (?r - robot ?o - obj ?c - robot ?pc ?pr ?po - position)
    :precondition (and (compose ?r ?o ?c) (on ?c ?pc)
                       (belongs-to ?pr ?r grasp-placement) (belongs-to ?po ?o placement)
                       (connection ?pc ?pr) (connection ?pc ?po))
    :effect (and (not (on ?c ?pc)) (on ?r ?pr) (on ?o ?po)))
)
)PDDL");
}

std::string stackDomainText(bool restingRules, bool spots) {
  std::string text(R"PDDL(; The domain of aSyMov's basic problems with stacking, written by asymov generate: the basic
; domain's goto, and pick and place with what rests on what. `(clear ?o)`: nothing rests on ?o;
; `(under ?p ?u)`: object position ?p rests on object ?u; `(on-static ?p)`: on the static world.
; The geometric layer holds the truth (an object with something on it cannot be taken); these
; facts let the symbolic heuristic know it too.
(define (domain asymov-stack)
  )PDDL" + std::string(kDomainHead) + R"PDDL(
    (clear ?o - obj)
    (under ?p - position ?u - obj)
    (on-static ?p - position))

)PDDL" + std::string(kGotoAction) + R"PDDL(
  ; Composition of ?r and ?o, with nothing on ?o, resting on the static world...
  (:action pick
    :parameters (?r - robot ?o - obj ?c - robot ?pr ?po ?pc - position)
    :precondition (and (compose ?r ?o ?c) (on ?r ?pr) (on ?o ?po) (clear ?o) (on-static ?po)
                       (belongs-to ?pc ?c transfer)
                       (connection ?pr ?pc) (connection ?po ?pc))
    :effect (and (not (on ?r ?pr)) (not (on ?o ?po)) (on ?c ?pc)))

  ; ... or on the object ?u, which is clear once ?o is taken.
  (:action pick-from
    :parameters (?r - robot ?o - obj ?c - robot ?pr ?po ?pc - position ?u - obj)
    :precondition (and (compose ?r ?o ?c) (on ?r ?pr) (on ?o ?po) (clear ?o) (under ?po ?u)
                       (belongs-to ?pc ?c transfer)
                       (connection ?pr ?pc) (connection ?po ?pc))
    :effect (and (not (on ?r ?pr)) (not (on ?o ?po)) (on ?c ?pc) (clear ?u)))

  ; Decomposition: ?o left on the static world...
  (:action place
    :parameters (?r - robot ?o - obj ?c - robot ?pc ?pr ?po - position)
    :precondition (and (compose ?r ?o ?c) (on ?c ?pc) (on-static ?po)
                       (belongs-to ?pr ?r grasp-placement) (belongs-to ?po ?o placement)
                       (connection ?pc ?pr) (connection ?pc ?po))
    :effect (and (not (on ?c ?pc)) (on ?r ?pr) (on ?o ?po)))

  ; ... or on the clear object ?u, which is then no longer clear.
  (:action place-on
    :parameters (?r - robot ?o - obj ?c - robot ?pc ?pr ?po - position ?u - obj)
    :precondition (and (compose ?r ?o ?c) (on ?c ?pc) (under ?po ?u) (clear ?u)
                       (belongs-to ?pr ?r grasp-placement) (belongs-to ?po ?o placement)
                       (connection ?pc ?pr) (connection ?pc ?po))
    :effect (and (not (on ?c ?pc)) (on ?r ?pr) (on ?o ?po) (not (clear ?u))))
)
)PDDL");
  auto insertAfter = [&](const std::string& anchor, const std::string& what) {
    const std::size_t at = text.find(anchor);
    if (at == std::string::npos) throw std::logic_error("stackDomainText: no '" + anchor + "'");
    text.insert(at + anchor.size(), what);
  };
  // `never-on` (a disc never on a smaller one): place-on needs the static (may-rest-on ?o ?u).
  if (restingRules) {
    insertAfter("(on-static ?p - position)", "\n    (may-rest-on ?o ?u - obj)");
    insertAfter("(under ?po ?u) (clear ?u)", " (may-rest-on ?o ?u)");
    insertAfter("; facts let the symbolic heuristic know it too.",
                "\n; `(may-rest-on ?o ?u)`: ?o may be put on ?u (every pair but those a meta file's never-on names).");
  }
  if (!spots) return text;
  // Spots (a meta file's `spots`: static surfaces that hold one object at a time, a peg).
  insertAfter("; facts let the symbolic heuristic know it too.",
              "\n; `(at-spot ?p ?s)`: object position ?p is on spot ?s, a static surface that holds one object at"
              "\n; a time; `(spot-free ?s)`: nothing is on it.");
  insertAfter("(:types robot position road-type pos-type", " spot");
  insertAfter("(on-static ?p - position)", "\n    (at-spot ?p - position ?s - spot)\n    (spot-free ?s - spot)");
  const std::size_t end = text.rfind(')');
  text.insert(end, std::string(kSpotActions));
  return text;
}

}  // namespace asymov::io
