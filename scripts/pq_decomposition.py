"""Where the sign of PQ comes from (issue 20's calibration, first step): Dog V2's PQ split into
within-leg and cross-leg terms, by stance and swing, in our simulator and in MuJoCo.

PQ = mean over steps of (Σ_i π_i)² − Σ_i π_i² = Σ_{i≠j} π_i π_j, π_i the power of actuated joint i
(metrics.py). With P_l the power of leg l,
    PQ = [(Σ_l P_l)² − Σ_l P_l²]  +  Σ_l [P_l² − Σ_{i∈l} π_i²]
           cross-leg pairs             within-leg pairs
and each leg's within term, and each pair of legs' cross term, is booked by whether those legs are
in stance or swing at the step (the planner's contact flags). Positive terms mean joints that do
work of the same sign at the same time; negative ones, power flowing from one joint to another.

    python scripts/pq_decomposition.py [--robot dog-v2] [--out docs/results/pq_decomposition.json]
    python scripts/pq_decomposition.py --calibration docs/results/calibration.json \
        --out docs/results/pq_decomposition_calibrated.json   # under the calibrated constants
"""
import argparse
import json

import numpy as np

import legopt  # noqa: F401
from legopt.designs import get_robot
from legopt.files import strict
from legopt.optimize.objective import task_weights, ObjectiveSpec
from legopt.sim import tasks as tk
from legopt.sim.control import with_control
from legopt.sim.evaluate import evaluate
from legopt.sim.problem import problem
from legopt.validate.loop import validate


def decompose(u, tau, contact, topo) -> dict:
    dofs = list(topo.actuated_dofs)
    pi = np.asarray(u)[:, dofs] * np.asarray(tau)  # (N, nτ)
    leg_of = []
    for d in dofs:
        body = d - 5  # hinge dof → its body (dof 6 is body 1)
        leg_of.append(next(i for i, leg in enumerate(topo.legs) if body in topo.leg_bodies(leg)))
    leg_of = np.array(leg_of)
    P = np.stack([pi[:, leg_of == l].sum(1) for l in range(len(topo.legs))], 1)  # (N, 4)
    down = np.asarray(contact) > 0.5
    n = len(pi)
    mean = lambda x: float(np.sum(x[1:]) / n)  # noqa: E731  (metrics.mean: the first step skipped)
    out = {"pq": mean(pi.sum(1) ** 2 - (pi ** 2).sum(1))}
    within = P ** 2 - np.stack([(pi[:, leg_of == l] ** 2).sum(1) for l in range(P.shape[1])], 1)
    out["within_leg_stance"] = mean(np.where(down, within, 0).sum(1))
    out["within_leg_swing"] = mean(np.where(~down, within, 0).sum(1))
    cross = {"both_stance": 0, "stance_swing": 0, "both_swing": 0}
    for a in range(4):
        for b in range(4):
            if a == b:
                continue
            term = P[:, a] * P[:, b]
            cls = np.where(down[:, a] & down[:, b], 0, np.where(down[:, a] ^ down[:, b], 1, 2))
            for k, name in enumerate(cross):
                cross[name] = cross[name] + np.where(cls == k, term, 0)
    for name, v in cross.items():
        out[f"cross_leg_{name}"] = mean(v)
    out["net_power_W"] = mean(pi.sum(1))
    out["negative_work_fraction"] = float(-np.minimum(pi, 0).sum() / np.abs(pi).sum())
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--robot", default="dog-v2")
    ap.add_argument("--out", default="docs/results/pq_decomposition.json")
    ap.add_argument("--calibration", default=None, help="calibration.json: decompose under its best constants")
    args = ap.parse_args()
    robot = get_robot(args.robot)
    if args.calibration:
        with open(args.calibration) as f:
            constants = json.load(f)["best"]["x"]
        robot = with_control(robot, tuple(constants), tk.DEFAULT)
        p = robot.vector(constants)
    else:
        p = robot.defaults()
    prob = problem(robot)
    res = evaluate(prob, p)
    trajs = res.pop("trajectories")
    rows = {"legopt": {}, "MuJoCo": {}}
    for i, name in enumerate(tk.DEFAULT):
        rows["legopt"][name] = decompose(trajs.u[i], trajs.tau[i], trajs.contact[i], robot.topology)
        r = validate(prob, p, name)
        rows["MuJoCo"][name] = decompose(r.traces.u, r.traces.tau, r.traces.contact, robot.topology)
        rows["MuJoCo"][name]["fell"] = r.fell
    w = dict(zip(tk.DEFAULT, task_weights(ObjectiveSpec())))
    for eng in rows:
        keys = [k for k in rows[eng][tk.DEFAULT[0]] if k != "fell"]
        rows[eng]["weighted"] = {k: sum(w[t] * rows[eng][t][k] for t in tk.DEFAULT) / sum(w.values()) for k in keys}
    for eng, tab in rows.items():
        print(f"{eng}:")
        for t, d in tab.items():
            print(f"  {t:14s} " + "  ".join(f"{k} {v:9.1f}" if k != 'negative_work_fraction' else f"{k} {v:.2f}"
                                            for k, v in d.items() if k != "fell"))
    initial = {}
    if not args.calibration:  # the Table II initial designs of Dog V3, ours: the within-leg part beside PQ
        v3 = get_robot("dog-v3")
        v3_problem = problem(v3)
        for name in ("V3-SMAV+", "V3-SMAV", "V3-PQ+", "V3-PQ", "V3-PZR+", "V3-PZR"):
            res = evaluate(v3_problem, v3.vector(v3.presets[name]))
            tr = res.pop("trajectories")
            parts = [decompose(tr.u[i], tr.tau[i], tr.contact[i], v3.topology) for i in range(len(tk.DEFAULT))]
            def mean(k, parts=parts):
                return sum(w[t] * d[k] for t, d in zip(tk.DEFAULT, parts)) / sum(w.values())

            initial[name] = {"pq": mean("pq"), "within_leg": mean("within_leg_stance") + mean("within_leg_swing")}
            print(f"  {name}: PQ {initial[name]['pq']:.1f}, within-leg {initial[name]['within_leg']:.1f}")
    with open(args.out, "w") as f:
        json.dump(strict({"robot": robot.name, "params": dict(zip(robot.names, map(float, p))), **rows,
                          "v3_initial_designs": initial}), f, indent=1)


if __name__ == "__main__":
    main()
