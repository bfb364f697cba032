#!/usr/bin/env python3
"""Measures dhgen and writes BENCHMARKS.md: the one script behind that file.

    python3 benches/report.py measure      # criterion benches, two rounds (~40 min)
    python3 benches/report.py measure ik   # only the benches named, the others' results kept
    python3 benches/report.py measure dynamics/derivatives
                                           # only that bench's ids matching the criterion
                                           # filter after the slash, the others' results kept
    python3 benches/report.py stats        # generation and rustc times by joint count
    python3 benches/report.py fresh-clone  # quick start from a fresh clone (~7 min)
    python3 benches/report.py render       # BENCHMARKS.md from benches/results/
    python3 benches/report.py all          # all of the above, then render

Every measurement is stored in benches/results/ (JSON or the command's own
output) with the machine, the date and the exact command, so that `render`
rebuilds BENCHMARKS.md without measuring again. The Pinocchio comparison is
measured by benches/peers/pinocchio/run.sh, which leaves its table in
benches/results/pinocchio.md (and, with `run.sh --native`, pinocchio_native.md); the IK peers (ik-geo, EAIK) by
benches/peers/ik/run.sh, which leaves benches/results/ik_peers.md.

Criterion medians only; each bench runs twice (round 1, then round 2, the
benches interleaved) and both medians are shown, because this 2-core machine
drifts by tens of percent over minutes: compare ratios within one round.
"""

import datetime
import json
import os
import platform
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
RESULTS = REPO / "benches" / "results"
BENCHES = ["kinematics", "dynamics", "ik", "control", "identification"]
CRITERION_ARGS = ["--warm-up-time", "1", "--measurement-time", "3"]
ROUNDS = 2


def machine():
    """CPU model, cores, rustc version."""
    model = platform.processor() or "unknown CPU"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    rustc = subprocess.run(["rustc", "--version"], capture_output=True, text=True).stdout.strip()
    return f"{model}, {os.cpu_count()} cores, {rustc}"


def today():
    return datetime.date.today().isoformat()


def bench_command(name):
    """`name` is a bench, or `bench/filter` for the ids matching criterion's filter."""
    bench, _, pattern = name.partition("/")
    return (["cargo", "bench", "-p", "dhgen-benches", "--bench", bench, "--"] + CRITERION_ARGS
            + ([pattern] if pattern else []))


UNITS = {"ps": 1e-3, "ns": 1.0, "µs": 1e3, "us": 1e3, "ms": 1e6, "s": 1e9}
TIME = re.compile(r"time:\s+\[\S+ \S+ (\S+) (\S+) \S+ \S+\]")


def parse_medians(output):
    """{benchmark id: median ns} from criterion's text output."""
    medians, last_id = {}, None
    for line in output.splitlines():
        stripped = line.strip()
        m = TIME.search(stripped)
        head = stripped.split("time:")[0].strip() if "time:" in stripped else stripped
        if head and not head.startswith(("Benchmarking", "Found", "change:", "Performance", "No change",
                                         "Change within", "thrpt:")) and " " not in head:
            last_id = head
        if m and last_id:
            medians[last_id] = float(m.group(1)) * UNITS[m.group(2)]
    return medians


def measure(names=None):
    """Every bench (or those named), ROUNDS times, interleaved. Named benches
    overwrite their own results in criterion.json and keep the others'."""
    names = names or BENCHES
    check_machine(names)
    runs = [dict() for _ in range(ROUNDS)]
    old = RESULTS / "criterion.json"
    if names != BENCHES and old.exists():
        runs = json.loads(old.read_text())["rounds"]
    for r in range(ROUNDS):
        for name in names:
            print(f"== round {r + 1}: {name}", flush=True)
            out = subprocess.run(bench_command(name), cwd=REPO, capture_output=True, text=True)
            if out.returncode != 0:
                sys.exit(f"{' '.join(bench_command(name))} failed:\n{out.stderr}")
            runs[r].update(parse_medians(out.stdout))
    # A filtered run re-measures some ids only: say which, and when.
    partial = []
    if names != BENCHES and old.exists():
        partial = json.loads(old.read_text()).get("partial", [])
    filtered = [" ".join(bench_command(n)) for n in names if "/" in n]
    partial = [p for p in partial if p["command"] not in filtered]
    partial += [{"command": c, "date": today()} for c in filtered]
    # Where each bench was measured: a whole bench measured here replaces its
    # record (and its filtered re-measurements); the others keep theirs.
    machines = bench_machines(json.loads(old.read_text())) if old.exists() else {}
    for name in names:
        if "/" not in name:
            machines[name] = {"machine": machine(), "date": today()}
            partial = [p for p in partial if f"--bench {name} " not in p["command"]]
    RESULTS.mkdir(parents=True, exist_ok=True)
    (RESULTS / "criterion.json").write_text(json.dumps({
        "machine": machine(),
        "date": today(),
        "commands": [" ".join(bench_command(n)) for n in BENCHES],
        "partial": partial,
        "machines": machines,
        "rounds": runs,
    }, indent=1, ensure_ascii=False) + "\n")


def bench_machines(crit):
    """{bench: {machine, date}} of a criterion.json; a file from before the
    record was kept per bench has one machine and date for all."""
    return crit.get("machines") or {b: {"machine": crit["machine"], "date": crit["date"]} for b in BENCHES}


def check_machine(names):
    """A filtered re-measurement joins figures measured earlier: refuse it on
    another machine than the one its bench was measured on."""
    old = RESULTS / "criterion.json"
    if not old.exists():
        return
    machines = bench_machines(json.loads(old.read_text()))
    for name in names:
        bench = name.partition("/")[0]
        if "/" in name and bench in machines and machines[bench]["machine"] != machine():
            sys.exit(f"{bench} was measured on {machines[bench]['machine']}; this is {machine()}: "
                     f"measure the whole bench (`report.py measure {bench}`), not a filter of it")


def stats():
    """`dhgen stats --max 12 --build`: generation and rustc times."""
    cmd = ["cargo", "run", "--release", "--", "stats", "--max", "12", "--build"]
    out = subprocess.run(cmd, cwd=REPO, capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit(f"{' '.join(cmd)} failed:\n{out.stderr}")
    check = ["cargo", "run", "--release", "--", "check", "robots/rx90.yaml"]
    counts = subprocess.run(check, cwd=REPO, capture_output=True, text=True)
    if counts.returncode != 0:
        sys.exit(f"{' '.join(check)} failed:\n{counts.stderr}")
    RESULTS.mkdir(parents=True, exist_ok=True)
    (RESULTS / "stats.json").write_text(json.dumps({
        "machine": machine(), "date": today(), "command": " ".join(cmd), "output": out.stdout,
        "check_command": " ".join(check), "check_output": counts.stdout,
    }, indent=1) + "\n")


def fresh_clone():
    """The README's quick start on a fresh clone with an empty target directory."""
    work = Path(tempfile.mkdtemp(prefix="dhgen-fresh-"))
    try:
        subprocess.run(["git", "clone", "-q", str(REPO), str(work / "dhgen")], check=True)
        env = dict(os.environ, CARGO_TARGET_DIR=str(work / "dhgen" / "target"))
        steps = []
        for cmd in (["cargo", "run", "--release", "--", "simulate"], readme_test_command()):
            start = time.monotonic()
            subprocess.run(cmd, cwd=work / "dhgen", env=env, check=True,
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            steps.append({"command": " ".join(cmd), "seconds": round(time.monotonic() - start)})
    finally:
        shutil.rmtree(work, ignore_errors=True)
    RESULTS.mkdir(parents=True, exist_ok=True)
    (RESULTS / "fresh_clone.json").write_text(json.dumps({
        "machine": machine(), "date": today(),
        "setup": "git clone of the repository, empty target directory, crates already in cargo's download cache",
        "steps": steps,
    }, indent=1) + "\n")


def readme_test_command():
    text = (REPO / "README.md").read_text()
    block = text.split("## Quick start", 1)[1].split("```sh", 1)[1].split("```", 1)[0]
    lines = [l.strip() for l in block.strip().splitlines() if l.strip()]
    return lines[1].split()


# ---------------------------------------------------------------- rendering

def fmt(ns):
    if ns is None:
        return "n/a"
    if ns >= 1e6:
        return f"{ns / 1e6:.2f} ms"
    if ns >= 1e3:
        return f"{ns / 1e3:.2f} µs"
    return f"{ns:.1f} ns"


def ratio(a, b):
    return "n/a" if a is None or b is None or b == 0 else f"{a / b:.1f}x"


class Rounds:
    def __init__(self, data):
        self.rounds = data["rounds"]

    def get(self, bench_id):
        return [r.get(bench_id) for r in self.rounds]

    def cell(self, bench_id):
        return " / ".join(fmt(x) for x in self.get(bench_id))

    def ratios(self, slow, fast):
        return " / ".join(ratio(s, f) for s, f in zip(self.get(slow), self.get(fast)))

    def spread(self, bench_id):
        v = [x for x in self.get(bench_id) if x]
        return 0.0 if len(v) < 2 else (max(v) - min(v)) / min(v) * 100

    def ids(self):
        out = []
        for r in self.rounds:
            out += [k for k in r if k not in out]
        return out


def machine_groups(crit):
    """{machine: [(bench, date), ...]} in the order of BENCHES."""
    machines = bench_machines(crit)
    groups = {}
    for bench in BENCHES:
        m = machines.get(bench)
        if m:
            groups.setdefault(m["machine"], []).append((bench, m["date"]))
    return groups


def machine_lines(crit):
    """The header's machines: one line if every bench ran on one machine."""
    groups = {m: [f"{b} {d}" for b, d in runs] for m, runs in machine_groups(crit).items()}
    if len(groups) == 1:
        (m, runs), = groups.items()
        return [f"Machine: {m}. Dates: {', '.join(runs)}."]
    lines = ["Machines (bench, date; absolute times from different machines do not compare,",
             "ratios against a peer in one table do: the peer ran in the same run):", ""]
    lines += [f"- {m}: {', '.join(runs)}" for m, runs in groups.items()]
    return lines


def section_machine(crit, bench):
    """A section's own machine line, where the benches ran on more than one."""
    machines = bench_machines(crit)
    if len({m["machine"] for m in machines.values()}) < 2 or bench not in machines:
        return []
    m = machines[bench]
    return [f"Measured on {m['machine']}, {m['date']}.", ""]


def pair_table(rd, title_cols, rows):
    """rows: (label, fast id, slow id)."""
    lines = ["| " + " | ".join(title_cols) + " |", "|" + "---|" * len(title_cols)]
    for label, fast, slow in rows:
        lines.append(f"| {label} | {rd.cell(fast)} | {rd.cell(slow)} | {rd.ratios(slow, fast)} |")
    return "\n".join(lines)


def render():
    crit = json.loads((RESULTS / "criterion.json").read_text())
    rd = Rounds(crit)
    ids = rd.ids()
    out = ["# Benchmarks", "",
           "Written by `python3 benches/report.py render` from the measurements in",
           "`benches/results/` (`python3 benches/report.py all` measures everything again).",
           "Criterion medians. Every benchmark ran twice in one measurement run, round 1 then",
           "round 2 with the benchmarks interleaved; cells show `round 1 / round 2`.",
           "The machine drifts by tens of percent over minutes, so compare within a round.",
           ""] + machine_lines(crit) + ["", "Commands:", ""]
    out += [f"    {c}" for c in crit["commands"]]
    if crit.get("partial"):
        out += ["", "The ids matching a filter were measured again after code that only they run",
                "changed (both rounds; the other ids keep their figures):", ""]
        out += [f"    {p['command']}    # {p['date']}" for p in crit["partial"]]
    spreads = sorted(rd.spread(i) for i in ids)
    if spreads:
        out += ["", f"Between the two rounds the medians moved by {spreads[len(spreads) // 2]:.0f} % "
                f"(the median benchmark) and by at most {spreads[-1]:.0f} %."]

    robots = []
    for i in ids:
        m = re.match(r"([a-z0-9_]+)/fk/generated$", i)
        if m:
            robots.append(m.group(1))
    out += ["", "## Kinematics", "",
            *section_machine(crit, "kinematics"),
            "Generated code against dhgen's numerical reference model (`dhgen_runtime::DhChain`),",
            "and the UR5 in the `k` crate.", ""]
    rows = []
    for r in robots:
        for f in ("fk", "jacobian"):
            rows.append((f"{r} {f}", f"{r}/{f}/generated", f"{r}/{f}/reference"))
    out.append(pair_table(rd, ["robot, function", "generated", "reference model", "reference / generated"], rows))
    if "ur5/fk/k" in ids:
        out += ["", pair_table(rd, ["peer", "dhgen", "k 0.32", "k / dhgen"],
                               [("ur5 fk", "ur5/fk/generated", "ur5/fk/k")])]

    out += ["", "## Dynamics", "",
            *section_machine(crit, "dynamics"),
            "Generated functions (`nominal`: the description's parameters folded in; `base`: the",
            "base regressor) against the reference model (recursive Newton-Euler, CRBA).", "",
            "| robot, function | generated | nominal / base | reference model | reference / generated |",
            "|---|---|---|---|---|"]
    for i in ids:
        m = re.match(r"([a-z0-9_]+)/([a-z_]+)/generated$", i)
        if not m or m.group(2) in ("fk", "jacobian", "step", "simulate_10s_slotine_li"):
            continue
        if m.group(1) == "excavator5" and m.group(2).startswith("step"):
            continue
        group = f"{m.group(1)}/{m.group(2)}"
        if f"{group}/reference" not in ids:
            continue
        other = f"{group}/nominal" if f"{group}/nominal" in ids else f"{group}/base"
        other_cell = rd.cell(other) if other in ids else "-"
        out.append(f"| {m.group(1)} {m.group(2)} | {rd.cell(i)} | {other_cell} | "
                   f"{rd.cell(group + '/reference')} | {rd.ratios(group + '/reference', i)} |")

    out += ["", "## Derivatives of the dynamics", "",
            *section_machine(crit, "dynamics"),
            "(d tau/dq, d tau/dqd), D^-1 and (d qdd/dq, d qdd/dqd, d qdd/dtau), generated with the",
            "parameters as an argument and with the description's parameters folded in (`nominal`).",
            "Pinocchio's analytical derivatives on the same robots are in the Pinocchio section.", "",
            "| robot, function | generated | nominal |", "|---|---|---|"]
    for i in ids:
        m = re.match(r"([a-z0-9_]+)/(inverse_dynamics_derivatives|mass_matrix_inverse|"
                     r"forward_dynamics_derivatives)/generated$", i)
        if not m:
            continue
        nominal = f"{m.group(1)}/{m.group(2)}/nominal"
        out.append(f"| {m.group(1)} {m.group(2)} | {rd.cell(i)} | "
                   f"{rd.cell(nominal) if nominal in ids else '-'} |")

    out += ["", "## Inverse kinematics", "",
            *section_machine(crit, "ik"),
            "Closed forms (every branch) and the numeric solver, against rs-opw-kinematics 3.0",
            "(analytic OPW solver) on the same ABB IRB 2400 (`robots/irb2400.yaml`) and",
            "against k 0.32's JacobianIkSolver on the UR5 at the same tolerance.", ""]
    rows = [(f"irb2400 {what}", f"irb2400/{what}/dhgen", f"irb2400/{what}/rs_opw")
            for what in ("fk", "ik_all_branches", "ik_256_targets") if f"irb2400/{what}/dhgen" in ids]
    out.append(pair_table(rd, ["function", "dhgen", "rs-opw-kinematics", "rs-opw / dhgen"], rows))
    cf = [i for i in ids if i.startswith("ik/closed_form_all_branches/dhgen_")]
    if cf:
        peer = "ik/closed_form_all_branches/rs_opw_irb2400"
        rows = [(i.rsplit("dhgen_", 1)[1], i, peer) for i in cf]
        out += ["", "All branches of one target, each robot, against rs-opw's IRB 2400 in the same group",
                "(ur5, excavator5, puma560, rx90: the DH-aligned kernels; stanford_rtb, shoulder6: the",
                "general subproblem decomposition; wrist_general6, parallel_offset6: its quartic splits",
                "(three meeting axes, three parallel axes); elbow3, oblique3: three-joint positioning arms",
                "(the tool origin placed, axes 2-3 parallel and oblique axes: the position split's quartic);",
                "pan_tilt: two joints, the tool origin placed on the surface it reaches;",
                "scara: four joints, the tool origin by that split, joint 4 by SP1; wrist5: five joints,",
                "the six-joint solver with a virtual sixth axis held at 0;",
                "ur10e_calibrated: the UR kernel on the nominal table,",
                "every branch polished by Newton's method on the real one):", "",
                pair_table(rd, ["robot", "dhgen", "rs-opw (irb2400)", "rs-opw / dhgen"], rows)]
    fj = [i for i in ids if i.startswith("ik/free_joint_all_branches/dhgen_")]
    if fj:
        out += ["", "Seven joints, every branch with the free joint held (`ik_free`: iiwa14 joint 3,",
                "panda joint 7; the six-joint table is built per call):", "",
                "| robot | dhgen |", "|---|---|"]
        out += [f"| {i.rsplit('dhgen_', 1)[1]} | {rd.cell(i)} |" for i in fj]
    gen = [i for i in ids if i.startswith("ik/general_6r_all_solutions/dhgen_")]
    if gen:
        peer = "ik/general_6r_all_solutions/k_general6r_near_seed"
        rows = [(i.rsplit("dhgen_", 1)[1], i, peer) for i in gen]
        out += ["", "General six-joint arms, every real solution (Raghavan-Roth elimination, each",
                "root polished by Newton's method): general6r (no structure), jaco2 (Robotics",
                "Toolbox's Jaco 2) and crx_type (CRX-10iA lengths), against k's numeric solver",
                "finding one solution from a seed 0.05 rad away on general6r:", "",
                pair_table(rd, ["robot", "dhgen (all solutions)", "k (one, general6r)", "k / dhgen"], rows)]
    rnd = [i for i in ids if i.startswith("ik/random_targets_256/dhgen_")]
    if rnd:
        # One criterion iteration solves all 256 targets: the cell per target.
        per = lambda i: " / ".join(fmt(x / 256 if x else None) for x in rd.get(i))
        out += ["", "Every solution of 256 random targets (configurations within the limits), per",
                "target, beside the one target of the tables above: the average over targets of",
                "every kind. The calibrated arm runs the general solver as well where its nominal",
                "set is in doubt (near the nominal structure's singularities), which the one",
                "target above is not; the general solver re-fits its determinant in windows",
                "where it has valleys (on many of jaco2's and crx_type's targets):", "",
                "| robot | dhgen, 256 targets (per target) | dhgen, the one target above |",
                "|---|---|---|"]
        for i in rnd:
            name = i.rsplit("dhgen_", 1)[1]
            # The same arm's one-target figure, from whichever group has it.
            one = next((j for j in (f"ik/closed_form_all_branches/dhgen_{name}",
                                    f"ik/general_6r_all_solutions/dhgen_{name}") if j in ids), None)
            out.append(f"| {name} | {per(i)} | {rd.cell(one) if one else '-'} |")
    rows = [(f"ur5 numeric, {seed} seed", f"ik/numeric_ur5/dhgen_{seed}_seed", f"ik/numeric_ur5/k_{seed}_seed")
            for seed in ("near", "far") if f"ik/numeric_ur5/dhgen_{seed}_seed" in ids]
    if rows:
        out += ["", pair_table(rd, ["solver", "dhgen", "k", "k / dhgen"], rows)]

    out += ["", "## Control", "",
            *section_machine(crit, "control"),
            "One controller step on excavator5 (generated code against the reference model),",
            "and 10 s of closed loop at 1 kHz (plant by RK4 and Slotine-Li).", ""]
    rows = []
    for i in ids:
        m = re.match(r"excavator5/step/([a-z_-]+)/generated$", i)
        if m:
            rows.append((m.group(1), i, f"excavator5/step/{m.group(1)}/reference"))
    out.append(pair_table(rd, ["controller", "generated", "reference model", "reference / generated"], rows))
    sim = "excavator5/simulate_10s_slotine_li/generated"
    if sim in ids:
        out += ["", f"10 s of closed loop: {rd.cell(sim)}."]

    ident = [(m, f"ur5/identify_60s/{m}") for m in ("ols", "wls", "consistent")]
    if all(i in ids for _, i in ident):
        out += ["", "## Identification", "",
                *section_machine(crit, "identification"),
                "The ur5 (generated code) from 60 s at 1 kHz of simulated measurements (encoder",
                "2^-20 rev, torque noise 1 % of the peak): zero-phase filtering, differences and",
                "decimation to 100 Hz, the observation matrix, then the estimate.", "",
                "| estimate | time (whole pipeline after reading the CSV) |", "|---|---|"]
        names = {"ols": "ordinary least squares", "wls": "weighted least squares (iterated weights)",
                 "consistent": "WLS, then the physically consistent estimate"}
        for m, i in ident:
            out.append(f"| {names[m]} | {rd.cell(i)} |")

    out += ["", "## Generation and build", ""]
    gen = "generate/chain12_fk_jacobian"
    if gen in ids:
        out += [f"Deriving and rendering fk and the Jacobian of a general 12-joint chain: {rd.cell(gen)}.", ""]
    stats_file = RESULTS / "stats.json"
    if stats_file.exists():
        st = json.loads(stats_file.read_text())
        out += [f"The whole module of random general chains (`{st['command']}`;",
                f"{st['machine']}, {st['date']}):", "", st["output"].strip()]
    if stats_file.exists() and "check_output" in st:
        # OpenSYMORO's counts for the same RX-90 model, from its published output files.
        symoro = {"inverse_dynamics": "378 mul, 329 add", "mass_matrix": "305 mul, 243 add",
                  "base_regressor": "168 mul, 136 add"}
        ours = {}
        for line in st["check_output"].splitlines():
            m = re.match(r"\s+([a-z_]+)\s+(\d+) add, (\d+) mul", line)
            if m:
                ours[m.group(1)] = f"{m.group(3)} mul, {m.group(2)} add"
        out += ["", "## Operation counts: Stäubli RX-90 against OpenSYMORO", "",
                f"`{st['check_command']}` (Khalil & Dombre's modified DH table; the counts do not",
                "depend on the inertial values, which enter as symbols). OpenSYMORO's counts are",
                "taken from its published output files for the same robot.", "",
                "| model | dhgen | OpenSYMORO |", "|---|---|---|"]
        for key, label in (("inverse_dynamics", "inverse dynamics, friction and rotor inertia"),
                           ("mass_matrix", "inertia matrix"),
                           ("base_regressor", "identification model (base regressor)")):
            out.append(f"| {label} | {ours.get(key, 'n/a')} | {symoro[key]} |")
    pin = RESULTS / "pinocchio.md"
    if pin.exists():
        out += ["", "## Pinocchio", "", pin.read_text().strip()]
    pin_native = RESULTS / "pinocchio_native.md"
    if pin_native.exists():
        out += ["", "## Pinocchio, dhgen built for this CPU", "",
                "The same comparison with dhgen compiled for the machine's own instruction set, as",
                "`bench_header` and `bench_codegen` are (`-march=native`): the long straight-line",
                "functions gain most from the larger register file.", "",
                pin_native.read_text().strip()]
    ik_peers = RESULTS / "ik_peers.md"
    if ik_peers.exists():
        out += ["", "## Inverse kinematics: ik-geo and EAIK", "", ik_peers.read_text().strip()]
    fresh = RESULTS / "fresh_clone.json"
    if fresh.exists():
        fc = json.loads(fresh.read_text())
        out += ["", "## Quick start from a fresh clone", "",
                f"{fc['setup']}; {fc['machine']}, {fc['date']}.", "",
                "| command | seconds |", "|---|---|"]
        out += [f"| `{s['command']}` | {s['seconds']} |" for s in fc["steps"]]
    (REPO / "BENCHMARKS.md").write_text("\n".join(out) + "\n")
    readme_speed(crit, rd, ids)


def readme_speed(crit, rd, ids):
    """README.md's speed section, between its markers, from the same results."""
    # Benches grouped by machine (its model, without the cores and rustc) and date.
    groups = {}
    for m, runs in machine_groups(crit).items():
        for bench, date in runs:
            groups.setdefault((m.split(",")[0], date), []).append(bench)
    if len(groups) == 1:
        when = f"measurement run, {next(iter(groups))[1]}"
    else:
        when = ("measurement run per bench: " + "; ".join(
            f"{', '.join(b)} on {m}, {d}" for (m, d), b in groups.items())
            + "; compare the ratios, each against a peer in the same run")
    lines = ["Figures from BENCHMARKS.md (criterion medians; `round 1 / round 2` of one",
             f"{when}; written there and here by",
             "`python3 benches/report.py render`). Ratios: how many times faster dhgen is.", "",
             "| what | dhgen | against | ratio |", "|---|---|---|---|"]
    for r in ("excavator5", "ur5", "puma560"):
        for f in ("fk", "jacobian"):
            g = f"{r}/{f}/generated"
            if g in ids:
                lines.append(f"| {r} {f} | {rd.cell(g)} | reference model {rd.cell(f'{r}/{f}/reference')} | "
                             f"{rd.ratios(f'{r}/{f}/reference', g)} |")
    if "ur5/fk/k" in ids:
        lines.append(f"| ur5 fk | {rd.cell('ur5/fk/generated')} | k 0.32 {rd.cell('ur5/fk/k')} | "
                     f"{rd.ratios('ur5/fk/k', 'ur5/fk/generated')} |")
    for r in ("ur5",):
        for f in ("inverse_dynamics", "mass_matrix", "coriolis_matrix", "forward_dynamics", "regressor"):
            g = f"{r}/{f}/generated"
            if g in ids:
                lines.append(f"| {r} {f.replace('_', ' ')} | {rd.cell(g)} | reference model "
                             f"{rd.cell(f'{r}/{f}/reference')} | {rd.ratios(f'{r}/{f}/reference', g)} |")
    for what, label in (("ik_all_branches", "irb2400 closed-form IK, all 8 branches"),
                        ("ik_256_targets", "irb2400 closed-form IK, 256 targets")):
        d = f"irb2400/{what}/dhgen"
        if d in ids:
            lines.append(f"| {label} | {rd.cell(d)} | rs-opw-kinematics {rd.cell(f'irb2400/{what}/rs_opw')} | "
                         f"{rd.ratios(f'irb2400/{what}/rs_opw', d)} |")
    d = "ik/general_6r_all_solutions/dhgen_general6r"
    if d in ids:
        k = "ik/general_6r_all_solutions/k_general6r_near_seed"
        lines.append(f"| general 6R IK (general6r), every real solution | {rd.cell(d)} | "
                     f"k, one solution from a near seed {rd.cell(k)} | {rd.ratios(k, d)} |")
    for seed in ("near", "far"):
        d = f"ik/numeric_ur5/dhgen_{seed}_seed"
        if d in ids:
            lines.append(f"| ur5 numeric IK, {seed} seed | {rd.cell(d)} | k {rd.cell(f'ik/numeric_ur5/k_{seed}_seed')} | "
                         f"{rd.ratios(f'ik/numeric_ur5/k_{seed}_seed', d)} |")
    for c in ("adaptive", "slotine-li"):
        g = f"excavator5/step/{c}/generated"
        if g in ids:
            lines.append(f"| excavator5 {c} controller step | {rd.cell(g)} | reference model "
                         f"{rd.cell(f'excavator5/step/{c}/reference')} | {rd.ratios(f'excavator5/step/{c}/reference', g)} |")
    sim = "excavator5/simulate_10s_slotine_li/generated"
    if sim in ids:
        lines += ["", f"10 s of closed loop at 1 kHz (plant and Slotine-Li) simulate in {rd.cell(sim)}."]
    stats_file = RESULTS / "stats.json"
    if stats_file.exists():
        st = json.loads(stats_file.read_text())
        row = [l for l in st["output"].splitlines() if l.startswith("| 12 |")]
        if row:
            ms = row[0].split("|")[2].strip()
            lines.append(f"The whole module of a general 12-joint chain is derived and rendered in {ms} ms "
                         f"(`{st['command']}`).")
    fresh = RESULTS / "fresh_clone.json"
    if fresh.exists():
        fc = json.loads(fresh.read_text())
        steps = ", ".join(f"`{s['command']}` {s['seconds']} s" for s in fc["steps"])
        lines.append(f"From a fresh clone ({fc['date']}): {steps}.")
    if (RESULTS / "pinocchio.md").exists():
        lines.append("Against Pinocchio 4.1 and code-generated Pinocchio, function by function: "
                     "BENCHMARKS.md, \"Pinocchio\".")
    if (RESULTS / "ik_peers.md").exists():
        lines.append("Against ik-geo and EAIK, arm by arm: BENCHMARKS.md, "
                     "\"Inverse kinematics: ik-geo and EAIK\".")
    readme = REPO / "README.md"
    text = readme.read_text()
    begin, end = "<!-- speed:begin -->", "<!-- speed:end -->"
    if begin in text and end in text:
        head, rest = text.split(begin, 1)
        _, tail = rest.split(end, 1)
        readme.write_text(head + begin + "\n" + "\n".join(lines) + "\n" + end + tail)


def main():
    what = sys.argv[1] if len(sys.argv) > 1 else "render"
    steps = {"measure": measure, "stats": stats, "fresh-clone": fresh_clone, "render": render}
    if what == "all":
        for f in (measure, stats, fresh_clone, render):
            f()
    elif what == "measure":
        measure(sys.argv[2:])
    elif what in steps:
        steps[what]()
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main()
