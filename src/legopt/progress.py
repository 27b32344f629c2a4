"""Progress on long steps. Library functions take `progress(message)` (default: silent); the CLI
passes one that prints to stderr where a person watches (cli/__init__: a terminal, no --json).

`first_use` wraps a step that may compile: it says so before, and after it whether the step
compiled (and that JAX's persistent cache makes the next start fast) or came from that cache.
"""

from __future__ import annotations

import time
from contextlib import contextmanager

import jax

_events = {"hits": 0, "misses": 0}


def _listen(event: str, **_kw):
    if event == "/jax/compilation_cache/cache_hits":
        _events["hits"] += 1
    elif event == "/jax/compilation_cache/cache_misses":
        _events["misses"] += 1


jax.monitoring.register_event_listener(_listen)


def silent(_message: str) -> None:
    pass


@contextmanager
def first_use(progress, what: str):
    """Announce `what` (a step that compiles on first use), then how long it took and why."""
    before = dict(_events)
    cache = jax.config.jax_compilation_cache_dir
    progress(f"{what}: compiling if this is the first use on this machine (a minute at most; "
             f"JAX's cache in {cache} makes later starts take seconds)…")
    t0 = time.perf_counter()
    yield
    dt = time.perf_counter() - t0
    misses, hits = _events["misses"] - before["misses"], _events["hits"] - before["hits"]
    how = "compiled, and cached for next time" if misses else ("from the compile cache" if hits else "already compiled")
    progress(f"{what}: ready in {dt:.1f} s ({how})")
