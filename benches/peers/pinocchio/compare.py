#!/usr/bin/env python3
"""One table per robot: dhgen's criterion medians next to Pinocchio's.

    python3 compare.py --criterion target/criterion --pinocchio build/pinocchio_header.json \
        build/pinocchio_lib.json [--codegen build/pinocchio_codegen.json] [--since EPOCH] \
        [--markdown OUT.md]

dhgen: target/criterion/<robot>_<function>/generated/new/estimates.json
(median.point_estimate, ns, with criterion's 95% confidence interval of the
median), written by `cargo bench -p dhgen-benches`.
Pinocchio: the JSON files bench_header / bench_lib wrote (median ns per call).
The ratio is dhgen / Pinocchio, against the faster of the Pinocchio builds
given; below 1 dhgen is faster. With --codegen (the JSON file bench_codegen
wrote: Pinocchio's code-generated functions), a column with its medians, a
second ratio dhgen / codegen with its own target on the rows it covers (the
other rows leave those cells empty), and a table of its generation and
compile times. Code-generated Pinocchio has the model's numbers folded into
its C, so that ratio takes dhgen's `nominal` variant (parameters folded in
likewise: target/criterion/<robot>_<function>/nominal), shown in its own
column. A criterion figure older than --since (the start of this run)
is marked "(old)"; a missing one is "n/a".
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

# (criterion function, label, Pinocchio call, target: dhgen / Pinocchio at most,
#  target: dhgen / code-generated Pinocchio at most, None: no code-generated function)
ROWS = [
    ("fk", "tool pose", "forwardKinematics + updateFramePlacement", 0.3, None),
    ("jacobian", "tool Jacobian", "computeFrameJacobian (LOCAL_WORLD_ALIGNED)", 0.25, None),
    ("inverse_dynamics", "inverse dynamics", "rnea", 0.2, 0.5),
    ("mass_matrix", "mass matrix", "crba", 0.3, 0.5),
    ("coriolis_matrix", "Coriolis matrix", "computeCoriolisMatrix", 0.1, None),
    ("gravity_torques", "gravity", "computeGeneralizedGravity", 0.2, None),
    ("forward_dynamics", "forward dynamics", "aba", 0.3, 0.5),
    ("regressor", "regressor", "computeJointTorqueRegressor", 0.2, None),
    ("inverse_dynamics_derivatives", "d tau / d(q, qd)", "computeRNEADerivatives", 0.2, 0.5),
    ("mass_matrix_inverse", "D^-1", "computeMinverse", 0.2, 0.5),
    ("forward_dynamics_derivatives", "d qdd / d(q, qd, tau)", "computeABADerivatives", 0.2, 0.5),
]


def criterion_median(root: Path, robot: str, fn: str, since: float | None, variant: str = "generated"):
    path = root / f"{robot}_{fn}" / variant / "new" / "estimates.json"
    if not path.exists():
        return None, None, False
    med = json.loads(path.read_text())["median"]
    ci = med["confidence_interval"]
    old = since is not None and path.stat().st_mtime < since
    return float(med["point_estimate"]), (ci["lower_bound"], ci["upper_bound"]), old


def fmt_ns(x):
    if x is None:
        return "n/a"
    return f"{x:.1f}" if x < 10000 else f"{x:.0f}"


def ratio_cells(d, ref, target):
    """(ratio, met) cells of dhgen / ref against target; None when either is missing."""
    if d is None or not ref:
        return None
    r = d / ref
    return r, f"{r:.3f}", "yes" if r <= target else f"no ({r / target:.2f}x the target)"


def judged(d, ref, target, summary, robot, label):
    """(ratio, met) cells of dhgen / ref, the ratio noted in summary; "n/a" when missing."""
    cells = ratio_cells(d, ref, target)
    if not cells:
        return "n/a", "n/a"
    r, ratio, met = cells
    summary.append((robot, label, r, target))
    return ratio, met


def codegen_times_table(cg):
    """Markdown lines: generation + compile seconds per robot and algorithm."""
    rows = [(fn, label) for fn, label, _, _, cgt in ROWS if cgt is not None]
    gen_c = cg["generated_c"]
    md = [
        "",
        f"**Pinocchio codegen: generation + compile time** (s; CppADCodeGen {gen_c['cppadcg'].split('-')[-1]}; "
        "generation: the CodeGen class's constructor, `initLib()` (CppAD records the algorithm and optimizes "
        f"the tape) and the C sources; compile: `gcc {gen_c['flags']}` of those sources and the link "
        "of the shared library; in brackets the size of the C)",
        "",
        "| robot | " + " | ".join(label for _, label in rows) + " | total |",
        "|" + "---|" * (len(rows) + 2),
    ]
    for robot, per in cg["codegen"].items():
        cells, total = [], 0.0
        for fn, _ in rows:
            t = per.get(fn)
            if t is None:
                cells.append("n/a")
                continue
            total += t["generate_s"] + t["compile_s"]
            cells.append(f"{t['generate_s']:.3f} + {t['compile_s']:.2f} ({t['c_bytes'] / 1000:.0f} kB)")
        md.append(f"| {robot} | " + " | ".join(cells) + f" | {total:.1f} |")
    return md


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--criterion", type=Path, required=True)
    ap.add_argument("--pinocchio", type=Path, nargs="+", required=True)
    ap.add_argument("--codegen", type=Path, default=None)
    ap.add_argument("--since", type=float, default=None)
    ap.add_argument("--markdown", type=Path, default=None)
    args = ap.parse_args(argv)

    pins = [json.loads(p.read_text()) for p in args.pinocchio]
    cg = json.loads(args.codegen.read_text()) if args.codegen else None
    robots = list(pins[0]["timing"])
    builds = [f"Pinocchio {p['variant']} (ns)" for p in pins]
    header = ["function", "Pinocchio call", "dhgen (ns) [95% CI]", *builds]
    if cg:
        header += ["dhgen nominal (ns)", f"Pinocchio {cg['variant']} (ns)"]
    header += ["dhgen / Pinocchio", "target", "met"]
    if cg:
        header += [f"dhgen nominal / {cg['variant']}", f"{cg['variant']} target", f"{cg['variant']} met"]
    md = []
    md.append(
        "Pinocchio " + pins[0]["pinocchio_version"] + "; builds: "
        + "; ".join(f"{p['variant']}: `g++ {p['flags']}`" for p in pins)
        + ". Ratio against the faster build."
    )
    if cg:
        md[-1] += (
            f" {cg['variant']}: Pinocchio's CodeGen classes (CppADCodeGen "
            f"{cg['generated_c']['cppadcg'].split('-')[-1]}), the generated C compiled with "
            f"`gcc {cg['generated_c']['flags']}`, timed as `evalFunction` (program: `g++ {cg['flags']}`); "
            f"`dhgen nominal / {cg['variant']}` is the ratio of dhgen's `_nominal` function (the "
            f"description's parameters folded in, as {cg['variant']} folds in the model's) against it, on "
            "the rows it has a function for."
        )
    any_old = False
    missing = []
    summary = []
    cg_summary = []
    for robot in robots:
        md.append("")
        md.append(f"**{robot}**")
        md.append("")
        md.append("| " + " | ".join(header) + " |")
        md.append("|" + "---|" * len(header))
        for fn, label, call, target, cg_target in ROWS:
            d, ci, old = criterion_median(args.criterion, robot, fn, args.since)
            any_old |= old
            ps = [p["timing"].get(robot, {}).get(fn, {}).get("median_ns") for p in pins]
            avail = [x for x in ps if x is not None]
            best = min(avail) if avail else None
            ratio, met = judged(d, best, target, summary, robot, label)
            if d is None:
                missing.append(f"{robot}/{fn}/generated")
            dtxt = fmt_ns(d) + (f" [{ci[0]:.0f}-{ci[1]:.0f}]" if ci else "") + (" (old)" if old else "")
            row = [label, f"`{call}`", dtxt, *[fmt_ns(x) for x in ps]]
            if cg:
                c = cg["timing"].get(robot, {}).get(fn, {}).get("median_ns")
                dn, _, old_n = criterion_median(args.criterion, robot, fn, args.since, "nominal")
                any_old |= old_n
                if cg_target is None:
                    row += ["", ""]
                else:
                    row += [fmt_ns(dn) + (" (old)" if old_n else ""), fmt_ns(c)]
            row += [ratio, f"<= {target}", met]
            if cg:
                if cg_target is None:
                    row += ["", "", ""]
                else:
                    cg_ratio, cg_met = judged(dn, c, cg_target, cg_summary, robot, label)
                    row += [cg_ratio, f"<= {cg_target}", cg_met]
            md.append("| " + " | ".join(row) + " |")
    if cg:
        md += codegen_times_table(cg)
    text = "\n".join(md)
    print(text)
    if any_old:
        print("\n(old): the criterion file predates this run (cargo bench did not rerun that benchmark).")
    if missing:
        print("\nn/a: no criterion result for " + ", ".join(missing)
              + " (not benchmarked by benches/benches/*.rs, or not run yet).")
    met = sum(1 for _, _, r, t in summary if r <= t)
    print(f"\ntargets met: {met} of {len(summary)} measured rows")
    if cg:
        cg_met = sum(1 for _, _, r, t in cg_summary if r <= t)
        print(f"{cg['variant']} targets met: {cg_met} of {len(cg_summary)} measured rows")
    if args.markdown:
        args.markdown.write_text(text + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
