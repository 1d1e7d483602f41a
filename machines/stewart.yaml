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
# Masses (dynamics; this file's assumption for a hexapod of these dimensions: values of their
# class, not data of a built machine; every one is a parameter, `--set` to change it):
# - Each leg is a ball-screw actuator. The cylinder (housing, motor, screw, U yoke; cyl_m = 15 kg)
#   turns with the U only: the body on U_i. The piston rod (the 60 x 5 mm leg tube, 6.78 kg/m, over
#   rod_len = 650 mm = 4.4 kg, with the screw nut and the S housing: rod_m = 6 kg) also slides with
#   P_i: the body on P_i. COMs on the leg axis at home: the cylinder's cyl_com = 200 mm from the U
#   centre (the motor sits near the U), the rod's rod_com = 325 mm from the S centre (mid-rod).
#   Inertias about the COM: a solid cylinder (radius cyl_r = 50 mm, length cyl_len = 500 mm) and a
#   tube (radii 30/25 mm, length 650 mm), It across and Ia along the leg, turned into B's axes:
#   I = It (1 - n n^T) + Ia n n^T with n the unit leg axis at home (parameters n1x..n6z), written
#   in the file's product convention, Ixy = -I_xy(tensor) = +(It - Ia) nx ny.
# - Platform: plat_m = 80 kg, a plate of radius 350 mm (rp + 50) with the joint brackets and a
#   spindle (the 50-150 kg class of a hexapod's spindle carrier); COM on the platform axis in the
#   plane of the S centres (plat_com = 0), inertia of a solid disc 350 x 60 mm (2.47, 2.47,
#   4.9 kg m^2).
# - Drives: the rotating parts reflected to each slide, drive_m = (J_rotor + J_screw) (2 pi/lead)^2,
#   J_rotor = 3e-4 kg m^2 (1 kW AC servo class), J_screw = 1.5e-4 kg m^2 (steel screw 25 mm x
#   500 mm), lead 10 mm: 178 kg per leg, more than the platform; the drives dominate the inertia.
# - The limits' 450..1100 mm (a length ratio of 2.4) cannot be met by a plain cylinder and rod of
#   these lengths without the retracted rod passing behind the U centre (as through a gimbal):
#   the masses take the rod as long as the stroke and do not resolve this.
# - Check (pkm inverse-dynamics at rest at home, and by hand): each leg pushes 206.66 N =
#   g (plat_m/6 + rod_m (1 - rod_com (1 - nz^2)/l0) + cyl_m cyl_com (1 - nz^2)/l0) / nz, the
#   virtual work of a heave (l0 = 755.11 mm, nz = 0.92702); the legs carry the platform, most of
#   the rods' weight and a little of the cylinders' (the rest goes straight into the U joints).
format: pkm-machine/1
name: Stewart-Gough 6-UPS
description: >-
  6-UPS Stewart-Gough platform (hexapod) with six actuated legs in the classic semi-regular
  layout. Task: all six pose coordinates x, y, z, a, b, c.
source: >-
  Layout: J. E. Fichter, "A Stewart platform-based manipulator: general theory and practical
  construction", Int. J. Robotics Research 5(2), 157-182, 1986; parametrisation as in Jakobovic,
  Jelenkovic, "Kinematic evaluation and forward kinematic problem for Stewart platform based
  manipulators" (base and platform radii, angle between the closest joints). Dimensions,
  sections and masses are this file's assumption (see the comment at the top of this file).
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
  # ---- masses (dynamics; this file's assumption, see the header) ----
  cyl_m: 15        # kg, each leg's cylinder: housing, motor, ball screw, U yoke (moves with the U only)
  cyl_len: 500     # mm, its length from the U centre (for its inertia)
  cyl_r: 50        # mm, its radius (inertia of a solid cylinder)
  cyl_com: 200     # mm, its COM from the U centre along the leg (the motor sits near the U)
  rod_m: 6         # kg, each leg's piston rod with the screw nut and the S housing (moves with U and P)
  rod_len: 650     # mm, its length (= the stroke of the limits 450..1100 mm)
  rod_ro: 30       # mm, its outer radius: the 60 x 5 mm leg tube
  rod_ri: 25       # mm, its inner radius
  rod_com: 325     # mm, its COM from the S centre along the leg (mid-rod)
  plat_m: 80       # kg, platform plate with the joint brackets and a spindle (spindle carrier)
  plat_r: 350      # mm, radius of the plate (rp + 50 mm; inertia of a solid disc)
  plat_h: 60       # mm, its thickness
  plat_com: 0      # mm, COM above the plane of the S centres, on the platform axis
  drive_J: 3.0e-4  # kg m^2, motor rotor (1 kW AC servo class)
  screw_d: 25      # mm, ball screw diameter (spins with the rotor)
  lead: 10         # mm per revolution
  # ---- derived masses (kg) and inertias (kg m^2, about the COM) ----
  screw_J: "pi/32*7850*(screw_d*1e-3)^4*(cyl_len*1e-3)"   # kg m^2, steel screw as long as the cylinder
  drive_m: "(drive_J + screw_J)*(2*pi/(lead*1e-3))^2"     # kg, rotor + screw reflected to the slide
  cyl_It: "cyl_m*(3*cyl_r^2 + cyl_len^2)/12*1e-6"         # across the leg
  cyl_Ia: "cyl_m*cyl_r^2/2*1e-6"                          # along the leg
  cyl_dI: "cyl_It - cyl_Ia"   # I = It 1 - dI n n^T; file products Ixy = +dI nx ny
  rod_It: "rod_m*(3*(rod_ro^2 + rod_ri^2) + rod_len^2)/12*1e-6"
  rod_Ia: "rod_m*(rod_ro^2 + rod_ri^2)/2*1e-6"
  rod_dI: "rod_It - rod_Ia"
  plat_Ixx: "plat_m*(3*plat_r^2 + plat_h^2)/12*1e-6"
  plat_Izz: "plat_m*plat_r^2/2*1e-6"
  n1x: "(rp*cos(php1*deg) - rb*cos(phb1*deg))/len1"   # unit leg axis at home
  n1y: "(rp*sin(php1*deg) - rb*sin(phb1*deg))/len1"
  n1z: "z0/len1"
  n2x: "(rp*cos(php2*deg) - rb*cos(phb2*deg))/len2"   # unit leg axis at home
  n2y: "(rp*sin(php2*deg) - rb*sin(phb2*deg))/len2"
  n2z: "z0/len2"
  n3x: "(rp*cos(php3*deg) - rb*cos(phb3*deg))/len3"   # unit leg axis at home
  n3y: "(rp*sin(php3*deg) - rb*sin(phb3*deg))/len3"
  n3z: "z0/len3"
  n4x: "(rp*cos(php4*deg) - rb*cos(phb4*deg))/len4"   # unit leg axis at home
  n4y: "(rp*sin(php4*deg) - rb*sin(phb4*deg))/len4"
  n4z: "z0/len4"
  n5x: "(rp*cos(php5*deg) - rb*cos(phb5*deg))/len5"   # unit leg axis at home
  n5y: "(rp*sin(php5*deg) - rb*sin(phb5*deg))/len5"
  n5z: "z0/len5"
  n6x: "(rp*cos(php6*deg) - rb*cos(phb6*deg))/len6"   # unit leg axis at home
  n6y: "(rp*sin(php6*deg) - rb*sin(phb6*deg))/len6"
  n6z: "z0/len6"
pose:
  rotation: [[a, x], [b, y], [c, z]]   # R = R_x(a) R_y(b) R_z(c)
  task: [x, y, z, a, b, c]
  ranges: {x: [-100, 100], y: [-100, 100], z: [600, 800], a: [-15, 15], b: [-15, 15], c: [-20, 20]}
home: {x: 0, y: 0, z: z0, a: 0, b: 0, c: 0}
limbs:
  - name: leg1
    joints:
      - {name: U1, type: U, limits: [[-35, 35], [-35, 35]], at: ["rb*cos(phb1*deg)", "rb*sin(phb1*deg)", 0], axes: [["-sin(phb1*deg)", "cos(phb1*deg)", 0], ["cos(phb1*deg)", "sin(phb1*deg)", 0]],
         body: {mass: cyl_m, com: ["rb*cos(phb1*deg) + cyl_com*n1x", "rb*sin(phb1*deg) + cyl_com*n1y", "cyl_com*n1z"],
                inertia: ["cyl_It - cyl_dI*n1x^2", "cyl_It - cyl_dI*n1y^2", "cyl_It - cyl_dI*n1z^2", "cyl_dI*n1x*n1y", "cyl_dI*n1x*n1z", "cyl_dI*n1y*n1z"]}}
      - {name: P1, type: P, limits: [450, 1100], axis: ["rp*cos(php1*deg) - rb*cos(phb1*deg)", "rp*sin(php1*deg) - rb*sin(phb1*deg)", z0], actuated: true, offset: len1, drive: {inertia: drive_m},
         body: {mass: rod_m, com: ["rp*cos(php1*deg) - rod_com*n1x", "rp*sin(php1*deg) - rod_com*n1y", "z0 - rod_com*n1z"],
                inertia: ["rod_It - rod_dI*n1x^2", "rod_It - rod_dI*n1y^2", "rod_It - rod_dI*n1z^2", "rod_dI*n1x*n1y", "rod_dI*n1x*n1z", "rod_dI*n1y*n1z"]}}
      - {name: S1, type: S, limits: {axis: ["rp*cos(php1*deg) - rb*cos(phb1*deg)", "rp*sin(php1*deg) - rb*sin(phb1*deg)", z0], cone: 60}, at: ["rp*cos(php1*deg)", "rp*sin(php1*deg)", z0]}
    segments:
      - {from: U1, to: S1, section: {d: leg_d, t: leg_t}, material: {E: E, G: G}}
  - name: leg2
    joints:
      - {name: U2, type: U, limits: [[-35, 35], [-35, 35]], at: ["rb*cos(phb2*deg)", "rb*sin(phb2*deg)", 0], axes: [["-sin(phb2*deg)", "cos(phb2*deg)", 0], ["cos(phb2*deg)", "sin(phb2*deg)", 0]],
         body: {mass: cyl_m, com: ["rb*cos(phb2*deg) + cyl_com*n2x", "rb*sin(phb2*deg) + cyl_com*n2y", "cyl_com*n2z"],
                inertia: ["cyl_It - cyl_dI*n2x^2", "cyl_It - cyl_dI*n2y^2", "cyl_It - cyl_dI*n2z^2", "cyl_dI*n2x*n2y", "cyl_dI*n2x*n2z", "cyl_dI*n2y*n2z"]}}
      - {name: P2, type: P, limits: [450, 1100], axis: ["rp*cos(php2*deg) - rb*cos(phb2*deg)", "rp*sin(php2*deg) - rb*sin(phb2*deg)", z0], actuated: true, offset: len2, drive: {inertia: drive_m},
         body: {mass: rod_m, com: ["rp*cos(php2*deg) - rod_com*n2x", "rp*sin(php2*deg) - rod_com*n2y", "z0 - rod_com*n2z"],
                inertia: ["rod_It - rod_dI*n2x^2", "rod_It - rod_dI*n2y^2", "rod_It - rod_dI*n2z^2", "rod_dI*n2x*n2y", "rod_dI*n2x*n2z", "rod_dI*n2y*n2z"]}}
      - {name: S2, type: S, limits: {axis: ["rp*cos(php2*deg) - rb*cos(phb2*deg)", "rp*sin(php2*deg) - rb*sin(phb2*deg)", z0], cone: 60}, at: ["rp*cos(php2*deg)", "rp*sin(php2*deg)", z0]}
    segments:
      - {from: U2, to: S2, section: {d: leg_d, t: leg_t}, material: {E: E, G: G}}
  - name: leg3
    joints:
      - {name: U3, type: U, limits: [[-35, 35], [-35, 35]], at: ["rb*cos(phb3*deg)", "rb*sin(phb3*deg)", 0], axes: [["-sin(phb3*deg)", "cos(phb3*deg)", 0], ["cos(phb3*deg)", "sin(phb3*deg)", 0]],
         body: {mass: cyl_m, com: ["rb*cos(phb3*deg) + cyl_com*n3x", "rb*sin(phb3*deg) + cyl_com*n3y", "cyl_com*n3z"],
                inertia: ["cyl_It - cyl_dI*n3x^2", "cyl_It - cyl_dI*n3y^2", "cyl_It - cyl_dI*n3z^2", "cyl_dI*n3x*n3y", "cyl_dI*n3x*n3z", "cyl_dI*n3y*n3z"]}}
      - {name: P3, type: P, limits: [450, 1100], axis: ["rp*cos(php3*deg) - rb*cos(phb3*deg)", "rp*sin(php3*deg) - rb*sin(phb3*deg)", z0], actuated: true, offset: len3, drive: {inertia: drive_m},
         body: {mass: rod_m, com: ["rp*cos(php3*deg) - rod_com*n3x", "rp*sin(php3*deg) - rod_com*n3y", "z0 - rod_com*n3z"],
                inertia: ["rod_It - rod_dI*n3x^2", "rod_It - rod_dI*n3y^2", "rod_It - rod_dI*n3z^2", "rod_dI*n3x*n3y", "rod_dI*n3x*n3z", "rod_dI*n3y*n3z"]}}
      - {name: S3, type: S, limits: {axis: ["rp*cos(php3*deg) - rb*cos(phb3*deg)", "rp*sin(php3*deg) - rb*sin(phb3*deg)", z0], cone: 60}, at: ["rp*cos(php3*deg)", "rp*sin(php3*deg)", z0]}
    segments:
      - {from: U3, to: S3, section: {d: leg_d, t: leg_t}, material: {E: E, G: G}}
  - name: leg4
    joints:
      - {name: U4, type: U, limits: [[-35, 35], [-35, 35]], at: ["rb*cos(phb4*deg)", "rb*sin(phb4*deg)", 0], axes: [["-sin(phb4*deg)", "cos(phb4*deg)", 0], ["cos(phb4*deg)", "sin(phb4*deg)", 0]],
         body: {mass: cyl_m, com: ["rb*cos(phb4*deg) + cyl_com*n4x", "rb*sin(phb4*deg) + cyl_com*n4y", "cyl_com*n4z"],
                inertia: ["cyl_It - cyl_dI*n4x^2", "cyl_It - cyl_dI*n4y^2", "cyl_It - cyl_dI*n4z^2", "cyl_dI*n4x*n4y", "cyl_dI*n4x*n4z", "cyl_dI*n4y*n4z"]}}
      - {name: P4, type: P, limits: [450, 1100], axis: ["rp*cos(php4*deg) - rb*cos(phb4*deg)", "rp*sin(php4*deg) - rb*sin(phb4*deg)", z0], actuated: true, offset: len4, drive: {inertia: drive_m},
         body: {mass: rod_m, com: ["rp*cos(php4*deg) - rod_com*n4x", "rp*sin(php4*deg) - rod_com*n4y", "z0 - rod_com*n4z"],
                inertia: ["rod_It - rod_dI*n4x^2", "rod_It - rod_dI*n4y^2", "rod_It - rod_dI*n4z^2", "rod_dI*n4x*n4y", "rod_dI*n4x*n4z", "rod_dI*n4y*n4z"]}}
      - {name: S4, type: S, limits: {axis: ["rp*cos(php4*deg) - rb*cos(phb4*deg)", "rp*sin(php4*deg) - rb*sin(phb4*deg)", z0], cone: 60}, at: ["rp*cos(php4*deg)", "rp*sin(php4*deg)", z0]}
    segments:
      - {from: U4, to: S4, section: {d: leg_d, t: leg_t}, material: {E: E, G: G}}
  - name: leg5
    joints:
      - {name: U5, type: U, limits: [[-35, 35], [-35, 35]], at: ["rb*cos(phb5*deg)", "rb*sin(phb5*deg)", 0], axes: [["-sin(phb5*deg)", "cos(phb5*deg)", 0], ["cos(phb5*deg)", "sin(phb5*deg)", 0]],
         body: {mass: cyl_m, com: ["rb*cos(phb5*deg) + cyl_com*n5x", "rb*sin(phb5*deg) + cyl_com*n5y", "cyl_com*n5z"],
                inertia: ["cyl_It - cyl_dI*n5x^2", "cyl_It - cyl_dI*n5y^2", "cyl_It - cyl_dI*n5z^2", "cyl_dI*n5x*n5y", "cyl_dI*n5x*n5z", "cyl_dI*n5y*n5z"]}}
      - {name: P5, type: P, limits: [450, 1100], axis: ["rp*cos(php5*deg) - rb*cos(phb5*deg)", "rp*sin(php5*deg) - rb*sin(phb5*deg)", z0], actuated: true, offset: len5, drive: {inertia: drive_m},
         body: {mass: rod_m, com: ["rp*cos(php5*deg) - rod_com*n5x", "rp*sin(php5*deg) - rod_com*n5y", "z0 - rod_com*n5z"],
                inertia: ["rod_It - rod_dI*n5x^2", "rod_It - rod_dI*n5y^2", "rod_It - rod_dI*n5z^2", "rod_dI*n5x*n5y", "rod_dI*n5x*n5z", "rod_dI*n5y*n5z"]}}
      - {name: S5, type: S, limits: {axis: ["rp*cos(php5*deg) - rb*cos(phb5*deg)", "rp*sin(php5*deg) - rb*sin(phb5*deg)", z0], cone: 60}, at: ["rp*cos(php5*deg)", "rp*sin(php5*deg)", z0]}
    segments:
      - {from: U5, to: S5, section: {d: leg_d, t: leg_t}, material: {E: E, G: G}}
  - name: leg6
    joints:
      - {name: U6, type: U, limits: [[-35, 35], [-35, 35]], at: ["rb*cos(phb6*deg)", "rb*sin(phb6*deg)", 0], axes: [["-sin(phb6*deg)", "cos(phb6*deg)", 0], ["cos(phb6*deg)", "sin(phb6*deg)", 0]],
         body: {mass: cyl_m, com: ["rb*cos(phb6*deg) + cyl_com*n6x", "rb*sin(phb6*deg) + cyl_com*n6y", "cyl_com*n6z"],
                inertia: ["cyl_It - cyl_dI*n6x^2", "cyl_It - cyl_dI*n6y^2", "cyl_It - cyl_dI*n6z^2", "cyl_dI*n6x*n6y", "cyl_dI*n6x*n6z", "cyl_dI*n6y*n6z"]}}
      - {name: P6, type: P, limits: [450, 1100], axis: ["rp*cos(php6*deg) - rb*cos(phb6*deg)", "rp*sin(php6*deg) - rb*sin(phb6*deg)", z0], actuated: true, offset: len6, drive: {inertia: drive_m},
         body: {mass: rod_m, com: ["rp*cos(php6*deg) - rod_com*n6x", "rp*sin(php6*deg) - rod_com*n6y", "z0 - rod_com*n6z"],
                inertia: ["rod_It - rod_dI*n6x^2", "rod_It - rod_dI*n6y^2", "rod_It - rod_dI*n6z^2", "rod_dI*n6x*n6y", "rod_dI*n6x*n6z", "rod_dI*n6y*n6z"]}}
      - {name: S6, type: S, limits: {axis: ["rp*cos(php6*deg) - rb*cos(phb6*deg)", "rp*sin(php6*deg) - rb*sin(phb6*deg)", z0], cone: 60}, at: ["rp*cos(php6*deg)", "rp*sin(php6*deg)", z0]}
    segments:
      - {from: U6, to: S6, section: {d: leg_d, t: leg_t}, material: {E: E, G: G}}
platform:
  body: {mass: plat_m, com: [0, 0, "z0 + plat_com"], inertia: [plat_Ixx, plat_Ixx, plat_Izz, 0, 0, 0]}
gravity: [0, 0, -9.81]
