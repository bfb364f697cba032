#!/usr/bin/env python3
"""dhgen, ik-geo and EAIK in one table: criterion medians of the same run
(target/criterion/ik_geo_<arm>/{dhgen,ik_geo}), EAIK's medians from
eaik_bench.py, and how the answers agreed before timing.

    compare.py --criterion DIR --ik-geo AGREEMENT.json --eaik EAIK.json --out TABLE.md
"""

import argparse
import datetime
import json
import os
import platform
import subprocess


def median_ns(criterion, arm, who):
    for group in (f"ik_geo_{arm}", f"ik_geo/{arm}"):
        path = os.path.join(criterion, group, who, "new", "estimates.json")
        if os.path.exists(path):
            with open(path) as f:
                return json.load(f)["median"]["point_estimate"]
    return None


def us(ns):
    return "—" if ns is None else f"{ns / 1000:.3g}"


def ratio(a, b):
    return "—" if a is None or b is None else f"{a / b:.3f}"


def agreed(row):
    if row is None or not row.get("solver", row.get("solved")):
        return "no solver"
    return f"{row['equal_sets']}/{row['targets']} equal sets, {row['peer_off_target']} off"


def cpu():
    try:
        out = subprocess.run(["grep", "-m1", "model name", "/proc/cpuinfo"], capture_output=True, text=True)
        return out.stdout.split(":", 1)[1].strip()
    except (IndexError, OSError):
        return platform.processor()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--criterion", required=True)
    ap.add_argument("--ik-geo", required=True)
    ap.add_argument("--eaik", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    with open(a.ik_geo) as f:
        geo = {r["arm"]: r for r in json.load(f)}
    with open(a.eaik) as f:
        eaik = {r["arm"]: r for r in json.load(f)}
    lines = [
        "dhgen's generated `ik` (every solution; `ik_free` for seven joints) against",
        "the `ik-geo` crate 0.1.2 (Rust, criterion, same run) and EAIK 1.2.2 (its pip",
        "wheel, one `IK` call per target through its Python binding), on the same",
        "arms: both peers get the product of exponentials read from dhgen's generated",
        "`fk` and `jacobian`. Before timing, every solution set is compared with",
        "dhgen's (ik-geo on 40 targets, EAIK on 64; equal = each solution within 1e-6",
        "rad of one in the other set, off = solutions flagged exact that miss the",
        "target). Times are medians per target, µs. ik-geo's solver is the first of",
        "its decompositions that finds the target's configuration on 95 % of the",
        "targets; its 1-D and 2-D searches returned no solution reaching the target",
        "on any arm here, so arms without one of its closed forms have no ik-geo",
        "figure. EAIK's figure includes its binding's floor (one `fwdKin` call, last",
        "column). elbow3 and oblique3 are three-joint positioning arms: dhgen's `ik` gives",
        "every configuration that places the tool origin, EAIK's 3R solver the pose, so their",
        "answers are compared on dhgen's solutions that reach the whole pose.",
        "Measured by `bash benches/peers/ik/run.sh`",
        f"({cpu()}, {os.cpu_count()} cores) on {datetime.date.today().isoformat()}.",
        "",
        "| arm | EAIK's family | ik-geo's solver | dhgen µs | ik-geo µs | dhgen / ik-geo | EAIK µs | dhgen / EAIK | ik-geo answers | EAIK answers | EAIK binding floor µs |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for arm in geo:
        d = median_ns(a.criterion, arm, "dhgen")
        g = median_ns(a.criterion, arm, "ik_geo")
        e = eaik.get(arm, {})
        e_ns = e.get("call_ns") if e.get("solved") else None
        lines.append(
            f"| {arm} | {e.get('family', '—')} | {geo[arm].get('solver') or '—'} | {us(d)} | {us(g)} | "
            f"{ratio(d, g)} | {us(e_ns)} | {ratio(d, e_ns)} | {agreed(geo[arm])} | {agreed(e)} | "
            f"{us(e.get('binding_floor_ns'))} |"
        )
    with open(a.out, "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
