# 3-UPU translational tripod (Tsai type), written by a new user from docs/machine-format.md.
# Base U centres B_i at radius rb, angles 0/120/240 deg, z = 0; platform U centres A_i at radius rp,
# z = h at home. Leg i lies in the plane of u_i = (cos, sin, 0) and z; t_i = (-sin, cos, 0).
# U1 axes: t_i (base), then m_i = t_i x n_i; U2 axes: m_i, then t_i (platform) -> each limb
# carries one constraint couple along n_i; three legs: translation only.
format: pkm-machine/1
name: 3-UPU translational tripod
description: Tsai-type 3-UPU, three actuated ball-screw legs, pure translation x, y, z.
source: new-user trial; dimensions and masses assumed.
parameters:
  rb: 400
  rp: 150
  h: 600
  leg_d: 60
  leg_t: 6
  E: 210000
  G: 80000
  c2: "cos(120*deg)"
  s2: "sin(120*deg)"
  L: "hypot(rb - rp, h)"       # 650 mm
  nr: "(rp - rb)/L"            # radial part of n
  nz: "h/L"
  # masses (kg), inertias (kg m^2)
  cyl_m: 12        # cylinder + motor, on U (moves with the base U only)
  cyl_com: 180     # mm from B_i along the leg
  cyl_len: 400
  cyl_r: 45
  rod_m: 5         # piston rod, on P
  rod_com: 250     # mm from A_i back along the leg
  rod_len: 500
  rod_ro: 30
  rod_ri: 24
  brk_m: 1.5       # platform-side U bracket, on the last U (moves with the platform)
  plat_m: 40       # platform
  plat_r: 200
  plat_t: 40
  drive_m: 60      # kg reflected to each slide
  cyl_It: "cyl_m*(3*cyl_r^2 + cyl_len^2)/12*1e-6"
  cyl_Ia: "cyl_m*cyl_r^2/2*1e-6"
  cyl_dI: "cyl_It - cyl_Ia"
  rod_It: "rod_m*(3*(rod_ro^2 + rod_ri^2) + rod_len^2)/12*1e-6"
  rod_Ia: "rod_m*(rod_ro^2 + rod_ri^2)/2*1e-6"
  rod_dI: "rod_It - rod_Ia"
  plat_Ixx: "plat_m*(3*plat_r^2 + plat_t^2)/12*1e-6"
  plat_Izz: "plat_m*plat_r^2/2*1e-6"
pose:
  rotation: [[a, x], [b, y], [c, z]]
  task: [x, y, z]
  ranges: {x: [-100, 100], y: [-100, 100], z: [500, 750]}
home: {x: 0, y: 0, z: h, a: 0, b: 0, c: 0}
limbs:
  - name: leg1
    joints:
      - {name: Ub1, type: U, at: [rb, 0, 0], axes: [[0, 1, 0], [nz, 0, "-nr"]], limits: [[-40, 40], [-40, 40]],
         body: {mass: cyl_m, com: ["rb + cyl_com*nr", 0, "cyl_com*nz"],
                inertia: ["cyl_It - cyl_dI*nr^2", cyl_It, "cyl_It - cyl_dI*nz^2", 0, "cyl_dI*nr*nz", 0]}}
      - {name: P1, type: P, axis: [nr, 0, nz], actuated: true, offset: L, limits: [450, 850], drive: {inertia: drive_m},
         body: {mass: rod_m, com: ["rp - rod_com*nr", 0, "h - rod_com*nz"],
                inertia: ["rod_It - rod_dI*nr^2", rod_It, "rod_It - rod_dI*nz^2", 0, "rod_dI*nr*nz", 0]}}
      - {name: Up1, type: U, at: [rp, 0, h], axes: [[nz, 0, "-nr"], [0, 1, 0]], limits: [[-40, 40], [-40, 40]],
         body: {mass: brk_m, com: [rp, 0, h]}}
    segments:
      - {from: Ub1, to: Up1, section: {d: leg_d, t: leg_t}, material: {E: E, G: G}}
  - name: leg2
    joints:
      - {name: Ub2, type: U, at: ["rb*c2", "rb*s2", 0], axes: [["-s2", c2, 0], ["nz*c2", "nz*s2", "-nr"]], limits: [[-40, 40], [-40, 40]],
         body: {mass: cyl_m, com: ["(rb + cyl_com*nr)*c2", "(rb + cyl_com*nr)*s2", "cyl_com*nz"],
                inertia: ["cyl_It - cyl_dI*(nr*c2)^2", "cyl_It - cyl_dI*(nr*s2)^2", "cyl_It - cyl_dI*nz^2", "cyl_dI*nr^2*c2*s2", "cyl_dI*nr*c2*nz", "cyl_dI*nr*s2*nz"]}}
      - {name: P2, type: P, axis: ["nr*c2", "nr*s2", nz], actuated: true, offset: L, limits: [450, 850], drive: {inertia: drive_m},
         body: {mass: rod_m, com: ["(rp - rod_com*nr)*c2", "(rp - rod_com*nr)*s2", "h - rod_com*nz"],
                inertia: ["rod_It - rod_dI*(nr*c2)^2", "rod_It - rod_dI*(nr*s2)^2", "rod_It - rod_dI*nz^2", "rod_dI*nr^2*c2*s2", "rod_dI*nr*c2*nz", "rod_dI*nr*s2*nz"]}}
      - {name: Up2, type: U, at: ["rp*c2", "rp*s2", h], axes: [["nz*c2", "nz*s2", "-nr"], ["-s2", c2, 0]], limits: [[-40, 40], [-40, 40]],
         body: {mass: brk_m, com: ["rp*c2", "rp*s2", h]}}
    segments:
      - {from: Ub2, to: Up2, section: {d: leg_d, t: leg_t}, material: {E: E, G: G}}
  - name: leg3
    joints:
      - {name: Ub3, type: U, at: ["rb*c2", "-rb*s2", 0], axes: [[s2, c2, 0], ["nz*c2", "-nz*s2", "-nr"]], limits: [[-40, 40], [-40, 40]],
         body: {mass: cyl_m, com: ["(rb + cyl_com*nr)*c2", "-(rb + cyl_com*nr)*s2", "cyl_com*nz"],
                inertia: ["cyl_It - cyl_dI*(nr*c2)^2", "cyl_It - cyl_dI*(nr*s2)^2", "cyl_It - cyl_dI*nz^2", "-cyl_dI*nr^2*c2*s2", "cyl_dI*nr*c2*nz", "-cyl_dI*nr*s2*nz"]}}
      - {name: P3, type: P, axis: ["nr*c2", "-nr*s2", nz], actuated: true, offset: L, limits: [450, 850], drive: {inertia: drive_m},
         body: {mass: rod_m, com: ["(rp - rod_com*nr)*c2", "-(rp - rod_com*nr)*s2", "h - rod_com*nz"],
                inertia: ["rod_It - rod_dI*(nr*c2)^2", "rod_It - rod_dI*(nr*s2)^2", "rod_It - rod_dI*nz^2", "-rod_dI*nr^2*c2*s2", "rod_dI*nr*c2*nz", "-rod_dI*nr*s2*nz"]}}
      - {name: Up3, type: U, at: ["rp*c2", "-rp*s2", h], axes: [["nz*c2", "-nz*s2", "-nr"], [s2, c2, 0]], limits: [[-40, 40], [-40, 40]],
         body: {mass: brk_m, com: ["rp*c2", "-rp*s2", h]}}
    segments:
      - {from: Ub3, to: Up3, section: {d: leg_d, t: leg_t}, material: {E: E, G: G}}
platform:
  body: {mass: plat_m, com: [0, 0, h], inertia: [plat_Ixx, plat_Ixx, plat_Izz, 0, 0, 0]}
