"""Outputs: written so that nothing half-made is ever left (a temporary name beside the
destination, renamed into place only when complete), and strict JSON (what a browser's
JSON.parse accepts: no NaN)."""

from __future__ import annotations

import math
import os
from contextlib import contextmanager
from pathlib import Path

import numpy as np


@contextmanager
def atomic(path):
    """Yield a temporary path (same folder, same suffix) to write; on success it replaces `path`,
    on failure it is removed."""
    path = Path(path)
    tmp = path.with_name(f".{path.stem}.{os.getpid()}.tmp{path.suffix}")
    try:
        yield tmp
        tmp.replace(path)
    finally:
        tmp.unlink(missing_ok=True)


def read_toml(path, what: str, error) -> dict:
    """The TOML file at `path` as a dict; `error` (an exception class) names `what` it is if it is
    missing or not TOML."""
    import tomllib

    path = Path(path)
    try:
        return tomllib.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise error(f"{what} {path} not found") from None
    except (OSError, UnicodeDecodeError, tomllib.TOMLDecodeError) as e:
        raise error(f"{what} {path} is not TOML: {e}") from None


def write_text(path, text: str) -> None:
    with atomic(path) as tmp:
        tmp.write_text(text)


def strict(obj):
    """`obj` for strict JSON: NaN and ±inf (anywhere in dicts, lists, tuples) become None, NumPy
    scalars and arrays plain Python."""
    if isinstance(obj, dict):
        return {k: strict(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [strict(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return strict(obj.tolist())
    if isinstance(obj, np.bool_):
        return bool(obj)
    if isinstance(obj, np.integer):
        return int(obj)
    if isinstance(obj, (float, np.floating)):
        return float(obj) if math.isfinite(obj) else None
    return obj
