# A 6-PUS Hexaglide on parallel rails, in format 1 (pkm-machine/1).
#
# Six horizontal rails parallel to x in the plane z = 0 of the base frame B (z up), at
# y_i = -375, -225, -75, 75, 225, 375 mm. On each rail an actuated slider (P along x, ball-screw
# drive with a lumped axial stiffness k_drive) carries a universal joint U_i; a strut of fixed
# length joins U_i to a spherical joint S_i on the platform. The struts are rigid (light
# carbon tubes much stiffer than the drives, as in the Hexaglide's design): each leg is a
# spring-only leg, its only compliance the drive's spring. Six legs, six task coordinates.
#
# Geometry (this file's choice, in the proportions of the ETH Hexaglide, Honegger, Codourey and
# Burdet 1997; the layout point-symmetric about the z axis): platform joints on a hexagon of
# radius rp = 200 mm at 270, 330, 210, 150, 30, 90 deg (legs 1 to 6, in rail order), at height
# z0 = 450 mm above the rails at home; each slider dx = 400 mm ahead of (+) or behind (-) its
# platform joint along x, in the pattern + - - + + - (the pattern of the six that gives the
# best-conditioned Jacobian at home, condition number 7.8 with rotations scaled by 200 mm).
# All 64 corners of the six ranges below close (checked with `pkm stiffness` at each); the
# slider readings there span -814 to 819 mm (rails of about 1.7 m).
# U joints: first axis vertical, second horizontal and normal to the strut at home.
# Joint limits (this file's choice): rails of +-900 mm, U angles +-60 deg, S cones of 60 deg
# about the vertical (the ball stems point up into the platform).
#
# Task: x, y, z (mm) and the three angles a, b, c (deg) of R = R_x(a) R_y(b) R_z(c).
format: pkm-machine/1
name: Hexaglide 6-PUS
description: >-
  6-PUS Hexaglide: six parallel horizontal rails with actuated sliders, universal joints,
  fixed-length rigid struts and spherical joints on the platform; the drives' axial
  stiffness is the machine's compliance.
source: >-
  Architecture: Honegger, Codourey, Burdet, "Adaptive control of the Hexaglide, a 6 dof parallel
  manipulator", IEEE ICRA 1997, and Merlet, "Parallel Robots" (2006), sec. 2.4. Dimensions and
  drive stiffness are this file's choice (see the comment at the top of this file): a ball-screw
  drive of 200 N/um axial stiffness.
parameters:
  rp: 200          # mm, radius of the platform joints S_i
  z0: 450          # mm, platform height above the rails at home
  dx: 400          # mm, slider offset along x from its platform joint at home
  k_drive: 2.0e5   # N/mm, axial stiffness of each slider drive (200 N/um)
  # ---- derived: platform joints (platform frame = B's axes, origin at the platform centre) ----
  x1: "rp*cos(270*deg)"
  y1: "rp*sin(270*deg)"
  x2: "rp*cos(330*deg)"
  y2: "rp*sin(330*deg)"
  x3: "rp*cos(210*deg)"
  y3: "rp*sin(210*deg)"
  x4: "rp*cos(150*deg)"
  y4: "rp*sin(150*deg)"
  x5: "rp*cos(30*deg)"
  y5: "rp*sin(30*deg)"
  x6: "rp*cos(90*deg)"
  y6: "rp*sin(90*deg)"
pose:
  rotation: [[a, x], [b, y], [c, z]]
  task: [x, y, z, a, b, c]
  ranges: {x: [-150, 150], y: [-50, 50], z: [400, 500], a: [-8, 8], b: [-8, 8], c: [-10, 10]}
home: {x: 0, y: 0, z: z0, a: 0, b: 0, c: 0}
limbs:
  - name: leg1
    joints:
      - {name: P1, type: P, axis: [1, 0, 0], actuated: true, offset: "x1 + dx", stiffness: k_drive, limits: [-900, 900]}
      - {name: U1, type: U, at: ["x1 + dx", -375, 0], axes: [[0, 0, 1], ["375 + y1", "dx", 0]], limits: [[-60, 60], [-60, 60]]}
      - {name: S1, type: S, at: [x1, y1, z0], limits: {axis: [0, 0, 1], cone: 60}}
  - name: leg2
    joints:
      - {name: P2, type: P, axis: [1, 0, 0], actuated: true, offset: "x2 - dx", stiffness: k_drive, limits: [-900, 900]}
      - {name: U2, type: U, at: ["x2 - dx", -225, 0], axes: [[0, 0, 1], ["225 + y2", "-dx", 0]], limits: [[-60, 60], [-60, 60]]}
      - {name: S2, type: S, at: [x2, y2, z0], limits: {axis: [0, 0, 1], cone: 60}}
  - name: leg3
    joints:
      - {name: P3, type: P, axis: [1, 0, 0], actuated: true, offset: "x3 - dx", stiffness: k_drive, limits: [-900, 900]}
      - {name: U3, type: U, at: ["x3 - dx", -75, 0], axes: [[0, 0, 1], ["75 + y3", "-dx", 0]], limits: [[-60, 60], [-60, 60]]}
      - {name: S3, type: S, at: [x3, y3, z0], limits: {axis: [0, 0, 1], cone: 60}}
  - name: leg4
    joints:
      - {name: P4, type: P, axis: [1, 0, 0], actuated: true, offset: "x4 + dx", stiffness: k_drive, limits: [-900, 900]}
      - {name: U4, type: U, at: ["x4 + dx", 75, 0], axes: [[0, 0, 1], ["y4 - 75", "dx", 0]], limits: [[-60, 60], [-60, 60]]}
      - {name: S4, type: S, at: [x4, y4, z0], limits: {axis: [0, 0, 1], cone: 60}}
  - name: leg5
    joints:
      - {name: P5, type: P, axis: [1, 0, 0], actuated: true, offset: "x5 + dx", stiffness: k_drive, limits: [-900, 900]}
      - {name: U5, type: U, at: ["x5 + dx", 225, 0], axes: [[0, 0, 1], ["y5 - 225", "dx", 0]], limits: [[-60, 60], [-60, 60]]}
      - {name: S5, type: S, at: [x5, y5, z0], limits: {axis: [0, 0, 1], cone: 60}}
  - name: leg6
    joints:
      - {name: P6, type: P, axis: [1, 0, 0], actuated: true, offset: "x6 - dx", stiffness: k_drive, limits: [-900, 900]}
      - {name: U6, type: U, at: ["x6 - dx", 375, 0], axes: [[0, 0, 1], ["y6 - 375", "-dx", 0]], limits: [[-60, 60], [-60, 60]]}
      - {name: S6, type: S, at: [x6, y6, z0], limits: {axis: [0, 0, 1], cone: 60}}
