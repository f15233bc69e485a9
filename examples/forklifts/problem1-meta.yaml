# aSyMov's problem 1 as a meta-description: bring the flat-box from room B to its goal area in
# room A; the big-box stands in the passage. `asymov generate problem1-meta.yaml` writes
# domain.pddl, problem1.pddl and problem1.links.yaml (format: docs/links-format.md).
asymov_meta: 1
name: forklifts-problem1
world: world.yaml
domain: domain.pddl
problem: problem1.pddl
links: problem1.links.yaml
robots: [forklift-1, forklift-2]
objects:
  - name: flat-box
    goal: {region: {min: [-4.6, -3.0], max: [-3.4, -2.0]}, on: floor}
    placements:
      - {name: flat-box-on-sill, at: {on: window-sill/top}}   # the hand-over through the window
  - name: big-box
