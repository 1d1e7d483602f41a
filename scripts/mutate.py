#!/usr/bin/env python3
"""Mutation testing of the numeric core: flips one arithmetic operator at a time (+ <-> -,
* <-> /), runs the core test programs, and counts the mutants that make a test fail ("killed").
A mutant whose flipped operator does not compile for its operand types is not counted
("stillborn").

    python3 scripts/mutate.py [--count N] [--seed S] [--files a.cpp,b.hpp] [--jobs J]
                              [--text] [--verify] [--no-suite]

Works on a copy of the checkout (out/mutation/tree/, tracked and untracked-unignored files,
built in out/mutation/tree/build/), never on the checkout itself.

Mutant schemata (the default): every chosen site is compiled into ONE build through
scripts/mutation_schema.hpp, and the test programs run once per mutant with PKM_MUTANT=K,
so a mutant costs a test run, not a rebuild:
    a + b -> a + pkm_mut::Sign<K>{} * b            a * b -> a * pkm_mut::Flip<K, '*'>{} * b
    a - b -> a - pkm_mut::Sign<K>{} * b            a / b -> a * pkm_mut::Flip<K, '/'>{} * b
(Sign<K>{} * b is -b when K is active; a * Flip<K, op>{} * b is a op' b then, by C++'s
precedence and left associativity the same expression the text mutant gives.) A site whose
rewrite does not compile (a constant expression, a template argument) is put back and run as a
text mutant instead: the operator flipped in the source, rebuilt. With --verify every survivor is
re-run as a text mutant too (one rebuild each), which tells a survivor in a template that is
never instantiated (it compiles either way) from one whose flip would not compile.
--text runs every mutant as a text mutant (slow: one rebuild each).

Writes out/mutation/mutants.csv (every mutant, outcome, seconds) and out/mutation/summary.json,
and prints the survivors."""
import argparse, concurrent.futures, csv, filecmp, json, os, random, re, shutil, subprocess, sys, time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TREE = os.path.join(ROOT, "out", "mutation", "tree")
BUILD = os.path.join(TREE, "build")
# The numeric core: screw algebra, beam strain energy, stiffness assembly and indices, the
# generic mechanism (kinematics, loop closure, wrench systems, limbs, mobility, sweeps), the
# 2-UPR-PRU model and its map kernel, the 3PTT-2R kinematics and dynamics, Kane's method.
CORE = ["src/spatial/screw.cpp", "include/pkm/spatial/screw.hpp",
        "src/beam/segment.cpp", "src/beam/section.cpp", "include/pkm/beam/segment.hpp",
        "include/pkm/beam/section.hpp",
        "src/stiffness/assembly.cpp", "src/stiffness/limb.cpp", "src/stiffness/indices.cpp",
        "include/pkm/stiffness/assembly.hpp", "include/pkm/stiffness/fixed.hpp",
        "src/mechanism/chain.cpp", "src/mechanism/closure.cpp", "src/mechanism/limbs.cpp",
        "src/mechanism/wrench_system.cpp", "src/mechanism/vsi.cpp", "src/mechanism/mobility.cpp",
        "src/mechanism/model.cpp", "src/mechanism/work.hpp",
        "src/machines/upr_pru/kinematics.cpp", "src/machines/upr_pru/limbs.cpp",
        "src/machines/upr_pru/vsi_kernel.cpp", "src/machines/upr_pru/vsi_map.cpp",
        "include/pkm/machines/upr_pru/kinematics.hpp", "include/pkm/machines/upr_pru/limbs.hpp",
        "src/machines/ptt3_2r/kinematics.cpp", "src/machines/ptt3_2r/dynamics.cpp",
        "src/machines/ptt3_2r/link_motion.hpp", "src/machines/ptt3_2r/model.cpp",
        "include/pkm/machines/ptt3_2r/model.hpp", "include/pkm/dynamics/kane.hpp",
        "include/pkm/workspace/map.hpp"]
# (program, gtest filter): the test programs that cover the core, fastest first (a mutant stops
# at its first failing program). The minutes-long solid FE tests are left out.
TESTS = [("test_io", "*"), ("test_upr_pru", "*"), ("test_ptt3_2r", "*"), ("test_mujoco", "*"),
         ("test_machines", "*"), ("test_mechanism", "*"), ("test_stiffness", "*"), ("test_beam", "*"),
         ("test_spatial", "*"), ("test_machining", "*"), ("test_fe", "-FeSolid*")]
# A mutant that survives these is then run through the whole CTest suite (the CLI tests, the
# fuzz corpus, the install test: everything but the solid FE tests and the sanitizer-only ones).
CTEST_EXCLUDE = "FeSolid|install\\.find_package"
FLIP = {"+": "-", "-": "+", "*": "/", "/": "*"}
# a binary operator with spaces around it (the house format), not in ++, --, ->, //, /*, */
OP = re.compile(r"(?<=[\w\)\]]) ([+\-*/]) (?=[\w\(\-\.])")
SCHEMA = "scripts/mutation_schema.hpp"


def sites(path, root=ROOT):
    out = []
    in_block = False
    for i, line in enumerate(open(os.path.join(root, path))):
        s = line.strip()
        if in_block:
            in_block = "*/" not in s
            continue
        if s.startswith("/*"):
            in_block = "*/" not in s
            continue
        if s.startswith(("//", "#", "///")) or '"' in s or "require(" in s or "throw" in s:
            continue
        code = line.split("//")[0]
        for m in OP.finditer(code):
            out.append((path, i, m.start(1), m.group(1)))
    return out


def run(cmd, timeout, env=None, cwd=TREE):
    try:
        p = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, errors="replace", timeout=timeout,
                           env=env)
        return p.returncode, p.stdout + p.stderr
    except subprocess.TimeoutExpired:
        return -1, "timeout"


def copy_tree():
    """Copies the checkout's files into TREE, leaving unchanged files (and their times) alone."""
    files = subprocess.run(["git", "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
                           cwd=ROOT, capture_output=True, check=True).stdout.decode().split("\0")
    for f in filter(None, files):
        src, dst = os.path.join(ROOT, f), os.path.join(TREE, f)
        if not os.path.isfile(src):
            continue
        if os.path.exists(dst) and filecmp.cmp(src, dst, shallow=False):
            continue
        os.makedirs(os.path.dirname(dst), exist_ok=True)
        shutil.copy2(src, dst)


def original(path):
    return open(os.path.join(ROOT, path)).read().split("\n")


def write(path, lines):
    full = os.path.join(TREE, path)
    text = "\n".join(lines)
    if open(full).read() != text:
        open(full, "w").write(text)


def rewrite(site, k):
    path, line, col, op = site
    if op in "+-":
        return f" {op} pkm_mut::Sign<{k}>{{}} * "
    return f" * pkm_mut::Flip<{k}, '{op}'>{{}} * "


def schemata_lines(path, active, text_flip=None):
    """The file with the sites in `active` ({site: k}) rewritten, plus one text flip if given,
    and the schema included on a line of its own before line 1 (error lines are shifted by 1)."""
    lines = original(path)
    per_line = {}
    for s, k in active.items():
        if s[0] == path:
            per_line.setdefault(s[1], []).append((s[2], rewrite(s, k)))
    if text_flip and text_flip[0] == path:
        per_line.setdefault(text_flip[1], []).append((text_flip[2], f" {FLIP[text_flip[3]]} "))
    for i, edits in per_line.items():
        t = lines[i]
        for col, new in sorted(edits, reverse=True):
            t = t[:col - 1] + new + t[col + 2:]
        lines[i] = t
    return [f'#include "{os.path.join(TREE, SCHEMA)}"  // mutation schemata'] + lines


def build(targets, timeout=7200):
    return run(["ninja", "-C", BUILD, "-k", "0"] + targets, timeout)


def run_tests(env_k=None, timeout=60):  # 6x the slowest program (test_fe, 10 s)
    env = dict(os.environ, OMP_NUM_THREADS="1")
    env.pop("PKM_MUTANT", None)
    if env_k is not None:
        env["PKM_MUTANT"] = str(env_k)
    for prog, filt in TESTS:
        rc, out = run([os.path.join(BUILD, "bin", prog), f"--gtest_filter={filt}", "--gtest_brief=1"],
                      timeout, env)
        if rc == 77 and "does not compile in text form" in out:
            return "stillborn"
        if rc != 0:
            return f"killed by {prog}" + (" (timeout)" if rc == -1 else "")
    return "survived"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--count", type=int, default=0, help="mutants to run (0: every site)")
    ap.add_argument("--seed", type=int, default=1, help="shuffle seed for --count")
    ap.add_argument("--files", default="", help="comma-separated files (default: the core)")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="mutants run at once")
    ap.add_argument("--text", action="store_true", help="text mutants only (one rebuild each)")
    ap.add_argument("--no-suite", action="store_true",
                    help="do not run the survivors through the whole CTest suite")
    ap.add_argument("--verify", action="store_true",
                    help="re-run the survivors as text mutants (one rebuild each)")
    a = ap.parse_args()
    files = [f.strip() for f in a.files.split(",") if f.strip()] if a.files else CORE
    problems = [f"--files: {f} is not a file of this checkout" for f in files
                if not os.path.isfile(os.path.join(ROOT, f))]
    if a.count < 0:
        problems.append(f"--count must be >= 0 (0: every site), got {a.count}")
    if a.jobs < 1:
        problems.append(f"--jobs must be >= 1, got {a.jobs}")
    if problems:
        print("mutate.py: " + "; ".join(problems), file=sys.stderr)
        sys.exit(2)
    all_sites = [s for f in files for s in sites(f)]
    chosen = list(all_sites)
    if a.count:
        random.Random(a.seed).shuffle(chosen)
        chosen = chosen[: a.count]
    chosen.sort()
    ids = {s: n for n, s in enumerate(chosen, 1)}
    print(f"{len(all_sites)} sites in {len(files)} files; running {len(chosen)}", flush=True)
    os.makedirs(TREE, exist_ok=True)
    copy_tree()
    # (re)configured every time: new test folders are new programs
    launcher = ["-DCMAKE_CXX_COMPILER_LAUNCHER=ccache"] if shutil.which("ccache") else []
    subprocess.run(["cmake", "-S", ".", "-B", BUILD, "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release",
                    "-DPKM_BUILD_BENCH=OFF", "-DPKM_WITH_MUJOCO=ON"] + launcher,
                   cwd=TREE, check=True, capture_output=True)
    os.environ.setdefault("CCACHE_BASEDIR", ROOT)
    targets = [t for t, _ in TESTS] + ["all"]
    t_start = time.time()

    schem = {} if a.text else dict(ids)
    text_only = [s for s in chosen if s not in schem]
    # rewrite, build, put back the sites whose rewrite does not compile, until it builds
    for round_ in range(1, 30):
        for f in files:
            write(f, schemata_lines(f, schem))
        rc, out = build(targets)
        if rc == 0:
            break
        bad = set()
        for f in files:
            for m in re.finditer(re.escape(os.path.join(TREE, f)) + r":(\d+):", out):
                bad.add((f, int(m.group(1)) - 2))  # 1-based, after the include line
        back = [s for s in schem if (s[0], s[1]) in bad]
        if not back:
            sys.exit("the schemata tree does not build, and no error names a mutated line:\n" + out[-4000:])
        for s in back:
            del schem[s]
        text_only += back
        print(f"schemata round {round_}: {len(back)} sites put back (text mutants)", flush=True)
    else:
        sys.exit("the schemata tree does not build after 30 rounds")
    print(f"built with {len(schem)} schemata sites ({time.time() - t_start:.0f} s); "
          f"{len(text_only)} text mutants", flush=True)
    base = run_tests()
    if base != "survived":
        sys.exit(f"the unmutated tree fails its tests: {base}")

    results = {}
    out_dir = os.path.join(ROOT, "out", "mutation")
    log = open(os.path.join(out_dir, "progress.log"), "w")

    def record(s, outcome, secs, how):
        results[s] = (outcome, secs, how)
        line = (f"[{len(results)}/{len(chosen)}] {s[0]}:{s[1] + 1} {s[3]}->{FLIP[s[3]]} "
                f"({how}): {outcome} {secs:.0f} s")
        print(line, flush=True)
        log.write(line + "\n")
        log.flush()

    def one(s):
        t0 = time.time()
        return s, run_tests(ids[s]), time.time() - t0

    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, a.jobs)) as pool:
        for s, outcome, secs in pool.map(one, sorted(schem, key=lambda s: ids[s])):
            record(s, outcome, secs, "schemata")

    def whole_suite(k):
        env = dict(os.environ, PKM_MUTANT=str(k), OMP_NUM_THREADS="1")
        rc, out = run(["ctest", "--test-dir", BUILD, "-E", CTEST_EXCLUDE, "-j", "2", "--timeout", "120", "--stop-on-failure"],
                      3600, env)
        if rc == 0:
            return "survived"
        failed = re.findall(r"\d+ - (\S+) \(", out)
        return "killed by ctest " + (failed[0] if failed else "(see ctest)")

    for s in [s for s in schem if results[s][0] == "survived" and not a.no_suite]:
        t0 = time.time()
        outcome = whole_suite(ids[s])
        record(s, outcome, time.time() - t0 + results[s][1], "schemata, whole suite")

    def text_mutant(s):
        t0 = time.time()
        try:
            for f in files:
                write(f, schemata_lines(f, {x: k for x, k in schem.items() if x != s}, text_flip=s))
            rc, out = build(targets)
            outcome = run_tests() if rc == 0 else "stillborn"
        finally:
            for f in files:
                write(f, schemata_lines(f, schem))
        return outcome, time.time() - t0

    for s in text_only:
        outcome, secs = text_mutant(s)
        record(s, outcome, secs, "text")
    if a.verify:
        for s in [s for s in schem if results[s][0] == "survived"]:
            outcome, secs = text_mutant(s)
            if outcome != "survived":
                print(f"  verified as text mutant: {outcome}", flush=True)
            record(s, outcome, secs + results[s][1], "schemata, text-verified")
    for f in files:  # leave the copy's sources as the checkout (rebuilt by the next run)
        write(f, original(f))

    rows = [[s[0], s[1] + 1, s[3], FLIP[s[3]], original(s[0])[s[1]].strip(), *results[s]]
            for s in chosen]
    with open(os.path.join(out_dir, "mutants.csv"), "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["file", "line", "from", "to", "code", "outcome", "seconds", "how"])
        w.writerows([r[:6] + [f"{r[6]:.1f}", r[7]] for r in rows])
    killed = sum(1 for r in rows if r[5].startswith("killed"))
    survived = [r for r in rows if r[5] == "survived"]
    stillborn = sum(1 for r in rows if r[5] == "stillborn")
    counted = killed + len(survived)
    summary = {"sites": len(all_sites), "run": len(chosen), "killed": killed,
               "survived": len(survived), "stillborn": stillborn,
               "killed_percent": round(100.0 * killed / max(counted, 1), 2),
               "minutes": round((time.time() - t_start) / 60, 1),
               "survivors": [f"{r[0]}:{r[1]} {r[2]}->{r[3]}: {r[4]}" for r in survived]}
    json.dump(summary, open(os.path.join(out_dir, "summary.json"), "w"), indent=2)
    print(f"{killed} killed, {len(survived)} survived, {stillborn} did not compile: "
          f"{summary['killed_percent']:.1f} % killed ({summary['minutes']} min)")
    for r in summary["survivors"]:
        print("  survivor " + r)


if __name__ == "__main__":
    main()
