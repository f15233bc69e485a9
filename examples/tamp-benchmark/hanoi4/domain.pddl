; The domain of aSyMov's basic problems with stacking, written by asymov generate: the basic
; domain's goto, and pick and place with what rests on what. `(clear ?o)`: nothing rests on ?o;
; `(under ?p ?u)`: object position ?p rests on object ?u; `(on-static ?p)`: on the static world.
; The geometric layer holds the truth (an object with something on it cannot be taken); these
; facts let the symbolic heuristic know it too.
; `(at-spot ?p ?s)`: object position ?p is on spot ?s, a static surface that holds one object at
; a time; `(spot-free ?s)`: nothing is on it.
; `(may-rest-on ?o ?u)`: ?o may be put on ?u (every pair but those a meta file's never-on names).
(define (domain asymov-stack)
  (:requirements :strips :typing)
  (:types robot position road-type pos-type spot - object
          obj - robot)
  (:constants transit transfer grasp-placement placement - road-type
              init goal - pos-type)
  (:predicates
    (compose ?r - robot ?o - obj ?c - robot)
    (belongs-to ?p - position ?r - robot ?t - road-type)
    (is-specific-pos ?p - position ?t - pos-type)
    (path ?p1 ?p2 - position)
    (connection ?p1 ?p2 - position)
    (on ?r - robot ?p - position)
    (clear ?o - obj)
    (under ?p - position ?u - obj)
    (on-static ?p - position)
    (at-spot ?p - position ?s - spot)
    (spot-free ?s - spot)
    (may-rest-on ?o ?u - obj))

  ; A motion of ?r within one of its roadmaps.
  (:action goto
    :parameters (?r - robot ?from ?to - position ?t - road-type)
    :precondition (and (on ?r ?from) (belongs-to ?to ?r ?t) (path ?from ?to))
    :effect (and (not (on ?r ?from)) (on ?r ?to)))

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
    :precondition (and (compose ?r ?o ?c) (on ?c ?pc) (under ?po ?u) (clear ?u) (may-rest-on ?o ?u)
                       (belongs-to ?pr ?r grasp-placement) (belongs-to ?po ?o placement)
                       (connection ?pc ?pr) (connection ?pc ?po))
    :effect (and (not (on ?c ?pc)) (on ?r ?pr) (on ?o ?po) (not (clear ?u))))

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
)
