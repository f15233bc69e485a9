# PDDLStream's `mirror`: a ends at x 0.2 (its frame, the bottom centre, within 1 mm of that
# pose), the mirror image of where it starts; both gantries end where they started.
# `asymov generate meta.yaml` writes domain.pddl, problem.pddl and problem.links.yaml.
asymov_meta: 1
name: pddlstream-2d-mirror
world: world.yaml
domain: domain.pddl
problem: problem.pddl
links: problem.links.yaml
robots:
  - {name: r0, goal: {configuration: {x: -0.5, z: 0.6}}}
  - {name: r1, goal: {configuration: {x: 0.5, z: 0.6}}}
objects:
  - name: a
    goal: {pose: {xyz: [0.2, 0, 0.001]}, tolerance: 0.001}
