# PDDLStream's `tight`: a and b wholly inside red (x 0.5 .. 1.0): their frames (bottom centres)
# within x 0.6 .. 0.9; side by side they leave 0.1 m. The gantry ends where it started.
# `asymov generate meta.yaml` writes domain.pddl, problem.pddl and problem.links.yaml.
asymov_meta: 1
name: pddlstream-2d-tight
world: world.yaml
domain: domain.pddl
problem: problem.pddl
links: problem.links.yaml
robots:
  - {name: r0, goal: {configuration: {x: -0.5, z: 0.6}}}
objects:
  - name: a
    goal: {region: {min: [0.6, -0.01], max: [0.9, 0.01]}, on: ground}
  - name: b
    goal: {region: {min: [0.6, -0.01], max: [0.9, 0.01]}, on: ground}
