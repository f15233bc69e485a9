# Written by benchmarks/kept-roadmaps/make_goals.py from problem1.links.yaml (format: docs/links-format.md).
asymov_links: 1
world: ../../../examples/forklifts/world.yaml
domain: ../../../examples/forklifts/domain.pddl
problem: ../../../examples/forklifts/problem1.pddl
compositions:
  - {name: forklift-1-with-flat-box, robot: forklift-1, object: flat-box}
  - {name: forklift-1-with-big-box, robot: forklift-1, object: big-box}
  - {name: forklift-2-with-flat-box, robot: forklift-2, object: flat-box}
  - {name: forklift-2-with-big-box, robot: forklift-2, object: big-box}
positions:
  - {name: forklift-1-start, entity: forklift-1, road: transit, at: initial}
  - {name: forklift-1-at-flat-box, entity: forklift-1, road: grasp-placement, at: {grasp-placement: flat-box}}
  - {name: forklift-1-with-flat-box-put, entity: forklift-1-with-flat-box, road: grasp-placement, at: {grasp-placement: flat-box}}
  - {name: forklift-1-with-flat-box-carry, entity: forklift-1-with-flat-box, road: transfer, at: any}
  - {name: forklift-1-at-big-box, entity: forklift-1, road: grasp-placement, at: {grasp-placement: big-box}}
  - {name: forklift-1-with-big-box-put, entity: forklift-1-with-big-box, road: grasp-placement, at: {grasp-placement: big-box}}
  - {name: forklift-1-with-big-box-carry, entity: forklift-1-with-big-box, road: transfer, at: any}
  - {name: forklift-2-start, entity: forklift-2, road: transit, at: initial}
  - {name: forklift-2-at-flat-box, entity: forklift-2, road: grasp-placement, at: {grasp-placement: flat-box}}
  - {name: forklift-2-with-flat-box-put, entity: forklift-2-with-flat-box, road: grasp-placement, at: {grasp-placement: flat-box}}
  - {name: forklift-2-with-flat-box-carry, entity: forklift-2-with-flat-box, road: transfer, at: any}
  - {name: forklift-2-at-big-box, entity: forklift-2, road: grasp-placement, at: {grasp-placement: big-box}}
  - {name: forklift-2-with-big-box-put, entity: forklift-2-with-big-box, road: grasp-placement, at: {grasp-placement: big-box}}
  - {name: forklift-2-with-big-box-carry, entity: forklift-2-with-big-box, road: transfer, at: any}
  - {name: flat-box-start, entity: flat-box, road: placement, at: initial}
  - {name: flat-box-goal, entity: flat-box, road: placement, at: {region: {min: [5.8, -2.1], max: [7.0, -1.1]}, on: floor}}
  - {name: flat-box-aside, entity: flat-box, road: placement, at: any}
  - {name: flat-box-on-sill, entity: flat-box, road: placement, at: {on: window-sill/top}}
  - {name: big-box-start, entity: big-box, road: placement, at: initial}
  - {name: big-box-aside, entity: big-box, road: placement, at: any}
