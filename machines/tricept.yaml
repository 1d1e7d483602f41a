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
# Masses (dynamics; this file's assumption for a Tricept of these dimensions: values of their
# class, not data of a built machine; every one is a parameter, `--set` to change it):
# - actuated legs, ball-screw actuators: the cylinder (housing, motor, screw, U yoke; cyl_m =
#   28 kg) turns with the U only, the body on U_i; the rod (the file's 90 x 10 mm tube, 19.7 kg/m,
#   over rod_len = 800 mm = 15.8 kg, with nut and S housing: rod_m = 18 kg, heavier than a typical
#   rod because the file's section is) slides with P_i, the body on P_i. COMs on the leg axis:
#   cyl_com = 250 mm from the U centre (the motor near the U), rod_com = 400 mm from the S centre.
#   Inertias about the COM: a solid cylinder (radius 60 mm, length 750 mm) and the tube (45/35 mm,
#   800 mm), I = It (1 - n n^T) + Ia n n^T with the leg's unit axis at home n_i = (nr u_i, nz),
#   file products Ixy = +(It - Ia) nx ny.
# - central leg: the sleeve the tube slides in, with the U's cross (the format puts a U's body
#   after both of its rotations), sleeve_m = 40 kg at the U centre, the body on U0 (inertia of
#   a bush 250/190 mm x 300 mm of that mass: 0.55, 0.55, 0.49 kg m^2); the tube, the file's
#   180 x 12 mm section (49.7 kg/m) over tube_len = 1500 mm (z0 = 1000 mm below the U and 500 mm
#   above it at home, as the slide limit +400 mm needs): tube_m = 75 kg, the body on P0, which
#   moves with the platform (COM on the tube axis 750 mm above the platform origin; 14.3, 14.3,
#   0.53 kg m^2).
# - platform with the wrist and spindle as one rigid body: plat_m = 120 kg (the 50-150 kg class
#   of a spindle carrier; a wrist head with its motors may weigh more), COM 150 mm below
#   the platform origin on the tube axis, inertia of a solid cylinder 200 x 500 mm (3.7, 3.7, 2.4).
# - drives: drive_m = (J_rotor + J_screw) (2 pi/lead)^2 with J_rotor = 1e-3 kg m^2 (3 kW AC servo
#   class), J_screw = 7.3e-4 kg m^2 (steel 32 x 900 mm), lead 20 mm: 170 kg per leg.
# - Check (pkm inverse-dynamics at rest at home, and by hand): the passive slide P0 along the
#   tube (vertical at home) passes no vertical force, so the three legs carry the platform and
#   the tube in full, the rods' weight less a share rod_com (1 - nz^2)/l0 and a share
#   cyl_com (1 - nz^2)/l0 of the cylinders' (the rest goes into the U joints; virtual work of a
#   heave, l0 = 1019.80 mm, nz = 0.98058): each leg pulls -g (120 + 75 + 3 x 17.992)/(3 nz) =
#   -830.28 N (negative: in tension, holding the platform up against +z).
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
  2002. Dimensions, sections and masses are this file's assumption (see the comment at the top).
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
  # ---- masses (dynamics; this file's assumption, see the header) ----
  cyl_m: 28        # kg, each actuated leg's cylinder: housing, motor, ball screw, U yoke (moves with the U only)
  cyl_len: 750     # mm, its length from the U centre (for its inertia)
  cyl_r: 60        # mm, its radius (inertia of a solid cylinder)
  cyl_com: 250     # mm, its COM from the U centre along the leg (the motor sits near the U)
  rod_m: 18        # kg, each leg's rod: the 90 x 10 mm tube (19.7 kg/m) over rod_len, nut, S housing (moves with U and P)
  rod_len: 800     # mm, its length (the 750 mm stroke of the limits 750..1500 mm and an overlap)
  rod_ro: 45       # mm, its outer radius (leg_d/2)
  rod_ri: 35       # mm, its inner radius (leg_d/2 - leg_t)
  rod_com: 400     # mm, its COM from the S centre along the leg (mid-rod)
  sleeve_m: 40     # kg, the central U's sleeve: the bearing housing the tube slides in, with the U's cross (on U0)
  sleeve_len: 300  # mm, its length along the tube, centred on the U (for its inertia)
  sleeve_ro: 125   # mm, its outer radius
  sleeve_ri: 95    # mm, its inner radius
  tube_m: 75       # kg, the central tube: 180 x 12 mm steel (49.7 kg/m) over tube_len (on P0, fixed to the platform)
  tube_len: 1500   # mm, its length up from the platform origin (z0 below the U, 500 mm above it at home)
  tube_ro: 90      # mm, its outer radius (tube_d/2)
  tube_ri: 78      # mm, its inner radius (tube_d/2 - tube_t)
  plat_m: 120      # kg, platform with the wrist and spindle as one rigid body
  plat_r: 200      # mm, radius of the platform-wrist cylinder (rp; for the inertia)
  plat_h: 500      # mm, its length along the tube axis
  plat_com: 150    # mm, COM below the platform origin (toward the tool), on the axis
  drive_J: 1.0e-3  # kg m^2, motor rotor (3 kW AC servo class)
  screw_d: 32      # mm, ball screw diameter (spins with the rotor)
  screw_len: 900   # mm, its length (the stroke and its bearings)
  lead: 20         # mm per revolution
  # ---- derived masses (kg) and inertias (kg m^2, about the COM) ----
  screw_J: "pi/32*7850*(screw_d*1e-3)^4*(screw_len*1e-3)"   # kg m^2, steel screw
  drive_m: "(drive_J + screw_J)*(2*pi/(lead*1e-3))^2"       # kg, rotor + screw reflected to the slide
  nr: "(rp - rb)/leg0"     # radial part of an actuated leg's unit axis n_i (U to S) at home
  nz: "z0/leg0"            # its vertical part
  cyl_It: "cyl_m*(3*cyl_r^2 + cyl_len^2)/12*1e-6"                  # solid cylinder, across
  cyl_Ia: "cyl_m*cyl_r^2/2*1e-6"                                   # along
  cyl_dI: "cyl_It - cyl_Ia"   # I = It 1 - dI n n^T; file products Ixy = +dI nx ny
  rod_It: "rod_m*(3*(rod_ro^2 + rod_ri^2) + rod_len^2)/12*1e-6"    # tube, across
  rod_Ia: "rod_m*(rod_ro^2 + rod_ri^2)/2*1e-6"                     # tube, along
  rod_dI: "rod_It - rod_Ia"
  sleeve_It: "sleeve_m*(3*(sleeve_ro^2 + sleeve_ri^2) + sleeve_len^2)/12*1e-6"
  sleeve_Ia: "sleeve_m*(sleeve_ro^2 + sleeve_ri^2)/2*1e-6"
  tube_It: "tube_m*(3*(tube_ro^2 + tube_ri^2) + tube_len^2)/12*1e-6"
  tube_Ia: "tube_m*(tube_ro^2 + tube_ri^2)/2*1e-6"
  plat_Ixx: "plat_m*(3*plat_r^2 + plat_h^2)/12*1e-6"
  plat_Izz: "plat_m*plat_r^2/2*1e-6"
pose:
  rotation: [[a, x], [b, y], [c, z]]   # R = R_x(a) R_y(b) R_z(c), as the central U turns
  task: [x, y, z]
  ranges: {x: [-300, 300], y: [-300, 300], z: [900, 1200]}
home: {x: 0, y: 0, z: z0, a: 0, b: 0, c: 0}
limbs:
  - name: leg1
    joints:
      - {name: U1, type: U, limits: [[-35, 35], [-35, 35]], at: [rb, 0, 0], axes: [[0, 1, 0], [1, 0, 0]],
         body: {mass: cyl_m, com: ["rb + cyl_com*nr", 0, "cyl_com*nz"],
                inertia: ["cyl_It - cyl_dI*nr^2", cyl_It, "cyl_It - cyl_dI*nz^2", 0, "cyl_dI*nr*nz", 0]}}
      - {name: P1, type: P, limits: [750, 1500], axis: ["rp - rb", 0, z0], actuated: true, offset: leg0, drive: {inertia: drive_m},
         body: {mass: rod_m, com: ["rp - rod_com*nr", 0, "z0 - rod_com*nz"],
                inertia: ["rod_It - rod_dI*nr^2", rod_It, "rod_It - rod_dI*nz^2", 0, "rod_dI*nr*nz", 0]}}
      - {name: S1, type: S, limits: {axis: ["rp - rb", 0, z0], cone: 30}, at: [rp, 0, z0]}
    segments:
      - {from: U1, to: S1, section: {d: leg_d, t: leg_t}, material: {E: E, G: G}}
  - name: leg2
    joints:
      - {name: U2, type: U, limits: [[-35, 35], [-35, 35]], at: ["rb*c2", "rb*s2", 0], axes: [["-s2", c2, 0], [c2, s2, 0]],
         body: {mass: cyl_m, com: ["(rb + cyl_com*nr)*c2", "(rb + cyl_com*nr)*s2", "cyl_com*nz"],
                inertia: ["cyl_It - cyl_dI*(nr*c2)^2", "cyl_It - cyl_dI*(nr*s2)^2", "cyl_It - cyl_dI*nz^2", "cyl_dI*nr^2*c2*s2", "cyl_dI*nr*c2*nz", "cyl_dI*nr*s2*nz"]}}
      - {name: P2, type: P, limits: [750, 1500], axis: ["(rp - rb)*c2", "(rp - rb)*s2", z0], actuated: true, offset: leg0, drive: {inertia: drive_m},
         body: {mass: rod_m, com: ["(rp - rod_com*nr)*c2", "(rp - rod_com*nr)*s2", "z0 - rod_com*nz"],
                inertia: ["rod_It - rod_dI*(nr*c2)^2", "rod_It - rod_dI*(nr*s2)^2", "rod_It - rod_dI*nz^2", "rod_dI*nr^2*c2*s2", "rod_dI*nr*c2*nz", "rod_dI*nr*s2*nz"]}}
      - {name: S2, type: S, limits: {axis: ["(rp - rb)*c2", "(rp - rb)*s2", z0], cone: 30}, at: ["rp*c2", "rp*s2", z0]}
    segments:
      - {from: U2, to: S2, section: {d: leg_d, t: leg_t}, material: {E: E, G: G}}
  - name: leg3
    joints:
      - {name: U3, type: U, limits: [[-35, 35], [-35, 35]], at: ["rb*c2", "-rb*s2", 0], axes: [[s2, c2, 0], [c2, "-s2", 0]],
         body: {mass: cyl_m, com: ["(rb + cyl_com*nr)*c2", "-(rb + cyl_com*nr)*s2", "cyl_com*nz"],
                inertia: ["cyl_It - cyl_dI*(nr*c2)^2", "cyl_It - cyl_dI*(nr*s2)^2", "cyl_It - cyl_dI*nz^2", "-cyl_dI*nr^2*c2*s2", "cyl_dI*nr*c2*nz", "-cyl_dI*nr*s2*nz"]}}
      - {name: P3, type: P, limits: [750, 1500], axis: ["(rp - rb)*c2", "-(rp - rb)*s2", z0], actuated: true, offset: leg0, drive: {inertia: drive_m},
         body: {mass: rod_m, com: ["(rp - rod_com*nr)*c2", "-(rp - rod_com*nr)*s2", "z0 - rod_com*nz"],
                inertia: ["rod_It - rod_dI*(nr*c2)^2", "rod_It - rod_dI*(nr*s2)^2", "rod_It - rod_dI*nz^2", "-rod_dI*nr^2*c2*s2", "rod_dI*nr*c2*nz", "-rod_dI*nr*s2*nz"]}}
      - {name: S3, type: S, limits: {axis: ["(rp - rb)*c2", "-(rp - rb)*s2", z0], cone: 30}, at: ["rp*c2", "-rp*s2", z0]}
    segments:
      - {from: U3, to: S3, section: {d: leg_d, t: leg_t}, material: {E: E, G: G}}
  - name: central
    joints:
      - {name: U0, type: U, limits: [[-30, 30], [-30, 30]], at: [0, 0, 0], axes: [[1, 0, 0], [0, 1, 0]],
         body: {mass: sleeve_m, com: [0, 0, 0], inertia: [sleeve_It, sleeve_It, sleeve_Ia, 0, 0, 0]}}
      - {name: P0, type: P, limits: [-200, 400], axis: [0, 0, 1],             # passive: the tube slides in the U
         body: {mass: tube_m, com: [0, 0, "z0 - tube_len/2"], inertia: [tube_It, tube_It, tube_Ia, 0, 0, 0]}}
    segments:
      - {from: U0, to: {platform: [0, 0, 0]}, section: {d: tube_d, t: tube_t}, material: {E: E, G: G}}
platform:
  body: {mass: plat_m, com: [0, 0, "z0 + plat_com"], inertia: [plat_Ixx, plat_Ixx, plat_Izz, 0, 0, 0]}
gravity: [0, 0, 9.81]   # z points down
