"""`legopt sweep sweep.toml`: many optimizations into one results folder, on worker processes.

    out = "../runs/table2"          # one run folder per job inside (relative to this file)
    workers = 2                     # processes (default: the machine's cores)

    [defaults]                      # any key of a run file (run_file.py), for every job
    steps = 508

    [[run]]                         # a job: run-file keys, and its folder's name
    name = "V2-femur-SMAV"
    robot = "dog-v2-femur"
    metric = "smav"

    [grid]                          # and/or: every combination of these lists is a job,
    robot = ["dog-v3"]              # named by its values (e.g. dog-v3_pzr_V3-PZR+)
    metric = ["smav", "pzr"]
    init = ["V3-SMAV+", "V3-PZR+"]
    fix = [["a2", "xi"]]

Resumable like a single run: a job whose folder holds a finished run is kept, one that was
interrupted is resumed from its journal, a folder holding a different run is refused. Jobs run in
separate processes (two CPU devices in one process deadlock in XLA's runtime: docs/performance.md),
each process compiling once per (robot, horizon) and keeping its compilations for its next job;
the results equal those of the same runs made one by one (L-BFGS-B and the rollouts are
deterministic). A job that fails is reported, and the others' results stay.
"""

from __future__ import annotations

import itertools
import json
import os
import sys
from dataclasses import dataclass
from pathlib import Path

from ..errors import ConfigError, LegoptError
from ..files import read_toml
from . import run_file


@dataclass(frozen=True)
class Job:
    name: str
    entries: dict  # run-file options (run_file.parse), paths resolved
    out: str  # its run folder


SWEEP_KEYS = {"out": str, "workers": int, "defaults": dict, "run": list, "grid": dict}
_JOB_KEYS = {k: v for k, v in run_file.TOP.items() if k != "out"}


def _label(value) -> str:
    if isinstance(value, list):
        return "fix-" + "-".join(value) if value else "free"
    return Path(str(value)).stem if str(value).endswith((".toml", ".json")) else str(value)


def _folder_name(name, where: str) -> str:
    """A job's name: one plain folder name inside the sweep's out (no path, so no job writes elsewhere,
    and no two spellings of one folder)."""
    if not isinstance(name, str) or not name.strip():
        raise ConfigError(f"{where}: name = {name!r}: a job needs a non-empty name (its run folder)")
    if name in (".", "..") or any(c in name for c in "/\\\0") or name != name.strip() or name.startswith("."):
        raise ConfigError(f"{where}: name = {name!r} is not a plain folder name (no /, no leading dot or space): "
                          f"each job's run folder lies inside the sweep's out")
    return name


def read_sweep(path) -> tuple[list[Job], str, int | None]:
    """The jobs of a sweep file, its results folder and its worker count (None: the cores)."""
    path = Path(path)
    data = read_toml(path, "sweep file", ConfigError)
    where = str(path)
    run_file._unknown(data, SWEEP_KEYS, where)
    for k, v in data.items():
        run_file._typed(v, SWEEP_KEYS[k], f"{where}: {k}")
    if "out" not in data:
        raise ConfigError(f"{where}: needs out = the folder of the sweep's run folders")
    workers = data.get("workers")
    if workers is not None and workers < 1:
        raise ConfigError(f"{where}: workers must be ≥ 1, got {workers}")
    here, out = path.parent, os.path.normpath(path.parent / data["out"])
    defaults = data.get("defaults", {})
    run_file.parse(defaults, here, f"{where}: [defaults]", _JOB_KEYS)  # checked alone too
    raw: list[tuple[str, dict, str]] = []
    for i, job in enumerate(data.get("run", [])):
        w = f"{where}: run {i + 1}"
        if not isinstance(job, dict) or "name" not in job:
            raise ConfigError(f"{w}: each [[run]] needs a name (its run folder)")
        raw.append((_folder_name(job["name"], w), {k: v for k, v in job.items() if k != "name"}, w))
    grid = data.get("grid", {})
    for k, v in grid.items():
        if k not in _JOB_KEYS:
            run_file._unknown({k: v}, _JOB_KEYS, f"{where}: [grid]")
        if not isinstance(v, list) or not v:
            raise ConfigError(f"{where}: grid.{k} must be a non-empty list of values")
    if grid:
        keys = list(grid)
        for values in itertools.product(*(grid[k] for k in keys)):
            combo = dict(zip(keys, values))
            w = f"{where}: grid {combo}"
            raw.append((_folder_name("_".join(_label(combo[k]) for k in keys), w), combo, w))
    if not raw:
        raise ConfigError(f"{where}: no job: give [[run]] entries or a [grid]")
    names = [n for n, _, _ in raw]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise ConfigError(f"{where}: two jobs are both called {dup[0]!r}")
    jobs = []
    for name, table, w in raw:
        entries = run_file.parse({**defaults, **table}, here, w, _JOB_KEYS)
        run_file.resolve(entries)  # every job is checked before any runs
        jobs.append(Job(name, entries, os.path.join(out, name)))
    return jobs, out, workers


def run_job(job: Job, progress: bool = False) -> dict:
    """One job, in whichever process runs it: start, resume or keep its run folder. Returns
    {"name", "out", "status": finished | failed, "result" or "error"}."""
    from . import run
    from .config import load_config, run_config
    from .store import RunStore

    say = (lambda m: print(f"[{job.name}] {m}", file=sys.stderr, flush=True)) if progress else (lambda m: None)
    try:
        cfg = run_file.resolve(job.entries)
        folder = Path(job.out)
        if (folder / "config.json").exists():
            store = RunStore.open(folder)
            # compared as this version writes them (a folder of an earlier version has fewer keys)
            stored = load_config(store.config, str(folder / "config.json"))
            mine, theirs = (json.dumps({k: v for k, v in run_config(c, folder).items() if k != "legopt_version"},
                                       sort_keys=True) for c in (cfg, stored))
            if mine != theirs:
                raise ConfigError(f"{folder} holds a different run than this job; move it, or rename the job")
            result = run.optimize(store, say)
        else:
            result = run.start(folder, cfg, say)
        return {"name": job.name, "out": job.out, "status": "finished", "result": result}
    except LegoptError as e:
        return {"name": job.name, "out": job.out, "status": "failed", "error": str(e)}
    except Exception as e:  # noqa: BLE001  (a fault of legopt's own: this job fails, the other jobs go on)
        return {"name": job.name, "out": job.out, "status": "failed",
                "error": f"internal error {type(e).__name__}: {e} (please report it)"}


def run_sweep(jobs: list[Job], workers: int | None = None, progress: bool = False, ray_address=None,
              use_ray: bool = False) -> list[dict]:
    """Every job, on `workers` local processes (or as Ray tasks), in the order given; a job whose
    folder holds a finished run is read back here (checked against its config the same way), so that
    resuming a sweep starts no process for it."""
    if use_ray:
        return _on_ray(jobs, progress, ray_address)
    done = {j.name: run_job(j, progress) for j in jobs if (Path(j.out) / "result.json").exists()}
    todo = [j for j in jobs if j.name not in done]
    done.update(zip((j.name for j in todo), _on_processes(todo, workers, progress)))
    return [done[j.name] for j in jobs]


def _on_processes(jobs: list[Job], workers: int | None, progress: bool) -> list[dict]:
    if not jobs:
        return []
    workers = max(1, min(workers or os.cpu_count() or 1, len(jobs)))
    if workers == 1:
        return [run_job(j, progress) for j in jobs]
    import multiprocessing as mp
    from concurrent.futures import ProcessPoolExecutor

    # spawn: a forked child would inherit XLA's threads mid-flight
    from .workers import die_with_parent

    with ProcessPoolExecutor(max_workers=workers, mp_context=mp.get_context("spawn"),
                             initializer=die_with_parent, initargs=(os.getpid(),)) as pool:
        return list(pool.map(run_job, jobs, [progress] * len(jobs)))


def connect_ray(address: str | None, progress: bool = False) -> None:
    """Start (address None or "") or join (host:port, "auto", ray://host:port) Ray, or a ConfigError that
    names the address: checked before the sweep makes any folder."""
    try:
        import ray
    except ImportError:
        raise ConfigError("--ray needs Ray: pip install 'legopt[ray]'") from None
    if address and address != "auto":
        client = address.startswith("ray://")
        host, sep, port = address.removeprefix("ray://").rpartition(":")
        if not sep or not host or not port.isdigit() or not 0 < int(port) < 65536:
            raise ConfigError(f"--ray {address}: expected host:port (e.g. 10.0.0.5:6379), ray://host:port or auto")
        if client:
            import importlib.util

            if importlib.util.find_spec("grpc") is None:
                raise ConfigError(f"--ray {address}: a ray:// address needs Ray's client: pip install 'ray[client]'")
        import socket

        try:  # ray.init would wait ~20 s before it says so
            socket.create_connection((host, int(port)), timeout=5).close()
        except OSError as e:
            raise ConfigError(f"--ray {address}: no Ray cluster answers there ({e.strerror or e})") from None
    try:
        ray.init(address=address or None, ignore_reinit_error=True, log_to_driver=progress, include_dashboard=False)
    except (ConnectionError, ValueError, RuntimeError, TimeoutError) as e:
        raise ConfigError(f"--ray {address or '(local)'}: Ray did not start or connect: {str(e).splitlines()[0]}") from None


def _on_ray(jobs, progress, address):
    import ray

    connect_ray(address, progress)
    remote = ray.remote(num_cpus=1)(run_job)
    try:
        return ray.get([remote.remote(j, progress) for j in jobs])
    finally:
        ray.shutdown()
