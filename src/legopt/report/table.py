"""Table II from run folders: initial → optimized parameters, iterations, and the weighted
SMAV / PQ / PZR of each optimum over the run's own tasks and horizon (shown in the table;
Table II proper is four tasks × 508 steps with the weights of Table I)."""

from __future__ import annotations

import csv
import io
from pathlib import Path

from ..optimize.lbfgs import load_config
from ..optimize.store import RunError, RunStore

METRIC_ROWS = (("smav", "SMAV (N²m²)"), ("pq", "PQ (W²)"), ("pzr", "PZR (W)"))


def run_column(path) -> dict:
    store = RunStore.open(path)
    robot, p0, spec, fixed, options = load_config(store.config)
    res = store.result
    if res is None:
        raise RunError(f"{path}: the run has not finished (no result.json); resume it with --resume")
    units = {p.name: p.unit for p in robot.parameters}
    return {"name": Path(path).name, "robot": robot.name, "metric": spec.metric, "fixed": sorted(fixed),
            "steps": spec.steps, "tasks": len(spec.tasks), "status": res["status"], "iterations": res["iterations"],
            "units": units, "initial": res["initial"], "final": res["final"]}


def baseline_column(steps: int = 508) -> dict:
    """The Dog V2 baseline of Table II, evaluated now on the four tasks."""
    from ..designs import get_robot
    from ..sim.evaluate import evaluate

    robot = get_robot("dog-v2")
    p = robot.defaults()
    w = evaluate(robot, p, steps=steps)["weighted"]
    params = {n: float(v) for n, v in zip(robot.names, p)}
    summary = {"params": params, **w}
    return {"name": "Dog V2", "robot": robot.name, "metric": None, "fixed": [], "steps": steps, "tasks": 4,
            "status": "baseline",
            "iterations": None, "units": {q.name: q.unit for q in robot.parameters}, "initial": summary, "final": summary}


def _fmt_param(v, unit):
    return f"{v * 1e3:.1f}" if unit == "m" else f"{v:.3f}"


def rows(columns) -> list[list[str]]:
    """Header plus rows: a parameter row shows 'initial → optimized' (mm, rad); '=' marks fixed values."""
    names = []
    for c in columns:
        names += [n for n in c["final"]["params"] if n not in names]
    out = [["", *[c["name"] for c in columns]]]
    for n in names:
        row = [n + (" (mm)" if any(c["units"].get(n) == "m" for c in columns) else " (rad)")]
        for c in columns:
            if n not in c["final"]["params"]:
                row.append("")
                continue
            u = c["units"][n]
            a, b = _fmt_param(c["initial"]["params"][n], u), _fmt_param(c["final"]["params"][n], u)
            row.append(a if c["status"] == "baseline" else (f"{a} =" if n in c["fixed"] else f"{a} → {b}"))
        out.append(row)
    out.append(["iterations", *["" if c["iterations"] is None else str(c["iterations"]) for c in columns]])
    out.append(["status", *[c["status"] for c in columns]])
    out.append(["horizon", *[f"{c['tasks']} tasks × {c['steps']}" for c in columns]])
    out.append(["own metric", *["" if c["metric"] is None else
                                f"{c['metric'].upper()} {c['initial'][c['metric']]:.1f} → {c['final'][c['metric']]:.1f}"
                                for c in columns]])
    for key, label in METRIC_ROWS:
        out.append([label, *[f"{c['final'][key]:.1f}" if key != "pzr" else f"{c['final'][key]:.2f}" for c in columns]])
    return out


def format_table(columns, fmt: str = "text") -> str:
    table = rows(columns)
    if fmt == "csv":
        buf = io.StringIO()
        csv.writer(buf).writerows(table)
        return buf.getvalue()
    widths = [max(len(r[i]) for r in table) for i in range(len(table[0]))]
    lines = ["  ".join(cell.rjust(w) if i else cell.ljust(w) for i, (cell, w) in enumerate(zip(r, widths))) for r in table]
    lines.insert(1, "-" * len(lines[0]))
    return "\n".join(lines) + "\n"
