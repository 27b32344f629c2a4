"""Which reading of the paper's Dog V3 geometry fits its Table II (issue 34).

For every Dog V3 convention of the grid (designs/dog_v3.py `Convention`: ξ's zero and sense ×
the lower levers' side × each chain's assembly mode, masses as today; then the other mass
placements for the best-fitting readings and the default), evaluates Table II's designs — Dog
V2, the four distinct Dog V3 initial designs and the paper's six optima — on Table I's four tasks
(508 steps) in our simulator, and scores how well the convention reproduces the paper's table:

* assembles: how many of the ten Dog V3 designs assemble at the stance pose;
* track: how many of them track all four tasks with their chains closed and stance feet down (what
  an optimization accepts: `Options.max_loop_gap`, `max_stance_error`), so that a run could start there;
* ρ SMAV / PQ / PZR: Spearman's rank correlation with the paper's values over the eleven designs
  (over those that run; the count says how many);
* improves: of the six runs, how many of the paper's optima beat their own initial design on the
  run's own metric (a convention under which the paper's optimizer moved downhill should agree);
* SMAV ratio: ours ÷ the paper's, its range over the designs that run (an unpublished body scale
  would make it one constant).

Then, for the --mujoco best readings and the default, every design in MuJoCo (`legopt validate
--task all`, Table I's weights, falls), and Fig. 5-style drawings of the paper's six runs (its
initial design dashed, its optimum solid) under each.

Resumable: one JSON line per (convention, design) in --out/evaluations.jsonl and mujoco.jsonl; the
summary goes to --out/conventions.json and conventions.md (the tables of docs/results.md).

    python scripts/conventions.py [--out docs/results/conventions] [--workers 2] [--top 4] [--mujoco 3]
"""

import argparse
import itertools
import json
import multiprocessing as mp
import subprocess
import sys
from pathlib import Path

import numpy as np

# Table II (SMAV N²m², PQ W², PZR W): Dog V2, the distinct initial designs, the paper's optima
PAPER = {
    "Dog V2": (1183, -427, 24),
    "V3-SMAV+": (1287, -719, 27), "V3-SMAV": (1273, -484, 24), "V3-PQ": (1745, -1594, 35), "V3-PZR+": (1259, -685, 26),
    "paper:V3-SMAV+": (778, -141, 21), "paper:V3-SMAV": (680, -97, 20), "paper:V3-PQ+": (754, -45, 21),
    "paper:V3-PQ": (750, -141, 21), "paper:V3-PZR+": (658, -53, 19), "paper:V3-PZR": (758, -52, 20),
}
V3_DESIGNS = [d for d in PAPER if d != "Dog V2"]
# run → (its initial design, its metric): the paper's optimum of each run against its start
RUNS = {"V3-SMAV+": ("V3-SMAV+", "smav"), "V3-SMAV": ("V3-SMAV", "smav"), "V3-PQ+": ("V3-SMAV+", "pq"),
        "V3-PQ": ("V3-PQ", "pq"), "V3-PZR+": ("V3-PZR+", "pzr"), "V3-PZR": ("V3-SMAV", "pzr")}
METRICS = ("smav", "pq", "pzr")


def grid():
    """The first pass: every ξ reading, lever side and assembly mode, masses as today (the mass
    placements come second: a compiled rollout per mass × ξ × lever side, and most modes fail)."""
    from legopt.designs.dog_v3 import OPTIONS, Convention

    return [Convention(xi=x, levers=lv, upper=u, lower=lo).name
            for x, lv, u, lo in itertools.product(OPTIONS["xi"], OPTIONS["levers"], OPTIONS["upper"], OPTIONS["lower"])]


def evaluate_convention(name: str) -> list[dict]:
    """Every Table II design under the convention `name` (one compiled rollout for them all)."""
    from legopt.designs import get_robot
    from legopt.errors import InfeasibleDesignError
    from legopt.sim.evaluate import evaluate
    from legopt.sim.problem import problem

    from legopt.optimize.config import Options

    robot = get_robot(name)
    prob = problem(robot)
    limits = Options()  # what an optimization refuses: a loop that opens, a stance foot that lifts
    rows = []
    for design in V3_DESIGNS:
        row = {"convention": name, "design": design}
        try:
            e = evaluate(prob, robot.vector(robot.presets[design]))
        except InfeasibleDesignError as err:  # the design does not assemble under this reading
            rows.append(row | {"status": "infeasible", "reason": str(err)})
            continue
        worst = lambda k: max(t["tracking"][k] for t in e["tasks"].values())  # noqa: E731
        row |= {"status": e["status"], "reason": e.get("status_reason", ""), **{k: e["weighted"][k] for k in METRICS},
                "kappa_max": worst("loop_condition_max"), "loop_gap_max_m": worst("loop_residual_max_m"),
                "stance_error_max_m": worst("stance_height_error_max_m")}
        if row["status"] == "tracked" and row["loop_gap_max_m"] > limits.max_loop_gap:
            row |= {"status": "refused", "reason": f"a chain opened by {row['loop_gap_max_m'] * 1e3:.3g} mm"}
        elif row["status"] == "tracked" and row["stance_error_max_m"] > limits.max_stance_error:
            row |= {"status": "refused", "reason": f"a stance foot lifted {row['stance_error_max_m'] * 1e3:.3g} mm"}
        rows.append(row)
    return rows


def _work(args):
    name, path = args
    rows = evaluate_convention(name)
    with open(path, "a") as f:  # one process writes a convention's lines at once (append is atomic enough here)
        f.write("".join(json.dumps(r) + "\n" for r in rows))
    return name


def validate_convention(name: str) -> list[dict]:
    """Every Table II design under `name` in MuJoCo, through the command a user runs."""
    from legopt.sim.tasks import TASKS

    rows = []
    for design in V3_DESIGNS:
        r = subprocess.run([sys.executable, "-m", "legopt.cli", "validate", "--robot", name, "--design", design,
                            "--task", "all", "--json"], capture_output=True, text=True)
        row = {"convention": name, "design": design}
        try:
            tasks = json.loads(r.stdout)["tasks"]
        except (json.JSONDecodeError, KeyError):
            rows.append(row | {"status": "infeasible", "reason": r.stderr.strip().splitlines()[-1]})
            continue
        w = sum(TASKS[t].weight for t in tasks)
        row |= {k: sum(TASKS[t].weight * tasks[t]["metrics"][k] for t in tasks) / w for k in METRICS}
        row["falls"] = {t: f"{v['fall_time']:.2f} s ({v['cause']})" for t, v in tasks.items() if v["fell"]}
        rows.append(row | {"status": "fell" if row["falls"] else "stood"})
    return rows


def _validate(args):
    name, path = args
    rows = validate_convention(name)
    with open(path, "a") as f:
        f.write("".join(json.dumps(r) + "\n" for r in rows))
    return name


def drawing(name: str, path: Path) -> None:
    """Fig. 5 under `name`: each of the paper's six runs, its initial design dashed, its optimum solid
    (a design that does not assemble under the reading leaves its panel's line out, said in the title)."""
    from legopt.designs import get_robot
    from legopt.errors import InfeasibleDesignError
    from legopt.report.drawing import draw_legs, leg_segments

    robot = get_robot(name)
    panels = []
    for run, (start, _) in RUNS.items():
        p0, p1 = (robot.vector(robot.presets[d]) for d in (start, f"paper:{run}"))
        title = run
        for label, p in (("initial", p0), ("optimum", p1)):
            try:
                leg_segments(robot, p)
            except InfeasibleDesignError:
                title += f"\n({label} does not assemble)"
        panels.append((title, robot, p0, p1))
    draw_legs(panels, path)


def spearman(a, b) -> float:
    ra, rb = (np.argsort(np.argsort(x)).astype(float) for x in (a, b))
    return float(np.corrcoef(ra, rb)[0, 1])


def score(name: str, rows: dict, v2: dict) -> dict:
    """The fit of one convention: its rows by design → the figures of the module docstring."""
    def ok(r):
        return r.get("status") == "tracked" and all(r.get(k) is not None and np.isfinite(r[k]) for k in METRICS)

    ran = {d: r for d, r in rows.items() if ok(r)}
    ran["Dog V2"] = v2
    names = [d for d in PAPER if d in ran]
    out = {"convention": name, "assembles": sum(r["status"] != "infeasible" for r in rows.values()),
           "tracked": len(ran) - 1, "designs": len(V3_DESIGNS)}
    for i, k in enumerate(METRICS):
        out[f"rho_{k}"] = spearman([PAPER[d][i] for d in names], [ran[d][k] for d in names]) if len(names) > 2 else None
    better = 0
    for run, (start, k) in RUNS.items():
        a, b = ran.get(start), ran.get(f"paper:{run}")
        if a and b and (b[k] > a[k] if k == "pq" else b[k] < a[k]):
            better += 1
    out["improves"] = better
    ratio = [ran[d]["smav"] / PAPER[d][0] for d in names]
    out["smav_ratio_min"], out["smav_ratio_max"] = float(min(ratio)), float(max(ratio))
    out["kappa_max"] = max((r["kappa_max"] for d, r in rows.items() if d in ran), default=None)
    return out


def table(scores: list[dict]) -> str:
    f = lambda v: "–" if v is None else f"{v:+.2f}"  # noqa: E731
    kappa = lambda v: "–" if v is None else f"{v:.0f}"  # noqa: E731
    ratio = lambda s: f"{s['smav_ratio_min']:.2f}–{s['smav_ratio_max']:.2f}" if s["tracked"] else "–"  # noqa: E731
    lines = ["| convention | assemble | track | ρ SMAV | ρ PQ | ρ PZR | paper's optimum beats its start | SMAV ours ÷ paper | max κ |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for s in scores:
        lines.append(f"| `{s['convention']}` | {s['assembles']}/{s['designs']} | {s['tracked']}/{s['designs']} | "
                     f"{f(s['rho_smav'])} | {f(s['rho_pq'])} | {f(s['rho_pzr'])} | {s['improves']}/6 | "
                     f"{ratio(s)} | {kappa(s['kappa_max'])} |")
    return "\n".join(lines)


def slug(name: str) -> str:
    return name.replace(":", "_").replace(",", "_").replace("=", "-")


def designs_table(names, by, mj) -> str:
    """Per design, under each checked reading: SMAV / PQ / PZR in our simulator and in MuJoCo, and falls."""
    fmt = lambda r: (" / ".join(f"{r[k]:.0f}" if k != "pzr" else f"{r[k]:.1f}" for k in METRICS)  # noqa: E731
                     if r and r.get("status") not in ("infeasible",) and all(r.get(k) is not None and np.isfinite(r[k]) for k in METRICS)
                     else (r or {}).get("status", "–"))
    head = "| design | paper | " + " | ".join(f"`{n}` ours | MuJoCo" for n in names) + " |"
    lines = [head, "| --- | --- | " + " | ".join("--- | ---" for _ in names) + " |"]
    for d in V3_DESIGNS:
        cells = []
        for n in names:
            m = mj.get(n, {}).get(d)
            falls = "; ".join(f"{t} {w}" for t, w in (m or {}).get("falls", {}).items())
            cells += [fmt(by[n].get(d)), fmt(m) + (f" (falls: {falls})" if falls else "")]
        p = PAPER[d]
        lines.append(f"| {d} | {p[0]} / {p[1]} / {p[2]} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def fit(s: dict) -> tuple:
    """Ranking key: all ten designs run, then the paper's optima improving, then the rank agreement."""
    rho = np.nanmean([s[f"rho_{k}"] if s[f"rho_{k}"] is not None else np.nan for k in METRICS])
    return (s["tracked"], s["improves"], float(np.nan_to_num(rho, nan=-1.0)))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default="docs/results/conventions")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--top", type=int, default=4, help="best readings that get the other mass placements")
    ap.add_argument("--mujoco", type=int, default=3, help="best readings validated in MuJoCo (and drawn), with the default")
    args = ap.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    lines = out / "evaluations.jsonl"

    mj_lines = out / "mujoco.jsonl"

    def load(path=lines):
        rows = [json.loads(s) for s in path.read_text().splitlines()] if path.exists() else []
        by = {}
        for r in rows:
            by.setdefault(r["convention"], {})[r["design"]] = r
        return by

    def run(names, work=_work, path=lines):
        todo = [n for n in names if n not in load(path)]
        if not todo:
            return
        with mp.get_context("spawn").Pool(args.workers) as pool:
            for done in pool.imap_unordered(work, [(n, str(path)) for n in todo]):
                print("done", done, file=sys.stderr, flush=True)

    from legopt.designs import get_robot
    from legopt.designs.dog_v3 import OPTIONS, Convention
    from legopt.sim.evaluate import evaluate
    from legopt.sim.problem import problem

    v2_file = out / "dog-v2.json"
    if not v2_file.exists():
        r = get_robot("dog-v2")
        v2_file.write_text(json.dumps({k: evaluate(problem(r), r.defaults())["weighted"][k] for k in METRICS}) + "\n")
    v2 = json.loads(v2_file.read_text()) | {"status": "tracked"}

    first = grid()
    run(first)
    by = load()
    ranked = sorted((score(n, by[n], v2) for n in first), key=fit, reverse=True)
    # the other mass placements: for every ξ reading and lever side in open modes, and the best readings
    seeds = [Convention(xi=x, levers=lv).name for x, lv in itertools.product(OPTIONS["xi"], OPTIONS["levers"])]
    seeds += [s["convention"] for s in ranked[: args.top] if s["convention"] not in seeds]
    second = []
    for name in seeds:
        conv = Convention.parse(name.partition(":")[2])
        second += [Convention(**{**conv.__dict__, "mass": m}).name for m in OPTIONS["mass"] if m != conv.mass]
    run(second)
    by = load()
    scores = sorted((score(n, by[n], v2) for n in first + second), key=fit, reverse=True)
    checked = list(dict.fromkeys([s["convention"] for s in scores[: args.mujoco]] + ["dog-v3"]))
    run(checked, _validate, mj_lines)
    mj = load(mj_lines)
    for name in checked:
        drawing(name, out / f"fig5_{slug(name)}.png")
    (out / "conventions.json").write_text(json.dumps({"paper": PAPER, "dog_v2": v2, "scores": scores,
                                                      "evaluations": by, "mujoco": mj}, indent=1) + "\n")
    text = table(scores) + "\n\n" + designs_table(checked, by, mj) + "\n"
    (out / "conventions.md").write_text(text)
    print(text)


if __name__ == "__main__":
    main()
