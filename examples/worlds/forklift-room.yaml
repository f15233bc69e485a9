# Two rooms separated by a wall with a passage (a door opening) and a window, one forklift and
# a crate on a pallet. Format: docs/world-format.md. Units: metres and radians.
#
#   y
#   ^   room A (x < 0)        wall (x = 0)        room B (x > 0)
#   |                          | passage: y in [1.5, 3.0], floor to ceiling
#   |                          | window:  y in [-2.5, -1.0], z in [0.9, 1.5]
#   +------> x
asymov_world: 1
name: forklift-room
units: {length: m, angle: rad}
workspace: {min: [-8, -4, 0], max: [8, 4, 3]}

static:
  - name: floor
    collides: false                  # drawn, and a support surface; things resting on it touch it
    color: [0.85, 0.85, 0.8]
    shapes:
      - box: {size: [16, 8, 0.02]}
        pose: {xyz: [0, 0, -0.01]}

  - name: outer-walls
    color: [0.75, 0.75, 0.75]
    shapes:
      - {name: west,  box: {size: [0.2, 8, 2.5]},  pose: {xyz: [-7.9, 0, 1.25]}}
      - {name: east,  box: {size: [0.2, 8, 2.5]},  pose: {xyz: [7.9, 0, 1.25]}}
      - {name: south, box: {size: [15.6, 0.2, 2.5]}, pose: {xyz: [0, -3.9, 1.25]}}
      - {name: north, box: {size: [15.6, 0.2, 2.5]}, pose: {xyz: [0, 3.9, 1.25]}}

  # The middle wall, built around its two openings.
  - name: wall
    color: [0.6, 0.6, 0.65]
    shapes:
      - {name: south,        box: {size: [0.2, 1.0, 2.5]}, pose: {xyz: [0, -3.3, 1.25]}}   # y -3.8 .. -2.8
      - {name: window-left,  box: {size: [0.2, 0.3, 2.5]}, pose: {xyz: [0, -2.65, 1.25]}}  # y -2.8 .. -2.5
      - {name: under-window, box: {size: [0.2, 1.5, 0.9]}, pose: {xyz: [0, -1.75, 0.45]}}  # z 0 .. 0.9
      - {name: over-window,  box: {size: [0.2, 1.5, 1.0]}, pose: {xyz: [0, -1.75, 2.0]}}   # z 1.5 .. 2.5
      - {name: middle,       box: {size: [0.2, 2.5, 2.5]}, pose: {xyz: [0, 0.25, 1.25]}}   # y -1.0 .. 1.5
      - {name: north,        box: {size: [0.2, 0.8, 2.5]}, pose: {xyz: [0, 3.4, 1.25]}}    # y 3.0 .. 3.8

  - name: shelf                      # furniture in room B, its top 0.8 m above the floor
    pose: {xyz: [5.5, -2.5, 0]}
    color: "#8b5a2b"
    shapes:
      - {name: top, box: {size: [1.6, 1.2, 0.05]}, pose: {xyz: [0, 0, 0.775]}}
      - {box: {size: [0.1, 1.2, 0.75]}, pose: {xyz: [-0.75, 0, 0.375]}}
      - {box: {size: [0.1, 1.2, 0.75]}, pose: {xyz: [0.75, 0, 0.375]}}
    surfaces:
      - {name: top, pose: {xyz: [0, 0, 0.8]}, size: [1.6, 1.2]}

models:
  # A forklift: planar base (x, y, yaw), a fixed mast, a fork carriage lifted along the mast.
  # Its base frame is on the floor at the centre of the chassis, x pointing to the forks.
  - name: forklift
    links:
      - name: chassis
        shapes:
          - {name: body, box: {size: [1.2, 0.8, 0.5]}, pose: {xyz: [0, 0, 0.3]}}
          - {name: cab,  box: {size: [0.5, 0.7, 0.9]}, pose: {xyz: [-0.25, 0, 1.0]}}
      - name: mast
        shapes:
          - box: {size: [0.1, 0.7, 2.0]}
            pose: {xyz: [0, 0, 1.05]}
      - name: forks
        color: [0.3, 0.3, 0.3]
        shapes:
          - {name: carriage, box: {size: [0.05, 0.7, 0.4]}, pose: {xyz: [0.025, 0, 0.2]}}
          - {name: left-tine,  box: {size: [1.2, 0.12, 0.05]}, pose: {xyz: [0.65, 0.25, 0.025]}}
          - {name: right-tine, box: {size: [1.2, 0.12, 0.05]}, pose: {xyz: [0.65, -0.25, 0.025]}}
    joints:
      - {name: base, type: planar, parent: world, child: chassis}     # limits: the workspace
      - {name: mast, type: fixed, parent: chassis, child: mast, origin: {xyz: [0.65, 0, 0]}}
      - name: lift
        type: prismatic
        parent: mast
        child: forks
        origin: {xyz: [0.05, 0, 0.1]}   # the tines' bottom is 0.1 m above the floor at lift 0
        axis: [0, 0, 1]
        limits: [0, 1.4]
    frames:
      # On top of the tines, half-way along them: a load rests here.
      - {name: fork, link: forks, pose: {xyz: [0.65, 0, 0.05]}}

robots:
  - name: forklift-1
    model: forklift
    color: "#e08a1e"
    initial: {base: [-5, 0, 0], lift: 0}

objects:
  # A crate on a pallet. Its frame is at the bottom centre of the pallet; the tines slide
  # between the runners (y = 0 and y = +-0.4) and lift the crate by its bottom (z = 0.17).
  - name: box
    base: free
    color: [0.6, 0.42, 0.2]
    shapes:
      - {name: runner-left,   box: {size: [0.8, 0.1, 0.17]}, pose: {xyz: [0, 0.4, 0.085]}}
      - {name: runner-middle, box: {size: [0.8, 0.1, 0.17]}, pose: {xyz: [0, 0, 0.085]}}
      - {name: runner-right,  box: {size: [0.8, 0.1, 0.17]}, pose: {xyz: [0, -0.4, 0.085]}}
      - {name: crate,         box: {size: [0.8, 0.9, 0.5]},  pose: {xyz: [0, 0, 0.42]}}
    pose: {xyz: [-2, -2, 0]}
    # Each grasp's approach (docs/world-format.md): the forks come in along the fork frame's x
    # axis, so the approach node backs the forklift off 1.3 m along -x; the tines may touch the
    # load while the fork frame is within 1.5 m and 0.2 rad of the grasp.
    grasps:
      - name: on-forks
        frame: fork
        pose: {xyz: [0, 0, -0.17]}
        approach: {direction: [-1, 0, 0], distance: 1.3, touch_links: [forks], radius: 1.5, max_angle: 0.2}
    placements:
      - {on: floor, offset: {xyz: [0, 0, 0]}}
      - {on: shelf, offset: {xyz: [0, 0, 0.001]}}   # 1 mm above: resting contact would count as collision
