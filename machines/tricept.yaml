# A Tricept-type 3UPS-UP parallel machine, in format 1 (pkm-machine/1).
#
# Three actuated UPS legs (U on the base, actuated P, S on the platform) and a passive central leg
# UP: a U at the base centre, a passive prismatic joint (the central tube slides through the U),
# and the tube fixed to the platform. The central leg lets the platform turn about the two U axes
# and move along the tube: three degrees of freedom, set by the three actuated legs. A user of a
# Tricept sets the position of the platform (the wrist on it orients the tool), so the task is
# x, y, z of the platform origin; the orientation a, b (and c = 0) follows from the central leg.
#
# Frames: base frame O at the centre of the central U, z DOWN toward the tool, x toward leg 1. Leg
# i at angle phi_i = 0, 120, 240 deg, u_i = (cos phi_i, sin phi_i, 0), t_i = e_z x u_i. Platform
# frame: origin where the central tube is fixed to the platform (on the tube axis, in the plane of
# the S centres), axes parallel to B's at home (tube along z).
#
# Readings and assumptions: the architecture is that of Neumann's Tricept as analysed by Siciliano
# and by Zhang and Gosselin (below); the dimensions are this file's choice, in the proportions of
# a Tricept 805 (the papers analyse the architecture with their own or normalised dimensions):
# - base U centres on a circle rb = 400 mm, platform S centres on rp = 200 mm, home depth of the
#   platform origin z0 = 1000 mm (actuated legs ~ 1.02 m at home).
# - U axes of the actuated legs: tangential t_i, then radial u_i (both in the base plane).
# - sections: actuated legs steel tubes 90 x 10 mm from the U centre to the S centre; central tube
#   180 x 12 mm from the central U centre to the platform origin (its elastic length is the
#   current distance; the part above the U carries no load). Joints, base and platform rigid.
# - joint limits (this file's choice, plausible; the sources give none): actuated legs 750..1500
#   mm, the central tube's slide -200..400 mm from home, the central U +-30 deg and the leg U
#   joints +-35 deg on each angle, the S joints a 30 deg cone about the leg at home. Over the
#   ranges the legs run 842..1413 mm, the slide -100..273 mm, the U joints -26..26 deg, the S
#   joints at most 4.2 deg.
format: pkm-machine/1
name: Tricept 3UPS-UP
description: >-
  Tricept-type parallel kinematic machine: three actuated UPS legs and a passive central UP leg
  whose tube is fixed to the platform. Task: position x, y, z of the platform origin; the tilts a
  (about x) and b (about the turned y) follow from the central leg, c stays 0.
source: >-
  Architecture: K.-E. Neumann, US patent 4 732 525 (1988) (the Tricept); B. Siciliano, "The
  Tricept robot: inverse kinematics, manipulability analysis and closed-loop direct kinematics
  algorithm", Robotica 17(4), 437-445, 1999; D. Zhang, C. M. Gosselin, "Kinetostatic analysis and
  design optimization of the Tricept machine tool family", J. Manuf. Sci. Eng. 124(3), 725-733,
  2002. Dimensions and sections are this file's assumption (see the comment at the top).
parameters:
  rb: 400          # mm, radius of the base U centres of the actuated legs
  rp: 200          # mm, radius of the platform S centres
  z0: 1000         # mm, home depth of the platform origin below the central U
  leg_d: 90        # mm, actuated leg tube outer diameter
  leg_t: 10        # mm, actuated leg tube wall
  tube_d: 180      # mm, central tube outer diameter
  tube_t: 12       # mm, central tube wall
  E: 210000        # MPa, steel
  G: 80000         # MPa
  # ---- derived ----
  c2: "cos(120*deg)"
  s2: "sin(120*deg)"
  leg0: "hypot(rb - rp, z0)"   # mm, actuated leg length at home
pose:
  rotation: [[a, x], [b, y], [c, z]]   # R = R_x(a) R_y(b) R_z(c), as the central U turns
  task: [x, y, z]
  ranges: {x: [-300, 300], y: [-300, 300], z: [900, 1200]}
home: {x: 0, y: 0, z: z0, a: 0, b: 0, c: 0}
limbs:
  - name: leg1
    joints:
      - {name: U1, type: U, limits: [[-35, 35], [-35, 35]], at: [rb, 0, 0], axes: [[0, 1, 0], [1, 0, 0]]}
      - {name: P1, type: P, limits: [750, 1500], axis: ["rp - rb", 0, z0], actuated: true, offset: leg0}
      - {name: S1, type: S, limits: {axis: ["rp - rb", 0, z0], cone: 30}, at: [rp, 0, z0]}
    segments:
      - {from: U1, to: S1, section: {d: leg_d, t: leg_t}, material: {E: E, G: G}}
  - name: leg2
    joints:
      - {name: U2, type: U, limits: [[-35, 35], [-35, 35]], at: ["rb*c2", "rb*s2", 0], axes: [["-s2", c2, 0], [c2, s2, 0]]}
      - {name: P2, type: P, limits: [750, 1500], axis: ["(rp - rb)*c2", "(rp - rb)*s2", z0], actuated: true, offset: leg0}
      - {name: S2, type: S, limits: {axis: ["(rp - rb)*c2", "(rp - rb)*s2", z0], cone: 30}, at: ["rp*c2", "rp*s2", z0]}
    segments:
      - {from: U2, to: S2, section: {d: leg_d, t: leg_t}, material: {E: E, G: G}}
  - name: leg3
    joints:
      - {name: U3, type: U, limits: [[-35, 35], [-35, 35]], at: ["rb*c2", "-rb*s2", 0], axes: [[s2, c2, 0], [c2, "-s2", 0]]}
      - {name: P3, type: P, limits: [750, 1500], axis: ["(rp - rb)*c2", "-(rp - rb)*s2", z0], actuated: true, offset: leg0}
      - {name: S3, type: S, limits: {axis: ["(rp - rb)*c2", "-(rp - rb)*s2", z0], cone: 30}, at: ["rp*c2", "-rp*s2", z0]}
    segments:
      - {from: U3, to: S3, section: {d: leg_d, t: leg_t}, material: {E: E, G: G}}
  - name: central
    joints:
      - {name: U0, type: U, limits: [[-30, 30], [-30, 30]], at: [0, 0, 0], axes: [[1, 0, 0], [0, 1, 0]]}
      - {name: P0, type: P, limits: [-200, 400], axis: [0, 0, 1]}                 # passive: the tube slides in the U
    segments:
      - {from: U0, to: {platform: [0, 0, 0]}, section: {d: tube_d, t: tube_t}, material: {E: E, G: G}}
gravity: [0, 0, 9.81]   # z points down
