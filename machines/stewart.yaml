# A 6-UPS Stewart-Gough platform (hexapod), in format 1 (pkm-machine/1).
#
# Six identical actuated legs, each a U on the base, an actuated P along the leg and an S on the
# platform: no constraint wrench, six degrees of freedom, all set by the user.
#
# Layout: the classic semi-regular hexapod (Fichter 1986; also the parametrisation of Jakobovic
# and Jelenkovic: base and platform radii and the angle between the closest joints). The base
# joints come in three pairs at 0, 120, 240 deg, each pair 2 tb apart; the platform joints in three
# pairs at 60, 180, 300 deg, each 2 tp apart; leg 2k+1 joins the base joint at 120k - tb to the
# platform joint at 120k - 60 + tp, leg 2k+2 joins 120k + tb to 120k + 60 - tp (the legs form the
# usual zig-zag).
#
# Frames: base frame O at the centre of the base joint circle, z UP, x through the middle of the
# first base pair. Platform frame: origin at the centre of the platform joint circle, axes
# parallel to B's at home.
#
# Readings and assumptions (the layout is classic; the numbers are this file's choice, for a
# machine-size hexapod): base radius rb = 500 mm, platform radius rp = 300 mm, half-spacings
# tb = tp = 15 deg, home height z0 = 700 mm (legs ~ 755 mm at home). U axes: tangential to the base
# circle, then radial (both in the base plane). Legs: steel tubes 60 x 5 mm from the U centre to
# the S centre; joints, base and platform rigid; no actuator springs (add `stiffness:` to a P to
# model the drive).
# Joint limits (this file's choice, plausible; the source gives none): leg strokes 450..1100 mm,
# U joints +-35 deg on each angle, S joints a 60 deg cone about the leg at home. Over the ranges
# the legs run 505..1052 mm, the U joints -22..22 deg, the S joints at most 49 deg.
format: pkm-machine/1
name: Stewart-Gough 6-UPS
description: >-
  6-UPS Stewart-Gough platform (hexapod) with six actuated legs in the classic semi-regular
  layout. Task: all six pose coordinates x, y, z, a, b, c.
source: >-
  Layout: J. E. Fichter, "A Stewart platform-based manipulator: general theory and practical
  construction", Int. J. Robotics Research 5(2), 157-182, 1986; parametrisation as in Jakobovic,
  Jelenkovic, "Kinematic evaluation and forward kinematic problem for Stewart platform based
  manipulators" (base and platform radii, angle between the closest joints). Dimensions and
  sections are this file's assumption (see the comment at the top of this file).
parameters:
  rb: 500          # mm, radius of the base U centres
  rp: 300          # mm, radius of the platform S centres
  tb: 15           # deg, half the angle between the two base joints of a pair
  tp: 15           # deg, half the angle between the two platform joints of a pair
  z0: 700          # mm, home height of the platform centre
  leg_d: 60        # mm, leg tube outer diameter
  leg_t: 5         # mm, leg tube wall
  E: 210000        # MPa, steel
  G: 80000         # MPa
  # ---- derived: joint angles (deg) and home leg lengths (mm) ----
  phb1: "0 - tb"
  php1: "-60 + tp"
  phb2: "0 + tb"
  php2: "60 - tp"
  phb3: "120 - tb"
  php3: "60 + tp"
  phb4: "120 + tb"
  php4: "180 - tp"
  phb5: "240 - tb"
  php5: "180 + tp"
  phb6: "240 + tb"
  php6: "300 - tp"
  len1: "sqrt((rp*cos(php1*deg) - rb*cos(phb1*deg))^2 + (rp*sin(php1*deg) - rb*sin(phb1*deg))^2 + z0^2)"
  len2: "sqrt((rp*cos(php2*deg) - rb*cos(phb2*deg))^2 + (rp*sin(php2*deg) - rb*sin(phb2*deg))^2 + z0^2)"
  len3: "sqrt((rp*cos(php3*deg) - rb*cos(phb3*deg))^2 + (rp*sin(php3*deg) - rb*sin(phb3*deg))^2 + z0^2)"
  len4: "sqrt((rp*cos(php4*deg) - rb*cos(phb4*deg))^2 + (rp*sin(php4*deg) - rb*sin(phb4*deg))^2 + z0^2)"
  len5: "sqrt((rp*cos(php5*deg) - rb*cos(phb5*deg))^2 + (rp*sin(php5*deg) - rb*sin(phb5*deg))^2 + z0^2)"
  len6: "sqrt((rp*cos(php6*deg) - rb*cos(phb6*deg))^2 + (rp*sin(php6*deg) - rb*sin(phb6*deg))^2 + z0^2)"
pose:
  rotation: [[a, x], [b, y], [c, z]]   # R = R_x(a) R_y(b) R_z(c)
  task: [x, y, z, a, b, c]
  ranges: {x: [-100, 100], y: [-100, 100], z: [600, 800], a: [-15, 15], b: [-15, 15], c: [-20, 20]}
home: {x: 0, y: 0, z: z0, a: 0, b: 0, c: 0}
limbs:
  - name: leg1
    joints:
      - {name: U1, type: U, limits: [[-35, 35], [-35, 35]], at: ["rb*cos(phb1*deg)", "rb*sin(phb1*deg)", 0], axes: [["-sin(phb1*deg)", "cos(phb1*deg)", 0], ["cos(phb1*deg)", "sin(phb1*deg)", 0]]}
      - {name: P1, type: P, limits: [450, 1100], axis: ["rp*cos(php1*deg) - rb*cos(phb1*deg)", "rp*sin(php1*deg) - rb*sin(phb1*deg)", z0], actuated: true, offset: len1}
      - {name: S1, type: S, limits: {axis: ["rp*cos(php1*deg) - rb*cos(phb1*deg)", "rp*sin(php1*deg) - rb*sin(phb1*deg)", z0], cone: 60}, at: ["rp*cos(php1*deg)", "rp*sin(php1*deg)", z0]}
    segments:
      - {from: U1, to: S1, section: {d: leg_d, t: leg_t}, material: {E: E, G: G}}
  - name: leg2
    joints:
      - {name: U2, type: U, limits: [[-35, 35], [-35, 35]], at: ["rb*cos(phb2*deg)", "rb*sin(phb2*deg)", 0], axes: [["-sin(phb2*deg)", "cos(phb2*deg)", 0], ["cos(phb2*deg)", "sin(phb2*deg)", 0]]}
      - {name: P2, type: P, limits: [450, 1100], axis: ["rp*cos(php2*deg) - rb*cos(phb2*deg)", "rp*sin(php2*deg) - rb*sin(phb2*deg)", z0], actuated: true, offset: len2}
      - {name: S2, type: S, limits: {axis: ["rp*cos(php2*deg) - rb*cos(phb2*deg)", "rp*sin(php2*deg) - rb*sin(phb2*deg)", z0], cone: 60}, at: ["rp*cos(php2*deg)", "rp*sin(php2*deg)", z0]}
    segments:
      - {from: U2, to: S2, section: {d: leg_d, t: leg_t}, material: {E: E, G: G}}
  - name: leg3
    joints:
      - {name: U3, type: U, limits: [[-35, 35], [-35, 35]], at: ["rb*cos(phb3*deg)", "rb*sin(phb3*deg)", 0], axes: [["-sin(phb3*deg)", "cos(phb3*deg)", 0], ["cos(phb3*deg)", "sin(phb3*deg)", 0]]}
      - {name: P3, type: P, limits: [450, 1100], axis: ["rp*cos(php3*deg) - rb*cos(phb3*deg)", "rp*sin(php3*deg) - rb*sin(phb3*deg)", z0], actuated: true, offset: len3}
      - {name: S3, type: S, limits: {axis: ["rp*cos(php3*deg) - rb*cos(phb3*deg)", "rp*sin(php3*deg) - rb*sin(phb3*deg)", z0], cone: 60}, at: ["rp*cos(php3*deg)", "rp*sin(php3*deg)", z0]}
    segments:
      - {from: U3, to: S3, section: {d: leg_d, t: leg_t}, material: {E: E, G: G}}
  - name: leg4
    joints:
      - {name: U4, type: U, limits: [[-35, 35], [-35, 35]], at: ["rb*cos(phb4*deg)", "rb*sin(phb4*deg)", 0], axes: [["-sin(phb4*deg)", "cos(phb4*deg)", 0], ["cos(phb4*deg)", "sin(phb4*deg)", 0]]}
      - {name: P4, type: P, limits: [450, 1100], axis: ["rp*cos(php4*deg) - rb*cos(phb4*deg)", "rp*sin(php4*deg) - rb*sin(phb4*deg)", z0], actuated: true, offset: len4}
      - {name: S4, type: S, limits: {axis: ["rp*cos(php4*deg) - rb*cos(phb4*deg)", "rp*sin(php4*deg) - rb*sin(phb4*deg)", z0], cone: 60}, at: ["rp*cos(php4*deg)", "rp*sin(php4*deg)", z0]}
    segments:
      - {from: U4, to: S4, section: {d: leg_d, t: leg_t}, material: {E: E, G: G}}
  - name: leg5
    joints:
      - {name: U5, type: U, limits: [[-35, 35], [-35, 35]], at: ["rb*cos(phb5*deg)", "rb*sin(phb5*deg)", 0], axes: [["-sin(phb5*deg)", "cos(phb5*deg)", 0], ["cos(phb5*deg)", "sin(phb5*deg)", 0]]}
      - {name: P5, type: P, limits: [450, 1100], axis: ["rp*cos(php5*deg) - rb*cos(phb5*deg)", "rp*sin(php5*deg) - rb*sin(phb5*deg)", z0], actuated: true, offset: len5}
      - {name: S5, type: S, limits: {axis: ["rp*cos(php5*deg) - rb*cos(phb5*deg)", "rp*sin(php5*deg) - rb*sin(phb5*deg)", z0], cone: 60}, at: ["rp*cos(php5*deg)", "rp*sin(php5*deg)", z0]}
    segments:
      - {from: U5, to: S5, section: {d: leg_d, t: leg_t}, material: {E: E, G: G}}
  - name: leg6
    joints:
      - {name: U6, type: U, limits: [[-35, 35], [-35, 35]], at: ["rb*cos(phb6*deg)", "rb*sin(phb6*deg)", 0], axes: [["-sin(phb6*deg)", "cos(phb6*deg)", 0], ["cos(phb6*deg)", "sin(phb6*deg)", 0]]}
      - {name: P6, type: P, limits: [450, 1100], axis: ["rp*cos(php6*deg) - rb*cos(phb6*deg)", "rp*sin(php6*deg) - rb*sin(phb6*deg)", z0], actuated: true, offset: len6}
      - {name: S6, type: S, limits: {axis: ["rp*cos(php6*deg) - rb*cos(phb6*deg)", "rp*sin(php6*deg) - rb*sin(phb6*deg)", z0], cone: 60}, at: ["rp*cos(php6*deg)", "rp*sin(php6*deg)", z0]}
    segments:
      - {from: U6, to: S6, section: {d: leg_d, t: leg_t}, material: {E: E, G: G}}
gravity: [0, 0, -9.81]
