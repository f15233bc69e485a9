; aSyMov's problem 2 domain: the basic domain (goto, pick, place over the fixed predicates and
; the fluent `on`) plus two purely symbolic actions. get-the-key needs a robot at a position
; declared (is-specific-pos ?p key-position); open-door a robot holding the key at a
; door-position. The links file says what (door-open door-1) does to the geometry: the door body
; is an obstacle while the fact is false.
(define (domain forklifts-door)
  (:requirements :strips :typing)
  (:types robot position road-type pos-type door - object
          obj - robot)
  (:constants transit transfer grasp-placement placement - road-type
              init goal key-position door-position - pos-type)
  (:predicates
    (compose ?r - robot ?o - obj ?c - robot)
    (belongs-to ?p - position ?r - robot ?t - road-type)
    (is-specific-pos ?p - position ?t - pos-type)
    (path ?p1 ?p2 - position)
    (connection ?p1 ?p2 - position)
    (on ?r - robot ?p - position)
    (have-magnetic-key ?r - robot)
    (door-open ?d - door))

  (:action goto
    :parameters (?r - robot ?from ?to - position ?t - road-type)
    :precondition (and (on ?r ?from) (belongs-to ?to ?r ?t) (path ?from ?to))
    :effect (and (not (on ?r ?from)) (on ?r ?to)))

  (:action pick
    :parameters (?r - robot ?o - obj ?c - robot ?pr ?po ?pc - position)
    :precondition (and (compose ?r ?o ?c) (on ?r ?pr) (on ?o ?po)
                       (belongs-to ?pc ?c transfer)
                       (connection ?pr ?pc) (connection ?po ?pc))
    :effect (and (not (on ?r ?pr)) (not (on ?o ?po)) (on ?c ?pc)))

  (:action place
    :parameters (?r - robot ?o - obj ?c - robot ?pc ?pr ?po - position)
    :precondition (and (compose ?r ?o ?c) (on ?c ?pc)
                       (belongs-to ?pr ?r grasp-placement) (belongs-to ?po ?o placement)
                       (connection ?pc ?pr) (connection ?pc ?po))
    :effect (and (not (on ?c ?pc)) (on ?r ?pr) (on ?o ?po)))

  (:action get-the-key
    :parameters (?r - robot ?p - position)
    :precondition (and (on ?r ?p) (is-specific-pos ?p key-position))
    :effect (have-magnetic-key ?r))

  (:action open-door
    :parameters (?r - robot ?p - position ?d - door)
    :precondition (and (on ?r ?p) (is-specific-pos ?p door-position) (have-magnetic-key ?r))
    :effect (door-open ?d))
)
