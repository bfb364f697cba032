#!/usr/bin/env python3
"""Write the robots as Pinocchio models and check states for the C++ benchmark.

Run by setup.sh / run.sh with the virtual environment's Python:

    .venv/bin/python export_model.py --values build/dhgen_values.json --out build [ROBOT ...]

For every robot (default: every robot in the dhgen values file) this script

1. reads ``robots/<robot>.yaml`` and builds the Pinocchio model with the
   DH -> Pinocchio mapping of ``tests/fixtures/make_fixtures.py`` (imported,
   not copied: ``load_robot`` and ``build_model``).  The mapping, in short:

   * every quantity in SI (the YAML's mm -> m, deg -> rad);
   * a revolute row is a ``JointModelRZ``, a prismatic row a ``JointModelPZ``
     (the joint variable is added to theta or d, i.e. a motion about or along z);
   * standard DH, ``T(i-1,i) = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i)``: the
     motion comes first, so Pinocchio joint i sits at DH frame i-1 (placement
     relative to joint i-1: the constant row matrix C_{i-1}, identity for joint
     1); body i (its YAML inertia, about the COM, axes of frame i) is appended
     to joint i at C_i; the tool frame is an OP_FRAME on joint n at
     C_n * C_tool;
   * modified DH, ``T(i-1,i) = Rx(alpha) Tx(a) Rz(theta_i) Tz(d_i)``: the joint
     frame is DH frame i (placement P_i relative to joint i-1), body i appended
     at identity, tool frame at P_tool;
   * ``actuator.inertia`` -> ``model.armature``; ``gravity`` ->
     ``model.gravity``; viscous and Coulomb friction and the payload are not
     modelled (dhgen's side sets FV = FC = 0 to match).

   make_fixtures.py verified this mapping against plain numpy DH products, a
   geometric Jacobian and a numpy-built mass matrix when it wrote the fixtures.

2. checks, before anything is written, that this Python model still gives the
   numbers of ``tests/fixtures/<robot>.json`` (so the YAML and the fixtures
   agree) and that dhgen's numbers (``--values``, written by
   ``dhgen-values``: the generated functions at the fixture states) equal
   Pinocchio's: tool pose, tool Jacobian (LOCAL_WORLD_ALIGNED), crba, rnea,
   computeGeneralizedGravity, computeCoriolisMatrix * qd, aba, and
   computeJointTorqueRegressor * (dynamic parameters) + armature * qdd against
   dhgen's regressor * p.  Tolerance 1e-9 of max(1, largest |entry|).

3. writes ``<out>/<robot>.model`` (the model, plain text: joint type, parent,
   placement, inertia, armature, tool frame, gravity; floats in repr, which
   round-trips exactly) and ``<out>/<robot>.states`` (inputs q, qd, qdd, tau
   and dhgen's values there, the expected numbers of the C++ check).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parent.parent.parent
sys.path.insert(0, str(REPO / "tests" / "fixtures"))

import numpy as np  # noqa: E402
import pinocchio as pin  # noqa: E402

import make_fixtures as mf  # noqa: E402  (the verified DH -> Pinocchio mapping)

TOL = 1e-9
QUANTITIES = [
    "fk",
    "jacobian",
    "mass_matrix",
    "gravity",
    "rnea",
    "coriolis_times_qd",
    "regressor_times_params",
    "aba",
    "rnea_dq",
    "rnea_dqd",
    "mass_matrix_inverse",
    "aba_dq",
    "aba_dqd",
]
# dhgen's name of a quantity where it differs from the key.
DHGEN_KEY = {"aba": "forward_dynamics"}


def flat(x):
    return [float(v) for v in np.asarray(x, dtype=float).ravel()]


def fmt(xs):
    return " ".join(repr(float(v)) for v in xs)


def rel_err(got, want):
    got, want = np.asarray(got, float).ravel(), np.asarray(want, float).ravel()
    if got.shape != want.shape:
        return float("inf")
    return float(np.max(np.abs(got - want)) / max(1.0, float(np.max(np.abs(want)))))


def pin_values(model, data, tool_fid, q, qd, qdd, tau):
    """Pinocchio's numbers at one state, in dhgen's layout."""
    pin.forwardKinematics(model, data, q)
    fk = pin.updateFramePlacement(model, data, tool_fid).homogeneous.copy()
    J = pin.computeFrameJacobian(model, data, q, tool_fid, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED).copy()
    M = pin.crba(model, data, q).copy()
    M = np.triu(M) + np.triu(M, 1).T  # crba fills the upper triangle
    g = pin.computeGeneralizedGravity(model, data, q).copy()
    rnea = pin.rnea(model, data, q, qd, qdd).copy()
    C = pin.computeCoriolisMatrix(model, data, q, qd).copy()
    Y = pin.computeJointTorqueRegressor(model, data, q, qd, qdd).copy()
    pi = np.concatenate([model.inertias[i].toDynamicParameters() for i in range(1, model.njoints)])
    acc = pin.aba(model, data, q, qd, tau).copy()
    dtau_dq, dtau_dqd, _ = mf.rnea_derivatives(model, data, q, qd, qdd)
    ddq_dq, ddq_dqd, _ = mf.aba_derivatives(model, data, q, qd, tau)
    minv = mf.symmetric_upper(pin.computeMinverse(model, data, q).copy())
    return {
        "rnea_dq": dtau_dq,
        "rnea_dqd": dtau_dqd,
        "mass_matrix_inverse": minv,
        "aba_dq": ddq_dq,
        "aba_dqd": ddq_dqd,
        "fk": fk,
        "jacobian": J,
        "mass_matrix": M,
        "gravity": g,
        "rnea": rnea,
        "coriolis_times_qd": C @ qd,
        "regressor_times_params": Y @ pi + model.armature * qdd,
        "aba": acc,
    }


def write_model(path: Path, robot, model, tool_fid):
    lines = [
        "pinocchio-peer-model 1",
        f"name {robot['name']}",
        f"nq {model.nq}",
        f"gravity {fmt(model.gravity.linear)}",
    ]
    for i in range(1, model.njoints):
        short = model.joints[i].shortname()
        kind = {"JointModelRZ": "RZ", "JointModelPZ": "PZ"}[short]
        X = model.jointPlacements[i]
        Y = model.inertias[i]
        lines.append(
            " ".join(
                [
                    "joint",
                    model.names[i],
                    kind,
                    str(model.parents[i]),
                    fmt(flat(X.rotation)),
                    fmt(flat(X.translation)),
                    repr(float(Y.mass)),
                    fmt(flat(Y.lever)),
                    fmt(flat(Y.inertia)),
                    repr(float(model.armature[model.joints[i].idx_v])),
                ]
            )
        )
    f = model.frames[tool_fid]
    lines.append(
        " ".join(["tool", str(f.parentJoint), fmt(flat(f.placement.rotation)), fmt(flat(f.placement.translation))])
    )
    path.write_text("\n".join(lines) + "\n")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("robots", nargs="*", help="robot names (default: all in --values)")
    ap.add_argument("--values", type=Path, required=True, help="dhgen's values (dhgen-values output)")
    ap.add_argument("--out", type=Path, required=True)
    args = ap.parse_args(argv)
    values = json.loads(args.values.read_text())
    names = args.robots or sorted(values)
    args.out.mkdir(parents=True, exist_ok=True)
    failures = []
    for name in names:
        robot = mf.load_robot(REPO / "robots" / f"{name}.yaml")
        model, _frame_ids, tool_fid, has_dyn = mf.build_model(robot)
        if not has_dyn:
            print(f"{name}: no inertial data, skipped")
            continue
        data = model.createData()
        fixture = json.loads((REPO / "tests" / "fixtures" / f"{name}.json").read_text())
        dh_states = values[name]["states"]
        if len(dh_states) != len(fixture["states"]):
            failures.append(f"{name}: {len(dh_states)} dhgen states, {len(fixture['states'])} fixture states")
            continue
        worst_fx = {k: 0.0 for k in QUANTITIES}
        worst_dh = {k: 0.0 for k in QUANTITIES}
        blocks = []
        mismatched_inputs = set()
        for s, (fs, ds) in enumerate(zip(fixture["states"], dh_states)):
            q, qd, qdd, tau = (np.array(fs[k], float) for k in ("q", "qd", "qdd", "tau_random"))
            for k, v in (("q", q), ("qd", qd), ("qdd", qdd), ("tau", tau)):
                if np.any(np.array(ds[k]) != v):
                    mismatched_inputs.add(k)
            pv = pin_values(model, data, tool_fid, q, qd, qdd, tau)
            dv = {k: ds[DHGEN_KEY.get(k, k)] for k in QUANTITIES}
            for k in QUANTITIES:
                if k in fs:  # the fixture has no regressor
                    worst_fx[k] = max(worst_fx[k], rel_err(pv[k], fs[k]))
                worst_dh[k] = max(worst_dh[k], rel_err(dv[k], pv[k]))
            blk = [f"state {s}"]
            for k, v in (("q", q), ("qd", qd), ("qdd", qdd), ("tau", tau)):
                blk.append(f"{k} {v.size} {fmt(v)}")
            for k in QUANTITIES:
                x = flat(dv[k])
                blk.append(f"{k} {len(x)} {fmt(x)}")
            blocks.append("\n".join(blk))
        if mismatched_inputs:
            failures.append(f"{name}: dhgen's inputs {sorted(mismatched_inputs)} are not the fixture's, bit for bit")
        bad_fx = {k: e for k, e in worst_fx.items() if not e <= TOL}
        bad_dh = {k: e for k, e in worst_dh.items() if not e <= TOL}
        if bad_fx:
            failures.append(f"{name}: Python Pinocchio model differs from tests/fixtures/{name}.json: {bad_fx}")
        if bad_dh:
            failures.append(f"{name}: dhgen differs from Python Pinocchio: {bad_dh}")
        print(
            f"{name}: {len(blocks)} states; max error dhgen vs Pinocchio (Python) "
            + ", ".join(f"{k} {e:.1e}" for k, e in worst_dh.items())
        )
        write_model(args.out / f"{name}.model", robot, model, tool_fid)
        (args.out / f"{name}.states").write_text(
            f"pinocchio-peer-states 1\nstates {len(blocks)}\n" + "\n".join(blocks) + "\n"
        )
    if failures:
        print("CHECK FAILED (Python side):", file=sys.stderr)
        for f in failures:
            print("  " + f, file=sys.stderr)
        return 1
    print(f"wrote {len(names)} model(s) and state file(s) to {args.out} (pinocchio {pin.__version__})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
