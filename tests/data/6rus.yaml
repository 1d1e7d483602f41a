format: pkm-machine/1
name: 6-RUS hexapod (user trial, rotary actuators)
# A 6-RUS hexapod (rotary cranks, U joints at the crank ends, S at the platform), written from
# docs/machine-format.md alone for a new-user trial (2026-12-22); tests the reach pre-check of the
# loop closure (tests/mechanism/test_status.cpp).
description: six crank-rod legs, R actuated at the base, U at the crank end, S at the platform
pose:
  rotation: [[a, x], [b, y], [c, z]]
  task: [x, y, z, a, b, c]
  ranges: {x: [-30, 30], y: [-30, 30], z: [360, 400], a: [-8, 8], b: [-8, 8], c: [-10, 10]}
home: {x: 0, y: 0, z: 380.0, a: 0, b: 0, c: 0}
limbs:
  - name: leg1
    joints:
      - {name: R1, type: R, at: [234.923155, -85.505036, 0.000000], axis: [0.342020, 0.939693, 0.000000], actuated: true, limits: [-60, 60]}
      - {name: U1, type: U, at: [347.686270, -126.547453, 0.000000], axes: [[0.342020, 0.939693, 0.000000], [0.765728, -0.278702, 0.579643]]}
      - {name: S1, type: S, at: [77.781746, -77.781746, 380.000000]}
    segments:
      - {from: R1, to: U1, section: {b: 30, h: 40, y: [0, 0, 1]}, material: {E: 70000, G: 26000}}
      - {from: U1, to: S1, section: {d: 18}, material: {E: 210000, G: 80000}}
  - name: leg2
    joints:
      - {name: R2, type: R, at: [234.923155, 85.505036, 0.000000], axis: [-0.342020, 0.939693, 0.000000], actuated: true, limits: [-60, 60]}
      - {name: U2, type: U, at: [347.686270, 126.547453, 0.000000], axes: [[-0.342020, 0.939693, 0.000000], [0.765728, 0.278702, 0.579643]]}
      - {name: S2, type: S, at: [77.781746, 77.781746, 380.000000]}
    segments:
      - {from: R2, to: U2, section: {b: 30, h: 40, y: [0, 0, 1]}, material: {E: 70000, G: 26000}}
      - {from: U2, to: S2, section: {d: 18}, material: {E: 210000, G: 80000}}
  - name: leg3
    joints:
      - {name: R3, type: R, at: [-43.412044, 246.201938, 0.000000], axis: [-0.984808, -0.173648, 0.000000], actuated: true, limits: [-60, 60]}
      - {name: U3, type: U, at: [-64.249826, 364.378869, 0.000000], axes: [[-0.984808, -0.173648, 0.000000], [-0.141501, 0.802491, 0.579643]]}
      - {name: S3, type: S, at: [28.470095, 106.251841, 380.000000]}
    segments:
      - {from: R3, to: U3, section: {b: 30, h: 40, y: [0, 0, 1]}, material: {E: 70000, G: 26000}}
      - {from: U3, to: S3, section: {d: 18}, material: {E: 210000, G: 80000}}
  - name: leg4
    joints:
      - {name: R4, type: R, at: [-191.511111, 160.696902, 0.000000], axis: [-0.642788, -0.766044, 0.000000], actuated: true, limits: [-60, 60]}
      - {name: U4, type: U, at: [-283.436444, 237.831416, 0.000000], axes: [[-0.642788, -0.766044, 0.000000], [-0.624227, 0.523789, 0.579643]]}
      - {name: S4, type: S, at: [-106.251841, 28.470095, 380.000000]}
    segments:
      - {from: R4, to: U4, section: {b: 30, h: 40, y: [0, 0, 1]}, material: {E: 70000, G: 26000}}
      - {from: U4, to: S4, section: {d: 18}, material: {E: 210000, G: 80000}}
  - name: leg5
    joints:
      - {name: R5, type: R, at: [-191.511111, -160.696902, 0.000000], axis: [0.642788, -0.766044, 0.000000], actuated: true, limits: [-60, 60]}
      - {name: U5, type: U, at: [-283.436444, -237.831416, 0.000000], axes: [[0.642788, -0.766044, 0.000000], [-0.624227, -0.523789, 0.579643]]}
      - {name: S5, type: S, at: [-106.251841, -28.470095, 380.000000]}
    segments:
      - {from: R5, to: U5, section: {b: 30, h: 40, y: [0, 0, 1]}, material: {E: 70000, G: 26000}}
      - {from: U5, to: S5, section: {d: 18}, material: {E: 210000, G: 80000}}
  - name: leg6
    joints:
      - {name: R6, type: R, at: [-43.412044, -246.201938, 0.000000], axis: [0.984808, -0.173648, 0.000000], actuated: true, limits: [-60, 60]}
      - {name: U6, type: U, at: [-64.249826, -364.378869, 0.000000], axes: [[0.984808, -0.173648, 0.000000], [-0.141501, -0.802491, 0.579643]]}
      - {name: S6, type: S, at: [28.470095, -106.251841, 380.000000]}
    segments:
      - {from: R6, to: U6, section: {b: 30, h: 40, y: [0, 0, 1]}, material: {E: 70000, G: 26000}}
      - {from: U6, to: S6, section: {d: 18}, material: {E: 210000, G: 80000}}
