#!/usr/bin/env python3
"""Writes the hostile inputs of issue 8 into the regression corpus fuzz/corpus/<harness>/
(hostile-*): deeply nested and huge YAML, expressions nested a million levels, 1e309, NaN,
empty files, binary junk. Deterministic; run from the repository root to regenerate them.
The inputs found by fuzzing live beside them (crash-*, slow-*), added by hand."""
import os
import random

DEMO = open("tests/data/3rps-demo.yaml").read()
UPR = open("machines/dedicated/2upr-pru.yaml").read()
PTT = open("machines/dedicated/3ptt-2r.yaml").read()
DEEP = 1_000_000
rng = random.Random(8)
junk = bytes(rng.randrange(256) for _ in range(4096))


def write(harness, name, data):
    os.makedirs(f"fuzz/corpus/{harness}", exist_ok=True)
    with open(f"fuzz/corpus/{harness}/hostile-{name}", "wb") as f:
        f.write(data.encode() if isinstance(data, str) else data)


def demo_with(value):  # the 3-RPS demo with parameter d set to `value` (YAML text)
    return DEMO.replace("d: 30,", f"d: {value},", 1)


huge = "format: pkm-machine/1\nname: huge\nparameters:\n" + "".join(
    f"  p{i}: {'p' + str(i - 1) + ' + 1' if i else '1'}\n" for i in range(100_000)) + DEMO.split("\n", 2)[2]
laughs = "".join(f"l{i}: &l{i} [{', '.join([f'*l{i - 1}'] * 9) if i else '1, 1, 1, 1, 1, 1, 1, 1, 1'}]\n" for i in range(10))
yaml_cases = {
    "nested-seq-100000.yaml": "[" * 100_000 + "]" * 100_000,
    "nested-map-100000.yaml": "{a: " * 100_000 + "1" + "}" * 100_000,
    "nested-block-1000.yaml": "".join(" " * i + f"k{i}:\n" for i in range(1000)) + " " * 1000 + "v\n",
    "nested-value-100000.yaml": DEMO.replace("h: 300,", "h: " + "[" * 100_000 + "]" * 100_000 + ",", 1),
    "huge-100000-parameters.yaml": huge,
    "billion-laughs.yaml": DEMO + laughs,
    "expression-parens-1e6.yaml": demo_with('"' + "(" * DEEP + "30" + ")" * DEEP + '"'),
    "expression-minus-1e6.yaml": demo_with('"' + "-" * DEEP + "30" + '"'),
    "expression-power-1e6.yaml": demo_with('"' + "1^" * DEEP + "1" + '"'),
    "1e309.yaml": demo_with("1e309"),
    "minus-1e309.yaml": demo_with("-1e309"),
    "nan.yaml": demo_with(".nan"),
    "inf.yaml": demo_with(".inf"),
    "nan-home.yaml": DEMO.replace("z: h,", "z: .NaN,", 1),
    "upr-1e309.yaml": UPR.replace("l1: 135", "l1: 1e309", 1),
    "upr-nan.yaml": UPR.replace("l1: 135", "l1: .nan", 1),
    "ptt-1e309.yaml": PTT.replace("link_length:", "link_length: 1e309 #", 1),
    "ptt-nan.yaml": PTT.replace("link_length:", "link_length: .nan #", 1),
    "empty.yaml": "",
    "binary-junk.bin": junk,
    "nul-bytes.yaml": "format: pkm-machine/1\x00\x00\nname: \x00x\n",
}
BIG = ("huge-100000-parameters.yaml", "expression-power-1e6.yaml", "expression-minus-1e6.yaml", "nested-block-1000.yaml")
for name, data in yaml_cases.items():
    write("format1", name, data)
    if name not in BIG:  # the dedicated harness reads format-1 files too; the largest once is enough
        write("dedicated", name, data)

expr_cases = {
    "parens-1e6": "(" * DEEP + "1" + ")" * DEEP,
    "minus-1e6": "-" * DEEP + "1",
    "power-1e6": "2^" * DEEP + "2",
    "call-1e5": "sqrt(" * 100_000 + "1" + ")" * 100_000,
    "unclosed-1e6": "(" * DEEP,
    "sum-1e5": "1+" * 100_000 + "1",
    "1e309": "1e309",
    "nan": "nan",
    "digits-1e5": "9" * 100_000,
    "empty": "",
    "binary-junk": junk,
}
for name, data in expr_cases.items():
    write("expression", name, data)

H = "t,x,y,z,th1,th2,vx,vy,vz,w1,w2,ax,ay,az,al1,al2,Fx,Fy,Fz\n"
row = "0,0,0,500,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0\n"
csv_cases = {
    "1e309.csv": H + row.replace("500", "1e309"),
    "nan.csv": H + row.replace("500", "nan"),
    "inf.csv": H + row.replace("500", "-inf"),
    "empty.csv": "",
    "binary-junk.csv": junk,
    "long-line-1e6.csv": H + "1," * DEEP,
    "many-commas.csv": H + "," * 100_000 + "\n",
    "header-nul.csv": H.replace(",x", "\x00x") + row,
}
for name, data in csv_cases.items():
    write("states_csv", name, data)

cli_cases = {}
for sel, parser in [(0, "list"), (1, "wrench"), (2, "range"), (3, "set"), (4, "pose")]:
    value = {"list": "1e309", "wrench": "1,2,3,1e309,5,6", "range": "0:1e309:3", "set": "l1=1e309",
             "pose": "beta=1e309,gamma=0,z=400"}[parser]
    cli_cases[f"{parser}-1e309"] = bytes([sel]) + value.encode()
    cli_cases[f"{parser}-nan"] = bytes([sel]) + value.replace("1e309", "nan").encode()
    cli_cases[f"{parser}-empty"] = bytes([sel])
    cli_cases[f"{parser}-junk"] = bytes([sel]) + junk
cli_cases["range-overflow"] = b"\x02-1e308:1e308:3"
cli_cases["range-1e5"] = b"\x02-1:1:100000"
cli_cases["list-1e5"] = b"\x00" + b"1," * 100_000 + b"1"
for name, data in cli_cases.items():
    write("cli_args", name, data)

# Issue 17: the classes a hostile user found, as format-1 inputs (written as hostile17-*):
# limbs with more freedoms than the fixed-size rank tests hold, names and bytes that are not
# UTF-8, a second YAML document, extreme magnitudes, and the 3-PRS with every length scaled by
# s (class 4: the similarity law; tests/mechanism/test_similarity.cpp checks the numbers).
PRS = open("machines/3-prs.yaml").read()


def write17(name, data):
    os.makedirs("fuzz/corpus/format1", exist_ok=True)
    with open(f"fuzz/corpus/format1/hostile17-{name}", "wb") as f:
        f.write(data.encode() if isinstance(data, str) else data)


def prs_scaled(s):
    import re
    t = PRS
    for p in ("rb", "rp", "L", "s0", "leg_d", "leg_t"):
        t = re.sub(rf"^(  {p}: )([0-9.e+-]+)", lambda m: m.group(1) + repr(float(m.group(2)) * s), t, count=1, flags=re.M)
    return t.replace("z: [700, 880]", f"z: [{700 * s!r}, {880 * s!r}]").replace(
        "limits: [50, 600]", f"limits: [{50 * s!r}, {600 * s!r}]")


long_head = ("format: pkm-machine/1\nname: long limb\npose: {rotation: [[a, x], [b, y], [c, z]], task: [z]}\n"
             "home: {x: 0, y: 0, z: 100, a: 0, b: 0, c: 0}\nlimbs:\n  - name: snake\n    joints:\n")
cases17 = {
    "r25.yaml": long_head + "".join(f"      - {{name: R{i}, type: R, at: [0, 0, {4 * i}], axis: [1, 0, 0]}}\n" for i in range(25)),
    "s9.yaml": long_head + "".join(f"      - {{name: S{i}, type: S, at: [0, 0, {4 * i}]}}\n" for i in range(9)),
    "latin1-name.yaml": DEMO.replace("name: leg1", "name: leg\xe91").encode("latin-1"),
    "overlong-utf8.yaml": DEMO.encode().replace(b"name: leg1", b"name: leg\xc0\xaf1"),
    "second-document.yaml": DEMO + "---\nformat: pkm-machine/1\nname: another\n",
    "axis-1e300.yaml": DEMO.replace("axis: [0, 1, 0]}", "axis: [0, 1e300, 0]}"),
    "axis-1e-200.yaml": DEMO.replace("axis: [0, 1, 0]}", "axis: [0, 1e-200, 0]}"),
    "point-1e200.yaml": DEMO.replace("\nhome: {x: 0", "\npoint: [1e200, 0, 0]\nhome: {x: 0", 1),
    "h-1e300.yaml": DEMO.replace("h: 300,", "h: 1e300,", 1),
    "E-1e-300.yaml": DEMO.replace("E: 210000, G: 80000", "E: 1e-300, G: 4e-301"),
    "E-1e300.yaml": DEMO.replace("E: 210000, G: 80000", "E: 1e300, G: 4e299"),
}
for s in (1e-12, 1e-6, 1e6, 1e9, 1e13):
    cases17[f"3prs-scaled-{s:g}.yaml"] = prs_scaled(s)
for name, data in cases17.items():
    write17(name, data)
