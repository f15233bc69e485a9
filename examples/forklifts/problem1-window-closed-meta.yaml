# Problem 1 with the window walled up (world-no-window.yaml): the big-box must be moved aside.
# `asymov generate problem1-window-closed-meta.yaml` writes domain.pddl,
# problem1-window-closed.pddl and problem1-window-closed.links.yaml.
asymov_meta: 1
name: forklifts-problem1-window-closed
world: world-no-window.yaml
domain: domain.pddl
problem: problem1-window-closed.pddl
links: problem1-window-closed.links.yaml
robots: [forklift-1, forklift-2]
objects:
  - name: flat-box
    goal: {region: {min: [-4.6, -3.0], max: [-3.4, -2.0]}, on: floor}
  - name: big-box
