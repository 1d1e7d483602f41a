format: pkm-machine/1
name: 3-RPS demo
parameters: {rb: 200, rp: 100, h: 300, d: 30, c2: "cos(120*deg)", s2: "sin(120*deg)"}
pose:
  rotation: [[a, x], [b, y], [c, z]]
  task: [z, a, b]
  ranges: {z: [250, 400], a: [-20, 20], b: [-20, 20]}
home: {x: 0, y: 0, z: h, a: 0, b: 0, c: 0}
limbs:
  - name: leg¿Ø1
    joints:
      - {name: R1, type: R, at: [rb, 0, 0], axis: [0, 1, 0]}
      - {name: P1, type: P, axis: ["rp - rb", 0, h], actuated: true, offset: "hypot(rb - rp, h)"}
      - {name: S1, type: S, at: [rp, 0, h]}
    segments:
      - {from: R1, to: S1, section: {d: d}, material: {E: 210000, G: 80000}}
  - name: leg2
    joints:
      - {name: R2, type: R, at: ["rb*c2", "rb*s2", 0], axis: ["-s2", c2, 0]}
      - {name: P2, type: P, axis: ["(rp - rb)*c2", "(rp - rb)*s2", h], actuated: true, offset: "hypot(rb - rp, h)"}
      - {name: S2, type: S, at: ["rp*c2", "rp*s2", h]}
    segments:
      - {from: R2, to: S2, section: {d: d}, material: {E: 210000, G: 80000}}
  - name: leg3
    joints:
      - {name: R3, type: R, at: ["rb*c2", "-rb*s2", 0], axis: [s2, c2, 0]}
      - {name: P3, type: P, axis: ["(rp - rb)*c2", "-(rp - rb)*s2", h], actuated: true, offset: "hypot(rb - rp, h)"}
      - {name: S3, type: S, at: ["rp*c2", "-rp*s2", h]}
    segments:
      - {from: R3, to: S3, section: {d: d}, material: {E: 210000, G: 80000}}
