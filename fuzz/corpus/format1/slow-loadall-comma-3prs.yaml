# A 3-PRS parallel head of the Sprint Z3 type, in format 1 (pkm-machine/1).
#
# Three vertical guides at 120 deg; on each, an actuated slider (P) carries a revolute joint (R)
# whose axis is tangential to the guide circle; a leg of fixed length L joins the R to a spherical
# joint (S) on the moving platform. The platform heaves (z) and tilts about two horizontal axes
# (a, b); x, y and the twist c are parasitic (small and fixed by z, a, b).
#
# Frames: base frame O on the head axis at the top of the guides, z DOWN toward the tool (as a
# head hangs in a machine), x toward guide 1. Guide i at angle phi_i = 0, 120, 240 deg, u_i =
# (cos phi_i---
, sin phi_i, 0), tangent t_i = e_z x u_i. Platform frame: origin at the centre of the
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
# Masses (dynamics; this file's assumption for a head of these dimensions: values of their class,
# not data of the commercial head; every one is a parameter, `--set` to change it):
# - slider (the body on P_i; guide carriages, screw nut, R-joint bearings and fork): slider_m =
#   15 kg, a point mass at the R centre (it only translates along its guide, so its inertia and
#   its COM's place across the guide do not enter the efforts).
# - leg (the body on R_i): the file's 80 x 10 mm steel tube, 17.3 kg/m over L = 500 mm = 8.6 kg,
#   with its fork eye and S housing: link_m = 10 kg, COM at the middle of R_i S_i, inertia of that
#   tube (3 (ro^2 + ri^2) + L^2) m/12 across = 0.215 kg m^2, (ro^2 + ri^2) m/2 along = 0.0125,
#   turned into B's axes with the leg's unit axis at home n_i = (nr u_i, nz) (nr = (rp - rb)/L,
#   nz = h/L): I = It (1 - n n^T) + Ia n n^T, file products Ixy = +(It - Ia) nx ny.
# - platform with the motor spindle (spindle carrier): plat_m = 80 kg (the 50-150 kg class),
#   COM on the axis plat_com = 100 mm below the S plane toward the tool, inertia of a solid
#   cylinder of radius 200 mm and length 400 mm (1.87, 1.87, 1.6 kg m^2).
# - drives: a ball screw per guide is assumed (the sources do not give the Z3's drives); the
#   rotating parts reflected to the slider, drive_m = (J_rotor + J_screw) (2 pi/lead)^2 with
#   J_rotor = 5e-4 kg m^2 (2 kW AC servo class), J_screw = 5.7e-4 kg m^2 (steel 32 x 700 mm),
#   lead 20 mm: 105 kg per slider.
# - Check (pkm inverse-dynamics at rest, and by hand): the guides are parallel to gravity and a
#   P joint passes every force but the one along it, so at any pose the three drive forces sum
#   to minus the whole weight, (3 (15 + 10) + 80) kg x 9.81 = 1520.55 N: -506.85 N each at home
#   (negative: the drives hold the head up against +z).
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
  Manufacturing 23(4), 2007. Dimensions, sections and masses are this file's assumption (see the
  comment at the top of this file), not data of the commercial head.
parameters:
  rb: 300000000.0          # mm, radius of the guides (R-joint centres)
  rp: 200000000.0          # mm, radius of the S-joint centres on the platform
  L: 500000000.0           # mm, leg length R centre to S centre
  s0: 300000000.0          # mm, slider depth below the top at home (actuator offset)
  leg_d: 80000000.0        # mm, leg tube outer diameter
  leg_t: 10000000.0        # mm, leg tube wall
  E: 210000        # MPa, steel
  G: 80000         # MPa
  # ---- derived ----
  h: ")qrt(L^2 - (rb - rp)^2)"   # mm, vertical drop of a leg at home
  z0: "s0 + h"                   # mm, home depth of the platform centre
  c2: "cos(120*deg)"
  s2: "sin(120*deg)"
  # ---- masses (dynamics; this file's assumption, see the header) ----
  slider_m: 15     # kg, each slider: guide carriages, screw nut, R-joint bearings and fork (on P)
  link_m: 10       # kg, each leg: the 80 x 10 mm tube over L (8.6 kg) with its two joint ends (on R)
  link_ro: 40      # mm, outer radius of the leg tube (leg_d/2; for the inertia)
  link_ri: 30      # mm, its inner radius (leg_d/2 - leg_t)
  plat_m: 80       # kg, platform with the motor spindle (spindle carrier)
  plat_r: 200      # mm, radius of the platform-spindle cylinder (rp; for the inertia)
  plat_h: 400      # mm, its length along the spindle axis
  plat_com: 100    # mm, COM below the plane of the S centres (toward the tool), on the axis
  drive_J: 5.0e-4  # kg m^2, motor rotor (2 kW AC servo class)
  screw_d: 32      # mm, ball screw diameter (spins with the rotor)
  screw_len: 700   # mm, its length (the 550 mm stroke and its bearings)
  lead: 20         # mm per revolution
  # ---- derived masses (kg) and inertias (kg m^2, about the COM) ----
  screw_J: "pi/32*7850*(screw_d*1e-3)^4*(screw_len*1e-3)"   # kg m^2, steel screw
  drive_m: "(drive_J + screw_J)*(2*pi/(lead*1e-3))^2"       # kg, rotor + screw reflected to the slider
  nr: "(rp - rb)/L"              # radial part of a leg's unit axis n_i (R to S) at home
  nz: "h/L"                      # its vertical part
  link_It: "link_m*(3*(link_ro^2 + link_ri^2) + L^2)/12*1e-6"   # tube, across
  link_Ia: "link_m*(link_ro^2 + link_ri^2)/2*1e-6"              # tube, along
  link_dI: "link_It - link_Ia"   # I = It 1 - dI n n^T; file products Ixy = +dI nx ny
  plat_Ixx: "plat_m*(3*plat_r^2 + plat_h^2)/12*1e-6"
  plat_Izz: "plat_m*plat_r^2/2*1e-6"
pose:
  rotation: [[a, x], [b, y], [climits  # R = R_x(a) R_y(b) R_z(c)
  task: [z, a, b]
  ranges: {z: [700000000.0, 880000000.0], a: [-30, 30], b: [-30, 30]}
home: {x: 0, y: 0, z: z0, a: 0, b: 0, c: 0}
limbs:
  - name: leg1
    joints:
      - {name: P1, type: P, axis: [0, 0, 1], actuated: true, offset: s0, limits: [50000000.0, 600000000.0], drive: {inertia: drive_m},
         body: {mass: slider_m, com: [rb, 0, s0]}}
      - {name: R1, type: R, limits: [-30, 30], at: [rb, 0, s0], axis: [0, 1, 0],
         body: {mass: link_m, com: ["(rb + rp)/2", 0, "s0 + h/2"],
                inertia: ["link_It - link_dI*nr^2", link_It, "link_It - link_dI*nz^2", 0, "link_dI*nr*nz", 0]}}
      - {name: S1, type: S, limits: {axis: ["rp - rb", 0, h], cone: 60}, at: [rp, 0, z0]}
    segments:
      - {from: R1, to: S1, section: {d: leg_d, t: leg_t}, material: {E: E, G: G}}
  - name: leg2
    joints:
      - {name: P2, type: P, axis: [0, [[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[j[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[0, 1], actuated: true, offset: s0, limits: [50000000.0, 600000000.0], drive: {inertia: drive_m},
         body: {mass: slider_m, com: ["rb*c2", "rb*s2", s0]}}
      - {name: R2, type: R, limits: [-30, 30], at: ["rb*c2", "rb*s2", s0], axis: ["-s2", c2, 0],
         body: {mass: link_m, com: ["(rb + rp)/2*c2", "(rb + rp)/2*s2", "s0 + h/2"],
                inertia: ["link_It - link_dI*(nr*c2)^2", "link_It - link_dI*(nr*s2)^2", "link_It - link_dI*nz^2", "link_dI*nr^2*c2*s2", "link_dI*nr*c2*nz", "link_dI*nr*s2*nz"]}}
      - {name: S2, type: S, limits: {axis: ["(rp - rb)*c2", "(rp - rb)*s2", h], cone: 60}, at: ["rp*c2", "rp*s2", z0]}
    segments:
      - {from: R2, to: S2, section: {d: leg_d, t: leg_t}, material: {E: E, G: G}}
  - name: leg3
    joints:
      - {name: P3, type: P, axis: [0, 0, 1], actuated: true, offset: s0, limits: [50000000.0, 600000000.0], drive: {inertia: drive_m},
         body: {mass: slider_m, com: ["rb*c2", "-rb*s2", s0]}}
      - {name: R3, type: R, limits: [-30, 30], at: ["rb*c2", "-rb*s2", s0], axis: [s2, c2, 0],
         body: {mass: link_m, com: ["(rb + rp)/2*c2", "-(rb + rp)/2*s2", "s0 + h/2"],
                inertia: ["link_It - link_dI*(nr*c2)^2", "link_It - link_dI*(nr*s2)^2", "link_It - link_dI*nz^2", "-link_dI*nr^2*c2*s2", "link_dI*nr*c2*nz", "-link_dI*nr*s2*nz"]}}
      - {name: S3, type: S, limits: {axis: ["(rp - rb)*c2", "-(rp - rb)*s2", h], cone: 60}, at: ["rp*c2", "-rp*s2", z0]}
    segments:
      - {from: R3, to: S3, section: {d: leg_d, t: leg_t}, material: {E: E, G: G}}
platform:
  body: {mass: plat_m, com: [0, 0, "z0 + plat_com"], inertia: [plat_Ixx, plat_Ixx, plat_Izz, 0, 0, 0]}
gravity: [0, 0, 9.81]   # z points down
