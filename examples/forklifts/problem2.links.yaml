# aSyMov's problem 2 (format: docs/links-format.md): problem 1's links for world-door.yaml, the key
# and door positions, and the door as an obstacle while it is closed.
asymov_links: 1
world: world-door.yaml
domain: domain-door.pddl
problem: problem2.pddl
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
  - {name: flat-box-goal, entity: flat-box, road: placement, at: {region: {min: [-4.6, -3.0], max: [-3.4, -2.0]}, on: floor}}
  - {name: flat-box-aside, entity: flat-box, road: placement, at: any}
  - {name: flat-box-on-sill, entity: flat-box, road: placement, at: {on: window-sill/top}}
  - {name: big-box-start, entity: big-box, road: placement, at: initial}
  - {name: big-box-aside, entity: big-box, road: placement, at: any}
  - {name: forklift-1-at-key, entity: forklift-1, road: transit, at: {region: {min: [-6.5, -3.0], max: [-5.5, -2.0]}}}
  - {name: forklift-1-at-door, entity: forklift-1, road: transit, at: {region: {min: [-2.6, 1.95], max: [-1.8, 2.55], yaw: [-0.4, 0.4]}}}
  - {name: forklift-2-at-key, entity: forklift-2, road: transit, at: {region: {min: [-6.5, -3.0], max: [-5.5, -2.0]}}}
  - {name: forklift-2-at-door, entity: forklift-2, road: transit, at: {region: {min: [1.8, 1.95], max: [2.6, 2.55], yaw: [2.74, -2.74]}}}
effects:
  - {fact: (door-open door-1), obstacle: door-1, present-while: false}
