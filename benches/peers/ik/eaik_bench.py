#!/usr/bin/env python3
"""EAIK (Ostermeier et al. 2025, its pip wheel) on the arms dhgen benchmarks.

Reads the arms written by the crate's `export` binary (the product of
exponentials read from dhgen's generated code, 64 random targets per arm with
their configurations and dhgen's solutions) and, per arm:

1. builds an `HPRobot` (a seven-joint arm with dhgen's held joint fixed at
   the targets' value) and records EAIK's kinematic family;
2. checks, before any timing, that EAIK's forward kinematics gives dhgen's
   targets (1e-12), and compares the solution sets: hits (the target's own
   configuration among the solutions that reach the target, 1e-6), equal
   sets, solutions flagged exact that miss the target (on EAIK's own forward
   kinematics, 1e-6);
3. times `IK_batched` on the 64 targets with one worker thread (the C++
   solver with the Python call spread over the batch) and `IK` one target
   per call, 21 repetitions each; the median per target and the spread
   (max - min over median) are written, with the cost of one `fwdKin` call
   (the Python binding's floor, for scale).

    eaik_bench.py ARMS.json OUT.json
"""

import json
import sys
import time

import numpy as np
from eaik.IK_HP import HPRobot

REPEATS = 21


def wrapped(a, b):
    d = (np.asarray(a) - np.asarray(b) + np.pi) % (2 * np.pi) - np.pi
    return np.abs(d).max()


def close(q, sols):
    return any(wrapped(q, s) < 1e-6 for s in sols)


def peer_pose(target, r0):
    t = np.asarray(target)
    pose = np.eye(4)
    pose[:3, :3] = t[:3, :3] @ np.asarray(r0).T
    pose[:3, 3] = t[:3, 3]
    return pose


def median_time(call, per):
    times = []
    call()
    for _ in range(REPEATS):
        start = time.perf_counter()
        call()
        times.append((time.perf_counter() - start) / per)
    times.sort()
    med = times[len(times) // 2]
    return med * 1e9, (times[-1] - times[0]) / med


def run(arm):
    h, p = np.array(arm["h"]), np.array(arm["p"])
    targets = arm["targets"]
    free = arm["free"]
    fixed = [(free, targets[0]["q"][free])] if free is not None else None
    robot = HPRobot(h, p, fixed_axes=fixed) if fixed else HPRobot(h, p)
    row = {"arm": arm["arm"], "family": robot.getKinematicFamily()}
    if not robot.hasKnownDecomposition():
        row["solved"] = False
        return row
    poses = [peer_pose(t["target"], arm["r0"]) for t in targets]
    model_error = max(np.abs(robot.fwdKin(np.array(t["q"])) - pose).max()
                      for t, pose in zip(targets, poses))
    if model_error > 1e-12:
        sys.exit(f"{arm['arm']}: EAIK's forward kinematics is {model_error:e} off dhgen's")
    hits = peer_hits = equal = off = n_ours = n_theirs = 0
    for t, pose in zip(targets, poses):
        sol = robot.IK(pose)
        # EAIK flags every solution of its search-based families as least
        # squares, exact or not: a solution counts as exact when it reaches
        # the target, and as off-target when it is flagged exact and does not.
        err = [np.abs(robot.fwdKin(q) - pose).max() for q in np.array(sol.Q)]
        off += sum(e > 1e-6 and not ls for e, ls in zip(err, sol.is_LS))
        theirs = [q for q, e in zip(np.array(sol.Q), err) if e <= 1e-6]
        # The pose-reaching ones: a positioning arm's `ik` places the tool
        # origin only, EAIK's solves the pose.
        ours = t.get("dhgen_pose", t["dhgen"])
        hits += close(t["q"], ours)
        peer_hits += close(t["q"], theirs)
        equal += all(close(a, theirs) for a in ours) and all(close(a, ours) for a in theirs)
        n_ours += len(ours)
        n_theirs += len(theirs)
    row.update(solved=True, targets=len(targets), dhgen_hits=int(hits), peer_hits=int(peer_hits),
               equal_sets=int(equal), peer_off_target=int(off), solutions=[n_ours, n_theirs])
    row["batched_ns"], row["batched_spread"] = median_time(
        lambda: robot.IK_batched(poses, num_worker_threads=1), len(poses))
    row["call_ns"], row["call_spread"] = median_time(
        lambda: [robot.IK(pose) for pose in poses], len(poses))
    # The cost of a call through the Python binding alone, for scale.
    q0 = np.zeros(len(h))
    row["binding_floor_ns"], _ = median_time(lambda: [robot.fwdKin(q0) for _ in poses], len(poses))
    return row


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: eaik_bench.py ARMS.json OUT.json")
    with open(sys.argv[1]) as f:
        arms = json.load(f)
    rows = []
    for arm in arms:
        row = run(arm)
        print(json.dumps(row))
        rows.append(row)
    with open(sys.argv[2], "w") as f:
        json.dump(rows, f, indent=1)


if __name__ == "__main__":
    main()
