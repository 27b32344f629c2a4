"""The results store: one folder per optimization run, enough to reproduce it alone.

    runs/NAME/
      config.json        robot, metric, initial design, fixed set, horizon, tasks, optimizer
                         options, barrier, controller gains and gait — everything the run used
      evaluations.jsonl  the journal: every objective evaluation (x, L, ∇L, metrics, wall time),
                         appended and fsynced as it is computed — the checkpoint; each line
                         ends in its checksum, so an edited record is refused by name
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
import functools
import hashlib
import json
import os
import re
from contextlib import contextmanager
from pathlib import Path

from ..errors import LegoptError
from ..files import strict, write_text

FORMAT = "legopt-run/2"  # 2: journal lines carry a checksum
FORMATS = ("legopt-run/1", FORMAT)  # a folder of format 1 (before checksums) is read as it is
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


def _refuse_constant(name):
    raise ValueError(f"{name} (not strict JSON)")


def read_json(path: Path, what: str = "file"):
    """A strict JSON file of the store (or beside it), or a RunError naming it: not UTF-8, not JSON, NaN."""
    try:
        return json.loads(Path(path).read_bytes().decode("utf-8"), parse_constant=_refuse_constant)
    except UnicodeDecodeError:
        raise RunError(f"{path}: the {what} is not UTF-8 text (the file is corrupted)") from None
    except ValueError as e:  # json.JSONDecodeError is a ValueError
        raise RunError(f"{path}: the {what} is not valid JSON ({e}; the file is corrupted or was edited)") from None


# A journal line ends with the checksum of the record before it (format 2), so that an edited or
# corrupted evaluation is refused by name instead of silently steering a resumed run elsewhere.
_CHECK = re.compile(r', "sha256": "([0-9a-f]{16})"}$')


def _digest(text: str) -> str:
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def _line(record: dict) -> str:
    body = dumps(record)
    return f'{body[:-1]}, "sha256": "{_digest(body)}"}}'


def _parse_line(path: Path, i: int, line: str, checked: bool) -> dict:
    """One journal line → its record; a torn line raises json.JSONDecodeError, anything else a RunError."""
    rec = json.loads(line, parse_constant=_refuse_constant)
    if not isinstance(rec, dict):
        raise RunError(f"{path}: line {i + 1} is not a JSON object (the file is corrupted)")
    if checked:
        m = _CHECK.search(line)
        if m is None or _digest(line[:m.start()] + "}") != m.group(1):
            raise RunError(f"{path}: line {i + 1} does not match its checksum (the record was edited or corrupted); "
                           f"a run can only continue from the evaluations it made: restore the file, or start anew")
        del rec["sha256"]
    return rec


def _read_jsonl(path: Path, checked: bool = True) -> list[dict]:
    """Records of a JSON-lines file, ignoring a torn last line (a kill mid-write)."""
    if not path.exists():
        return []
    try:
        lines = path.read_bytes().decode("utf-8").splitlines()
    except UnicodeDecodeError as e:
        line = path.read_bytes()[:e.start].count(b"\n") + 1
        raise RunError(f"{path}: line {line} is not UTF-8 text (the file is corrupted)") from None
    out = []
    for i, line in enumerate(lines):
        try:
            out.append(_parse_line(path, i, line, checked))
        except ValueError as e:  # not JSON (a torn last line is expected after a kill), or a NaN
            if i != len(lines) - 1 or not isinstance(e, json.JSONDecodeError):
                raise RunError(f"{path}: line {i + 1} is not strict JSON ({e}; the file is corrupted or was edited)") from None
    return out


def _repair_jsonl(path: Path, checked: bool) -> None:
    """Rewrite `path` with its complete records only, each ending in a newline (atomic); the
    complete lines are kept verbatim."""
    if not path.exists():
        return
    n = len(_read_jsonl(path, checked))  # raises on a corrupted line other than the last
    text = path.read_text()
    lines = text.splitlines()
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
        if not cfg.exists():
            raise RunError(f"{store.path} is not a legopt run folder: it has no {CONFIG}")
        data = read_json(cfg, "run config")
        if not isinstance(data, dict) or data.get("format") not in FORMATS:
            raise RunError(f"{cfg} is not a legopt run config (format {data.get('format') if isinstance(data, dict) else None!r}, "
                           f"expected {FORMAT!r})")
        return store

    # -- reading ------------------------------------------------------------------------
    @property
    def config(self) -> dict:
        return read_json(self.path / CONFIG, "run config")

    @functools.cached_property
    def checked(self) -> bool:
        """Whether the journal's lines carry checksums (format 2 on)."""
        return self.config.get("format") != "legopt-run/1"

    def check_config(self) -> None:
        """Refuse a config.json changed since the run started: a resumed run would mix two objectives
        (folders written before the frozen copy existed are not checked)."""
        frozen = self.path / FROZEN
        if not frozen.exists():
            return
        diff = _differences(self.config, read_json(frozen, "frozen run config"))
        if diff:
            raise RunError(f"{self.path / CONFIG} was changed since the run started ({'; '.join(diff)}): a resumed "
                           f"run must keep its configuration; restore it, or start a new run in another folder")

    def evaluations(self) -> list[dict]:
        return _read_jsonl(self.path / EVALS, self.checked)

    def iterations(self) -> list[dict]:
        return _read_jsonl(self.path / ITERS, self.checked)

    @property
    def result(self) -> dict | None:
        f = self.path / RESULT
        if not f.exists():
            return None
        data = read_json(f, "run's result")
        if not isinstance(data, dict) or not isinstance(data.get("final"), dict):
            raise RunError(f"{f}: the run's result is not a legopt result (no final design; the file was edited?)")
        return data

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
        _repair_jsonl(self.path / EVALS, self.checked)
        _repair_jsonl(self.path / ITERS, self.checked)

    def _append(self, name: str, record: dict) -> None:
        with open(self.path / name, "a") as f:
            f.write((_line(record) if self.checked else dumps(record)) + "\n")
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
