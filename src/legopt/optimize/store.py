"""The results store: one folder per optimization run, enough to reproduce it alone.

    runs/NAME/
      config.json        robot, metric, initial design, fixed set, horizon, tasks, optimizer
                         options, barrier, controller gains and gait — everything the run used
      evaluations.jsonl  the journal: every objective evaluation (x, L, ∇L, metrics, wall time),
                         appended and fsynced as it is computed — the checkpoint
      iterations.jsonl   one line per L-BFGS iteration (objective, |g|, design, metrics, time)
      result.json        status, message, counts, initial and final design (when finished)
      design.json        the optimized design, loadable with --design
      design.xml         its MJCF
      design.urdf        its URDF, for a robot read from one (its joint origins and link inertials changed)
      .config.json       the configuration as the run started (resume refuses an edited config.json)

A killed run loses at most the evaluation in flight: `--resume` replays the journal
through the (deterministic) optimizer and continues from where it stopped. Every file is
strict JSON (no NaN: a refused point's figures are null, and its record says why).
"""

from __future__ import annotations

import fcntl
import json
import os
from contextlib import contextmanager
from pathlib import Path

from ..errors import LegoptError
from ..files import strict, write_text

FORMAT = "legopt-run/1"
CONFIG, EVALS, ITERS, RESULT, DESIGN, MJCF, URDF, FROZEN = (
    "config.json", "evaluations.jsonl", "iterations.jsonl", "result.json", "design.json", "design.xml", "design.urdf",
    ".config.json")


def dumps(obj, **kw) -> str:
    """Strict JSON (what a browser's JSON.parse accepts): NaN or ±inf anywhere is written as null."""
    return json.dumps(strict(obj), allow_nan=False, **kw)


def _differences(a, b, prefix="") -> list[str]:
    """Dotted keys whose values differ between two JSON objects."""
    if isinstance(a, dict) and isinstance(b, dict):
        out = []
        for k in sorted(set(a) | set(b)):
            out += _differences(a.get(k), b.get(k), f"{prefix}{k}.")
        return out
    return [] if a == b else [f"{prefix[:-1]} ({json.dumps(b)} → {json.dumps(a)})"]


class RunError(LegoptError):
    """A run folder that is missing, not a run, inconsistent, or already taken."""


def _read_jsonl(path: Path) -> list[dict]:
    """Records of a JSON-lines file, ignoring a torn last line (a kill mid-write)."""
    if not path.exists():
        return []
    lines = path.read_text().splitlines()
    out = []
    for i, line in enumerate(lines):
        try:
            out.append(json.loads(line))
        except json.JSONDecodeError:
            if i != len(lines) - 1:
                raise RunError(f"{path}: line {i + 1} is not JSON (the file is corrupted)") from None
    return out


def _repair_jsonl(path: Path) -> None:
    """Rewrite `path` with its complete records only, each ending in a newline (atomic); the
    complete lines are kept verbatim."""
    if not path.exists():
        return
    text = path.read_text()
    lines = text.splitlines()
    n = len(_read_jsonl(path))  # raises on a corrupted line other than the last
    fixed = "".join(line + "\n" for line in lines[:n])
    if fixed != text:
        write_text(path, fixed)


class RunStore:
    def __init__(self, path: str | Path):
        self.path = Path(path)

    # -- creating and opening -------------------------------------------------------------
    @classmethod
    def create(cls, path, config: dict) -> "RunStore":
        store = cls(path)
        if store.path.exists() and any(store.path.iterdir()):
            raise RunError(f"run folder {store.path} already exists and is not empty; "
                           f"pass --resume to continue it, or choose another --out")
        store.path.mkdir(parents=True, exist_ok=True)
        store._write_json(CONFIG, {"format": FORMAT, **config})
        store._write_json(FROZEN, {"format": FORMAT, **config})
        return store

    @classmethod
    def open(cls, path) -> "RunStore":
        store = cls(path)
        if not store.path.is_dir():
            raise RunError(f"{store.path} is not a folder (expected a legopt run folder)")
        cfg = store.path / CONFIG
        try:
            data = json.loads(cfg.read_text())
        except FileNotFoundError:
            raise RunError(f"{store.path} is not a legopt run folder: it has no {CONFIG}") from None
        except json.JSONDecodeError as e:
            raise RunError(f"{cfg} is not valid JSON: {e}") from None
        if not isinstance(data, dict) or data.get("format") != FORMAT:
            raise RunError(f"{cfg} is not a legopt run config (format {data.get('format') if isinstance(data, dict) else None!r}, "
                           f"expected {FORMAT!r})")
        return store

    # -- reading ------------------------------------------------------------------------
    @property
    def config(self) -> dict:
        return json.loads((self.path / CONFIG).read_text())

    def check_config(self) -> None:
        """Refuse a config.json changed since the run started: a resumed run would mix two objectives
        (folders written before the frozen copy existed are not checked)."""
        frozen = self.path / FROZEN
        if not frozen.exists():
            return
        diff = _differences(self.config, json.loads(frozen.read_text()))
        if diff:
            raise RunError(f"{self.path / CONFIG} was changed since the run started ({'; '.join(diff)}): a resumed "
                           f"run must keep its configuration; restore it, or start a new run in another folder")

    def evaluations(self) -> list[dict]:
        return _read_jsonl(self.path / EVALS)

    def iterations(self) -> list[dict]:
        return _read_jsonl(self.path / ITERS)

    @property
    def result(self) -> dict | None:
        f = self.path / RESULT
        return json.loads(f.read_text()) if f.exists() else None

    # -- writing ------------------------------------------------------------------------
    @contextmanager
    def lock(self):
        """Exclusive use of the folder: two processes must never append to one journal."""
        with open(self.path / ".lock", "w") as f:
            try:
                fcntl.flock(f, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except BlockingIOError:
                raise RunError(f"run folder {self.path} is in use by another legopt process") from None
            yield

    def repair(self) -> None:
        """Drop a torn last line from the journal and the iteration log (only the run's owner calls this)."""
        _repair_jsonl(self.path / EVALS)
        _repair_jsonl(self.path / ITERS)

    def _append(self, name: str, record: dict) -> None:
        with open(self.path / name, "a") as f:
            f.write(dumps(record) + "\n")
            f.flush()
            os.fsync(f.fileno())  # a checkpoint is only one if it survives a kill

    def append_evaluation(self, record: dict) -> None:
        self._append(EVALS, record)

    def append_iteration(self, record: dict) -> None:
        self._append(ITERS, record)

    def _write_json(self, name: str, data: dict) -> None:
        write_text(self.path / name, dumps(data, indent=2) + "\n")  # atomic: never a half-written result

    def write_result(self, result: dict, design: dict, mjcf: str, urdf: str | None = None) -> None:
        self._write_json(DESIGN, design)
        write_text(self.path / MJCF, mjcf)
        if urdf is not None:
            write_text(self.path / URDF, urdf)
        self._write_json(RESULT, result)
