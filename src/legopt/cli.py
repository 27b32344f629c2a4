"""The `legopt` command. Every command accepts --json for machine-readable output."""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

import numpy as np


def _setup_jax():
    import jax

    jax.config.update("jax_enable_x64", True)
    cache = os.environ.get("JAX_COMPILATION_CACHE_DIR", str(Path.home() / ".cache" / "legopt" / "jax"))
    jax.config.update("jax_compilation_cache_dir", cache)
    jax.config.update("jax_persistent_cache_min_compile_time_secs", 1.0)


def _design(args):
    from .designs import get_robot, load_design

    robot = get_robot(args.robot)
    return load_design(robot, args.design)


def cmd_info(args) -> dict:
    from .model import loops
    from .model.tree import total_mass
    from .sim.initial_state import solve_initial_state

    design = _design(args)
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
        "actuated_joints": [topo.joint_names[i - 1] for i in range(1, topo.nb) if topo.actuated[i]],
        "total_mass_kg": float(total_mass(geom)),
        "body_masses_kg": {n: float(m) for n, m in zip(topo.body_names, np.asarray(geom.mass))},
        "loops": [lp.name for lp in topo.loops],
        "closure_residual_m": max(rep.loop_residuals.values(), default=0.0),
        "loop_residuals_m": rep.loop_residuals,
        "loop_condition_numbers": {lp.name: float(k) for lp, k in zip(topo.loops, kappa)},
        "dof_per_leg": rep.dof_per_leg,
        "params": design.params,
        "bounds": {par.name: [float(a), float(b), par.unit] for par, a, b in zip(robot.parameters, lo, hi)},
        "home_qpos": [float(x) for x in rep.q0],
    }


def print_info(d: dict):
    print(f"{d['robot']}: {d['description']}")
    print(f"  nq = {d['nq']}, nv = {d['nv']}, actuators = {d['actuators']} ({', '.join(d['actuated_joints'])})")
    print(f"  total mass {d['total_mass_kg']:.6f} kg")
    if d["loops"]:
        print(f"  closed chains: {len(d['loops'])}; closure residual at the stance pose {d['closure_residual_m']:.2e} m")
        for name in d["loops"]:
            print(f"    {name:24s} residual {d['loop_residuals_m'][name]:.2e} m, cond(J_CKC) {d['loop_condition_numbers'][name]:.2f}")
    print(f"  degrees of freedom per leg: {d['dof_per_leg']}")
    print("  parameters (value [lower, upper]):")
    for name, v in d["params"].items():
        lo, hi, unit = d["bounds"][name]
        print(f"    {name:4s} = {v:8.4f} {unit:3s}  [{lo:g}, {hi:g}]")


def cmd_export(args) -> dict:
    from .model.mjcf import export_design

    design = _design(args)
    xml = export_design(design.robot, design.p)
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(xml)
    return {"robot": design.robot.name, "out": str(out), "bytes": len(xml), "params": design.params}


def _task_names(args):
    from .control.planner import TASKS
    from .errors import DesignError

    if args.task not in TASKS:
        raise DesignError(f"unknown task {args.task!r}; valid tasks: {', '.join(TASKS)}")
    return args.task


def cmd_simulate(args) -> dict:
    import jax

    from .sim.evaluate import evaluate

    design = _design(args)
    task = _task_names(args)
    res = evaluate(design.robot, design.p, steps=args.steps, tasks=(task,))
    traj = jax.tree_util.tree_map(lambda a: np.asarray(a[0]), res.pop("trajectories"))
    out = {"robot": design.robot.name, "task": task, "steps": args.steps, "params": design.params, **res["tasks"][task]}
    if args.save:
        path = Path(args.save)
        path.parent.mkdir(parents=True, exist_ok=True)
        np.savez(path, t=traj.t, q=traj.q, u=traj.u, tau=traj.tau, lam=traj.lam, contact=traj.contact)
        from .report.plots import plot_trajectory

        topo = design.robot.topology
        png = path.with_suffix(".png")
        plot_trajectory(traj, [topo.joint_names[d - 6] for d in topo.actuated_dofs], f"{design.robot.name} — {task}", png)
        out["saved"] = {"npz": str(path), "png": str(png)}
    return out


def cmd_evaluate(args) -> dict:
    from .sim.evaluate import evaluate

    design = _design(args)
    res = evaluate(design.robot, design.p, steps=args.steps)
    res.pop("trajectories")
    return res


def _print_tracking(name, d):
    m, tr = d["metrics"], d["tracking"]
    speed = f"{tr['stride_speed_error_max_m_s']:.3f}" if "stride_speed_error_max_m_s" in tr else "   - "
    print(f"  {name:14s} {m['smav']:9.1f} {m['pq']:9.1f} {m['pzr']:7.2f} {m['peak_torque_Nm']:6.1f} "
          f"{tr['height_error_max_m'] * 1e3:7.2f} {tr['roll_pitch_max_deg']:6.2f} {speed:>6s} "
          f"{tr['stance_drift_max_m'] * 1e3:6.2f} {tr['loop_residual_max_m']:8.1e} {'ok' if tr['finite'] else 'NaN'}")
    if tr.get("qp_failure"):
        f = tr["qp_failure"]
        print(f"    ! QP did not converge at step {f['step']} (t = {f['t']:.3f} s): primal residual "
              f"{f['primal_residual']:.1e}, dual residual {f['dual_residual']:.1e}; figures after it are not physical")


_HEADER = ("  task              SMAV[N²m²]  PQ[W²]  PZR[W] τmax   dz[mm] rp[°]  dv[m/s] drift[mm] loop[m]")


def print_simulate(d):
    print(f"{d['robot']} — {d['task']}, {d['steps']} steps")
    print(_HEADER)
    _print_tracking(d["task"], d)
    if "saved" in d:
        print(f"  saved {d['saved']['npz']} and {d['saved']['png']}")


def print_evaluate(d):
    print(f"{d['robot']}: {d['steps']} steps per task")
    print(_HEADER)
    for name, t in d["tasks"].items():
        _print_tracking(name, t)
    w = d["weighted"]
    print(f"  weighted (Table I): SMAV {w['smav']:.1f} N²m², PQ {w['pq']:.1f} W², PZR {w['pzr']:.2f} W")


def cmd_gradient(args) -> dict:
    import time

    from .optimize.objective import ObjectiveSpec, make_objective

    design = _design(args)
    fixed = tuple(x for x in (args.fix or "").split(",") if x)
    spec = ObjectiveSpec(metric=args.metric, steps=args.steps)
    obj = make_objective(design.robot, spec, design.p, fixed)
    x = design.p[[design.robot.names.index(n) for n in obj.free]]
    t0 = time.perf_counter()
    value, aux, grad = obj.value_and_grad(x, args.mode)
    first = time.perf_counter() - t0
    out = {"robot": design.robot.name, "metric": args.metric, "mode": args.mode, "steps": args.steps,
           "value": value, "parts": aux, "gradient": dict(zip(obj.free, map(float, grad))),
           "fixed": sorted(fixed), "wall_time_s": first}
    if args.mode != "fd":  # a second call shows the cost without compilation
        t0 = time.perf_counter()
        obj.value_and_grad(x, args.mode)
        out["wall_time_compiled_s"] = time.perf_counter() - t0
    return out


def print_gradient(d):
    print(f"{d['robot']}: L_{d['metric']} = {d['value']:.6g} ({d['steps']} steps, mode {d['mode']})")
    for name, g in d["gradient"].items():
        print(f"  dL/d{name:4s} = {g: .6e}")
    extra = f", {d['wall_time_compiled_s']:.2f} s compiled" if "wall_time_compiled_s" in d else ""
    print(f"  wall time {d['wall_time_s']:.2f} s{extra}")


def _initial_design(args):
    """--init FILE (a design JSON) or --init PRESET (a named initial design of the robot)."""
    from .designs import get_robot, load_design
    from .errors import DesignError

    robot = get_robot(args.robot)
    if args.init is None:
        return robot, robot.defaults(), None
    if Path(args.init).is_file():
        return robot, load_design(robot, args.init).p, Path(args.init).stem
    if args.init in robot.presets:
        return robot, robot.vector(robot.presets[args.init]), args.init
    raise DesignError(f"--init {args.init}: no such design file, and not a preset of {robot.name} "
                      f"(presets: {', '.join(robot.presets) or 'none'})")


def cmd_optimize(args) -> dict:
    from .optimize import lbfgs
    from .optimize.objective import ObjectiveSpec
    from .optimize.store import RunStore

    progress = lambda msg: print(msg, file=sys.stderr, flush=True)  # noqa: E731  (stdout stays clean for --json)
    if args.resume:
        return lbfgs.optimize(RunStore.open(args.out), progress)
    robot, p0, init_name = _initial_design(args)
    fixed = tuple(x.strip() for x in (args.fix or "").split(",") if x.strip())
    tasks = tuple(args.tasks.split(",")) if args.tasks else ObjectiveSpec().tasks
    spec = ObjectiveSpec(metric=args.metric, steps=args.steps, tasks=tasks)
    options = lbfgs.Options(max_iter=args.max_iter, mode=args.mode)
    progress(f"optimizing {robot.name} ({init_name or 'defaults'}) for {args.metric.upper()}, "
             f"{len(tasks)} tasks × {args.steps} steps, fixed: {', '.join(fixed) or 'none'} → {args.out}")
    return lbfgs.start(args.out, robot, p0, spec, fixed, options, init_name, progress)


def print_optimize(d):
    print(f"{d['robot']} {d['metric'].upper()}: {d['status']} ({d['message']}) after {d['iterations']} iterations, "
          f"{d['evaluations']} evaluations ({d['rejected']} rejected), {d['elapsed_s']:.0f} s")
    for name in d["final"]["params"]:
        a, b = d["initial"]["params"][name], d["final"]["params"][name]
        print(f"  {name:4s} {a: .5f} → {b: .5f}" + ("" if name in d["free"] else "  (fixed)"))
    for k in ("L", "smav", "pq", "pzr", "cond_max"):
        print(f"  {k:8s} {d['initial'][k]: .6g} → {d['final'][k]: .6g}")


def cmd_table(args) -> dict:
    from .report.table import baseline_column, run_column

    cols = [run_column(r) for r in args.runs]
    if args.baseline:
        cols.insert(0, baseline_column(args.steps))
    return {"columns": cols}


def print_table(d, fmt="text"):
    from .report.table import format_table

    print(format_table(d["columns"], fmt), end="")


def cmd_draw(args) -> dict:
    from .optimize.store import RunStore
    from .optimize.lbfgs import load_config
    from .report.drawing import draw_legs

    panels = []
    for r in args.runs:
        store = RunStore.open(r)
        robot, p0, *_ = load_config(store.config)
        res = store.result
        if res is None:
            from .optimize.store import RunError

            raise RunError(f"{r}: the run has not finished (no result.json); resume it first")
        p1 = np.array([res["final"]["params"][n] for n in robot.names])
        panels.append((Path(r).name, robot, p0, p1))
    draw_legs(panels, args.out, args.leg)
    return {"out": args.out, "runs": list(args.runs)}


def _design_file_label(path: str) -> str:
    """A stride-plot label: the run folder's name for a run's design.json, else the file's stem."""
    f = Path(path)
    return f.parent.name if f.name == "design.json" else f.stem


def cmd_validate(args) -> dict:
    from .designs import get_robot, load_design
    from .sim.evaluate import TASKS
    from .validate.mujoco_loop import save_npz, stride_plot, validate

    if args.stride_plot:
        if not args.out:
            from .errors import DesignError

            raise DesignError("--stride-plot needs --out FIG.png")
        results = {}
        for f in args.stride_plot:
            robot_name = json.loads(Path(f).read_text()).get("robot", args.robot) if Path(f).is_file() else args.robot
            d = load_design(get_robot(robot_name), f)
            results[_design_file_label(f)] = validate(d.robot, d.p, "nominal-trot", args.duration)
        from .validate.mujoco_loop import ValidationError, stride_integrands

        plotted, skipped = {}, {}
        for k, r in results.items():  # a design that fell before a whole stride is reported, not plotted
            try:
                stride_integrands(r)
                plotted[k] = r
            except ValidationError as e:
                skipped[k] = str(e)
        if not plotted:
            raise ValidationError("no design completed a whole NOMINAL TROT stride: " + "; ".join(skipped.values()))
        png, csv_path = stride_plot(plotted, args.out)
        return {"out": str(png), "csv": str(csv_path), "skipped": skipped,
                "designs": {k: {"fell": r.fell, "fall_time": r.fall_time, "cause": r.cause, "metrics": r.metrics}
                            for k, r in results.items()}}
    design = _design(args)
    tasks = TASKS if args.task == "all" else (args.task,)
    out = {"robot": design.robot.name, "params": design.params, "tasks": {}}
    for task in tasks:
        r = validate(design.robot, design.p, task, args.duration, dt=args.dt)
        out["tasks"][task] = r.to_dict()
        if args.save:
            path = Path(args.save)
            save_npz(r, path if len(tasks) == 1 else path.with_name(f"{path.stem}_{task}{path.suffix or '.npz'}"))
    return out


def print_validate(d):
    if "out" in d:
        print(f"wrote {d['out']} and {d['csv']}")
        for k, r in d["designs"].items():
            m = r["metrics"]
            fell = f"  FELL at {r['fall_time']:.2f} s: {r['cause']}" if r["fell"] else ""
            fell += "  (not plotted: no whole stride)" if k in d["skipped"] else ""
            print(f"  {k:24s} SMAV {m['smav']:8.1f}  PQ {m['pq']:8.1f}  PZR {m['pzr']:6.2f}{fell}")
        return
    print(f"{d['robot']} in MuJoCo")
    print(f"  {'task':16s} {'SMAV':>8s} {'PQ':>8s} {'PZR':>6s} {'dz[mm]':>7s} {'dv[m/s]':>7s} {'rp[°]':>6s} {'loop[mm]':>8s}")
    for task, r in d["tasks"].items():
        m, tk = r["metrics"], r["tracking"]
        dv = tk.get("stride_speed_error_max_m_s")
        print(f"  {task:16s} {m['smav']:8.1f} {m['pq']:8.1f} {m['pzr']:6.2f} {tk.get('height_error_max_m', float('nan')) * 1e3:7.2f} "
              f"{'-' if dv is None else f'{dv:.3f}':>7s} {tk.get('roll_pitch_max_deg', float('nan')):6.2f} "
              f"{tk.get('loop_violation_max_m', float('nan')) * 1e3:8.3f}  {'FELL at %.2f s: %s' % (r['fall_time'], r['cause']) if r['fell'] else 'ok'}")


def _add_design_args(p):
    from .designs import DEFAULT_ROBOT

    p.add_argument("--robot", default=DEFAULT_ROBOT, help="dog-v2, dog-v2-femur or dog-v3 (default)")
    p.add_argument("--design", default=None, help='JSON design file {"robot": ..., "params": {...}} (SI units)')
    p.add_argument("--json", action="store_true", help="machine-readable output")


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="legopt", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    p = sub.add_parser("info", help="describe a design: masses, sizes, loops, closure at the stance pose, bounds")
    _add_design_args(p)
    p.set_defaults(run=cmd_info, show=print_info)
    p = sub.add_parser("export", help="write the MJCF of a design (keyframe 'home' = solved stance)")
    _add_design_args(p)
    p.add_argument("--out", required=True, help="output .xml file")
    p.set_defaults(run=cmd_export, show=lambda d: print(f"wrote {d['out']} ({d['bytes']} bytes)"))
    p = sub.add_parser("simulate", help="run one task under the whole-body controller")
    _add_design_args(p)
    p.add_argument("--task", default="nominal-trot", help="stand, crouched-trot, nominal-trot, power-trot")
    p.add_argument("--steps", type=int, default=508, help="time steps of 8.3 ms (default 508)")
    p.add_argument("--save", default=None, help="write the trajectory (npz: t, q, u, tau, lam, contact) and a PNG beside it")
    p.set_defaults(run=cmd_simulate, show=print_simulate)
    p = sub.add_parser("evaluate", help="metrics and tracking figures on all four tasks of Table I")
    _add_design_args(p)
    p.add_argument("--steps", type=int, default=508, help="time steps of 8.3 ms per task (default 508)")
    p.set_defaults(run=cmd_evaluate, show=print_evaluate)
    p = sub.add_parser("gradient", help="the design objective and its exact gradient")
    _add_design_args(p)
    p.add_argument("--metric", default="smav", choices=["smav", "pq", "pzr"])
    p.add_argument("--mode", default="reverse", choices=["forward", "reverse", "fd"])
    p.add_argument("--steps", type=int, default=508)
    p.add_argument("--fix", default=None, help="comma-separated parameters held fixed, e.g. a2,xi")
    p.set_defaults(run=cmd_gradient, show=print_gradient)
    p = sub.add_parser("optimize", help="L-BFGS-B design optimization on the exact gradient, checkpointed every evaluation")
    p.add_argument("--robot", default="dog-v3", help="dog-v2-femur or dog-v3 (default)")
    p.add_argument("--metric", default="smav", choices=["smav", "pq", "pzr"])
    p.add_argument("--init", default=None, help="initial design: a JSON file or a preset name (e.g. V3-SMAV); default: the robot's defaults")
    p.add_argument("--fix", default=None, help="comma-separated parameters held fixed, e.g. a2,xi")
    p.add_argument("--steps", type=int, default=508, help="time steps of 8.3 ms per task (default 508)")
    p.add_argument("--tasks", default=None, help="comma-separated tasks (default: all four of Table I)")
    p.add_argument("--max-iter", type=int, default=40)
    p.add_argument("--mode", default="reverse", choices=["forward", "reverse", "fd"], help="gradient mode")
    p.add_argument("--out", required=True, help="run folder (config, journal, iteration log, final design + MJCF)")
    p.add_argument("--resume", action="store_true", help="continue the run in --out from its journal (its config rules)")
    p.add_argument("--json", action="store_true", help="machine-readable output")
    p.set_defaults(run=cmd_optimize, show=print_optimize)
    p = sub.add_parser("table", help="Table II from run folders: initial → optimized parameters, iterations, metrics")
    p.add_argument("runs", nargs="+", help="run folders")
    p.add_argument("--baseline", action="store_true", help="add the Dog V2 baseline column (evaluated now)")
    p.add_argument("--steps", type=int, default=508, help="horizon of the baseline evaluation")
    g = p.add_mutually_exclusive_group()
    g.add_argument("--json", action="store_true", help="machine-readable output")
    g.add_argument("--csv", action="store_true", help="CSV output")
    p.set_defaults(run=cmd_table, show=print_table)
    p = sub.add_parser("draw", help="drawings of the initial and optimized hind legs of runs (the paper's Fig. 5), PNG")
    p.add_argument("runs", nargs="+", help="finished run folders")
    p.add_argument("--out", required=True, help="output PNG")
    p.add_argument("--leg", default="HL", help="leg to draw (default HL, a hind leg)")
    p.add_argument("--json", action="store_true", help="machine-readable output")
    p.set_defaults(run=cmd_draw, show=lambda d: print(f"wrote {d['out']} ({len(d['runs'])} runs)"))
    p = sub.add_parser("validate", help="run a design in MuJoCo under the same planner + WBC (sim-to-sim check); "
                                         "or --stride-plot: the paper's Fig. 6")
    _add_design_args(p)
    p.add_argument("--task", default="nominal-trot", help="stand, crouched-trot, nominal-trot, power-trot, or all")
    p.add_argument("--duration", type=float, default=None, help="simulated seconds (default 508 × 8.3 ms = 4.2 s)")
    p.add_argument("--dt", type=float, default=0.002, help="MuJoCo time step, s (default 0.002, implicitfast)")
    p.add_argument("--save", default=None, help="per-step traces (npz); with --task all one file per task")
    p.add_argument("--stride-plot", nargs="+", default=None, metavar="DESIGN_FILE",
                   help="design files (a run's design.json too): SMAV/PQ/PZR integrands over one NOMINAL TROT stride")
    p.add_argument("--out", default=None, help="PNG of the stride plot (a CSV is written beside it)")
    p.set_defaults(run=cmd_validate, show=print_validate)
    return parser


def main(argv=None) -> int:
    from .errors import LegoptError

    args = build_parser().parse_args(argv)
    _setup_jax()
    try:
        result = args.run(args)
    except LegoptError as e:
        print(f"legopt {args.command}: error: {e}", file=sys.stderr)
        return 2
    if args.json:
        print(json.dumps(result, indent=2))
    elif getattr(args, "csv", False):
        args.show(result, "csv")
    else:
        args.show(result)
    return 0


if __name__ == "__main__":
    sys.exit(main())
