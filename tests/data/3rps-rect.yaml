format: pkm-machine/1
name: 3-RPS with rectangular legs
description: >
  The 3-RPS demo (3rps-demo.yaml) with legs that face a way: a solid rectangle, a box and a
  rectangle with its own shear areas, each turning with the link after its R joint.
parameters: {rb: 200, rp: 100, h: 300, b: 40, hh: 25, t: 4, c2: "cos(120*deg)", s2: "sin(120*deg)"}
pose:
  rotation: [[a, x], [b, y], [c, z]]
  task: [z, a, b]
  ranges: {z: [250, 400], a: [-20, 20], b: [-20, 20]}
home: {x: 0, y: 0, z: h, a: 0, b: 0, c: 0}
limbs:
  - name: leg1
    joints:
      - {name: R1, type: R, at: [rb, 0, 0], axis: [0, 1, 0]}
      - {name: P1, type: P, axis: ["rp - rb", 0, h], actuated: true, offset: "hypot(rb - rp, h)"}
      - {name: S1, type: S, at: [rp, 0, h]}
    segments:   # width b along the R axis, height hh in the leg's plane
      - {from: R1, to: S1, section: {b: b, h: hh, y: [0, 1, 0]}, material: {E: 210000, G: 80000}}
  - name: leg2
    joints:
      - {name: R2, type: R, at: ["rb*c2", "rb*s2", 0], axis: ["-s2", c2, 0]}
      - {name: P2, type: P, axis: ["(rp - rb)*c2", "(rp - rb)*s2", h], actuated: true, offset: "hypot(rb - rp, h)"}
      - {name: S2, type: S, at: ["rp*c2", "rp*s2", h]}
    segments:   # a box, its y along the R axis
      - {from: R2, to: S2, section: {b: b, h: hh, t: t, y: ["-s2", c2, 0]}, material: {E: 210000, G: 80000}}
  - name: leg3
    joints:
      - {name: R3, type: R, at: ["rb*c2", "-rb*s2", 0], axis: [s2, c2, 0]}
      - {name: P3, type: P, axis: ["(rp - rb)*c2", "-(rp - rb)*s2", h], actuated: true, offset: "hypot(rb - rp, h)"}
      - {name: S3, type: S, at: ["rp*c2", "-rp*s2", h]}
    segments:   # y vertical (its part across the leg, in the leg's plane): the width in that plane
      - {from: R3, to: S3, section: {b: b, h: hh, y: [0, 0, 1], shear_area_y: 850, shear_area_z: 830},
         material: {E: 210000, G: 80000}}
