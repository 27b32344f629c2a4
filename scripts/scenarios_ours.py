"""Our simulator's verdict on the twenty scenarios beside MuJoCo's (issue 32): does the rigid-contact
plant (sim/plant.py) foresee which disturbed worlds fell a design in MuJoCo?

    python scripts/scenarios_ours.py [--out docs/results/robustness]

One `legopt evaluate --scenarios standard --json` per design (NAME.ours.json, skipped when it exists),
beside the MuJoCo runs of scripts/robustness.py (NAME.json). A (task, world) pair fails in ours when
its rollout diverges or falls (its QP stops converging, its base leaves the reference); it `slips`
when a stance foot needs more friction than the world's ground has on a Coulomb cone, or pulls on
the ground. ours.md: per design, the pairs that fail in each engine and how they agree.
"""

import argparse
from pathlib import Path

from robustness import DESIGNS, ROOT, legopt_json, run as run_mujoco

SHOWN = ("Dog V2 (stock)", "Dog V3 (default)", "V2-femur-PZR", "V3-SMAV", "V3-PQ", "V3-PZR", "V3-PZR+",
         "V3-PZR start", "V3-PZR robust")


def ours(name, stem, robot, design, out: Path) -> dict:
    return legopt_json(name, out / f"{stem}.ours.json", ["evaluate", "--robot", robot, "--scenarios", "standard",
                                                         *(["--design", design] if design else [])])


def row(name, o, m) -> str:
    pairs = [(t, w) for w in o["scenarios"] for t in o["scenarios"][w]["tasks"]]
    fails = {(t, w) for t, w in pairs if o["scenarios"][w]["tasks"][t]["status"] != "tracked"}
    slips = {(t, w) for t, w in pairs if o["scenarios"][w]["tasks"][t]["slips"]}
    fell = {(t, w) for t, w in pairs if m["scenarios"][t][w]["fell"]}
    both = len(fails & fell)
    return (f"| {name} | {len(fell)} | {len(fails)} | {both} | {len(fails - fell)} | {len(fell - fails)} | "
            f"{len(fell & (fails | slips))} of {len(fell)} | {len(slips - fell)} |")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=str(ROOT / "docs/results/robustness"))
    args = ap.parse_args()
    out = Path(args.out)
    lines = ["| design | MuJoCo falls | ours: fails | both | ours only | MuJoCo only | MuJoCo's falls that ours "
             "foresaw (a fail or a slip) | ours slips, MuJoCo stood |",
             "|---|---|---|---|---|---|---|---|"]
    for name in SHOWN:
        stem, robot, design = DESIGNS[name]
        lines.append(row(name, ours(name, stem, robot, design, out), run_mujoco(name, stem, robot, design, out)))
        (out / "ours.md").write_text("\n".join(lines) + "\n")
    print((out / "ours.md").read_text())


if __name__ == "__main__":
    main()
