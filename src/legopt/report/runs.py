"""What a run folder holds, for a report: finished, still running or stopped (killed), and the
designs to show — the initial one and the optimized one, or the best accepted iterate so far.
A multi-start folder (`legopt optimize --starts K`: start-01 … and starts.json) is shown as its
best start, with every start's outcome beside it. Read-only: a report never writes into a run
folder, and never waits for a running one.
"""

from __future__ import annotations

import fcntl
import json
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from ..optimize.config import RunConfig, load_config
from ..optimize.store import RunError, RunStore


@dataclass(frozen=True)
class RunView:
    path: Path
    name: str
    config: RunConfig
    state: str  # "finished", "running" (another process holds the folder) or "stopped" (killed, or not yet resumed)
    result: dict | None  # result.json (finished runs)
    iterations: tuple[dict, ...]  # iterations.jsonl
    evaluations: tuple[dict, ...]  # evaluations.jsonl (the journal)
    best: dict | None  # the iteration record shown as "optimized": the final design, or the best so far
    missing: tuple[str, ...]  # what the report cannot show, and why
    starts: StartsView | None = None  # the multi-start this run is the best start of

    @property
    def problem(self):
        return self.config.problem

    @property
    def best_L(self) -> float | None:
        return None if self.best is None else self.best.get("L")

    @property
    def p_initial(self) -> np.ndarray:
        return self.config.p0

    @property
    def p_best(self) -> np.ndarray | None:
        if self.best is None:
            return None
        return np.array([self.best["params"][n] for n in self.config.robot.names])

    @property
    def best_label(self) -> str:
        if self.state == "finished":
            return "optimized"
        return f"best so far (iteration {self.best['iter']})" if self.best is not None else "none yet"


def _running(path: Path) -> bool:
    """Another process holds the folder's lock (store.RunStore.lock): the run is going on now."""
    lock = path / ".lock"
    if not lock.exists():
        return False
    with open(lock) as f:
        try:
            fcntl.flock(f, fcntl.LOCK_SH | fcntl.LOCK_NB)
        except BlockingIOError:
            return True
        fcntl.flock(f, fcntl.LOCK_UN)
    return False


def read_run(path) -> RunView:
    """The run folder at `path` as the report shows it (a RunError if it is not a run folder)."""
    store = RunStore.open(path)
    cfg = load_config(store.config, str(Path(path) / "config.json"))
    result, iters, evals = store.result, tuple(store.iterations()), tuple(store.evaluations())
    missing = []
    if result is not None:
        state = "finished"
        final = result["final"]
        best = {**final, "iter": result["iterations"]}
    else:
        state = "running" if _running(store.path) else "stopped"
        accepted = [r for r in iters if r.get("L") is not None]
        best = min(accepted, key=lambda r: r["L"]) if accepted else None
        how = ("is still running" if state == "running" else
               "stopped before it finished (killed, or interrupted): `legopt optimize --resume` continues it")
        missing.append(f"the run {how}; no result.json yet, so the design shown as optimized is "
                       + (f"the best iterate so far (iteration {best['iter']} of {len(iters)})" if best else
                          "missing: no iteration is logged yet"))
    return RunView(Path(path), Path(path).resolve().name, cfg, state, result, iters, evals, best, tuple(missing))


@dataclass(frozen=True)
class StartsView:
    """A multi-start folder: how its starts were drawn, and each start's run as it stands now."""

    path: Path
    method: str | None  # "lhs" or "perturb" (None: starts.json does not say)
    seed: int | None
    runs: tuple[RunView, ...]  # the starts that have a run folder, in order
    absent: tuple[tuple[str, str], ...]  # (name, why) of the starts without one: failed before a first evaluation, …
    best: str | None  # the start with the lowest L so far (None while no start has an iterate)

    @property
    def k(self) -> int:
        return len(self.runs) + len(self.absent)

    @property
    def values(self) -> list[float]:
        return [v.best_L for v in self.runs if v.best_L is not None]


def read_starts(path) -> StartsView:
    """The multi-start folder at `path` (starts.json names its starts; each start's folder says how it stands)."""
    index = Path(path) / "starts.json"
    try:
        data = json.loads(index.read_text(encoding="utf-8"))
        saved = {s["name"]: s for s in data["starts"]}
        seed = None if data.get("seed") is None else int(data["seed"])
    except (OSError, ValueError, KeyError, TypeError) as e:
        raise RunError(f"{index}: not a multi-start index ({e})") from None
    runs, absent = [], []
    for name, s in saved.items():
        if (Path(path) / name / "config.json").is_file():
            runs.append(read_run(Path(path) / name))
        else:
            absent.append((name, f"failed: {s['error']}" if s.get("error") else "not begun (no run folder)"))
    if not runs:
        raise RunError(f"{path}: a multi-start folder with no start's run folder in it "
                       f"({next(iter(saved), 'start-01')}/config.json …): "
                       + ("; ".join(f"{n} {why}" for n, why in absent) or "starts.json lists no start"))
    scored = [v for v in runs if v.best_L is not None]
    best = min(scored, key=lambda v: v.best_L).name if scored else None
    method = data.get("method") if data.get("method") in ("lhs", "perturb") else None
    return StartsView(Path(path), method, seed, tuple(runs), tuple(absent), best)


def read_runs(paths) -> list[RunView]:
    views = []
    for p in paths:
        if (Path(p) / "starts.json").is_file() and not (Path(p) / "config.json").exists():
            ms = read_starts(p)
            best = next((v for v in ms.runs if v.name == ms.best), ms.runs[0])
            # a stopped start is continued with the whole multi-start, so that starts.json is rewritten too
            missing = tuple(m.replace("`legopt optimize --resume` continues it",
                                      f"the multi-start's `legopt optimize … --starts {ms.k} --out {p}` with `--resume` "
                                      "continues it")
                            for m in best.missing)
            views.append(replace(best, name=f"{Path(p).resolve().name}/{best.name}", starts=ms, missing=missing))
        else:
            views.append(read_run(p))
    names = [v.name for v in views]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise RunError(f"two runs are both called {dup[0]!r}: the report names runs by their folders")
    return views
