"""Table II from run folders: initial → optimized parameters, iterations, and the weighted
metrics (metrics.METRICS) of each optimum over the run's own tasks and horizon (shown in the table;
Table II proper is four tasks × 508 steps with the weights of Table I)."""

from __future__ import annotations

import csv
import io
from pathlib import Path

from .. import metrics as mt
from ..designs import BASELINE_ROBOT, get_robot
from ..optimize.config import load_config
from ..optimize.store import RunError, RunStore
from ..sim import tasks as tk

def _metric_rows(columns):
    """(name, label) of every metric some column has a value of (cost of transport: none, where a stand is among the tasks)."""
    return [(m.name, f"{m.label} ({m.unit})") for m in mt.METRICS.values()
            if any(mt.text(m.name, c["final"].get(m.name)) != "–" for c in columns)]


def run_column(path) -> dict:
    store = RunStore.open(path)
    cfg = load_config(store.config, str(Path(path) / "config.json"))
    res = store.result
    if res is None:
        raise RunError(f"{path}: the run has not finished (no result.json); resume it with --resume")
    units = {p.name: p.unit for p in cfg.robot.parameters}
    return {"name": Path(path).name, "robot": cfg.robot.name, "metric": cfg.spec.metric, "fixed": sorted(cfg.fixed),
            "steps": cfg.spec.steps, "tasks": len(cfg.spec.tasks), "status": res["status"],
            "iterations": res["iterations"], "units": units, "initial": res["initial"], "final": res["final"]}


def baseline_column(steps: int = tk.N) -> dict:
    """The baseline robot of Table II (Dog V2), evaluated now on the tasks of Table I."""
    from ..sim.evaluate import evaluate
    from ..sim.problem import problem

    robot = get_robot(BASELINE_ROBOT)
    p = robot.defaults()
    w = evaluate(problem(robot, None, steps), p)["weighted"]
    params = {n: float(v) for n, v in zip(robot.names, p)}
    summary = {"params": params, **w}
    return {"name": robot.description.split(",")[0], "robot": robot.name, "metric": None, "fixed": [], "steps": steps,
            "tasks": len(tk.DEFAULT), "status": "baseline", "iterations": None,
            "units": {q.name: q.unit for q in robot.parameters}, "initial": summary, "final": summary}


def _fmt_param(v, unit):
    return f"{v * 1e3:.1f}" if unit == "m" else f"{v:.3f}"


def _fmt_metric(key, v):
    return mt.text(key, v)


def rows(columns) -> list[list[str]]:
    """Header plus rows: a parameter row shows 'initial → optimized' (mm, rad); '=' marks fixed values."""
    names = []
    for c in columns:
        names += [n for n in c["final"]["params"] if n not in names]
    out = [["", *[c["name"] for c in columns]]]
    for n in names:
        unit = next((c["units"][n] for c in columns if n in c["units"]), "rad")
        row = [n + {"m": " (mm)", "rad": " (rad)", "s": " (s)"}.get(unit, "")]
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
                                f"{mt.METRICS[c['metric']].label} {_fmt_metric(c['metric'], c['initial'].get(c['metric']))} → "
                                f"{_fmt_metric(c['metric'], c['final'].get(c['metric']))}" for c in columns]])
    for key, label in _metric_rows(columns):
        out.append([label, *[_fmt_metric(key, c["final"].get(key)) for c in columns]])
    return out


def csv_rows(columns) -> list[list]:
    """The table for a spreadsheet: one row per (run, quantity), initial and optimized in columns of their own."""
    out = [["run", "robot", "metric", "status", "iterations", "steps", "tasks", "quantity", "unit", "fixed",
            "initial", "optimized"]]
    for c in columns:
        head = [c["name"], c["robot"], c["metric"] or "", c["status"], "" if c["iterations"] is None else c["iterations"],
                c["steps"], c["tasks"]]
        for n, v in c["final"]["params"].items():
            out.append([*head, n, c["units"][n], n in c["fixed"], c["initial"]["params"][n], v])
        for key in mt.METRICS:
            out.append([*head, key, mt.METRICS[key].unit, "", c["initial"].get(key), c["final"].get(key)])
    return out


def format_table(columns, fmt: str = "text") -> str:
    if fmt == "csv":
        buf = io.StringIO()
        csv.writer(buf).writerows(csv_rows(columns))
        return buf.getvalue()
    table = rows(columns)
    widths = [max(len(r[i]) for r in table) for i in range(len(table[0]))]
    lines = ["  ".join(cell.rjust(w) if i else cell.ljust(w) for i, (cell, w) in enumerate(zip(r, widths))) for r in table]
    lines.insert(1, "-" * len(lines[0]))
    return "\n".join(lines) + "\n"
