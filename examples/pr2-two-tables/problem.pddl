; The PR2 takes box-a in its right gripper, then box-b in its left one while the right holds
; box-a (the composition pr2-ab is built on pr2-a), carries both through the doorway and leaves
; them on table-2, box-b first (a composition leaves the load it took last). Links:
; problem.links.yaml; domain: asymov generate's basic domain.
(define (problem pr2-two-tables)
  (:domain asymov-basic)
  (:objects
    pr2 pr2-a pr2-ab - robot
    box-a box-b - obj
    pr2-start pr2-at-a pr2-a-put pr2-a-carry pr2-a-at-b pr2-ab-put pr2-ab-carry
    a-start a-goal b-start b-goal - position)
  (:init
    (compose pr2 box-a pr2-a)
    (compose pr2-a box-b pr2-ab)
    (belongs-to pr2-start pr2 transit)
    (belongs-to pr2-at-a pr2 grasp-placement)
    (belongs-to pr2-a-put pr2-a grasp-placement)
    (belongs-to pr2-a-carry pr2-a transfer)
    (belongs-to pr2-a-at-b pr2-a grasp-placement)
    (belongs-to pr2-ab-put pr2-ab grasp-placement)
    (belongs-to pr2-ab-carry pr2-ab transfer)
    (belongs-to a-start box-a placement)
    (belongs-to a-goal box-a placement)
    (belongs-to b-start box-b placement)
    (belongs-to b-goal box-b placement)
    (is-specific-pos pr2-start init)
    (is-specific-pos a-start init)
    (is-specific-pos b-start init)
    (path pr2-start pr2-at-a)
    (path pr2-at-a pr2-start)
    (path pr2-a-carry pr2-a-at-b)
    (path pr2-a-at-b pr2-a-carry)
    (path pr2-a-carry pr2-a-put)
    (path pr2-a-put pr2-a-carry)
    (path pr2-a-at-b pr2-a-put)
    (path pr2-ab-carry pr2-ab-put)
    (path pr2-ab-put pr2-ab-carry)
    (connection pr2-at-a pr2-a-carry)
    (connection a-start pr2-a-carry)
    (connection pr2-a-put pr2-at-a)
    (connection pr2-a-put a-goal)
    (connection pr2-a-at-b pr2-ab-carry)
    (connection b-start pr2-ab-carry)
    (connection pr2-ab-put pr2-a-at-b)
    (connection pr2-ab-put b-goal)
    (on pr2 pr2-start)
    (on box-a a-start)
    (on box-b b-start))
  (:goal (and (on box-a a-goal) (on box-b b-goal))))
