# The post-processing tests' scene: an open hall (no outer walls), a pillar, two forklifts (the
# model of examples/worlds/forklift-room.yaml), a crate on a pallet and a door slab that the
# tests make present or not. Units: metres and radians.
asymov_world: 1
name: two-forklifts
workspace: {min: [-10, -6, 0], max: [10, 6, 3]}

static:
  - name: floor
    collides: false
    shapes:
      - box: {size: [20, 12, 0.02]}
        pose: {xyz: [0, 0, -0.01]}
  - name: pillar
    shapes:
      - box: {size: [1.0, 1.0, 2.5]}
        pose: {xyz: [-7, 4.5, 1.25]}

models:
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
        shapes:
          - {name: carriage, box: {size: [0.05, 0.7, 0.4]}, pose: {xyz: [0.025, 0, 0.2]}}
          - {name: left-tine,  box: {size: [1.2, 0.12, 0.05]}, pose: {xyz: [0.65, 0.25, 0.025]}}
          - {name: right-tine, box: {size: [1.2, 0.12, 0.05]}, pose: {xyz: [0.65, -0.25, 0.025]}}
    joints:
      - {name: base, type: planar, parent: world, child: chassis}
      - {name: mast, type: fixed, parent: chassis, child: mast, origin: {xyz: [0.65, 0, 0]}}
      - name: lift
        type: prismatic
        parent: mast
        child: forks
        origin: {xyz: [0.05, 0, 0.1]}
        axis: [0, 0, 1]
        limits: [0, 1.4]
    frames:
      - {name: fork, link: forks, pose: {xyz: [0.65, 0, 0.05]}}

robots:
  - name: forklift-1
    model: forklift
    initial: {base: [-6, -3, 0], lift: 0}
  - name: forklift-2
    model: forklift
    initial: {base: [6, 3, 3.14159265358979], lift: 0}

objects:
  # The tines slide between the runners and lift the crate by its bottom (0.17 above the pallet's).
  - name: box
    base: free
    shapes:
      - {name: runner-left,   box: {size: [0.8, 0.1, 0.17]}, pose: {xyz: [0, 0.4, 0.085]}}
      - {name: runner-middle, box: {size: [0.8, 0.1, 0.17]}, pose: {xyz: [0, 0, 0.085]}}
      - {name: runner-right,  box: {size: [0.8, 0.1, 0.17]}, pose: {xyz: [0, -0.4, 0.085]}}
      - {name: crate,         box: {size: [0.8, 0.9, 0.5]},  pose: {xyz: [0, 0, 0.42]}}
    pose: {xyz: [-2, -5, 0]}
    # Each grasp's approach (docs/world-format.md): the forks come in along the fork frame's x
    # axis, so the approach node backs the forklift off 1.3 m along -x; the tines may touch the
    # load while the fork frame is within 1.5 m and 0.2 rad of the grasp.
    grasps:
      - name: on-forks
        frame: fork
        pose: {xyz: [0, 0, -0.17]}
        approach: {direction: [-1, 0, 0], distance: 1.3, touch_links: [forks], radius: 1.5, max_angle: 0.2}
      - name: on-forks-turned
        frame: fork
        pose: {xyz: [0, 0, -0.17], rpy: [0, 0, 3.14159265358979]}
        approach: {direction: [-1, 0, 0], distance: 1.3, touch_links: [forks], radius: 1.5, max_angle: 0.2}
    placements:
      - {on: floor, offset: {xyz: [0, 0, 0]}}
  # A door leaf standing across y = 3 at x = 3.9; the tests say when it is present.
  - name: door
    base: free
    shapes:
      - box: {size: [0.1, 2.0, 2.0]}
        pose: {xyz: [0, 0, 1.0]}
    pose: {xyz: [3.9, 3, 0.001]}
