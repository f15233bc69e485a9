# Problem 1 with an unreachable goal: the flat-box's goal is inside the closet of room A, which
# has no way in. Symbolically solvable, geometrically impossible: the hybrid planner must stop
# within its time limit and say why. `asymov generate problem1-unreachable-meta.yaml` writes
# domain.pddl, problem1-unreachable.pddl and problem1-unreachable.links.yaml.
asymov_meta: 1
name: forklifts-problem1-unreachable
world: world.yaml
domain: domain.pddl
problem: problem1-unreachable.pddl
links: problem1-unreachable.links.yaml
robots: [forklift-1, forklift-2]
objects:
  - name: flat-box
    goal: {pose: {xyz: [-6.7, 3.05, 0]}, tolerance: 0.05}
    placements:
      - {name: flat-box-on-sill, at: {on: window-sill/top}}
  - name: big-box
