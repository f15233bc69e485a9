; aSyMov's problem 2: bring the flat-box to its goal in room A; a locked door closes the passage.
; The magnetic key is picked up at key-position (room A), the door opened from door-position.
; Written from the generated problem 1 plus the key and door positions; links: problem2.links.yaml.
(define (problem forklifts-problem2)
  (:domain forklifts-door)
  (:objects
    forklift-1 forklift-2 forklift-1-with-flat-box forklift-1-with-big-box forklift-2-with-flat-box forklift-2-with-big-box - robot
    flat-box big-box - obj
    forklift-1-start - position
    forklift-1-at-flat-box - position
    forklift-1-with-flat-box-put - position
    forklift-1-with-flat-box-carry - position
    forklift-1-at-big-box - position
    forklift-1-with-big-box-put - position
    forklift-1-with-big-box-carry - position
    forklift-2-start - position
    forklift-2-at-flat-box - position
    forklift-2-with-flat-box-put - position
    forklift-2-with-flat-box-carry - position
    forklift-2-at-big-box - position
    forklift-2-with-big-box-put - position
    forklift-2-with-big-box-carry - position
    flat-box-start - position
    flat-box-goal - position
    flat-box-aside - position
    flat-box-on-sill - position
    big-box-start - position
    big-box-aside - position
    forklift-1-at-key - position
    forklift-1-at-door - position
    forklift-2-at-key - position
    forklift-2-at-door - position
    door-1 - door
  )
  (:init
    (compose forklift-1 flat-box forklift-1-with-flat-box)
    (compose forklift-1 big-box forklift-1-with-big-box)
    (compose forklift-2 flat-box forklift-2-with-flat-box)
    (compose forklift-2 big-box forklift-2-with-big-box)
    (belongs-to forklift-1-start forklift-1 transit)
    (belongs-to forklift-1-at-flat-box forklift-1 grasp-placement)
    (belongs-to forklift-1-with-flat-box-put forklift-1-with-flat-box grasp-placement)
    (belongs-to forklift-1-with-flat-box-carry forklift-1-with-flat-box transfer)
    (belongs-to forklift-1-at-big-box forklift-1 grasp-placement)
    (belongs-to forklift-1-with-big-box-put forklift-1-with-big-box grasp-placement)
    (belongs-to forklift-1-with-big-box-carry forklift-1-with-big-box transfer)
    (belongs-to forklift-2-start forklift-2 transit)
    (belongs-to forklift-2-at-flat-box forklift-2 grasp-placement)
    (belongs-to forklift-2-with-flat-box-put forklift-2-with-flat-box grasp-placement)
    (belongs-to forklift-2-with-flat-box-carry forklift-2-with-flat-box transfer)
    (belongs-to forklift-2-at-big-box forklift-2 grasp-placement)
    (belongs-to forklift-2-with-big-box-put forklift-2-with-big-box grasp-placement)
    (belongs-to forklift-2-with-big-box-carry forklift-2-with-big-box transfer)
    (belongs-to flat-box-start flat-box placement)
    (belongs-to flat-box-goal flat-box placement)
    (belongs-to flat-box-aside flat-box placement)
    (belongs-to flat-box-on-sill flat-box placement)
    (belongs-to big-box-start big-box placement)
    (belongs-to big-box-aside big-box placement)
    (is-specific-pos forklift-1-start init)
    (is-specific-pos forklift-2-start init)
    (is-specific-pos flat-box-start init)
    (is-specific-pos flat-box-goal goal)
    (is-specific-pos big-box-start init)
    (path forklift-1-with-flat-box-put forklift-1-with-flat-box-carry)
    (path forklift-1-with-flat-box-carry forklift-1-with-flat-box-put)
    (path forklift-1-with-big-box-put forklift-1-with-big-box-carry)
    (path forklift-1-with-big-box-carry forklift-1-with-big-box-put)
    (path forklift-1-start forklift-1-at-flat-box)
    (path forklift-1-at-flat-box forklift-1-start)
    (path forklift-1-start forklift-1-at-big-box)
    (path forklift-1-at-big-box forklift-1-start)
    (path forklift-1-at-flat-box forklift-1-at-big-box)
    (path forklift-1-at-big-box forklift-1-at-flat-box)
    (path forklift-2-with-flat-box-put forklift-2-with-flat-box-carry)
    (path forklift-2-with-flat-box-carry forklift-2-with-flat-box-put)
    (path forklift-2-with-big-box-put forklift-2-with-big-box-carry)
    (path forklift-2-with-big-box-carry forklift-2-with-big-box-put)
    (path forklift-2-start forklift-2-at-flat-box)
    (path forklift-2-at-flat-box forklift-2-start)
    (path forklift-2-start forklift-2-at-big-box)
    (path forklift-2-at-big-box forklift-2-start)
    (path forklift-2-at-flat-box forklift-2-at-big-box)
    (path forklift-2-at-big-box forklift-2-at-flat-box)
    (connection forklift-1-at-flat-box forklift-1-with-flat-box-carry)
    (connection forklift-1-with-flat-box-put forklift-1-at-flat-box)
    (connection forklift-1-at-big-box forklift-1-with-big-box-carry)
    (connection forklift-1-with-big-box-put forklift-1-at-big-box)
    (connection forklift-2-at-flat-box forklift-2-with-flat-box-carry)
    (connection forklift-2-with-flat-box-put forklift-2-at-flat-box)
    (connection forklift-2-at-big-box forklift-2-with-big-box-carry)
    (connection forklift-2-with-big-box-put forklift-2-at-big-box)
    (connection flat-box-start forklift-1-with-flat-box-carry)
    (connection forklift-1-with-flat-box-put flat-box-start)
    (connection flat-box-goal forklift-1-with-flat-box-carry)
    (connection forklift-1-with-flat-box-put flat-box-goal)
    (connection flat-box-aside forklift-1-with-flat-box-carry)
    (connection forklift-1-with-flat-box-put flat-box-aside)
    (connection flat-box-on-sill forklift-1-with-flat-box-carry)
    (connection forklift-1-with-flat-box-put flat-box-on-sill)
    (connection flat-box-start forklift-2-with-flat-box-carry)
    (connection forklift-2-with-flat-box-put flat-box-start)
    (connection flat-box-goal forklift-2-with-flat-box-carry)
    (connection forklift-2-with-flat-box-put flat-box-goal)
    (connection flat-box-aside forklift-2-with-flat-box-carry)
    (connection forklift-2-with-flat-box-put flat-box-aside)
    (connection flat-box-on-sill forklift-2-with-flat-box-carry)
    (connection forklift-2-with-flat-box-put flat-box-on-sill)
    (connection big-box-start forklift-1-with-big-box-carry)
    (connection forklift-1-with-big-box-put big-box-start)
    (connection big-box-aside forklift-1-with-big-box-carry)
    (connection forklift-1-with-big-box-put big-box-aside)
    (connection big-box-start forklift-2-with-big-box-carry)
    (connection forklift-2-with-big-box-put big-box-start)
    (connection big-box-aside forklift-2-with-big-box-carry)
    (connection forklift-2-with-big-box-put big-box-aside)
    (belongs-to forklift-1-at-key forklift-1 transit)
    (is-specific-pos forklift-1-at-key key-position)
    (belongs-to forklift-1-at-door forklift-1 transit)
    (is-specific-pos forklift-1-at-door door-position)
    (belongs-to forklift-2-at-key forklift-2 transit)
    (is-specific-pos forklift-2-at-key key-position)
    (belongs-to forklift-2-at-door forklift-2 transit)
    (is-specific-pos forklift-2-at-door door-position)
    (path forklift-1-at-key forklift-1-start)
    (path forklift-1-start forklift-1-at-key)
    (path forklift-1-at-key forklift-1-at-flat-box)
    (path forklift-1-at-flat-box forklift-1-at-key)
    (path forklift-1-at-key forklift-1-at-big-box)
    (path forklift-1-at-big-box forklift-1-at-key)
    (path forklift-1-at-door forklift-1-start)
    (path forklift-1-start forklift-1-at-door)
    (path forklift-1-at-door forklift-1-at-flat-box)
    (path forklift-1-at-flat-box forklift-1-at-door)
    (path forklift-1-at-door forklift-1-at-big-box)
    (path forklift-1-at-big-box forklift-1-at-door)
    (path forklift-1-at-door forklift-1-at-key)
    (path forklift-1-at-key forklift-1-at-door)
    (path forklift-2-at-key forklift-2-start)
    (path forklift-2-start forklift-2-at-key)
    (path forklift-2-at-key forklift-2-at-flat-box)
    (path forklift-2-at-flat-box forklift-2-at-key)
    (path forklift-2-at-key forklift-2-at-big-box)
    (path forklift-2-at-big-box forklift-2-at-key)
    (path forklift-2-at-door forklift-2-start)
    (path forklift-2-start forklift-2-at-door)
    (path forklift-2-at-door forklift-2-at-flat-box)
    (path forklift-2-at-flat-box forklift-2-at-door)
    (path forklift-2-at-door forklift-2-at-big-box)
    (path forklift-2-at-big-box forklift-2-at-door)
    (path forklift-2-at-door forklift-2-at-key)
    (path forklift-2-at-key forklift-2-at-door)
    (on forklift-1 forklift-1-start)
    (on forklift-2 forklift-2-start)
    (on flat-box flat-box-start)
    (on big-box big-box-start)
  )
  (:goal (and
    (on flat-box flat-box-goal))))
