# The Panda builds the tower a, b, c at the table's left; c starts on a, so it must go first.
# `asymov generate meta.yaml` writes domain.pddl, problem.pddl and problem.links.yaml
# (docs/links-format.md, "Generating basic problems").
asymov_meta: 1
name: panda-stack
world: world.yaml
domain: domain.pddl
problem: problem.pddl
links: problem.links.yaml
robots: [panda]
objects:
  - name: block-a
    goal: {region: {min: [0.5, 0.2], max: [0.6, 0.3]}, on: table}
  - name: block-b
    goal: {on: block-a}
  - name: block-c
    goal: {on: block-b}
