# The links of the PR2 two-tables problem (docs/links-format.md).
asymov_links: 1
world: world.yaml
domain: domain.pddl
problem: problem.pddl
# The base roams with both arms tucked (the world's `moves: base`, the arms at their initial
# values); an arm reaches a box with the base still (`reach`) and carries it tucked, its
# initial values (no `carry` key: the tuck is also the carry, see geometry.md). Each box's
# side grasp family has 4 members per gripper: pr2-a has 4 transfer roadmaps, pr2-ab 16.
compositions:
  - {name: pr2-a, robot: pr2, object: box-a, grasps: [right-side-0, right-side-1, right-side-2, right-side-3], reach: right_arm}
  - {name: pr2-ab, robot: pr2-a, object: box-b, grasps: [left-side-0, left-side-1, left-side-2, left-side-3], reach: left_arm}
positions:
  - {name: pr2-start, entity: pr2, road: transit, at: initial}
  - {name: pr2-at-a, entity: pr2, road: grasp-placement, at: {grasp-placement: box-a}}
  - {name: pr2-a-put, entity: pr2-a, road: grasp-placement, at: {grasp-placement: box-a}}
  - {name: pr2-a-carry, entity: pr2-a, road: transfer, at: any}
  - {name: pr2-a-at-b, entity: pr2-a, road: grasp-placement, at: {grasp-placement: box-b}}
  - {name: pr2-ab-put, entity: pr2-ab, road: grasp-placement, at: {grasp-placement: box-b}}
  - {name: pr2-ab-carry, entity: pr2-ab, road: transfer, at: any}
  - {name: a-start, entity: box-a, road: placement, at: initial}
  - {name: a-goal, entity: box-a, road: placement, at: {on: table-2}}
  - {name: b-start, entity: box-b, road: placement, at: initial}
  - {name: b-goal, entity: box-b, road: placement, at: {on: table-2}}
