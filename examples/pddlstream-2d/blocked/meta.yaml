# PDDLStream's `blocked`: a wholly inside red (x 0.5 .. 1.0): its frame (bottom centre) within
# x 0.6 .. 0.9. b (at 0.75) and c have no goal: they only have to be out of the way, and b must
# be: a fits on neither side of it. The gantry ends where it started.
# `asymov generate meta.yaml` writes domain.pddl, problem.pddl and problem.links.yaml.
asymov_meta: 1
name: pddlstream-2d-blocked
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
  - name: c
