# Problem 1 with the big-box fixed in place (no forklift can pick it): the only way is the
# hand-over through the window. `asymov generate problem1-big-box-fixed-meta.yaml` writes
# domain.pddl, problem1-big-box-fixed.pddl and problem1-big-box-fixed.links.yaml.
asymov_meta: 1
name: forklifts-problem1-big-box-fixed
world: world.yaml
domain: domain.pddl
problem: problem1-big-box-fixed.pddl
links: problem1-big-box-fixed.links.yaml
robots: [forklift-1, forklift-2]
objects:
  - name: flat-box
    goal: {region: {min: [-4.6, -3.0], max: [-3.4, -2.0]}, on: floor}
    placements:
      - {name: flat-box-on-sill, at: {on: window-sill/top}}
  - name: big-box
    movable: false
