format: pkm-machine/1
name: long limb
pose: {rotation: [[a, x], [b, y], [c, z]], task: [z]}
home: {x: 0, y: 0, z: 100, a: 0, b: 0, c: 0}
limbs:
  - name: snake
    joints:
      - {name: S0, type: S, at: [0, 0, 0]}
      - {name: S1, type: S, at: [0, 0, 4]}
      - {name: S2, type: S, at: [0, 0, 8]}
      - {name: S3, type: S, at: [0, 0, 12]}
      - {name: S4, type: S, at: [0, 0, 16]}
      - {name: S5, type: S, at: [0, 0, 20]}
      - {name: S6, type: S, at: [0, 0, 24]}
      - {name: S7, type: S, at: [0, 0, 28]}
      - {name: S8, type: S, at: [0, 0, 32]}
