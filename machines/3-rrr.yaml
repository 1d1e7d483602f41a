# A planar 3-RRR parallel table, in format 1 (pkm-machine/1): the worked planar example of
# docs/machine-format.md.
#
# Three limbs at 120 deg in the plane z = 0 of the base frame B (z up, normal to the plane of
# motion). Limb i: an actuated revolute joint Ai on the base (a motor turning a crank), a
# passive revolute elbow Bi, a passive revolute Ci on the platform; every axis along z. Each
# limb has two elastic links (crank Ai-Bi, coupler Bi-Ci), joined by the passive elbow: a
# limb with a passive joint between two elastic segments.
#
# Geometry (this file's choice, in the proportions of the planar 3-RRR of Gosselin and Angeles
# 1989): base joints on a circle of radius rb = 400 mm at phi_i = 90, 210, 330 deg; platform
# joints on a circle of rp = 100 mm at the same angles (the platform frame's axes are B's at
# home, its origin the platform centre); crank and coupler l1 = l2 = 250 mm. At home the
# platform centre is at O and each elbow is l_e = sqrt(l1^2 - ((rb - rp)/2)^2) = 200 mm off the
# line Ai-Ci, toward t_i = e_z x u_i (u_i the radial direction): the "+" working mode.
#
# Task coordinates x, y (mm) and the platform rotation c about z (deg); z, a, b are parasitic
# and stay zero (the out-of-plane motions are what the links' bending resists). The links are
# 60 x 20 mm steel bars standing on edge (60 mm along z: stiff out of the plane, as planar
# links are built): the section `{b: 60, h: 20, y: [0, 0, 1]}`, its width b along z.
# Joint limits (this file's choice): the drives turn +-90 deg from home, the elbows +-150 deg,
# the platform joints +-120 deg (wide: they stand for a real table's hard stops and cables; the
# task ranges below stay far inside them).
format: pkm-machine/1
name: 3-RRR planar table
description: >-
  Planar 3-RRR parallel table: three cranks driven at the base, passive elbows, passive
  revolute joints on a triangular platform; x, y and the rotation c in the plane.
source: >-
  Architecture: Gosselin and Angeles, "Singularity analysis of closed-loop kinematic chains",
  IEEE Trans. Robotics and Automation 6(3), 1990, and Merlet, "Parallel Robots" (2006), ch. 2.
  Dimensions and sections are this file's choice (see the comment at the top of this file).
parameters:
  rb: 400          # mm, radius of the base joints A_i
  rp: 100          # mm, radius of the platform joints C_i
  l1: 250          # mm, crank A_i B_i
  l2: 250          # mm, coupler B_i C_i (l1 = l2: the elbow sits off the midpoint of A_i C_i)
  bar_h: 60        # mm, bar height along z (out of the plane)
  bar_t: 20        # mm, bar thickness in the plane
  E: 210000        # MPa, steel
  G: 80000         # MPa
  # ---- derived ----
  m: "(rb + rp)/2"                       # mm, radial position of the elbows at home
  e: "sqrt(l1^2 - ((rb - rp)/2)^2)"      # mm, tangential offset of the elbows at home
  c1: "cos(90*deg)"
  s1: "sin(90*deg)"
  c2: "cos(210*deg)"
  s2: "sin(210*deg)"
  c3: "cos(330*deg)"
  s3: "sin(330*deg)"
pose:
  rotation: [[a, x], [b, y], [c, z]]   # R = R_x(a) R_y(b) R_z(c)
  task: [x, y, c]
  ranges: {x: [-60, 60], y: [-60, 60], c: [-20, 20]}
home: {x: 0, y: 0, z: 0, a: 0, b: 0, c: 0}
limbs:
  - name: limb1
    joints:
      - {name: A1, type: R, at: ["rb*c1", "rb*s1", 0], axis: [0, 0, 1], actuated: true, limits: [-90, 90]}
      - {name: B1, type: R, at: ["m*c1 - e*s1", "m*s1 + e*c1", 0], axis: [0, 0, 1], limits: [-150, 150]}
      - {name: C1, type: R, at: ["rp*c1", "rp*s1", 0], axis: [0, 0, 1], limits: [-120, 120]}
    segments:
      - {from: A1, to: B1, section: {b: bar_h, h: bar_t, y: [0, 0, 1]}, material: {E: E, G: G}}
      - {from: B1, to: C1, section: {b: bar_h, h: bar_t, y: [0, 0, 1]}, material: {E: E, G: G}}
  - name: limb2
    joints:
      - {name: A2, type: R, at: ["rb*c2", "rb*s2", 0], axis: [0, 0, 1], actuated: true, limits: [-90, 90]}
      - {name: B2, type: R, at: ["m*c2 - e*s2", "m*s2 + e*c2", 0], axis: [0, 0, 1], limits: [-150, 150]}
      - {name: C2, type: R, at: ["rp*c2", "rp*s2", 0], axis: [0, 0, 1], limits: [-120, 120]}
    segments:
      - {from: A2, to: B2, section: {b: bar_h, h: bar_t, y: [0, 0, 1]}, material: {E: E, G: G}}
      - {from: B2, to: C2, section: {b: bar_h, h: bar_t, y: [0, 0, 1]}, material: {E: E, G: G}}
  - name: limb3
    joints:
      - {name: A3, type: R, at: ["rb*c3", "rb*s3", 0], axis: [0, 0, 1], actuated: true, limits: [-90, 90]}
      - {name: B3, type: R, at: ["m*c3 - e*s3", "m*s3 + e*c3", 0], axis: [0, 0, 1], limits: [-150, 150]}
      - {name: C3, type: R, at: ["rp*c3", "rp*s3", 0], axis: [0, 0, 1], limits: [-120, 120]}
    segments:
      - {from: A3, to: B3, section: {b: bar_h, h: bar_t, y: [0, 0, 1]}, material: {E: E, G: G}}
      - {from: B3, to: C3, section: {b: bar_h, h: bar_t, y: [0, 0, 1]}, material: {E: E, G: G}}
