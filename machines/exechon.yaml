# An Exechon-type 2UPR-SPR parallel kinematic machine, in format 1 (pkm-machine/1).
#
# Two UPR limbs (1 and 3) lie in one plane through the line B1B3 (the first axes of their U joints
# are coaxial along B1B3; the second U axes and the platform R axes are normal to that plane),
# and one SPR limb (2) lies in the perpendicular plane, its platform R axis normal to its own
# plane. All three prismatic joints are actuated. The platform moves with one translation and two
# rotations (1T2R); x, y and the twist c are parasitic.
#
# Frames: base frame O at the middle of B1B3 (the U centres of limbs 1 and 3), z DOWN toward the
# tool, y toward B1, x away from limb 2 (B2 on -x). Platform frame: origin at the middle of A1A3
# (the R centres of limbs 1 and 3), axes parallel to B's at home.
#
# Readings and assumptions: the architecture (joint types and the two planes) is that of the
# papers below; the dimensions are this file's choice, in the proportions of the Exechon tripod
# (the papers give the architecture, not one set of manufacturer dimensions):
# - base: |OB1| = |OB3| = b13 = 400 mm, |OB2| = b2 = 450 mm; platform: |oA1| = |oA3| = a13 =
#   150 mm, |oA2| = a2 = 150 mm (A2 on -x); home depth z0 = 900 mm (legs ~ 0.9-1 m).
# - each limb one steel tube 100 x 10 mm from its base joint centre to its platform joint centre
#   (in the machine the legs slide through the base joints: the elastic length is the current
#   base-to-platform distance). Joints, base and platform rigid.
# - joint limits (this file's choice, plausible; the sources give none): leg strokes 650..1550 mm,
#   R joints +-30 deg, U joints +-40 deg on each angle, the S joint of limb 2 a 45 deg cone about
#   the leg at home. Over the ranges the legs run 739..1454 mm, the R joints -10..10 deg, the U
#   joints -34..34 deg.
# - rotation R = R_y(b) R_x(a) R_z(c): b first, about the fixed line B1B3 (the plane of limbs 1
#   and 3 turns about it), then a about the turned x axis.
format: pkm-machine/1
name: Exechon 2UPR-SPR
description: >-
  Exechon-type tripod: two UPR limbs in a common plane and one SPR limb, three actuated prismatic
  joints, one translation and two rotations. Task: depth z of the platform centre and the tilts a
  (about x) and b (about y); x, y, c are parasitic.
source: >-
  Architecture: Zoppi, Zlatanov, Molfino, "Kinematics analysis of the Exechon tripod", ASME
  IDETC 2010 (DETC2010-28668), and Bi, Jin, "Kinematic modeling of Exechon parallel kinematic
  machine", Robotics and Computer-Integrated Manufacturing 27(1), 186-193, 2011. Dimensions and
  sections are this file's assumption (see the comment at the top of this file).
parameters:
  b13: 400         # mm, |OB1| = |OB3|: U centres of limbs 1, 3 on the base
  b2: 450          # mm, |OB2|: S centre of limb 2 on the base
  a13: 150         # mm, |oA1| = |oA3|: R centres of limbs 1, 3 on the platform
  a2: 150          # mm, |oA2|: R centre of limb 2 on the platform
  z0: 900          # mm, home depth of the platform centre o below O
  leg_d: 100       # mm, leg tube outer diameter
  leg_t: 10        # mm, leg tube wall
  E: 210000        # MPa, steel
  G: 80000         # MPa
pose:
  rotation: [[b, y], [a, x], [c, z]]   # R = R_y(b) R_x(a) R_z(c)
  task: [z, a, b]
  ranges: {z: [800, 1000], a: [-25, 25], b: [-25, 25]}
home: {x: 0, y: 0, z: z0, a: 0, b: 0, c: 0}
limbs:
  - name: upr1
    joints:
      - {name: U1, type: U, limits: [[-40, 40], [-40, 40]], at: [0, b13, 0], axes: [[0, 1, 0], [1, 0, 0]]}
      - {name: P1, type: P, limits: [650, 1550], axis: [0, "a13 - b13", z0], actuated: true, offset: "hypot(b13 - a13, z0)"}
      - {name: R1, type: R, limits: [-30, 30], at: [0, a13, z0], axis: [1, 0, 0]}
    segments:
      - {from: U1, to: R1, section: {d: leg_d, t: leg_t}, material: {E: E, G: G}}
  - name: spr2
    joints:
      - {name: S2, type: S, limits: {axis: ["b2 - a2", 0, z0], cone: 45}, at: ["-b2", 0, 0]}
      - {name: P2, type: P, limits: [650, 1550], axis: ["b2 - a2", 0, z0], actuated: true, offset: "hypot(b2 - a2, z0)"}
      - {name: R2, type: R, limits: [-30, 30], at: ["-a2", 0, z0], axis: [0, 1, 0]}
    segments:
      - {from: S2, to: R2, section: {d: leg_d, t: leg_t}, material: {E: E, G: G}}
  - name: upr3
    joints:
      - {name: U3, type: U, limits: [[-40, 40], [-40, 40]], at: [0, "-b13", 0], axes: [[0, 1, 0], [1, 0, 0]]}
      - {name: P3, type: P, limits: [650, 1550], axis: [0, "b13 - a13", z0], actuated: true, offset: "hypot(b13 - a13, z0)"}
      - {name: R3, type: R, limits: [-30, 30], at: [0, "-a13", z0], axis: [1, 0, 0]}
    segments:
      - {from: U3, to: R3, section: {d: leg_d, t: leg_t}, material: {E: E, G: G}}
gravity: [0, 0, 9.81]   # z points down
