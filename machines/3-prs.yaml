# A 3-PRS parallel head of the Sprint Z3 type, in format 1 (pkm-machine/1).
#
# Three vertical guides at 120 deg; on each, an actuated slider (P) carries a revolute joint (R)
# whose axis is tangential to the guide circle; a leg of fixed length L joins the R to a spherical
# joint (S) on the moving platform. The platform heaves (z) and tilts about two horizontal axes
# (a, b); x, y and the twist c are parasitic (small and fixed by z, a, b).
#
# Frames: base frame O on the head axis at the top of the guides, z DOWN toward the tool (as a
# head hangs in a machine), x toward guide 1. Guide i at angle phi_i = 0, 120, 240 deg, u_i =
# (cos phi_i, sin phi_i, 0), tangent t_i = e_z x u_i. Platform frame: origin at the centre of the
# S joints, axes parallel to B's at home.
#
# Readings and assumptions (the Sprint Z3's own dimensions are not published with the
# architecture papers; these are this file's choice, in the head's proportions):
# - guide radius rb = 300 mm, S-joint radius rp = 200 mm, leg length L = 500 mm (legs 11.5 deg from
#   the guides at home), slider 300 mm below the top at home (actuator reading = slider depth).
# - legs: steel tubes 80 x 10 mm from the R centre to the S centre (the slider and platform rigid).
# - the stiffness reference point o is the platform centre (set `point` to the tool tip for a
#   spindle: [0, 0, tool_length] in the platform frame).
# - joint limits (this file's choice, plausible for such a head; the sources give none): slider
#   depth 50..600 mm (a 550 mm stroke), R joints +-30 deg, S joints a 60 deg cone about the leg
#   at home. Over the ranges the sliders move 103..533 mm, the R joints -7.6..2.5 deg and the S
#   joints at most 49 deg; a pose that needs more is status `limit`.
format: pkm-machine/1
name: 3-PRS head
description: >-
  3-PRS parallel kinematic head of the Sprint Z3 type (DS Technologie): three vertical actuated
  sliders, tangential revolute joints, fixed-length legs and spherical joints on the spindle
  platform. Task: heave z and the tilts a (about x) and b (about y); x, y, c are parasitic.
source: >-
  Architecture: the Sprint Z3 head of DS Technologie as described in Nigatu et al., "The stiffness
  of 3-PRS PM across parasitic and orientational workspace", arXiv:2405.08418 (2024), and Li, Xu,
  "Kinematic analysis of a 3-PRS parallel manipulator", Robotics and Computer-Integrated
  Manufacturing 23(4), 2007. Dimensions and sections are this file's assumption (see the comment
  at the top of this file), not data of the commercial head.
parameters:
  rb: 300          # mm, radius of the guides (R-joint centres)
  rp: 200          # mm, radius of the S-joint centres on the platform
  L: 500           # mm, leg length R centre to S centre
  s0: 300          # mm, slider depth below the top at home (actuator offset)
  leg_d: 80        # mm, leg tube outer diameter
  leg_t: 10        # mm, leg tube wall
  E: 210000        # MPa, steel
  G: 80000         # MPa
  # ---- derived ----
  h: "sqrt(L^2 - (rb - rp)^2)"   # mm, vertical drop of a leg at home
  z0: "s0 + h"                   # mm, home depth of the platform centre
  c2: "cos(120*deg)"
  s2: "sin(120*deg)"
pose:
  rotation: [[a, x], [b, y], [c, z]]   # R = R_x(a) R_y(b) R_z(c)
  task: [z, a, b]
  ranges: {z: [700, 880], a: [-30, 30], b: [-30, 30]}
home: {x: 0, y: 0, z: z0, a: 0, b: 0, c: 0}
limbs:
  - name: leg1
    joints:
      - {name: P1, type: P, axis: [0, 0, 1], actuated: true, offset: s0, limits: [50, 600]}
      - {name: R1, type: R, limits: [-30, 30], at: [rb, 0, s0], axis: [0, 1, 0]}
      - {name: S1, type: S, limits: {axis: ["rp - rb", 0, h], cone: 60}, at: [rp, 0, z0]}
    segments:
      - {from: R1, to: S1, section: {d: leg_d, t: leg_t}, material: {E: E, G: G}}
  - name: leg2
    joints:
      - {name: P2, type: P, axis: [0, 0, 1], actuated: true, offset: s0, limits: [50, 600]}
      - {name: R2, type: R, limits: [-30, 30], at: ["rb*c2", "rb*s2", s0], axis: ["-s2", c2, 0]}
      - {name: S2, type: S, limits: {axis: ["(rp - rb)*c2", "(rp - rb)*s2", h], cone: 60}, at: ["rp*c2", "rp*s2", z0]}
    segments:
      - {from: R2, to: S2, section: {d: leg_d, t: leg_t}, material: {E: E, G: G}}
  - name: leg3
    joints:
      - {name: P3, type: P, axis: [0, 0, 1], actuated: true, offset: s0, limits: [50, 600]}
      - {name: R3, type: R, limits: [-30, 30], at: ["rb*c2", "-rb*s2", s0], axis: [s2, c2, 0]}
      - {name: S3, type: S, limits: {axis: ["(rp - rb)*c2", "-(rp - rb)*s2", h], cone: 60}, at: ["rp*c2", "-rp*s2", z0]}
    segments:
      - {from: R3, to: S3, section: {d: leg_d, t: leg_t}, material: {E: E, G: G}}
gravity: [0, 0, 9.81]   # z points down
