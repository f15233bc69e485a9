# Towers of Hanoi with 4 discs (our instance after the TAMP benchmark's problem 1): the tower from
# peg1 to peg3, one disc at a time, never a disc on a smaller one; a peg holds one disc directly
# (a spot), the others rest on discs. As hanoi3's meta.yaml, with disc4 at the bottom.
# `asymov generate meta.yaml` writes domain.pddl, problem.pddl and problem.links.yaml.
asymov_meta: 1
name: hanoi4
world: world.yaml
domain: domain.pddl
problem: problem.pddl
links: problem.links.yaml
robots: [{name: pr2, hands: [r_gripper]}]   # the right gripper only (the torso moves the left one too)
spots: [peg1/sssp-0, peg2/sssp-0, peg3/sssp-0]
objects:
  - name: disc4
    goal: {on: peg3/sssp-0}
    aside: {on: [peg1/sssp-0, peg2/sssp-0, peg3/sssp-0]}   # on a peg, never the table
    never-on: [disc1, disc2, disc3]
  - name: disc3
    goal: {on: disc4/sssp-0}
    aside: {on: [peg1/sssp-0, peg2/sssp-0, peg3/sssp-0]}   # on a peg, never the table
    never-on: [disc1, disc2]
  - name: disc2
    goal: {on: disc3/sssp-0}
    aside: {on: [peg1/sssp-0, peg2/sssp-0, peg3/sssp-0, disc4/sssp-0]}   # on a peg or a larger disc, never the table
    never-on: [disc1]
  - name: disc1
    goal: {on: disc2/sssp-0}
    aside: {on: [peg1/sssp-0, peg2/sssp-0, peg3/sssp-0, disc3/sssp-0, disc4/sssp-0]}   # on a peg or a larger disc, never the table
