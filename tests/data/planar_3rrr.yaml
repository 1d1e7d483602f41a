# A planar 3-RRR (test machine of the FE check, issue 16): three revolute drives at the base,
# passive revolute elbows and passive revolute joints on the platform, all axes along z; two
# elastic links per limb (crank base -> elbow, rod elbow -> platform), so each elbow is a
# passive joint between two elastic segments.
#
# Geometry (mm): base joints B_i on radius rb at 90, 210, 330 deg; platform joints A_i on radius
# rp at the same angles (platform frame = base frame at home); elbow E_i = (rb + rp)/2 u_i +
# e t_i (u_i radial, t_i = e_z x u_i), so crank and rod are both sqrt(150^2 + 150^2) = 212.1 mm
# long and meet at 90 deg at home. Links: solid steel rods d = 30 mm. The out-of-plane wrenches
# (Fz, Mx, My) are carried by the links' bending and torsion.
format: pkm-machine/1
name: planar 3-RRR (test)
parameters: {rb: 400, rp: 100, e: 150, d: 30, E: 210000, G: 80000}
pose:
  rotation: [[a, x], [b, y], [c, z]]
  task: [x, y, c]
  ranges: {x: [-40, 40], y: [-40, 40], c: [-10, 10]}
home: {x: 0, y: 0, z: 0, a: 0, b: 0, c: 0}
limbs:
  - name: leg1
    joints:
      - {name: B1, type: R, at: ["rb*cos(90*deg)", "rb*sin(90*deg)", 0], axis: [0, 0, 1], actuated: true}
      - {name: E1, type: R, at: ["(rb + rp)/2*cos(90*deg) - e*sin(90*deg)", "(rb + rp)/2*sin(90*deg) + e*cos(90*deg)", 0], axis: [0, 0, 1]}
      - {name: A1, type: R, at: ["rp*cos(90*deg)", "rp*sin(90*deg)", 0], axis: [0, 0, 1]}
    segments:
      - {from: B1, to: E1, section: {d: d}, material: {E: E, G: G}}
      - {from: E1, to: A1, section: {d: d}, material: {E: E, G: G}}
  - name: leg2
    joints:
      - {name: B2, type: R, at: ["rb*cos(210*deg)", "rb*sin(210*deg)", 0], axis: [0, 0, 1], actuated: true}
      - {name: E2, type: R, at: ["(rb + rp)/2*cos(210*deg) - e*sin(210*deg)", "(rb + rp)/2*sin(210*deg) + e*cos(210*deg)", 0], axis: [0, 0, 1]}
      - {name: A2, type: R, at: ["rp*cos(210*deg)", "rp*sin(210*deg)", 0], axis: [0, 0, 1]}
    segments:
      - {from: B2, to: E2, section: {d: d}, material: {E: E, G: G}}
      - {from: E2, to: A2, section: {d: d}, material: {E: E, G: G}}
  - name: leg3
    joints:
      - {name: B3, type: R, at: ["rb*cos(330*deg)", "rb*sin(330*deg)", 0], axis: [0, 0, 1], actuated: true}
      - {name: E3, type: R, at: ["(rb + rp)/2*cos(330*deg) - e*sin(330*deg)", "(rb + rp)/2*sin(330*deg) + e*cos(330*deg)", 0], axis: [0, 0, 1]}
      - {name: A3, type: R, at: ["rp*cos(330*deg)", "rp*sin(330*deg)", 0], axis: [0, 0, 1]}
    segments:
      - {from: B3, to: E3, section: {d: d}, material: {E: E, G: G}}
      - {from: E3, to: A3, section: {d: d}, material: {E: E, G: G}}
