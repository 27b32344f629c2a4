"""`legopt report`: run folders → one self-contained HTML page (report/page.py).

For each run it shows the initial and the optimized design (or the best iterate so far, for a run
still going or killed: report/runs.py), each rolled out again on the run's own tasks and horizon
in our simulator and in MuJoCo (validate/), and from those records: the Table II comparison in
both engines, tracking per task, the NOMINAL TROT stride integrands (Fig. 6), leg drawings
(Fig. 5), the convergence of the run, the robot moving (report/frames.py), and on request how each
design fares in disturbed MuJoCo worlds (validate/scenarios.py). Whatever cannot be
computed (a run with no iteration yet, a design MuJoCo cannot load) is said in the page, not
raised: a report of a broken run is the report a user most needs.
"""

from __future__ import annotations

import base64
import io
import time

import jax
import numpy as np

from .. import metrics as mt
from ..errors import LegoptError
from ..progress import first_use, silent
from ..sim import tasks as tk
from . import figures, frames
from .runs import RunView, read_runs

ENGINES = ("legopt", "MuJoCo")


def _uri(png: bytes) -> str:
    return "data:image/png;base64," + base64.b64encode(png).decode()


def _weighted(per_task: dict, problem) -> dict:
    """The run's weighted mean of each metric over the tasks it counts (metrics.shares: a stand counts
    for no cost of transport); None if one of their figures is missing."""
    out = {}
    for k, counted in mt.counted(problem.names, problem.weights, problem.moving).items():
        vals = [per_task.get(n, {}).get(k) for n, _ in counted]
        out[k] = None if not counted or any(v is None for v in vals) else sum(s * v for (_, s), v in zip(counted, vals))
    return out


class _Design:
    """One design of one run: its records and figures in both engines."""

    def __init__(self, role: str, p):
        self.role, self.p = role, p
        self.records = {e: {} for e in ENGINES}  # engine → task → sim.record.Record
        self.metrics = {e: {} for e in ENGINES}  # engine → task → {smav, pq, pzr}
        self.tracking = {e: {} for e in ENGINES}  # engine → task → tracking figures
        self.falls = {}  # task → MuJoCo's cause
        self.worlds = {}  # task → scenario → MuJoCo's run in that disturbed world (validate/scenarios.py)
        self.missing = []


def _legopt(view: RunView, d: _Design, progress, first: bool):
    from ..sim.evaluate import evaluate

    problem = view.problem
    what = f"{view.name}, {d.role} design: our simulator, {len(problem.tasks)} tasks × {problem.steps} steps"
    try:
        if first:
            with first_use(progress, what):
                res = evaluate(problem, d.p)
        else:
            progress(what)
            res = evaluate(problem, d.p)
    except LegoptError as e:
        d.missing.append(f"our simulator could not run the {d.role} design: {e}")
        return
    trajs = res.pop("trajectories")
    for i, task in enumerate(problem.names):
        d.records["legopt"][task] = jax.tree_util.tree_map(lambda a: np.asarray(a[i]), trajs)
        d.metrics["legopt"][task] = {k: res["tasks"][task]["metrics"][k] for k in mt.METRICS}
        d.tracking["legopt"][task] = res["tasks"][task]["tracking"]


def _mujoco(view: RunView, d: _Design, progress):
    from ..validate.loop import validate

    for task in view.problem.names:
        progress(f"{view.name}, {d.role} design: MuJoCo, {task}")
        try:
            r = validate(view.problem, d.p, task)
        except LegoptError as e:
            d.missing.append(f"MuJoCo could not run the {d.role} design on {task}: {e}")
            continue
        d.records["MuJoCo"][task] = r.traces
        d.tracking["MuJoCo"][task] = r.tracking
        if r.fell:
            d.falls[task] = r.cause
        # a fall's metrics cover only the steps before it: shown, but not weighted with the others
        d.metrics["MuJoCo"][task] = {k: (None if r.fell else r.metrics.get(k)) for k in mt.METRICS}


def _robustness(view: RunView, d: _Design, worlds, progress):
    """The design in MuJoCo's disturbed worlds, every task (the nominal one is `_mujoco`'s run)."""
    from ..validate.loop import validate

    for task in view.problem.names:
        progress(f"{view.name}, {d.role} design: MuJoCo, {task}, {len(worlds)} disturbed worlds")
        for w in worlds:
            try:
                r = validate(view.problem, d.p, task, scenario=w)
            except LegoptError as e:
                d.missing.append(f"MuJoCo could not run the {d.role} design on {task} in world {w.name}: {e}")
                continue
            d.worlds.setdefault(task, {})[w.name] = {"fell": r.fell, "cause": r.cause, "metrics": r.metrics}


def _stride(view: RunView, designs) -> bytes | None:
    """Fig. 6 of a run: the integrands over one NOMINAL TROT stride, each design in each engine."""
    from ..validate.model import ValidationError
    from .stride import integrands_over_stride, stride_figure

    if "nominal-trot" not in tk.names(view.config.spec.tasks):
        return None
    gait = view.problem.gait
    data = {}
    for d in designs:
        for e in ENGINES:
            rec = d.records[e].get("nominal-trot")
            if rec is None:
                continue
            try:
                data[f"{d.role}, {e}"] = {**integrands_over_stride(rec.t, rec.u, rec.tau,
                                                                    view.config.robot.topology.actuated_dofs, gait),
                                          **figures.STYLE[(d.role, e)]}
            except ValidationError:
                continue  # too short a horizon, or a fall before a whole stride: the section says so
    if not data:
        return None
    return figures.png(stride_figure(data, f"{view.name}: NOMINAL TROT, one stride"))


def _drawing(views_designs) -> tuple[bytes | None, list[str]]:
    """Fig. 5: the initial (dashed) and optimized legs of every run, front and hind."""
    from .drawing import draw_legs

    out, legs_drawn = None, []
    panels = []
    for view, designs in views_designs:
        if len(designs) < 2:
            continue
        legs = view.config.robot.topology.legs
        for leg in [x for x in ("FL", "HL") if x in legs] or list(legs[:1]):
            panels.append((f"{view.name} — {leg}", view.config.robot, designs[0].p, designs[1].p, leg))
    if panels:
        buf = io.BytesIO()
        draw_legs([p[:4] for p in panels], buf, [p[4] for p in panels])
        out = buf.getvalue()
        legs_drawn = [p[0] for p in panels]
    return out, legs_drawn


def _comparison(view: RunView, designs) -> dict:
    """Table II of one run: parameters and the weighted metrics, initial → optimized, in both engines."""
    robot, spec = view.config.robot, view.config.spec
    rows = []
    for par in robot.parameters:
        vals = [float(d.p[robot.names.index(par.name)]) for d in designs]
        rows.append({"quantity": par.name, "unit": par.unit, "fixed": par.name in view.config.fixed, "values": vals})
    weighted = {e: [_weighted(d.metrics[e], view.problem) for d in designs] for e in ENGINES}
    for e in ENGINES:
        for k, m in mt.METRICS.items():
            if m.motors and all(w[k] is None for w in weighted[e]):  # a robot without motors has none
                continue
            rows.append({"quantity": f"{m.label}, {e}", "unit": m.unit, "metric": k, "engine": e,
                         "own": k == spec.metric, "values": [w[k] for w in weighted[e]]})
    # our rollouts again, against what the journal recorded when the run evaluated them
    check = None
    if view.best is not None and len(designs) == 2 and weighted["legopt"][1][spec.metric] is not None:
        was = view.best.get(spec.metric)
        now = weighted["legopt"][1][spec.metric]
        check = None if was is None else abs(now - was) / max(abs(was), 1e-12)
    return {"rows": rows, "labels": [d.role if d.role == "initial" else view.best_label for d in designs],
            "journal_reproduced_rel": check}


def build(paths, mujoco: bool = True, progress=silent, worlds=()) -> dict:
    """Everything the page shows, for run folders `paths` (see page.render); worlds: the disturbed
    MuJoCo worlds (validate/scenarios.py) each design also runs in (none: no robustness check)."""
    t0 = time.perf_counter()
    views = read_runs(paths)
    runs, first = [], True
    for view in views:
        designs = [_Design("initial", view.p_initial)]
        if view.p_best is not None:
            designs.append(_Design("optimized", view.p_best))
        for d in designs:
            _legopt(view, d, progress, first)
            first = False
            if mujoco:
                _mujoco(view, d, progress)
                if worlds:
                    _robustness(view, d, worlds, progress)
        runs.append((view, designs))
    progress("drawing the figures")
    fig5, fig5_panels = _drawing(runs)
    out = {"runs": [], "fig5": None if fig5 is None else _uri(fig5), "fig5_panels": fig5_panels, "mujoco": mujoco,
           "worlds": [w.name for w in worlds] if mujoco else []}
    for view, designs in runs:
        cfg = view.config
        topo = cfg.robot.topology
        records = {(d.role, e): d.records[e] for d in designs for e in ENGINES}
        anim = {}
        for task in tk.names(cfg.spec.tasks):
            anim[task] = {f"{d.role}|{e}": frames.frames(cfg.robot, d.p, d.records[e][task].q)
                          for d in designs for e in ENGINES if task in d.records[e]}
        stride = _stride(view, designs)
        out["runs"].append({
            "view": view,
            "designs": designs,
            "comparison": _comparison(view, designs),
            "convergence": _uri(figures.convergence(view.iterations, view.name)) if view.iterations else None,
            "tracking_png": _uri(figures.tracking(records, tk.names(cfg.spec.tasks), bool(topo.loops))),
            "stride": None if stride is None else _uri(stride),
            "animation": anim,
            "missing": list(view.missing) + [m for d in designs for m in d.missing]
                       + ([] if mujoco else ["MuJoCo validation: not run (--no-mujoco)"]),
        })
    out["wall_s"] = time.perf_counter() - t0
    return out
