"""The `legopt` command. Every command accepts --json for machine-readable output (strict JSON).

The contract with the user: bad input of any kind (an option, a design file, a run folder, an
output path, Ctrl-C) gets one line on stderr and exit code 2, checked before the work where it
can be, and nothing half-made is left behind. A simulation that ran but did not track (simulate,
evaluate, validate: its state or QP diverged, or the robot fell) prints its results, then one line
saying when and why, and exits with code 3 (NOT_TRACKED); its JSON's "status" says the same. Choices come from the registries (robots,
metrics, tasks), and comma lists are parsed in one place.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import warnings
from pathlib import Path

from .. import __version__
from ..errors import LegoptError

NOT_TRACKED = 3  # the exit code of a simulation that diverged or fell (2: bad input)


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # argparse prints usage + message; the contract is one line
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def _names(text: str) -> tuple[str, ...]:
    """A comma list, e.g. --fix "a2, xi": names stripped; an empty entry or a repeat is refused (a typo
    that would otherwise change what runs without a word)."""
    out = tuple(x.strip() for x in text.split(","))
    if not any(out):
        raise argparse.ArgumentTypeError(f"expected a comma-separated list of names, got {text!r}")
    if not all(out):
        raise argparse.ArgumentTypeError(f"an empty name between commas in {text!r}")
    twice = sorted({x for x in out if out.count(x) > 1})
    if twice:
        raise argparse.ArgumentTypeError(f"{twice[0]} is given twice in {text!r}")
    return out


def _number(cast, what: str, least):
    """An argparse type: `cast` of the text, finite, and ≥ least (whole numbers) or > least (reals)."""

    def parse(text: str):
        try:
            v = cast(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected {what}, got {text!r}") from None
        if not math.isfinite(v) or (v < least if cast is int else v <= least):
            raise argparse.ArgumentTypeError(f"must be a finite number {'≥' if cast is int else '>'} {least}, got {text}")
        return v

    return parse


def _task_list(text: str):
    """--tasks: a task file (path/to/tasks.toml), or a comma list of Table I's task names."""
    return text if text.strip().endswith(".toml") else _names(text)


_count = _number(int, "a whole number", 1)
_positive = _number(float, "a number", 0)


def build_parser() -> argparse.ArgumentParser:
    from .. import metrics as mt
    from ..designs import DEFAULT_ROBOT, ROBOTS, VARIANTS
    from ..optimize.config import METHODS
    from ..optimize.objective import MODES
    from ..sim import tasks as tk
    from ..sim.problem import ROBUST
    from . import commands as c
    from . import show

    robots = ", ".join(ROBOTS) + ", " + VARIANTS
    metrics, tasks = list(mt.METRICS), ", ".join(tk.TASKS)
    parser = _Parser(prog="legopt", description=__doc__.split("\n\n")[0])
    parser.add_argument("--version", action="version", version=f"legopt {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)

    def command(name, run, display, help, design=True):
        p = sub.add_parser(name, help=help)
        if design:
            p.add_argument("--robot", default=DEFAULT_ROBOT, help=f"{robots} (default {DEFAULT_ROBOT})")
            p.add_argument("--design", default=None, help='JSON design file {"robot": ..., "params": {...}} (SI units), '
                                'or a preset of the robot (legopt info lists them)')
        p.add_argument("--json", action="store_true", help="machine-readable output (strict JSON)")
        p.add_argument("--progress", choices=("auto", "always", "never"), default="auto",
                       help="progress messages on stderr (auto: on a terminal, and not with --json)")
        p.set_defaults(run=run, show=display)
        return p

    def steps(p, default=None):
        p.add_argument("--steps", type=_count, default=default,
                       help=f"time steps of {tk.H * 1e3:g} ms per task (default: the tasks' duration, {tk.N} for Table I)")

    def task_list(p):
        p.add_argument("--tasks", type=_task_list, default=None,
                       help=f"a task file (TOML, e.g. tasks/gaits.toml) or comma-separated tasks (default all: {tasks})")

    def control(p):
        p.add_argument("--control", type=_names, default=None,
                       help="control parameters appended to the design's (sim/control.py), e.g. "
                            "stride_period,swing_height,raibert_gain; a design file may set their values")

    def worlds(p):
        p.add_argument("--scenarios", default=None, metavar="standard|NAME,…",
                       help="roll each task out in these disturbed worlds too (sim/scenarios.py: pushes, payloads, "
                            "friction, the trunk's mass, control delay; our simulator, rigid contacts): the standard "
                            "twenty or those named")
        p.add_argument("--robust", default=None, choices=ROBUST,
                       help="how the objective takes the scenarios: their mean (default) or a smooth worst case")
        p.add_argument("--slip-weight", type=_positive, default=None,
                       help="penalise stance forces outside a scenario's friction cone (and feet that pull): this × "
                            "the metric's scale × the time mean of the squared excess over the robot's weight "
                            "(default 0)")

    def one_task(p, extra=()):
        p.add_argument("--task", default=None, help=f"a task of Table I ({tasks}{', all' if extra else ''}) or of the "
                                                     "--tasks file (default: nominal-trot, or the file's first)")
        task_list(p)

    command("info", c.info, show.info, "describe a design: masses, loops, closure at the stance pose, bounds, tasks")
    p = command("robot", c.robot, show.robot, "robot init MODEL: draft a robot file (TOML) from a URDF or MJCF, "
                                              "checked to stand", design=False)
    p.add_argument("action", choices=("init",))
    p.add_argument("model", help="a URDF or MJCF file, or PACKAGE:path inside a pip package "
                                 "(e.g. example-robot-data:robots/a1_description/urdf/a1.urdf)")
    p.add_argument("--out", default=None, help="the robot file to write (default robots/<model name>.toml)")
    p.add_argument("--name", default=None, help="the robot's name (default: the file's stem)")
    p.add_argument("--force", action="store_true", help="replace --out if it exists")
    p = command("export", c.export, show.export, "write the MJCF of a design (keyframe 'home' = solved stance), "
                                                 "on the ground of --task (a slope: its plane turned)")
    p.add_argument("--out", required=True, help="output .xml file")
    one_task(p)
    p = command("simulate", c.simulate, show.simulate, "run one task under the whole-body controller")
    one_task(p)
    control(p)
    steps(p)
    p.add_argument("--save", default=None, help="write the per-step record (npz, sim/record.py's fields: t, q, u, tau, lam, contact, feet_pos, the "
                   "closed chains' loop_residual and loop_cond, …; validate --save writes the same) and a PNG beside it")
    p = command("evaluate", c.evaluate, show.evaluate, "metrics and tracking figures on the tasks of Table I")
    steps(p)
    task_list(p)
    control(p)
    worlds(p)
    p = command("gradient", c.gradient, show.gradient, "the design objective and its exact gradient")
    p.add_argument("--metric", default="smav", choices=metrics)
    p.add_argument("--mode", default="reverse", choices=list(MODES))
    steps(p)
    task_list(p)
    control(p)
    p.add_argument("--fix", type=_names, default=(), help="comma-separated parameters held fixed, e.g. a2,xi")
    p.add_argument("--fd-step", type=_positive, default=None, help="finite-difference step (m or rad; default 1e-5)")
    worlds(p)

    # optimize: options default to None, so that --resume can tell which ones were given
    p = command("optimize", c.optimize, show.optimize,
                "L-BFGS-B design optimization on the exact gradient, checkpointed every evaluation", design=False)
    p.add_argument("--robot", default=None, help=f"{robots} (default {DEFAULT_ROBOT})")
    p.add_argument("--metric", default=None, choices=metrics, help="default smav")
    p.add_argument("--init", default=None, help="initial design: a JSON file or a preset name (e.g. V3-SMAV); "
                                                "default: the robot's defaults")
    p.add_argument("--fix", type=_names, default=None, help="comma-separated parameters held fixed, e.g. a2,xi")
    steps(p, None)
    task_list(p)
    control(p)
    worlds(p)
    p.add_argument("--max-iter", type=_count, default=None, help="default 40")
    p.add_argument("--mode", default=None, choices=list(MODES), help="gradient mode (default reverse)")
    p.add_argument("--task-workers", type=_count, default=None,
                   help="worker processes sharing each evaluation's tasks (reverse mode; default 1)")
    p.add_argument("--method", default=None, choices=list(METHODS),
                   help="lbfgs (default): L-BFGS-B from --init; cma: CMA-ES alone; cma+lbfgs: CMA-ES, then "
                        "L-BFGS-B from its best design")
    p.add_argument("--refuse-falls", action="store_const", const=True, default=None,
                   help="refuse trial points that fall in MuJoCo on a task where the initial design stands "
                        "(one MuJoCo run per task and point)")
    p.add_argument("--generations", type=_count, default=None, help="CMA-ES generations (default 20)")
    p.add_argument("--sigma", type=_positive, default=None,
                   help="CMA-ES's initial step, a fraction of each parameter's range (default 0.1)")
    p.add_argument("--out", default=None, help="run folder (config, journal, iteration log, final design + MJCF)")
    p.add_argument("--config", default=None, help="a run file (TOML: robot, metric, init, fix, tasks, weights, steps, "
                                                   "out, [optimizer], [barrier]); the command line wins")
    p.add_argument("--resume", action="store_true", help="continue the run in --out from its journal (its config rules)")
    p.add_argument("--starts", type=_count, default=None, metavar="K",
                   help="multi-start: K runs from K initial designs (--out holds start-01 … start-K and starts.json)")
    p.add_argument("--start-method", default="lhs", choices=("lhs", "perturb"),
                   help="Latin hypercube in the bounds (default), or perturbations of --init by --start-spread")
    p.add_argument("--start-spread", type=_positive, default=0.1, help="perturbations: a normal step of this × each range")
    p.add_argument("--seed", type=int, default=0, help="seed of the starts (default 0)")

    p = command("sweep", c.sweep, show.sweep, "many optimizations (a sweep file: a list and/or a grid of runs) on "
                                             "worker processes or Ray; resumable; a summary table", design=False)
    p.add_argument("file", help="sweep file (TOML)")
    p.add_argument("--workers", type=_count, default=None, help="local worker processes (default: the file's, "
                                                                "else the machine's cores)")
    p.add_argument("--ray", nargs="?", const="", default=None, metavar="ADDRESS",
                   help="run each job as a Ray task: on a local Ray, or the cluster at ADDRESS")
    p = command("table", c.table, show.table, "Table II from run folders: initial → optimized parameters, metrics",
                design=False)
    p.add_argument("runs", nargs="+", help="run folders")
    p.add_argument("--baseline", action="store_true", help="add the Dog V2 baseline column (evaluated now)")
    steps(p, tk.N)
    p.add_argument("--csv", action="store_true", help="CSV output (one row per run and quantity)")
    p = command("draw", c.draw, show.draw, "drawings of the initial and optimized legs of runs (the paper's Fig. 5), PNG",
                design=False)
    p.add_argument("runs", nargs="+", help="finished run folders")
    p.add_argument("--out", required=True, help="output PNG")
    p.add_argument("--leg", default="HL", help="leg to draw (default HL, a hind leg)")
    p = command("report", c.report, show.report, "an HTML page of runs: Table II in legopt and MuJoCo, convergence, "
                                                  "legs, stride, tracking, the robot moving", design=False)
    p.add_argument("runs", nargs="+", help="run folders (finished, still running, or killed)")
    p.add_argument("--out", required=True, help="folder for index.html (self-contained: opens offline from disk)")
    p.add_argument("--no-mujoco", action="store_true", help="skip the MuJoCo validation (our simulator only)")
    p.add_argument("--scenarios", default=None, metavar="standard|NAME,…",
                   help="also run each design in disturbed MuJoCo worlds (validate/scenarios.py): falls per world")
    p = command("validate", c.validate, show.validate, "run a design in MuJoCo under the same planner + WBC "
                                                       "(sim-to-sim check); or --stride-plot: the paper's Fig. 6")
    one_task(p, ("all",))
    control(p)
    g = p.add_mutually_exclusive_group()
    g.add_argument("--steps", type=_count, default=None, help=f"control steps of {tk.H * 1e3:g} ms (default {tk.N})")
    g.add_argument("--duration", type=_positive, default=None, help="simulated seconds, instead of --steps")
    p.add_argument("--dt", type=_positive, default=0.002, help="MuJoCo time step, s (default 0.002, implicitfast)")
    p.add_argument("--save", default=None, help="per-step traces (npz); with --task all one file per task")
    p.add_argument("--scenarios", default=None, metavar="standard|NAME,…",
                   help="also run each task under disturbances and model mismatch (pushes, payloads, friction, "
                        "the trunk's mass, control delay: validate/scenarios.py): the standard twenty or those named; "
                        "states falls and the metrics' spread")
    p.add_argument("--stride-plot", nargs="+", default=None, metavar="DESIGN_FILE",
                   help="design files (a run's design.json too): metric integrands over one NOMINAL TROT stride")
    p.add_argument("--out", default=None, help="PNG of the stride plot (a CSV is written beside it)")
    return parser


def main(argv=None) -> int:
    from ..files import strict
    from ..progress import silent
    from .paths import Outputs

    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as e:  # --help, --version, or a one-line usage error (_Parser.error)
        return int(e.code or 0)
    if args.json and getattr(args, "csv", False):
        print(f"legopt {args.command}: error: give --json or --csv, not both", file=sys.stderr)
        return 2
    outputs = Outputs()
    watched = args.progress == "always" or (args.progress == "auto" and not args.json and sys.stderr.isatty())
    args.progress = (lambda m: print(m, file=sys.stderr, flush=True)) if watched else silent
    # legopt's warnings (a model's missing meshes, …) as one line each, like its errors
    warnings.showwarning = lambda message, *_a, **_k: print(f"legopt {args.command}: warning: {message}", file=sys.stderr)
    try:
        result = args.run(args, outputs)
    except LegoptError as e:
        outputs.discard()
        print(f"legopt {args.command}: error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        outputs.discard()
        kept = args.command == "optimize" and args.out and (Path(args.out) / "config.json").exists()
        hint = f" ({args.out} keeps every evaluation so far: continue with --resume)" if kept else ""
        print(f"legopt {args.command}: interrupted{hint}", file=sys.stderr)
        return 2
    except BaseException:
        outputs.discard()
        raise
    for w in result.get("warnings", ()):
        print(f"legopt {args.command}: warning: {w}", file=sys.stderr)
    if args.json:
        print(json.dumps(strict(result), indent=2, allow_nan=False))
    elif getattr(args, "csv", False):
        args.show(result, "csv")
    else:
        args.show(result)
    if result.get("status") in ("diverged", "fell"):
        print(f"legopt {args.command}: the simulation did not track: {result['status_reason']}", file=sys.stderr)
        return NOT_TRACKED
    return 0
