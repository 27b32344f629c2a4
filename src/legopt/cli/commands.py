"""The commands: each takes the parsed arguments and the command's `Outputs` and returns a
JSON-ready dict (printed as text by show.py, or as JSON with --json). Output paths are checked
before any work; anything a user can get wrong raises a LegoptError (one line, exit code 2)."""

from __future__ import annotations

import dataclasses
import json
import os
import time
from pathlib import Path

import numpy as np

from ..designs import Design, get_robot, load_design, read_design_file
from ..errors import ConfigError, DesignError, LegoptError
from ..progress import first_use, silent
from ..sim import tasks as tk
from .paths import Outputs


def _tasks(args):
    """The command's task set: --tasks (names, or a task file), else Table I."""
    return tk.task_set(getattr(args, "tasks", None))


def _design(args, tasks):
    """The --design on --robot (a design file, or one of the robot's presets: V3-PZR, paper:V3-PZR, …);
    with --control, and any control parameters the design file names (a co-design run's design.json),
    appended to the robot's parameters (sim/control.py), which set the task set `tasks`."""
    from ..sim.control import NAMES, with_control

    robot = get_robot(args.robot)
    control = list(getattr(args, "control", None) or ())
    preset = bool(args.design) and not Path(args.design).is_file()  # as --init: a file wins over a preset
    if preset and args.design not in robot.presets and Path(args.design).exists():
        raise DesignError(f"--design {args.design} is a folder, not a design file (a run's design is its design.json)")
    if preset and args.design not in robot.presets:
        raise DesignError(f"--design {args.design}: no such design file, and not a preset of {robot.name} "
                          f"(presets: {', '.join(robot.presets) or 'none'})")
    if args.design and not preset:
        params = read_design_file(args.design).get("params", {})
        control += [n for n in params if n not in robot.names and n.rpartition(".")[2] in NAMES]
    gait = tk.gait_for(robot)
    robot = with_control(robot, tuple(dict.fromkeys(control)), tasks, gait)
    if preset:
        return Design(robot, robot.vector(robot.presets[args.design]), frozenset())
    return load_design(robot, args.design)


def _problem(args, tasks, steps=None):
    """The command's design (_design) and the Problem of it on `tasks` over --steps (or `steps`), with
    the warning of a horizon too short for its stepping tasks, as a list."""
    from ..sim.problem import problem

    design = _design(args, tasks)
    pb = problem(design.robot, tasks, args.steps if steps is None else steps)
    if getattr(args, "scenarios", None) and args.command in ("evaluate", "gradient"):  # our simulator's worlds
        pb = pb.with_scenarios(args.scenarios, robust=args.robust or "mean", slip_weight=args.slip_weight or 0.0)
    elif getattr(args, "robust", None) or getattr(args, "slip_weight", None):
        raise ConfigError("--robust and --slip-weight say how the objective takes the scenarios: give --scenarios "
                          "with them")
    why = pb.horizon_warning
    return design, pb, [why] if why else []


def _task_rows(robot) -> list[dict]:
    return [{"name": t.name, "height_m": t.height, "speed_m_s": t.speed, "gait": t.gait, "weight": t.weight}
            for t in tk.for_robot(robot).values()]


def _file_mass(robot) -> dict:
    """A robot file's model: the sum of its own inertials, read from the file (beside total_mass_kg)."""
    from ..designs import file_mass, model_file

    model = model_file(robot)
    if model is None:
        return {}
    m = file_mass(model)
    return {"file_mass_kg": m} if m is not None else {
        "file_mass_kg": None, "file_mass_reason": f"{model.name} is an MJCF: its bodies may take their masses from "
                                                  f"their geoms (MuJoCo's rule), so only MuJoCo's sum is shown"}


def info(args, outputs: Outputs) -> dict:
    from ..model import loops
    from ..model.tree import total_mass
    from ..sim.initial_state import solve_initial_state

    design = _design(args, _tasks(args))
    robot, topo = design.robot, design.robot.topology
    geom = robot.build(design.p)
    rep = solve_initial_state(robot, design.p)
    lo, hi = robot.bounds()
    kappa = np.asarray(loops.condition_numbers(topo, geom, rep.q0))
    return {
        "robot": robot.name,
        "description": robot.description,
        "nq": topo.nq,
        "nv": topo.nv,
        "actuators": topo.nu_act,
        "actuated_joints": [topo.joint_names[d - 6] for d in topo.actuated_dofs],
        "torque_limits_Nm": dict(zip((topo.joint_names[d - 6] for d in topo.actuated_dofs), topo.torque_limits)),
        "total_mass_kg": float(total_mass(geom)),
        **_file_mass(robot),
        "body_masses_kg": {n: float(m) for n, m in zip(topo.body_names, np.asarray(geom.mass))},
        "nominal_height_m": robot.nominal_height,
        "foot_radius_m": topo.foot_radius,
        "loops": [lp.name for lp in topo.loops],
        "closure_residual_m": max(rep.loop_residuals.values(), default=0.0),
        "loop_residuals_m": rep.loop_residuals,
        "loop_condition_numbers": {lp.name: float(k) for lp, k in zip(topo.loops, kappa)},
        "dof_per_leg": rep.dof_per_leg,
        "params": design.params,
        "bounds": {par.name: [float(a), float(b), par.unit] for par, a, b in zip(robot.parameters, lo, hi)},
        "presets": list(robot.presets),
        "source": robot.source,
        "tasks": _task_rows(robot),
        "gait": dataclasses.asdict(tk.gait_for(robot)),
        "step_s": tk.H,
        "steps_per_task": tk.N,
        "home_qpos": [float(x) for x in rep.q0],
    }


def robot(args, outputs: Outputs) -> dict:
    """robot init: the draft written, then loaded and its stance solved as every command will."""
    from ..designs import draft, file_mass, model_file
    from ..files import write_text
    from ..model.tree import total_mass
    from ..sim.initial_state import solve_initial_state

    stem = Path(args.model.rpartition(":")[2]).stem
    out = outputs.file(args.out or Path("robots") / f"{stem}.toml", "--out")
    if out.exists() and not args.force:
        raise DesignError(f"--out {out} exists; give --force to replace it")
    d = draft(args.model, out, args.name)  # (named after --out's stem by default)
    write_text(out, d.text)
    try:
        r = get_robot(str(out))  # (the registry's: the commands after it in this process reuse its compilations)
        p = r.defaults()
        rep = solve_initial_state(r, p)
    except LegoptError as e:
        raise DesignError(f"wrote {out}, but it does not stand yet: {e}; edit its [stance] (height, guess)") from None

    return {"robot": r.name, "out": str(out), "model": str(model_file(r)), "found": list(d.found),
            "guessed": list(d.guessed), "total_mass_kg": float(total_mass(r.build(p))),
            "file_mass_kg": file_mass(model_file(r)), "stance_height_m": r.nominal_height,
            "stance_residual": rep.residual, "params": dict(zip((q.name for q in r.parameters), map(float, p)))}


def export(args, outputs: Outputs) -> dict:
    from ..export import export_design
    from ..files import write_text

    out = outputs.file(args.out, "--out")
    spec = _one_task(args, get_robot(args.robot))
    design = _design(args, _tasks(args))
    xml = export_design(design.robot, design.p, spec)
    write_text(out, xml)
    return {"robot": design.robot.name, "out": str(out), "bytes": len(xml), "params": design.params,
            "task": spec.name, "slope_deg": spec.slope, "cross_slope_deg": spec.cross_slope}


def simulate(args, outputs: Outputs) -> dict:
    import jax

    from ..files import atomic
    from ..sim.evaluate import evaluate

    save = outputs.file(args.save, "--save") if args.save else None
    spec = _one_task(args, get_robot(args.robot))
    design, pb, warnings = _problem(args, (spec,))
    task, steps = spec.name, pb.steps
    with first_use(args.progress, f"{design.robot.name}: {task}, {steps} steps"):
        res = evaluate(pb, design.p)
    traj = jax.tree_util.tree_map(lambda a: np.asarray(a[0]), res.pop("trajectories"))
    out = {"robot": design.robot.name, "task": task, "steps": steps, "params": design.params,
           **res["tasks"][task], "status_reason": res["status_reason"], "warnings": warnings}
    if save:
        from ..report.plots import plot_trajectory

        with atomic(save) as tmp, open(tmp, "wb") as f:  # a file object: numpy appends no second ".npz"
            np.savez(f, **traj._asdict())  # every Record field, as validate --save writes MuJoCo's
        topo = design.robot.topology
        png = save.with_suffix(".png")
        with atomic(png) as tmp:
            plot_trajectory(traj, [topo.joint_names[d - 6] for d in topo.actuated_dofs],
                            f"{design.robot.name} — {task}", tmp)
        out["saved"] = {"npz": str(save), "png": str(png)}
    return out


def _one_task(args, robot):
    """simulate's and validate's --task: a name of Table I at the robot's scale (as every command runs
    them: sim/tasks.py), or of the --tasks file (default: its first)."""
    if args.tasks is None:
        return tk.task(args.task or "nominal-trot", robot)
    ts = tk.tasks(_tasks(args), robot)
    if args.task is None:
        return ts[0]
    for t in ts:
        if t.name == args.task:
            return t
    raise ConfigError(f"no task {args.task!r} in {args.tasks}; its tasks: {', '.join(t.name for t in ts)}")


def evaluate(args, outputs: Outputs) -> dict:
    from ..sim.evaluate import evaluate as run

    design, pb, warnings = _problem(args, _tasks(args))
    with first_use(args.progress, f"{design.robot.name}: {len(pb.tasks)} tasks × {pb.steps} steps"):
        res = run(pb, design.p)
    res.pop("trajectories")
    return {**res, "warnings": warnings}


# Two FD steps whose gradients differ by more than this (relative) mean the loss is too stiff for FD there.
FD_AGREEMENT = 1e-2
# Passive-joint condition number above which a chain is near singular (validate.loop: LOOP_SINGULAR_KAPPA):
# measured at the default Dog V3 (κ ≈ 2000), central FD at 1e-5 fails or is off by 10×.
STIFF_KAPPA = 100.0


def gradient(args, outputs: Outputs) -> dict:
    from ..optimize.objective import FD_STEP, make_objective

    design, pb, warnings = _problem(args, _tasks(args))
    obj = make_objective(pb, args.metric, design.p, args.fix)
    x = design.p[[design.robot.names.index(n) for n in obj.free]]
    out = {"robot": design.robot.name, "metric": args.metric, "mode": args.mode, "steps": pb.steps,
           "tasks": list(pb.names), "fixed": sorted(args.fix)}
    t0 = time.perf_counter()
    if args.mode == "fd":
        step = args.fd_step or FD_STEP
        value, aux, grad, schemes, failures = obj.fd_gradient(x, step)
        out["wall_time_s"] = time.perf_counter() - t0
        _, _, grad2, _, failures2 = obj.fd_gradient(x, 2 * step)
        failures = failures2 | failures
        if failures:
            warnings.append(f"no finite difference for {', '.join(failures)}: {'; '.join(failures.values())} "
                            f"(the design is that close to failing; --mode reverse gives the exact gradient)")
        # below the round-off of a difference quotient (the rollout is accurate to ~1e-12) a component is zero
        noise = 1e-11 * max(abs(value), 1.0) / step
        scale = np.maximum(np.abs(grad), np.abs(grad2))
        off = (np.abs(grad - grad2) > FD_AGREEMENT * np.maximum(scale, noise)) & np.isfinite(grad) & np.isfinite(grad2)
        out["fd"] = {"step": step, "schemes": schemes, "gradient_at_2step": dict(zip(obj.free, map(float, grad2))),
                     "disagree": [n for n, o in zip(obj.free, off) if o], "failures": failures}
        if off.any():
            worst = float(np.max(np.abs(grad - grad2)[off] / scale[off]))
            warnings.append(f"finite differences with steps {step:g} and {2 * step:g} disagree on "
                            f"{', '.join(out['fd']['disagree'])} (by up to {worst:.0%}): the loss is too stiff there "
                            f"for FD (passive-joint κ up to {aux['cond_max']:.0f}); trust --mode reverse, or try a "
                            f"smaller --fd-step")
    else:
        with first_use(args.progress, f"{design.robot.name}: the rollout and its {args.mode}-mode gradient"):
            value, aux, grad = obj.value_and_grad(x, args.mode)
        out["wall_time_s"] = time.perf_counter() - t0
        t0 = time.perf_counter()  # a second call shows the cost without compilation
        obj.value_and_grad(x, args.mode)
        out["wall_time_compiled_s"] = time.perf_counter() - t0
    if aux["cond_max"] > STIFF_KAPPA:
        warnings.append(f"a closed chain passes near its singular pose along the rollouts (passive-joint κ up to "
                        f"{aux['cond_max']:.0f}): L is stiff at this design, and finite differences need steps far "
                        f"below 1e-5 to agree with the exact gradient")
    out.update(value=value, parts=aux, gradient=dict(zip(obj.free, map(float, grad))), warnings=warnings)
    if not (np.isfinite(value) and np.all(np.isfinite(grad))):  # nulls in the JSON: say why
        from ..optimize.journal import rejection

        why = "not finite" + (f": {rejection(aux, 0.0, np.zeros(1), (None, None)) or 'the rollout overflowed'}")
        out.update({f"{k}_reason": why for k, ok in (("value", np.isfinite(value)), ("gradient", np.all(np.isfinite(grad))))
                    if not ok})
    return out


def _read_scenarios(given):
    from ..sim.scenarios import read

    return read(given)


def _resume_conflicts(args, cfg) -> list[str]:
    from ..optimize.run_file import initial_design

    """Command-line options that differ from the stored run's configuration (given ones only)."""
    stored = {"--robot": cfg.robot.name, "--metric": cfg.spec.metric, "--steps": cfg.spec.steps,
              "--tasks": tuple(cfg.spec.tasks), "--fix": tuple(sorted(cfg.fixed)), "--control": tuple(cfg.robot.control),
              "--max-iter": cfg.options.max_iter, "--mode": cfg.options.mode,
              "--task-workers": cfg.options.task_workers, "--method": cfg.options.method,
              "--generations": cfg.options.generations, "--sigma": cfg.options.sigma,
              "--refuse-falls": cfg.options.refuse_falls,
              "--scenarios": tuple(cfg.spec.scenarios), "--robust": cfg.spec.robust if cfg.spec.scenarios else None,
              "--slip-weight": cfg.spec.slip_weight}
    given = {"--robot": None if args.robot is None else get_robot(args.robot).name, "--metric": args.metric,
             "--steps": args.steps, "--tasks": None if args.tasks is None else tk.task_set(args.tasks),
             "--fix": None if args.fix is None else tuple(sorted(args.fix)), "--max-iter": args.max_iter,
             "--control": None if args.control is None else tuple(args.control),
             "--mode": args.mode, "--task-workers": args.task_workers, "--method": args.method,
             "--generations": args.generations, "--sigma": args.sigma, "--refuse-falls": args.refuse_falls,
             "--scenarios": None if args.scenarios is None else _read_scenarios(args.scenarios),
             "--robust": args.robust, "--slip-weight": args.slip_weight}
    out = [f"{k} {_show(v)} (the run has {_show(stored[k])})" for k, v in given.items()
           if v is not None and v != stored[k]]
    if args.init is not None:
        p0, _ = initial_design(cfg.robot, args.init)
        if not np.array_equal(p0, cfg.p0):
            out.append(f"--init {args.init} (the run started from {cfg.init_name or 'other values'})")
    return out


def _show(v) -> str:
    if isinstance(v, tuple):
        return ",".join(x if isinstance(x, str) else x.name for x in v)  # names, Tasks or Scenarios
    return str(v)


def _run_file(args) -> dict:
    """--config FILE merged under the command line (an option given there wins); fills args."""
    from ..optimize.run_file import read_run_file

    file = read_run_file(args.config) if args.config else {}
    for key in ("robot", "metric", "init", "fix", "tasks", "control", "steps", "out", "scenarios", "robust",
                "slip_weight"):
        if getattr(args, key) is None:
            setattr(args, key, file.get(key))
    if args.out is None:
        raise ConfigError("optimize needs a run folder: --out, or out = … in the --config file")
    options = dict(file.get("options") or {})
    for key, value in (("max_iter", args.max_iter), ("mode", args.mode), ("task_workers", args.task_workers),
                       ("method", args.method), ("generations", args.generations), ("sigma", args.sigma),
                       ("refuse_falls", args.refuse_falls)):
        if value is not None:
            options[key] = value
    if (args.robust is not None or args.slip_weight is not None) and not args.scenarios:
        raise ConfigError("--robust and --slip-weight say how the objective takes the scenarios: give --scenarios "
                          "with them")
    return {"options": options, "weights": file.get("weights"), "barrier": file.get("barrier") or {},
            "robust_temperature": file.get("robust_temperature")}


def optimize(args, outputs: Outputs) -> dict:
    from ..optimize import run
    from ..optimize.config import load_config
    from ..optimize.run_file import resolve
    from ..optimize.store import RunError, RunStore

    progress = args.progress  # stderr, where a person watches (cli/__init__): stdout stays clean for --json
    extra = _run_file(args)
    if args.starts:
        return _multi_start(args, outputs, extra)
    if args.resume:
        store = RunStore.open(args.out)
        cfg = load_config(store.config, str(Path(args.out) / "config.json"))
        conflicts = _resume_conflicts(args, cfg)
        stored = dataclasses.asdict(cfg.options)
        conflicts += [f"[optimizer] {k} = {v!r} (the run has {stored.get(k)!r})"
                      for k, v in extra["options"].items() if k not in ("max_iter", "mode", "task_workers", "method", "generations", "sigma", "refuse_falls")
                      and stored.get(k) != v]
        if conflicts:
            raise RunError(f"--resume continues {args.out} with its own configuration, but "
                           f"{'; '.join(conflicts)}: drop them, or start a new run with another --out")
        return run.optimize(store, progress)
    out = outputs.folder(args.out, "--out")
    cfg = resolve({**extra, **{k: getattr(args, k) for k in ("robot", "metric", "init", "fix", "tasks", "control", "steps",
                                                             "scenarios", "robust", "slip_weight")}})
    spec = cfg.spec
    run.check(cfg)  # refusals first: a refused run prints one line and nothing else
    progress(f"optimizing {cfg.robot.name} ({cfg.init_name or 'defaults'}) for {spec.metric.upper()}, "
             f"{len(spec.tasks)} tasks × {spec.steps} steps, fixed: {', '.join(cfg.fixed) or 'none'} → {args.out}")
    return run.start(out, cfg, progress)


STARTS = "starts.json"


def _multi_start(args, outputs: Outputs, extra: dict) -> dict:
    """--starts K: K runs from drawn initial designs (optimize/starts.py), on worker processes, into
    --out/start-01 …; starts.json keeps the starts (a resume redraws nothing) and the optima's spread."""
    from ..files import strict, write_text
    from ..optimize import run
    from ..optimize.objective import spec_objective
    from ..optimize.run_file import resolve
    from ..optimize.starts import Draw, draw_starts, spread_of
    from ..optimize.store import RunError, read_json
    from ..optimize.sweep import Job, run_sweep

    entries = {**extra, **{k: getattr(args, k) for k in ("robot", "metric", "init", "fix", "tasks", "control", "steps")}}
    cfg = resolve(entries)
    folder = Path(args.out)
    index = folder / STARTS
    if index.exists():
        if not args.resume:
            raise RunError(f"{folder} already holds a multi-start; pass --resume to continue it, or choose another --out")
        saved = read_json(index, "multi-start index")
        if not isinstance(saved, dict) or not {"k", "starts", "refused"} <= set(saved):
            raise RunError(f"{index}: not a multi-start index (the file was edited?)")
        if saved["k"] != args.starts:
            raise RunError(f"--starts {args.starts}, but {folder} holds {saved['k']} starts: drop it, or use another --out")
        starts = [np.array([s["initial"][n] for n in cfg.robot.names]) for s in saved["starts"]]
        refused = saved["refused"]
        drawn = {k: saved[k] for k in ("method", "seed", "spread_parameter")}  # how they were drawn, not this call's flags
    else:
        if args.resume:
            raise RunError(f"{folder} holds no multi-start ({STARTS}) to resume")
        outputs.folder(folder, "--out")
        if folder.exists() and any(folder.iterdir()):
            raise RunError(f"{folder} already exists and is not empty; choose another --out")
        run.check(cfg)
        obj = spec_objective(cfg.robot, cfg.spec, cfg.p0, cfg.fixed)
        with first_use(args.progress, f"{args.starts} starts drawn and screened in batched rollouts"):
            starts, refused = draw_starts(obj, args.starts, Draw(args.start_method, args.seed, args.start_spread),
                                          (cfg.options.max_loop_gap, cfg.options.max_stance_error))
        folder.mkdir(exist_ok=True)
        drawn = {"method": args.start_method, "seed": args.seed, "spread_parameter": args.start_spread}
    names = [f"start-{i + 1:02d}" for i in range(len(starts))]
    jobs = []
    for name, p in zip(names, starts):
        design = folder / f"{name}.design.json"
        params = {n: float(v) for n, v in zip(cfg.robot.names, p)}
        write_text(design, json.dumps({"robot": cfg.robot.name, "params": params}, indent=2) + "\n")
        jobs.append(Job(name, {**entries, "init": str(design)}, str(folder / name)))
    summary = {"k": len(starts), **drawn, "refused": refused,
               "starts": [{"name": n, "initial": dict(zip(cfg.robot.names, map(float, p)))} for n, p in zip(names, starts)]}
    write_text(index, json.dumps(strict(summary), indent=2) + "\n")
    args.progress(f"{len(jobs)} starts ({refused['stance']} stances and {refused['rollout']} rollouts refused and "
                  f"redrawn) → {folder}")
    done = run_sweep(jobs, None, args.progress is not silent)
    for s, d in zip(summary["starts"], done):
        s["status"] = d["status"]
        if "result" in d:
            r = d["result"]
            s.update(run_status=r["status"], iterations=r["iterations"], L0=r["initial"]["L"], L=r["final"]["L"],
                     final=r["final"]["params"])
        else:
            s["error"] = d["error"]
    summary["spread"] = spread_of(s.get("L") for s in summary["starts"])
    ok = [s for s in summary["starts"] if "L" in s]
    summary["best"] = min(ok, key=lambda s: s["L"])["name"] if ok else None
    write_text(index, json.dumps(strict(summary), indent=2) + "\n")
    failed = [s for s in summary["starts"] if s["status"] == "failed"]
    if failed:
        raise RunError(f"{len(failed)} of {len(done)} starts failed ({'; '.join(s['name'] + ': ' + s['error'] for s in failed)}); "
                       f"the others are in {folder}")
    return {"out": str(folder), "metric": cfg.spec.metric, **summary}


def sweep(args, outputs: Outputs) -> dict:
    from ..files import write_text
    from ..optimize.store import RunError
    from ..optimize.sweep import connect_ray, read_sweep, run_sweep
    from ..report.table import format_table, run_column

    jobs, out, workers = read_sweep(args.file)
    folder = outputs.folder(out, "the sweep's out")
    if args.ray is not None:
        connect_ray(args.ray or None, args.progress is not silent)  # a bad address: before any folder
    outputs.make(folder, "the sweep's out")
    watched = args.progress is not silent
    args.progress(f"sweep {args.file}: {len(jobs)} jobs → {out} "
                  + (f"on Ray{' at ' + args.ray if args.ray else ' (local)'}" if args.ray is not None
                     else f"on {min(args.workers or workers or os.cpu_count() or 1, len(jobs))} worker processes"))
    t0 = time.perf_counter()
    done = run_sweep(jobs, args.workers or workers, watched, args.ray or None, args.ray is not None)
    wall = time.perf_counter() - t0
    finished = [d for d in done if d["status"] == "finished"]
    cols = [run_column(d["out"]) for d in finished]
    summary = {"file": str(args.file), "out": out, "wall_time_s": wall, "jobs": [
        {k: d.get(k) for k in ("name", "out", "status", "error")}
        | ({"iterations": d["result"]["iterations"], "run_status": d["result"]["status"],
            "initial": d["result"]["initial"], "final": d["result"]["final"]} if "result" in d else {})
        for d in done]}
    if cols:
        write_text(folder / "table.txt", format_table(cols))
        write_text(folder / "table.csv", format_table(cols, "csv"))
    from ..files import strict

    write_text(folder / "sweep.json", json.dumps(strict(summary), indent=2, allow_nan=False) + "\n")
    failed = [d for d in done if d["status"] == "failed"]
    if failed:
        which = "; ".join(f"{d['name']}: {d['error']}" for d in failed)
        raise RunError(f"{len(failed)} of {len(done)} jobs failed ({which}); the others' runs and the table are in {out}")
    return {**summary, "columns": cols}


def table(args, outputs: Outputs) -> dict:
    from ..report.table import baseline_column, run_column

    cols = [run_column(r) for r in args.runs]
    if args.baseline:
        cols.insert(0, baseline_column(args.steps))
    return {"columns": cols}


def draw(args, outputs: Outputs) -> dict:
    from ..files import atomic
    from ..optimize.config import load_config
    from ..optimize.store import RunError, RunStore
    from ..report.drawing import draw_legs

    out = outputs.file(args.out, "--out")
    panels = []
    for r in args.runs:
        store = RunStore.open(r)
        cfg = load_config(store.config, str(Path(r) / "config.json"))
        res = store.result
        if res is None:
            raise RunError(f"{r}: the run has not finished (no result.json); resume it first")
        p1 = np.array([res["final"]["params"][n] for n in cfg.robot.names])
        panels.append((Path(r).name, cfg.robot, cfg.p0, p1))
    with atomic(out) as tmp:
        draw_legs(panels, tmp, args.leg)
    return {"out": str(out), "runs": list(args.runs)}


def report(args, outputs: Outputs) -> dict:
    from ..files import write_text
    from ..report.build import build
    from ..report.page import SECTIONS, render

    folder = outputs.folder(args.out, "--out")
    data = build(args.runs, mujoco=not args.no_mujoco, progress=args.progress, worlds=_scenarios(args))
    page = render(data)
    folder.mkdir(exist_ok=True)
    index = folder / "index.html"
    write_text(index, page)
    return {"out": str(index), "bytes": len(page.encode()), "sections": list(SECTIONS), "wall_time_s": data["wall_s"],
            "runs": {r["view"].name: {"state": r["view"].state, "shown_as_optimized": r["view"].best_label,
                                      "missing": r["missing"], "table": r["comparison"]["rows"],
                                      "mujoco_falls": {d.role: d.falls for d in r["designs"]},
                                      **({"robustness": {d.role: d.worlds for d in r["designs"]}} if data["worlds"] else {}),
                                      **_starts_summary(r["view"])}
                     for r in data["runs"]}}


def _starts_summary(view) -> dict:
    """A multi-start's starts as the report read them (empty for a single run)."""
    from ..optimize.starts import spread_of

    if view.starts is None:
        return {}
    ms = view.starts
    return {"starts": {v.name: {"state": v.state, "L": v.best_L} for v in ms.runs}, "best_start": ms.best,
            "spread": spread_of(ms.values)}


def _design_file_label(path: str) -> str:
    """A stride-plot label: the run folder's name for a run's design.json, else the file's stem."""
    f = Path(path)
    return f.parent.name if f.name == "design.json" else f.stem


def validate(args, outputs: Outputs) -> dict:
    from ..validate import scenarios as robustness
    from ..validate.loop import Settings, save_npz
    from ..validate.loop import validate as run

    steps = _steps(args)
    settings = Settings(dt=args.dt)
    if args.stride_plot:
        return _stride_plot(args, outputs, steps, settings)
    if args.out:
        raise ConfigError("--out is the stride plot's PNG: it needs --stride-plot (for traces, use --save)")
    save = outputs.file(args.save, "--save") if args.save else None
    robot = get_robot(args.robot)
    specs = tk.tasks(_tasks(args), robot) if args.task == "all" else (_one_task(args, robot),)
    design, pb, warnings = _problem(args, specs, steps or tk.horizon(specs))
    names, steps = pb.names, pb.steps
    out = {"robot": design.robot.name, "params": design.params, "steps": steps, "tasks": {}, "warnings": warnings}
    worlds = _scenarios(args)
    if worlds:
        out.update(scenarios={}, robustness={})
    for spec in specs:
        task = spec.name
        args.progress(f"MuJoCo: {design.robot.name}, {task}, {steps} steps")
        r = run(pb, design.p, task, settings)
        args.progress(f"  {'fell: ' + r.cause if r.fell else 'no fall'}; {r.wall_time_s:.1f} s")
        out["tasks"][task] = r.to_dict()
        if save:
            save_npz(r, save if len(names) == 1 else save.with_name(f"{save.stem}_{task}{save.suffix or '.npz'}"))
        if worlds:  # the nominal world is the run above; the others disturb it (validate/scenarios.py)
            res = {"nominal": out["tasks"][task]}
            for w in worlds:
                res[w.name] = run(pb, design.p, task, settings, scenario=w).to_dict()
                args.progress(f"  {w.name}: {'fell: ' + res[w.name]['cause'] if res[w.name]['fell'] else 'no fall'}")
            out["scenarios"][task], out["robustness"][task] = res, robustness.summary(res)
    # (the status is the nominal world's: a scenario's fall is a finding of the robustness check, not a failure)
    fell = [f"{task} fell at t = {r['fall_time']:.3f} s: {r['cause']}" for task, r in out["tasks"].items() if r["fell"]]
    return {**out, "status": "fell" if fell else "tracked", "status_reason": "; ".join(fell)}


def _scenarios(args):
    """validate's --scenarios: those of the standard set named (or all), less the nominal world."""
    from ..validate import scenarios as robustness

    if not getattr(args, "scenarios", None):
        return ()
    return tuple(w for w in robustness.scenarios(args.scenarios) if w.name != "nominal")


def _steps(args) -> int | None:
    """validate's horizon: --steps or --duration (in control steps), checked; None: the tasks' own."""
    from ..validate.model import ValidationError

    steps, duration = args.steps, args.duration
    if steps is not None and duration is not None:
        raise ValidationError("give --steps or --duration, not both")
    if duration is not None:
        if isinstance(duration, bool) or not isinstance(duration, (int, float)) or not np.isfinite(duration):
            raise ValidationError(f"duration must be a finite number of seconds, got {duration!r}")
        steps = tk.steps_of(duration)
        if steps < 1:
            raise ValidationError(f"duration {duration} s is shorter than one control step ({tk.H} s)")
    return steps


def _stride_plot(args, outputs: Outputs, steps, settings) -> dict:
    from ..report.stride import stride_integrands, stride_plot
    from ..sim.problem import problem
    from ..validate.loop import validate as run
    from ..validate.model import ValidationError

    if not args.out:
        raise ConfigError("--stride-plot needs --out FIG.png")
    png = outputs.file(args.out, "--out")
    designs, given = [], get_robot(args.robot)
    for f in args.stride_plot:  # a design file names its robot; --robot gives a robot file's path
        name = read_design_file(f).get("robot", given.name)
        robot = given if name == given.name else get_robot(name)
        designs.append((_design_file_label(f), load_design(robot, f)))
    nominal = "nominal-trot"  # the paper's Fig. 6 stride
    results = {label: run(problem(d.robot, (nominal,), steps), d.p, nominal, settings) for label, d in designs}
    plotted, skipped = {}, {}
    for k, r in results.items():  # a design that fell before a whole stride is reported, not plotted
        try:
            stride_integrands(r)
            plotted[k] = r
        except ValidationError as e:
            skipped[k] = str(e)
    if not plotted:
        raise ValidationError("no design completed a whole NOMINAL TROT stride: " + "; ".join(skipped.values()))
    png, csv_path = stride_plot(plotted, png)
    return {"out": str(png), "csv": str(csv_path), "skipped": skipped,
            "designs": {k: {"fell": r.fell, "fall_time": r.fall_time, "cause": r.cause, "metrics": r.metrics}
                        for k, r in results.items()}}
