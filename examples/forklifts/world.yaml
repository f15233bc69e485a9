# aSyMov's section 6 scene (Cambon, Gravot, Alami 2003): two rooms separated by a wall with a
# passage and a window, furniture, two identical forklifts and two boxes. Format:
# docs/world-format.md; units metres and radians. See README.md in this folder for the layout.
#
#   y
#   ^   room A (x < 0)            wall (x = 0)            room B (x > 0)
#   |   closet (x < -5.6, y > 2.2) | passage: y in [1.5, 3.0], floor to ceiling
#   |                              | window:  y in [-2.5, -1.0], z in [0.9, 1.5], sill at z 0.9
#   +------> x
# Variant: the big-box stands in the passage.
asymov_world: 1
name: forklifts
units: {length: m, angle: rad}
workspace: {min: [-8, -4, 0], max: [8, 4, 3]}

static:
  - name: floor
    collides: false
    color: [0.85, 0.85, 0.8]
    shapes: [{box: {size: [16, 8, 0.02]}, pose: {xyz: [0, 0, -0.01]}}]

  - name: outer-walls
    color: [0.75, 0.75, 0.75]
    shapes:
      - {name: west,  box: {size: [0.2, 8, 2.5]},    pose: {xyz: [-7.9, 0, 1.25]}}
      - {name: east,  box: {size: [0.2, 8, 2.5]},    pose: {xyz: [7.9, 0, 1.25]}}
      - {name: south, box: {size: [15.6, 0.2, 2.5]}, pose: {xyz: [0, -3.9, 1.25]}}
      - {name: north, box: {size: [15.6, 0.2, 2.5]}, pose: {xyz: [0, 3.9, 1.25]}}

  # The middle wall (x in [-0.1, 0.1]), built around its openings.
  - name: wall
    color: [0.6, 0.6, 0.65]
    shapes:
      - {name: south,        box: {size: [0.2, 1.3, 2.5]}, pose: {xyz: [0, -3.15, 1.25]}}  # y -3.8 .. -2.5
      - {name: under-window, box: {size: [0.2, 1.5, 0.9]}, pose: {xyz: [0, -1.75, 0.45]}}  # z 0 .. 0.9
      - {name: over-window,  box: {size: [0.2, 1.5, 1.0]}, pose: {xyz: [0, -1.75, 2.0]}}   # z 1.5 .. 2.5
      - {name: middle,       box: {size: [0.2, 2.5, 2.5]}, pose: {xyz: [0, 0.25, 1.25]}}   # y -1.0 .. 1.5
      - {name: north,        box: {size: [0.2, 0.8, 2.5]}, pose: {xyz: [0, 3.4, 1.25]}}    # y 3.0 .. 3.8

  # The window sill: a slab through the window, sticking out 0.4 m on both sides of the wall. Its
  # top (z 0.9) is a support surface; the surface rectangle is small (the flat-box's frame rests
  # near the middle of the window), the slab itself is 1.0 m long and as wide as the window.
  - name: window-sill
    color: [0.55, 0.45, 0.35]
    shapes: [{box: {size: [1.0, 1.5, 0.05]}, pose: {xyz: [0, -1.75, 0.875]}}]
    surfaces:
      - {name: top, pose: {xyz: [0, -1.75, 0.9]}, size: [0.2, 0.3]}

  # Furniture. Room A: a table, and a closet in the north-west corner with no way in.
  - name: table
    color: "#8b5a2b"
    pose: {xyz: [-6.6, 0.6, 0]}
    shapes:
      - {name: top, box: {size: [1.2, 0.8, 0.05]}, pose: {xyz: [0, 0, 0.725]}}
      - {box: {size: [1.1, 0.7, 0.7]}, pose: {xyz: [0, 0, 0.35]}}
  - name: closet
    color: [0.7, 0.65, 0.55]
    shapes:
      - {name: south, box: {size: [2.3, 0.1, 2.5]}, pose: {xyz: [-6.65, 2.25, 1.25]}}   # y 2.2 .. 2.3
      - {name: east,  box: {size: [0.1, 1.6, 2.5]}, pose: {xyz: [-5.55, 3.0, 1.25]}}    # x -5.6 .. -5.5
  # Room B: a shelf.
  - name: shelf
    color: "#8b5a2b"
    pose: {xyz: [5.5, 2.9, 0]}
    shapes:
      - {name: top, box: {size: [1.6, 1.0, 0.05]}, pose: {xyz: [0, 0, 0.775]}}
      - {box: {size: [0.1, 1.0, 0.75]}, pose: {xyz: [-0.75, 0, 0.375]}}
      - {box: {size: [0.1, 1.0, 0.75]}, pose: {xyz: [0.75, 0, 0.375]}}
    surfaces:
      - {name: top, pose: {xyz: [0, 0, 0.8]}, size: [1.6, 1.0]}

models:
  # The forklift of examples/worlds/forklift-room.yaml: planar base (x, y, yaw), fixed mast,
  # fork carriage lifted along the mast. Base frame on the floor at the centre of the chassis,
  # x towards the forks. Footprint x -0.6 .. 1.9 (tine tips), y -0.4 .. 0.4; mast top z 2.05.
  - name: forklift
    links:
      - name: chassis
        shapes:
          - {name: body, box: {size: [1.2, 0.8, 0.5]}, pose: {xyz: [0, 0, 0.3]}}
          - {name: cab,  box: {size: [0.5, 0.7, 0.9]}, pose: {xyz: [-0.25, 0, 1.0]}}
      - name: mast
        shapes: [{box: {size: [0.1, 0.7, 2.0]}, pose: {xyz: [0, 0, 1.05]}}]
      - name: forks
        color: [0.3, 0.3, 0.3]
        shapes:
          - {name: carriage,   box: {size: [0.05, 0.7, 0.4]},  pose: {xyz: [0.025, 0, 0.2]}}
          - {name: left-tine,  box: {size: [1.2, 0.12, 0.05]}, pose: {xyz: [0.65, 0.25, 0.025]}}
          - {name: right-tine, box: {size: [1.2, 0.12, 0.05]}, pose: {xyz: [0.65, -0.25, 0.025]}}
    joints:
      - {name: base, type: planar, parent: world, child: chassis}
      - {name: mast, type: fixed, parent: chassis, child: mast, origin: {xyz: [0.65, 0, 0]}}
      - {name: lift, type: prismatic, parent: mast, child: forks, origin: {xyz: [0.05, 0, 0.1]},
         axis: [0, 0, 1], limits: [0, 1.4]}
    frames:
      # On top of the tines, 1.35 m ahead of the base frame: z = 0.15 + lift.
      - {name: fork, link: forks, pose: {xyz: [0.65, 0, 0.05]}}

robots:
  - {name: forklift-1, model: forklift, color: "#e08a1e", initial: {base: [-5.0, 0.0, 0.0], lift: 0}}
  - {name: forklift-2, model: forklift, color: "#1e8ae0", initial: {base: [5.0, 0.0, 3.141592653589793], lift: 0}}

objects:
  # A long flat board on three runners (1.6 x 0.9 x 0.2), frame at its bottom centre. The tines
  # slide between the runners (y = 0 and +-0.4) and lift the board by its underside (z 0.15).
  # Held by one end: the board's centre is 0.25 m ahead of the fork frame, so its near end is
  # 0.05 m from the carriage and it sticks out 0.5 m beyond the tine tips. end-a and end-b are
  # the two ends; on the sill either end can be taken from its side of the wall.
  - name: flat-box
    color: [0.2, 0.6, 0.3]
    shapes:
      - {name: runner-left,   box: {size: [1.6, 0.1, 0.15]}, pose: {xyz: [0, 0.4, 0.075]}}
      - {name: runner-middle, box: {size: [1.6, 0.1, 0.15]}, pose: {xyz: [0, 0, 0.075]}}
      - {name: runner-right,  box: {size: [1.6, 0.1, 0.15]}, pose: {xyz: [0, -0.4, 0.075]}}
      - {name: board,         box: {size: [1.6, 0.9, 0.05]}, pose: {xyz: [0, 0, 0.175]}}
    pose: {xyz: [3.0, -2.6, 0]}
    # Each grasp's approach (docs/world-format.md): the forks come in along the fork frame's x
    # axis, so the approach node backs the forklift off 1.3 m along -x; the tines may touch the
    # load while the fork frame is within 1.5 m and 0.2 rad of the grasp.
    grasps:
      - name: end-a
        frame: fork
        pose: {xyz: [0.25, 0, -0.15]}
        approach: {direction: [-1, 0, 0], distance: 1.3, touch_links: [forks], radius: 1.5, max_angle: 0.2}
      - name: end-b
        frame: fork
        pose: {xyz: [0.25, 0, -0.15], rpy: [0, 0, 3.141592653589793]}
        approach: {direction: [-1, 0, 0], distance: 1.3, touch_links: [forks], radius: 1.5, max_angle: 0.2}
    placements:
      - {on: floor}
      - {on: window-sill, offset: {xyz: [0, 0, 0.001]}}   # 1 mm above: the sill collides
      - {on: shelf, offset: {xyz: [0, 0, 0.001]}}

  # A big crate on a pallet (1.0 x 1.0 x 0.95), frame at the bottom centre; the tines slide
  # between the runners (y = 0 and +-0.45).
  - name: big-box
    color: [0.6, 0.42, 0.2]
    shapes:
      - {name: runner-left,   box: {size: [1.0, 0.1, 0.15]}, pose: {xyz: [0, 0.45, 0.075]}}
      - {name: runner-middle, box: {size: [1.0, 0.1, 0.15]}, pose: {xyz: [0, 0, 0.075]}}
      - {name: runner-right,  box: {size: [1.0, 0.1, 0.15]}, pose: {xyz: [0, -0.45, 0.075]}}
      - {name: crate,         box: {size: [1.0, 1.0, 0.8]},  pose: {xyz: [0, 0, 0.55]}}
    pose: {xyz: [0, 2.25, 0]}        # in the passage
    grasps:
      - name: on-forks
        frame: fork
        pose: {xyz: [0, 0, -0.15]}
        approach: {direction: [-1, 0, 0], distance: 1.3, touch_links: [forks], radius: 1.5, max_angle: 0.2}
    placements:
      - {on: floor}
