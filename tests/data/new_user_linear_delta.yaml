# new_user_linear_delta.yaml -- a linear delta (3-PUU) written by a first-time pkm user from the
# user docs only (README, docs/machine-format.md, docs/cli.md), in the new-user trial of
# 2026-12-22 (issue 14). Three vertical rails at 120 deg on a circle of radius R, an actuated
# slider on each, a rigid steel rod of length L between two Hooke joints, the platform joints on
# a circle of radius r; the platform translates (task x, y, z). Checked by hand by that user:
# K_zz = 3 (EA/L) (h/L)^2, K_xx = 1.5 (EA/L) (D/L)^2, K_rz = 3 (GJ/L) (h/L)^2 at home equal
# `pkm machine check`'s values. Its Hooke joints' axes are in the order that keeps the platform
# from turning: tests/cli/machines.sh checks that `machine check` shows it (and shows the turn
# when the platform joints' two axes are swapped).
format: pkm-machine/1
name: linear delta 3-PUU
description: >
  Linear delta (3-PUU): three vertical rails at 120 deg on a circle of radius R, an actuated
  slider on each, a rigid rod of length L between two universal joints (slider, platform),
  platform joints on a circle of radius r. Slider U: a1 tangent to the circle (fixed in the
  slider), a2 normal to a1 and the rod (fixed in the rod). Platform U: a1 = the same normal
  (fixed in the rod), a2 = the same tangent (fixed in the platform), so the platform translates.
  Base frame: origin on the bed under the centre, z up; rails from z = zr to zr + 600 mm.
parameters:
  R: 250            # mm, rail circle radius
  r: 60             # mm, platform joint radius
  L: 400            # mm, rod length (U centre to U centre)
  d: 12             # mm, rod diameter (solid steel)
  E: 210000         # MPa
  G: 80000          # MPa
  zr: 400           # mm, z of the bottom of the rails (stroke 0)
  s0: 300           # mm, slider stroke at home (mid-stroke)
  D: "R - r"        # mm, horizontal rail-to-platform-joint distance at home
  h: "sqrt(L^2 - D^2)"   # mm, vertical drop of the rod at home
  zs: "zr + s0"     # mm, slider U height at home
  zp: "zs - h"      # mm, platform height at home
  c1: "cos(0*deg)"
  s1: "sin(0*deg)"
  c2: "cos(120*deg)"
  s2: "sin(120*deg)"
  c3: "cos(240*deg)"
  s3: "sin(240*deg)"
pose:
  rotation: [[a, x], [b, y], [c, z]]
  task: [x, y, z]
  ranges: {x: [-100, 100], y: [-100, 100], z: [200, 550]}
home: {x: 0, y: 0, z: zp, a: 0, b: 0, c: 0}
limbs:
  - name: leg1
    joints:
      - {name: P1, type: P, axis: [0, 0, 1], actuated: true, offset: s0, limits: [0, 600]}
      - {name: Us1, type: U, at: ["R*c1", "R*s1", zs], axes: [["-s1", c1, 0], ["-h*c1", "-h*s1", D]]}
      - {name: Up1, type: U, at: ["r*c1", "r*s1", zp], axes: [["-h*c1", "-h*s1", D], ["-s1", c1, 0]]}
    segments:
      - {from: Us1, to: Up1, section: {d: d}, material: {E: E, G: G}}
  - name: leg2
    joints:
      - {name: P2, type: P, axis: [0, 0, 1], actuated: true, offset: s0, limits: [0, 600]}
      - {name: Us2, type: U, at: ["R*c2", "R*s2", zs], axes: [["-s2", c2, 0], ["-h*c2", "-h*s2", D]]}
      - {name: Up2, type: U, at: ["r*c2", "r*s2", zp], axes: [["-h*c2", "-h*s2", D], ["-s2", c2, 0]]}
    segments:
      - {from: Us2, to: Up2, section: {d: d}, material: {E: E, G: G}}
  - name: leg3
    joints:
      - {name: P3, type: P, axis: [0, 0, 1], actuated: true, offset: s0, limits: [0, 600]}
      - {name: Us3, type: U, at: ["R*c3", "R*s3", zs], axes: [["-s3", c3, 0], ["-h*c3", "-h*s3", D]]}
      - {name: Up3, type: U, at: ["r*c3", "r*s3", zp], axes: [["-h*c3", "-h*s3", D], ["-s3", c3, 0]]}
    segments:
      - {from: Us3, to: Up3, section: {d: d}, material: {E: E, G: G}}
