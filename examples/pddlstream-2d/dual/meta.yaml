# PDDLStream's `dual`: a and b each wholly inside red (x -1.0 .. -0.85) or green (x 0.5 .. 1.0):
# a goal with two options per block. A block's frame (bottom centre) is 0.1 m from either side,
# so wholly inside green is a frame within x 0.6 .. 0.9 and wholly inside red a frame within
# x -0.9 .. -0.95: none, since red is narrower than a block. `asymov generate` leaves out an
# option whose region is empty (a comment in problem.pddl says so), and keeps a disjunction of
# the others: here green alone. The gantry ends where it started.
# `asymov generate meta.yaml` writes domain.pddl, problem.pddl and problem.links.yaml.
asymov_meta: 1
name: pddlstream-2d-dual
world: world.yaml
domain: domain.pddl
problem: problem.pddl
links: problem.links.yaml
robots:
  - {name: r0, goal: {configuration: {x: -0.5, z: 0.6}}}
objects:
  - name: a
    goal:
      any-of:
        - {name: red, at: {region: {min: [-0.9, -0.01], max: [-0.95, 0.01]}, on: ground}}
        - {name: green, at: {region: {min: [0.6, -0.01], max: [0.9, 0.01]}, on: ground}}
  - name: b
    goal:
      any-of:
        - {name: red, at: {region: {min: [-0.9, -0.01], max: [-0.95, 0.01]}, on: ground}}
        - {name: green, at: {region: {min: [0.6, -0.01], max: [0.9, 0.01]}, on: ground}}
