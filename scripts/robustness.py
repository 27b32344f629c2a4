"""Table II's optima under the standard twenty MuJoCo scenarios (issue 32): pushes, payloads, friction,
the trunk's mass, control delay (validate/scenarios.py), on Table I's four tasks, beside the stock
Dog V2 and the default Dog V3, and the V3-PZR run's start and its scenario-robust optimum.

    python scripts/robustness.py [--out docs/results/robustness]

One `legopt validate --task all --scenarios standard --json` per design (NAME.json, skipped when it
exists); robustness.md is the table of docs/results.md: falls out of 80 (4 tasks × 20 worlds), which
worlds felled it (in how many of the four tasks), and the range of each weighted metric over the worlds in
which all four tasks stood (Table I's weights; its spread relative to the nominal world's).
"""

import argparse
import json
import subprocess
import sys
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
RUNS = ROOT / "docs/results/runs"
DESIGNS = {  # name → (its file's stem, robot, design)
    "Dog V2 (stock)": ("dog-v2", "dog-v2", None),
    "Dog V3 (default)": ("dog-v3", "dog-v3", None),
    **{run: (run, "dog-v2-femur" if run.startswith("V2-femur") else "dog-v3", str(RUNS / run / "design.json"))
       for run in ("V2-femur-SMAV", "V2-femur-PZR", "V3-SMAV", "V3-SMAV+", "V3-PQ", "V3-PQ+", "V3-PZR", "V3-PZR+")},
    # the V3-PZR run's start, and the optimum of the same run over six scenarios in our simulator
    "V3-PZR start": ("V3-PZR-start", "dog-v3", "V3-PZR"),
    "V3-PZR robust": ("V3-PZR-robust", "dog-v3", str(RUNS / "V3-PZR-robust" / "design.json")),
    "V3-PZR robust, slip ×1000": ("V3-PZR-robust-slip1000", "dog-v3",
                                  str(RUNS / "V3-PZR-robust-slip1000" / "design.json")),
    "V3-PZR robust, w_torque free": ("V3-PZR-robust-wtorque", "dog-v3",
                                     str(RUNS / "V3-PZR-robust-wtorque" / "design.json")),
}
WEIGHTS = {"stand": 0.17, "crouched-trot": 0.07, "nominal-trot": 0.50, "power-trot": 0.26}


def legopt_json(name, f: Path, args) -> dict:
    """The JSON `legopt ARGS --json` prints, kept in f (run once: skipped when f exists)."""
    if not f.exists():
        res = subprocess.run([sys.executable, "-m", "legopt.cli", *args, "--json"], capture_output=True, text=True)
        if res.returncode not in (0, 3):
            raise SystemExit(f"{name}: {res.stderr.strip()}")
        f.write_text(res.stdout)
        print(f"{name}: wrote {f}", flush=True)
    return json.loads(f.read_text())


def run(name, stem, robot, design, out: Path) -> dict:
    return legopt_json(name, out / f"{stem}.json", ["validate", "--robot", robot, "--task", "all", "--scenarios",
                                                    "standard", *(["--design", design] if design else [])])


def row(name, d) -> str:
    falls = sum(r["falls"] for r in d["robustness"].values())
    total = sum(r["scenarios"] for r in d["robustness"].values())
    fell = Counter(s for r in d["robustness"].values() for s in r["fell"])  # world → tasks fallen in it
    which = [f"{s} ×{n}" if n > 1 else s for s, n in sorted(fell.items(), key=lambda x: (-x[1], x[0]))]
    cells = []
    for k in ("smav", "pzr"):  # the weighted figure's range over the worlds in which all four tasks stood
        worlds = [w for w in next(iter(d["scenarios"].values()))
                  if all(not d["scenarios"][t][w]["fell"] for t in d["scenarios"])]
        vals = [sum(WEIGHTS[t] * d["scenarios"][t][w]["metrics"][k] for t in d["scenarios"]) for w in worlds]
        nominal = vals[worlds.index("nominal")] if "nominal" in worlds else None
        cells.append(f"{min(vals):.4g} … {max(vals):.4g}" + (f" ({(max(vals) - min(vals)) / nominal:.0%})"
                                                            if nominal else "") if vals else "–")
    return f"| {name} | {falls} / {total} | {', '.join(which) or '–'} | {cells[0]} | {cells[1]} |"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=str(ROOT / "docs/results/robustness"))
    args = ap.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    lines = ["| design | falls | worlds that felled it (× tasks) | weighted SMAV [N²m²] where all four stood (spread) | weighted PZR [W] |",
             "|---|---|---|---|---|"]
    for name, (stem, robot, design) in DESIGNS.items():
        lines.append(row(name, run(name, stem, robot, design, out)))
        (out / "robustness.md").write_text("\n".join(lines) + "\n")
    print((out / "robustness.md").read_text())


if __name__ == "__main__":
    main()
