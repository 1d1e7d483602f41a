format: pkm-machine/1
name: long limb
pose: {rotation: [[a, x], [b, y], [c, z]], task: [z]}
home: {x: 0, y: 0, z: 100, a: 0, b: 0, c: 0}
limbs:
  - name: snake
    joints:
      - {name: R0, type: R, at: [0, 0, 0], axis: [1, 0, 0]}
      - {name: R1, type: R, at: [0, 0, 4], axis: [1, 0, 0]}
      - {name: R2, type: R, at: [0, 0, 8], axis: [1, 0, 0]}
      - {name: R3, type: R, at: [0, 0, 12], axis: [1, 0, 0]}
      - {name: R4, type: R, at: [0, 0, 16], axis: [1, 0, 0]}
      - {name: R5, type: R, at: [0, 0, 20], axis: [1, 0, 0]}
      - {name: R6, type: R, at: [0, 0, 24], axis: [1, 0, 0]}
      - {name: R7, type: R, at: [0, 0, 28], axis: [1, 0, 0]}
      - {name: R8, type: R, at: [0, 0, 32], axis: [1, 0, 0]}
      - {name: R9, type: R, at: [0, 0, 36], axis: [1, 0, 0]}
      - {name: R10, type: R, at: [0, 0, 40], axis: [1, 0, 0]}
      - {name: R11, type: R, at: [0, 0, 44], axis: [1, 0, 0]}
      - {name: R12, type: R, at: [0, 0, 48], axis: [1, 0, 0]}
      - {name: R13, type: R, at: [0, 0, 52], axis: [1, 0, 0]}
      - {name: R14, type: R, at: [0, 0, 56], axis: [1, 0, 0]}
      - {name: R15, type: R, at: [0, 0, 60], axis: [1, 0, 0]}
      - {name: R16, type: R, at: [0, 0, 64], axis: [1, 0, 0]}
      - {name: R17, type: R, at: [0, 0, 68], axis: [1, 0, 0]}
      - {name: R18, type: R, at: [0, 0, 72], axis: [1, 0, 0]}
      - {name: R19, type: R, at: [0, 0, 76], axis: [1, 0, 0]}
      - {name: R20, type: R, at: [0, 0, 80], axis: [1, 0, 0]}
      - {name: R21, type: R, at: [0, 0, 84], axis: [1, 0, 0]}
      - {name: R22, type: R, at: [0, 0, 88], axis: [1, 0, 0]}
      - {name: R23, type: R, at: [0, 0, 92], axis: [1, 0, 0]}
      - {name: R24, type: R, at: [0, 0, 96], axis: [1, 0, 0]}
