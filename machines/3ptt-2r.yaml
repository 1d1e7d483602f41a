# The 3PTT-2R serial-parallel machine tool of seed 001, in format 1 (pkm-machine/1): its
# translational parallel part (three vertical screws, saddles, parallelogram legs) and its 2R head
# (C axis about the vertical, A axis swinging the spindle).
#
# World frame on the table, z up; screw i at angle a_i, u_i = (cos a_i, sin a_i, 0) outward,
# t_i = e_z x u_i. Geometry, masses and the head are those of pkm's dedicated model (built-in
# `3ptt-2r`, include/pkm/machines/ptt3_2r/model.hpp; docs/3ptt-2r.md gives the reading of the
# seed's Table 1, which cannot be assembled as printed, and where the masses come from).
#
# Readings made for this file:
# - Each parallelogram leg (two rods of length L spaced along t_i, Hooke joints at both ends) is
#   ONE P-U-U chain: P actuated along e_z (the saddle), U at the saddle joint centre B_i with axes
#   [t_i, w_i], U at the platform joint centre A_i with axes [w_i, t_i], where n_i = (B_i - A_i)/L
#   and w_i = n_i x t_i. The leg's only constraint is then a couple along n_i; the three couples
#   keep the platform from rotating, as the parallelograms do. The actuator reads the saddle height
#   s_i (height of B_i), as the dedicated model's s_i: offset s_h = z0 + sqrt(L^2 - R_eff^2) with
#   R_eff = screw_radius - saddle_offset - platform_radius (200 mm).
# - Home: p = (0, 0, z0) with z0 = 400 mm, the dedicated model's reference pose (docs/3ptt-2r.md,
#   "M(q) at home"); the head at th1 = th2 = 0.
# - Elasticity (NOT the dedicated model's data: that model is rigid, for dynamics only): the two
#   rods of a leg as one segment U-U with the summed section of two solid rods of radius r =
#   link_radius, A = 2 pi r^2, I = 2 pi r^4/4, J = 2 pi r^4/2, steel. This ignores the extra
#   bending/torsion stiffness the parallelogram gets from the rod spacing, so the couple along n_i
#   would be resisted only by rod torsion (J = 2 pi r^4 / 2): with that, `pkm machine check` at
#   home gives dx/Fx = dy/Fy = 0.079 mm/N against dz/Fz = 6.6e-7 mm/N. The parallelogram's own
#   resistance to turning (the two rods' axial stiffness at spacing w = link_spacing = 120 mm)
#   is E A_rod w^2 / (2 G) = 1.34e7 mm^4 as an equivalent torsion constant (84 times the rods'),
#   and that is the default `leg_J` here (`--set leg_J=...` for another reading). The couple it
#   resists is along n_i, not normal to the parallelogram's plane as in the real leg: format 1
#   has no parallelogram joint, and the P-U-U chain is the one that keeps the kinematics exact.
# - Bodies (dynamics, from the dedicated model at home): saddle = point mass on the screw axis
#   (screw_radius u_i, height s_h) on the P joint; the two rods of a leg = one body of 2 link_mass
#   at the leg midpoint whose inertia is twice one rod's about its own COM (solid rod: m(3r^2 +
#   L^2)/12 across, m r^2/2 along n_i). The rods' spacing adds no parallel-axis term because each
#   rod's COM only translates (the saddle and platform do not rotate), so this body's kinetic
#   energy equals the two rods'. Platform = point mass at p. H1, H2 as in the dedicated model
#   (COMs and principal inertias in R1, R2 = B's axes at home).
# - Joint limits (Table 1): the saddle stroke of 850 mm, placed at saddle heights 200..1050 mm
#   (the paper gives the length, not the placement; this one holds home, 852.8 mm, and the
#   saddle heights over the file's ranges, 579..992 mm); the Hooke joints' 90 deg bend limit
#   (the link's tilt from the vertical, docs/3ptt-2r.md) as +-45 deg on each angle of every U
#   from home: the link is 23.8 deg from the vertical at home, so inside this box its tilt stays
#   below 23.8 + 45 sqrt(2) = 87.4 deg (the box is inside the bend cone; over the ranges the U
#   angles reach 32 deg). The rods' ball ends are U joints in this reading (see above), so the
#   ball-joint angle limit is this one.
format: pkm-machine/1
name: 3PTT-2R
description: >-
  5-axis serial-parallel machine tool: a 3PTT translational parallel platform (three vertical ball
  screws driving saddles, each saddle carrying a two-rod parallelogram leg with Hooke joints) with
  a 2R head (C axis about the vertical through the platform centre, A axis swinging the spindle).
  Task: the platform centre x, y, z and the head angles C, A.
source: >-
  Seed 001: Cai, Zhang, Yao, "Dynamics coupling characteristics of 3PTT-2R NC serial-parallel
  machine tool", Trans. CSAM 46(12), 2015, doi:10.6041/j.issn.1000-1298.2015.12.049, Table 1
  (screw radius 814, platform radius 312, link length 495 mm, stroke 850 mm, workspace radius
  250 mm); pkm's reading of it and the masses of the dedicated model
  (include/pkm/machines/ptt3_2r/model.hpp, docs/3ptt-2r.md). The rod sections as elastic beams
  are this file's assumption.
parameters:
  a1: 90                  # deg, screw angles
  a2: 210
  a3: 330
  screw_radius: 814       # mm, radius of the screw axes (Table 1)
  saddle_offset: 302      # mm, saddle bracket toward the machine axis
  platform_radius: 312    # mm, radius of the platform joint centres (Table 1)
  link_length: 495        # mm (Table 1)
  link_radius: 15         # mm, solid rods
  z0: 400                 # mm, home height of the platform centre p
  d2_x: 0                 # mm, A-axis point from p (in R1)
  d2_y: 0
  d2_z: -160
  tip_x: 0                # mm, tool tip from the A-axis point (in R2)
  tip_y: 0
  tip_z: -220
  saddle_mass: 15         # kg, each saddle with its upper joints
  link_mass: 1.5          # kg, each of the six rods
  platform_mass: 20       # kg, platform with its lower joints
  h1_mass: 12             # kg, head body H1 (C axis)
  h1_com_x: 40            # mm, COM of H1 from p (in R1 = B's axes at home)
  h1_com_y: 0
  h1_com_z: -80
  h1_Ixx: 0.08            # kg m^2, principal inertias of H1 about its COM (R1 axes)
  h1_Iyy: 0.08
  h1_Izz: 0.05
  h2_mass: 10             # kg, head body H2 (A axis, spindle, tool)
  h2_com_x: 30            # mm, COM of H2 from the A-axis point (in R2 = B's axes at home)
  h2_com_y: 0
  h2_com_z: -80
  h2_Ixx: 0.06            # kg m^2, principal inertias of H2 about its COM (R2 axes)
  h2_Iyy: 0.06
  h2_Izz: 0.02
  screw_drive: 0          # kg, screw + rotor inertia reflected to each saddle (drive inertia)
  rotor_C: 0              # kg m^2, C-motor rotor inertia on the C axis
  rotor_A: 0              # kg m^2, A-motor rotor inertia on the A axis
  g: 9.81                 # m/s^2, gravity along -z
  E: 210000               # MPa, steel rods
  G: 80000                # MPa
  link_spacing: 120       # mm, the two rods of a leg along t_i (the dedicated model's; stiffness only)
  stroke: 850             # mm, saddle stroke (Table 1)
  stroke_min: 200         # mm, lowest saddle height (this file's placement of the stroke, see above)
  hooke: 45               # deg, each angle of a Hooke joint from home (inside the 90 deg bend, see above)
  # mm^4, torsion constant of a leg: the parallelogram's resistance to turning, the two rods'
  # axial stiffness at their spacing, E A_rod w^2 / 2 as G J (see the note above)
  leg_J: "pi*link_radius^2 * link_spacing^2 * E / (2*G)"
  # ---- derived (do not --set) ----
  R_eff: "screw_radius - saddle_offset - platform_radius"   # mm, plan offset B_i - A_i (200)
  h_leg: "sqrt(link_length^2 - R_eff^2)"                    # mm, height of B_i above A_i at home
  s_h: "z0 + h_leg"                                         # mm, saddle height at home
  r_B: "screw_radius - saddle_offset"                       # mm, radius of B_i
  nz: "h_leg / link_length"                                 # vertical part of n_i
  nr: "R_eff / link_length"                                 # radial part of n_i
  c1: "cos(a1*deg)"
  s1: "sin(a1*deg)"
  c2: "cos(a2*deg)"
  s2: "sin(a2*deg)"
  c3: "cos(a3*deg)"
  s3: "sin(a3*deg)"
  rod_It: "link_mass*(3*link_radius^2 + link_length^2)/12*1e-6"   # kg m^2, one rod, across
  rod_Ia: "link_mass*link_radius^2/2*1e-6"                        # kg m^2, one rod, along
  dI: "2*(rod_It - rod_Ia)"   # two rods: I = 2 It 1 - dI n n^T; file products Ixy = +dI nx ny
pose:
  rotation: [[rx, x], [ry, y], [rz, z]]   # the platform only translates: rx, ry, rz stay 0
  task: [x, y, z, C, A]
  ranges: {x: [-150, 150], y: [-150, 150], z: [300, 500], C: [-180, 180], A: [-30, 30]}
home: {x: 0, y: 0, z: z0, rx: 0, ry: 0, rz: 0}
limbs:
  - name: leg1
    joints:
      - name: S1
        type: P
        axis: [0, 0, 1]
        actuated: true
        offset: s_h
        drive: {inertia: screw_drive}
        limits: [stroke_min, "stroke_min + stroke"]
        body: {mass: saddle_mass, com: ["screw_radius*c1", "screw_radius*s1", s_h], inertia: [0, 0, 0, 0, 0, 0]}
      - name: U1a
        type: U
        limits: [[-hooke, hooke], [-hooke, hooke]]
        at: ["r_B*c1", "r_B*s1", s_h]
        axes: [["-s1", c1, 0], ["-nz*c1", "-nz*s1", nr]]
        body:
          mass: "2*link_mass"
          com: ["(r_B + platform_radius)/2*c1", "(r_B + platform_radius)/2*s1", "z0 + h_leg/2"]
          inertia: ["2*rod_It - dI*(nr*c1)^2", "2*rod_It - dI*(nr*s1)^2", "2*rod_It - dI*nz^2",
                    "dI*nr^2*c1*s1", "dI*nr*c1*nz", "dI*nr*s1*nz"]
      - {name: U1b, type: U, limits: [[-hooke, hooke], [-hooke, hooke]], at: ["platform_radius*c1", "platform_radius*s1", z0], axes: [["-nz*c1", "-nz*s1", nr], ["-s1", c1, 0]]}
    segments:
      - from: U1a
        to: U1b
        section: {A: "2*pi*link_radius^2", I: "2*pi*link_radius^4/4", J: leg_J}
        material: {E: E, G: G}
  - name: leg2
    joints:
      - name: S2
        type: P
        axis: [0, 0, 1]
        actuated: true
        offset: s_h
        drive: {inertia: screw_drive}
        limits: [stroke_min, "stroke_min + stroke"]
        body: {mass: saddle_mass, com: ["screw_radius*c2", "screw_radius*s2", s_h], inertia: [0, 0, 0, 0, 0, 0]}
      - name: U2a
        type: U
        limits: [[-hooke, hooke], [-hooke, hooke]]
        at: ["r_B*c2", "r_B*s2", s_h]
        axes: [["-s2", c2, 0], ["-nz*c2", "-nz*s2", nr]]
        body:
          mass: "2*link_mass"
          com: ["(r_B + platform_radius)/2*c2", "(r_B + platform_radius)/2*s2", "z0 + h_leg/2"]
          inertia: ["2*rod_It - dI*(nr*c2)^2", "2*rod_It - dI*(nr*s2)^2", "2*rod_It - dI*nz^2",
                    "dI*nr^2*c2*s2", "dI*nr*c2*nz", "dI*nr*s2*nz"]
      - {name: U2b, type: U, limits: [[-hooke, hooke], [-hooke, hooke]], at: ["platform_radius*c2", "platform_radius*s2", z0], axes: [["-nz*c2", "-nz*s2", nr], ["-s2", c2, 0]]}
    segments:
      - from: U2a
        to: U2b
        section: {A: "2*pi*link_radius^2", I: "2*pi*link_radius^4/4", J: leg_J}
        material: {E: E, G: G}
  - name: leg3
    joints:
      - name: S3
        type: P
        axis: [0, 0, 1]
        actuated: true
        offset: s_h
        drive: {inertia: screw_drive}
        limits: [stroke_min, "stroke_min + stroke"]
        body: {mass: saddle_mass, com: ["screw_radius*c3", "screw_radius*s3", s_h], inertia: [0, 0, 0, 0, 0, 0]}
      - name: U3a
        type: U
        limits: [[-hooke, hooke], [-hooke, hooke]]
        at: ["r_B*c3", "r_B*s3", s_h]
        axes: [["-s3", c3, 0], ["-nz*c3", "-nz*s3", nr]]
        body:
          mass: "2*link_mass"
          com: ["(r_B + platform_radius)/2*c3", "(r_B + platform_radius)/2*s3", "z0 + h_leg/2"]
          inertia: ["2*rod_It - dI*(nr*c3)^2", "2*rod_It - dI*(nr*s3)^2", "2*rod_It - dI*nz^2",
                    "dI*nr^2*c3*s3", "dI*nr*c3*nz", "dI*nr*s3*nz"]
      - {name: U3b, type: U, limits: [[-hooke, hooke], [-hooke, hooke]], at: ["platform_radius*c3", "platform_radius*s3", z0], axes: [["-nz*c3", "-nz*s3", nr], ["-s3", c3, 0]]}
    segments:
      - from: U3a
        to: U3b
        section: {A: "2*pi*link_radius^2", I: "2*pi*link_radius^4/4", J: leg_J}
        material: {E: E, G: G}
platform:
  body: {mass: platform_mass, com: [0, 0, z0], inertia: [0, 0, 0, 0, 0, 0]}
head:
  joints:
    - name: C
      type: R
      at: [0, 0, z0]
      axis: [0, 0, 1]
      drive: {inertia: rotor_C}
      body: {mass: h1_mass, com: [h1_com_x, h1_com_y, "z0 + h1_com_z"], inertia: [h1_Ixx, h1_Iyy, h1_Izz, 0, 0, 0]}
    - name: A
      type: R
      at: [d2_x, d2_y, "z0 + d2_z"]
      axis: [1, 0, 0]
      drive: {inertia: rotor_A}
      body: {mass: h2_mass, com: ["d2_x + h2_com_x", "d2_y + h2_com_y", "z0 + d2_z + h2_com_z"], inertia: [h2_Ixx, h2_Iyy, h2_Izz, 0, 0, 0]}
  tool: ["d2_x + tip_x", "d2_y + tip_y", "z0 + d2_z + tip_z"]
gravity: [0, 0, "-g"]
