# A 6-PUS of the Hexaglide type (test machine of the FE check, issue 16): six actuated sliders
# on three parallel rails along x (two per rail, at y = -300, 0, 300 mm, z = 0), each carrying a
# Hooke joint (U); a rigid leg of fixed length joins it to a spherical joint (S) on the platform
# (radius 150 mm, at z = 350 mm at home). The legs are rigid; each drive has a lumped spring
# (the ball screw and its bearings, 2e5 N/mm), so each limb is spring-only: P* (spring), U, S,
# no elastic segment. Platform joint angles (deg) -100, -80 (rail y = -300), 140, 40 (y = 0),
# 100, 80 (y = 300); each slider 300 mm outward along its rail from its platform joint.
format: pkm-machine/1
name: 6-PUS Hexaglide (test)
parameters: {k: 200000}
pose:
  rotation: [[a, x], [b, y], [c, z]]
  task: [x, y, z, a, b, c]
  ranges: {x: [-50, 50], y: [-50, 50], z: [320, 380], a: [-5, 5], b: [-5, 5], c: [-5, 5]}
home: {x: 0, y: 0, z: 350, a: 0, b: 0, c: 0}
limbs:
  - name: leg1
    joints:
      - {name: P1, type: P, axis: [1, 0, 0], actuated: true, offset: -326.04722665, stiffness: k}
      - {name: U1, type: U, at: [-326.04722665, -300, 0], axes: [[0.452624167253, -0.891701386799, 0], [0.642862322682, 0.326314422934, -0.692998507546]]}
      - {name: S1, type: S, at: [-26.04722665, -147.721162952, 350]}
  - name: leg2
    joints:
      - {name: P2, type: P, axis: [1, 0, 0], actuated: true, offset: 326.04722665, stiffness: k}
      - {name: U2, type: U, at: [326.04722665, -300, 0], axes: [[0.452624167253, 0.891701386799, 0], [-0.642862322682, 0.326314422934, -0.692998507546]]}
      - {name: S2, type: S, at: [26.04722665, -147.721162952, 350]}
  - name: leg3
    joints:
      - {name: P3, type: P, axis: [1, 0, 0], actuated: true, offset: -414.906666468, stiffness: k}
      - {name: U3, type: U, at: [-414.906666468, 0, 0], axes: [[0.305979180599, -0.952038203561, 0], [0.707530420696, 0.22739589395, -0.669097759079]]}
      - {name: S3, type: S, at: [-114.906666468, 96.418141453, 350]}
  - name: leg4
    joints:
      - {name: P4, type: P, axis: [1, 0, 0], actuated: true, offset: 414.906666468, stiffness: k}
      - {name: U4, type: U, at: [414.906666468, 0, 0], axes: [[0.305979180599, 0.952038203561, 0], [-0.707530420696, 0.22739589395, -0.669097759079]]}
      - {name: S4, type: S, at: [114.906666468, 96.418141453, 350]}
  - name: leg5
    joints:
      - {name: P5, type: P, axis: [1, 0, 0], actuated: true, offset: -326.04722665, stiffness: k}
      - {name: U5, type: U, at: [-326.04722665, 300, 0], axes: [[-0.452624167253, -0.891701386799, 0], [0.642862322682, -0.326314422934, -0.692998507546]]}
      - {name: S5, type: S, at: [-26.04722665, 147.721162952, 350]}
  - name: leg6
    joints:
      - {name: P6, type: P, axis: [1, 0, 0], actuated: true, offset: 326.04722665, stiffness: k}
      - {name: U6, type: U, at: [326.04722665, 300, 0], axes: [[-0.452624167253, 0.891701386799, 0], [-0.642862322682, -0.326314422934, -0.692998507546]]}
      - {name: S6, type: S, at: [26.04722665, 147.721162952, 350]}
