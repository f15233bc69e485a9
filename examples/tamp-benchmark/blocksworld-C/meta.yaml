# blocksworld instance C of the TAMP benchmark (problem 2): the tower c on b on a, block a on the
# table or on either tray. Block a starts on the table, so its start is one more option of its
# goal (docs/links-format.md, "Generating basic problems"). `asymov generate meta.yaml` writes
# domain.pddl, problem.pddl and problem.links.yaml.
asymov_meta: 1
name: blocksworld-c
world: world.yaml
domain: domain.pddl
problem: problem.pddl
links: problem.links.yaml
robots: [pr2]
objects:
  - name: block_a
    goal:
      any-of:
        - {name: table, at: {on: table/sssp-0}}
        - {name: blue, at: {on: blue_tray/sssp-0}}
        - {name: red, at: {on: red_tray/sssp-0}}
  - name: block_b
    goal: {on: block_a/sssp-0}
  - name: block_c
    goal: {on: block_b/sssp-0}
