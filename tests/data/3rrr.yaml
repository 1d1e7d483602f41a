# A planar 3-RRR (tests): R drive at the base A_i, passive R elbow B_i between two elastic
# segments, passive R at the platform C_i; all axes along z, everything in the plane z = 0.
# Limb i along u_i = (cos a_i, sin a_i), t_i = e_z x u_i, a_i = 90, 210, 330 deg:
# A_i = 400 u_i, B_i = 250 u_i + 132.29 t_i, C_i = p + 100 u_i; both links 200 mm long.
# Limb leg1 is at full stretch (|A_1 - C_1| = 400 mm, a boundary singularity) at x = 0,
# y = -100 mm, c = 0.
format: pkm-machine/1
name: planar 3-RRR
parameters: {rA: 400, rB: 250, eB: "sqrt(200^2 - 150^2)", rC: 100, d: 30, c1: 0, s1: 1, c2: "cos(210*deg)", s2: "sin(210*deg)", c3: "cos(330*deg)", s3: "sin(330*deg)"}
pose:
  rotation: [[a, x], [b, y], [c, z]]
  task: [x, y, c]
  ranges: {x: [-50, 50], y: [-50, 50], c: [-20, 20]}
home: {x: 0, y: 0, z: 0, a: 0, b: 0, c: 0}
limbs:
  - name: leg1
    joints:
      - {name: A1, type: R, at: ["rA*c1 - 0*s1", "rA*s1 + 0*c1", 0], axis: [0, 0, 1], actuated: true}
      - {name: B1, type: R, at: ["rB*c1 - eB*s1", "rB*s1 + eB*c1", 0], axis: [0, 0, 1]}
      - {name: C1, type: R, at: ["rC*c1 - 0*s1", "rC*s1 + 0*c1", 0], axis: [0, 0, 1]}
    segments:
      - {from: A1, to: B1, section: {d: d}, material: {E: 210000, G: 80000}}
      - {from: B1, to: C1, section: {d: d}, material: {E: 210000, G: 80000}}
  - name: leg2
    joints:
      - {name: A2, type: R, at: ["rA*c2 - 0*s2", "rA*s2 + 0*c2", 0], axis: [0, 0, 1], actuated: true}
      - {name: B2, type: R, at: ["rB*c2 - eB*s2", "rB*s2 + eB*c2", 0], axis: [0, 0, 1]}
      - {name: C2, type: R, at: ["rC*c2 - 0*s2", "rC*s2 + 0*c2", 0], axis: [0, 0, 1]}
    segments:
      - {from: A2, to: B2, section: {d: d}, material: {E: 210000, G: 80000}}
      - {from: B2, to: C2, section: {d: d}, material: {E: 210000, G: 80000}}
  - name: leg3
    joints:
      - {name: A3, type: R, at: ["rA*c3 - 0*s3", "rA*s3 + 0*c3", 0], axis: [0, 0, 1], actuated: true}
      - {name: B3, type: R, at: ["rB*c3 - eB*s3", "rB*s3 + eB*c3", 0], axis: [0, 0, 1]}
      - {name: C3, type: R, at: ["rC*c3 - 0*s3", "rC*s3 + 0*c3", 0], axis: [0, 0, 1]}
    segments:
      - {from: A3, to: B3, section: {d: d}, material: {E: 210000, G: 80000}}
      - {from: B3, to: C3, section: {d: d}, material: {E: 210000, G: 80000}}
