"""Issue 28's hostile walk, case by case (scripts/hostile_walk.py re-runs it through the command as a
user would): each bad input gets the contract (one line naming the culprit, exit 2, nothing left
behind, checked before the work), an edited journal is refused by name, the screening batch cannot
deadlock, and no worker outlives its parent."""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from helpers import refused
from legopt.cli import main
from legopt.control import planner as pl
from legopt.designs import get_robot
from legopt.optimize import objective as ob
from legopt.optimize import run
from legopt.optimize.config import RunConfig
from legopt.optimize.objective import ObjectiveSpec
from legopt.optimize.store import RunError, RunStore
from test_cli_contract import _Bowl

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "scripts"))
from hostile_walk import SWEEP_JOB, alive, children  # noqa: E402

GO2 = (ROOT / "robots" / "go2.toml").read_text()


def test_robot_files(tmp_path, capsys):
    cases = {
        "neg": (GO2.replace("height = 0.32 ", "height = -0.32"), "[stance] height = -0.32 m must be above the ground"),
        "legs": (GO2.replace("radius = 0.022 ", 'legs = ["FL", "FL", "HL", "HR"]\nradius = 0.022 '), "the leg 'FL' twice"),
        "feet": (GO2.replace('"RR_foot"]', '"FL_foot"]'), "the foot 'FL_foot' twice"),
        "tau": (GO2.replace("[[parameters]]", "[actuators]\ntorque_limits = { calf_joint = 0 }\n\n[[parameters]]", 1),
                "torque_limits.calf_joint = 0 N m: a torque limit must be > 0"),
        "radius": (GO2.replace("radius = 0.022 ", "radius = -0.022 "), "[feet] radius = -0.022 m is negative"),
    }
    for name, (text, says) in cases.items():
        f = tmp_path / f"{name}.toml"
        f.write_text(text)
        refused(["info", "--robot", str(f)], tmp_path, capsys, [str(f), says])


def test_task_weights_all_zero_and_repeated_names(tmp_path, capsys):
    f = tmp_path / "zero.toml"
    f.write_text('[[task]]\nname = "a"\ngait = "stand"\nweight = 0\n[[task]]\nname = "b"\ngait = "trot"\nspeed = 0.4\n'
                 'weight = 0\n')
    refused(["evaluate", "--tasks", str(f), "--steps", "100"], tmp_path, capsys, "the weights of the tasks a, b are all 0")
    for argv, says in [
        (["evaluate", "--tasks", "stand,,stand"], "--tasks: an empty name between commas in 'stand,,stand'"),
        (["evaluate", "--tasks", "stand,stand"], "--tasks: stand is given twice"),
        (["simulate", "--control", "swing_height,swing_height"], "--control: swing_height is given twice"),
        (["gradient", "--fix", "a2,xi,a2"], "--fix: a2 is given twice"),
        (["optimize", "--fix", "a2,", "--out", str(tmp_path / "r")], "--fix: an empty name"),
    ]:
        refused(argv, tmp_path, capsys, says)


def test_absurd_horizons_are_refused_before_the_work(tmp_path, capsys):
    """A horizon the machine cannot hold is refused by name (it aborted with std::bad_alloc at 2e9 steps,
    and 1e20 is no int64), on every command that simulates, before a run folder is made."""
    for argv in (["evaluate", "--steps", "99999999999999999999", "--tasks", "stand"],
                 ["simulate", "--steps", "2000000000", "--task", "stand"],
                 ["validate", "--steps", "2000000000", "--task", "stand"],
                 ["gradient", "--steps", "2000000000", "--tasks", "stand"],
                 ["optimize", "--robot", "dog-v2-femur", "--steps", "2000000000", "--out", str(tmp_path / "r")]):
        line = refused(argv, tmp_path, capsys, ["steps = ", "more than this machine's", "GiB of memory"])
        assert argv[argv.index("--steps") + 1] in line


@pytest.mark.parametrize("name", ["../../escape", "./a", "", " a", ".a", "a/b", "a\\\\b"])
def test_sweep_jobs_stay_inside_the_sweep(tmp_path, capsys, name):
    f = tmp_path / "s.toml"
    f.write_text(f'out = "sw"\n{SWEEP_JOB}[[run]]\nname = "a"\n[[run]]\nname = "{name}"\n')
    refused(["sweep", str(f)], tmp_path, capsys, ["run 2", "name = "])


def test_sweep_ray_addresses(tmp_path, capsys):
    """A Ray address that cannot work is refused at once (not after ~20 s), and makes no sweep folder."""
    pytest.importorskip("ray", reason="Ray is an optional extra (the test setup has it)")
    f = tmp_path / "s.toml"
    f.write_text(f'out = "sw"\n{SWEEP_JOB}[[run]]\nname = "a"\n')
    t0 = time.perf_counter()
    for address, says in [("127.0.0.1:1", "--ray 127.0.0.1:1: no Ray cluster answers there"),
                          ("not-a-host:abc", "--ray not-a-host:abc: expected host:port"),
                          ("host:99999", "expected host:port"),
                          ("ray://127.0.0.1:1", "--ray ray://127.0.0.1:1: ")]:
        refused(["sweep", str(f), "--ray", address], tmp_path, capsys, says)
    assert time.perf_counter() - t0 < 30


@pytest.fixture
def finished(tmp_path):
    """A finished run folder (the stand-in objective: no rollout)."""
    robot = get_robot("dog-v2-femur")
    spec = ObjectiveSpec(steps=100, tasks=("nominal-trot",), gait=pl.GaitConfig(settle_time=0.1, ramp_time=0.4))
    run.start(tmp_path / "run", RunConfig(robot, robot.defaults(), spec), progress=lambda m: None, objective=_Bowl())
    return tmp_path / "run"


def _copy(folder, name, edit):
    out = folder.parent / name
    shutil.copytree(folder, out)
    edit(out)
    return str(out)


def test_corrupted_run_folders_are_refused_by_name(finished, capsys):
    tmp = finished.parent

    def binary(f):
        (f / "evaluations.jsonl").write_bytes(b'{"n": 0}\n\xff\xfe\x00garbage\n')
        (f / "result.json").unlink()  # killed: --resume would continue from the journal

    def garbage(f):
        (f / "result.json").write_text("{not json")

    b, g = _copy(finished, "binary", binary), _copy(finished, "garbage", garbage)
    for argv, says in [(["optimize", "--resume", "--out", b], "evaluations.jsonl: line 2 is not UTF-8"),
                       (["report", b, "--no-mujoco", "--out", str(tmp / "rep")], "line 2 is not UTF-8"),
                       (["report", g, "--no-mujoco", "--out", str(tmp / "rep")], "result.json: the run's result is not valid JSON"),
                       (["optimize", "--resume", "--out", g], "result.json: the run's result is not valid JSON"),
                       (["table", g], "result.json: the run's result is not valid JSON"),
                       (["draw", g, "--out", str(tmp / "f.png")], "result.json")]:
        refused(argv, tmp, capsys, says)


def test_an_edited_journal_is_refused_by_its_checksum(finished, capsys):
    lines = (finished / "evaluations.jsonl").read_text().splitlines()
    rec = json.loads(lines[1])
    assert len(rec["sha256"]) == 16  # every line carries its checksum (format 2)
    assert RunStore.open(finished).evaluations()[1] == {k: v for k, v in rec.items() if k != "sha256"}

    def edit(old, new):
        def apply(f):
            text = (f / "evaluations.jsonl").read_text().splitlines()
            assert old in text[1]
            text[1] = text[1].replace(old, new, 1)
            (f / "evaluations.jsonl").write_text("\n".join(text) + "\n")
            (f / "result.json").unlink()  # so that a resume would continue from the journal
        return apply

    L = json.dumps(rec["L"])
    for name, old, new, says in [
        ("edited", f'"L": {L}', f'"L": {json.dumps(rec["L"] * 0.5)}', "line 2 does not match its checksum"),
        ("nan", f'"L": {L}', '"L": NaN', "line 2 is not strict JSON (NaN"),
        ("unsigned", f', "sha256": "{rec["sha256"]}"', "", "line 2 does not match its checksum"),
    ]:
        f = _copy(finished, name, edit(old, new))
        refused(["optimize", "--resume", "--out", f], finished.parent, capsys, [f, says])
    # a folder of format 1 (written before checksums) is read as it was
    old = Path(_copy(finished, "v1", lambda f: None))
    for name in ("config.json", ".config.json"):
        cfg = json.loads((old / name).read_text())
        (old / name).write_text(json.dumps({**cfg, "format": "legopt-run/1"}))
    for name in ("evaluations.jsonl", "iterations.jsonl"):
        recs = [json.loads(x) for x in (old / name).read_text().splitlines()]
        (old / name).write_text("".join(json.dumps({k: v for k, v in r.items() if k != "sha256"}) + "\n" for r in recs))
    assert RunStore.open(old).evaluations() == RunStore.open(finished).evaluations()
    assert main(["table", str(old), "--json"]) == 0
    capsys.readouterr()


def test_a_sweep_names_the_job_whose_folder_is_corrupted(finished, tmp_path, capsys):
    """The job fails by name and the sweep's other jobs finish (the pool died with a JSONDecodeError)."""
    from legopt.optimize.config import run_config
    from legopt.optimize.run_file import resolve
    from legopt.optimize.sweep import read_sweep

    f = tmp_path / "s.toml"
    f.write_text(f'out = "sw"\n{SWEEP_JOB}[[run]]\nname = "a"\n[[run]]\nname = "b"\n')
    jobs, _, _ = read_sweep(f)
    for job in jobs:  # both folders as if run: a's result.json garbled, b's finished
        folder = Path(job.out)
        RunStore.create(folder, run_config(resolve(job.entries), folder))
        shutil.copy(finished / "result.json", folder / "result.json")
    (tmp_path / "sw" / "a" / "result.json").write_text("{not json")
    assert main(["sweep", str(f), "--workers", "1"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "1 of 2 jobs failed (a: " in err and "result.json" in err, err
    summary = json.loads((tmp_path / "sw" / "sweep.json").read_text())
    assert {j["name"]: j["status"] for j in summary["jobs"]} == {"a": "failed", "b": "finished"}


def test_nulls_in_json_carry_their_reason(capsys, monkeypatch):
    """A non-finite figure is null in strict JSON, and beside it `<name>_reason` says why."""
    from legopt.sim.evaluate import diverged, explain
    from legopt.sim.record import Record

    def non_finite(self, x, mode="reverse"):
        aux = {"smav": float("nan"), "pq": 0.0, "pzr": 0.0, "barrier": 0.0, "cond_max": 0.0,
               "qp_primal_max": float("nan"), "qp_dual_max": 0.0}
        return float("nan"), aux, np.full(len(x), np.nan)

    monkeypatch.setattr(ob.Objective, "value_and_grad", non_finite)
    assert main(["gradient", "--robot", "dog-v2-femur", "--steps", "8", "--tasks", "stand", "--json"]) == 0
    d = json.loads(capsys.readouterr().out, parse_constant=lambda c: pytest.fail(f"non-strict JSON: {c}"))
    assert d["value"] is None and d["gradient"] == {"p1": None}
    assert d["value_reason"] == d["gradient_reason"] and "the QP stopped converging" in d["value_reason"]
    # evaluate's (and simulate's) figures: the step at which the rollout diverged
    n = 20
    tr = Record(*(np.zeros((n, 3)) for _ in Record._fields))
    tr = tr._replace(tau=np.where(np.arange(n)[:, None] >= 7, np.nan, 0.0) * np.ones((n, 3)), qp_primal=np.zeros(n),
                     qp_dual=np.zeros(n))
    why = diverged(tr)
    assert why == "its state or torques are not finite from step 7 (t = 0.058 s)"
    figures = explain({"smav": float("nan"), "pq": 1.0}, why)
    assert list(figures) == ["smav", "pq", "smav_reason"] and figures["smav_reason"] == why and figures["pq"] == 1.0


def test_screening_batches_are_split_below_the_deadlock(monkeypatch):
    """Objective.many holds at most MAX_ROLLOUTS (design, task) pairs a call (XLA:CPU deadlocked from 256
    on: the --starts 40 hang), in chunks of one shape, and returns every row in order."""
    robot = get_robot("dog-v2-femur")
    obj = ob.spec_objective(robot, ObjectiveSpec(steps=100), robot.defaults())
    shapes = []

    def fake(robot_, spec, P, w, G):
        shapes.append(P.shape)
        L = np.asarray(P)[:, 0] * 10
        return L, {"smav": L, "qp_primal_max": L * 0}

    monkeypatch.setattr(ob, "_batch_value", fake)
    monkeypatch.setattr(ob, "MAX_ROLLOUTS", 8)  # 2 designs of 4 tasks a call
    X = np.linspace(0.20, 0.30, 5)[:, None]
    out = obj.many(X)
    assert shapes == [(2, 1)] * 3 and [r["L"] for r in out] == pytest.approx(list(X[:, 0] * 10))
    shapes.clear()
    obj.many(X[:2])
    assert shapes == [(2, 1)]  # within the limit: one call as before


def _wait_for(pid, n, limit=120.0):
    t0 = time.time()
    while time.time() - t0 < limit:
        kids = children(pid)
        if len(kids) >= n:
            return kids
        time.sleep(0.5)
    pytest.fail(f"only {len(children(pid))} worker processes came up in {limit:g} s")


def _killed(proc, n):
    """kill -9 proc once it has n descendants; those still alive 10 s later."""
    _wait_for(proc.pid, n)
    time.sleep(5)  # (a worker killed while still importing JAX dies when its import ends)
    kids = children(proc.pid)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    deadline = time.time() + 10
    while alive(kids) and time.time() < deadline:
        time.sleep(0.5)
    left = alive(kids)
    for p in left:
        os.kill(p, signal.SIGKILL)
    return kids, left


def test_no_worker_outlives_its_parent(tmp_path):
    """kill -9 of `legopt sweep` (its job workers and multiprocessing's resource tracker) and of a
    TaskSplit's owner: every process of theirs is gone within 10 s (they ran on, ~720 MB each, and wrote
    into run folders after the parent died)."""
    f = tmp_path / "k.toml"
    f.write_text(f'out = "sw"\nworkers = 2\n{SWEEP_JOB}[grid]\nmetric = ["smav", "pzr"]\n')
    proc = subprocess.Popen([sys.executable, "-m", "legopt.cli", "sweep", str(f)], cwd=tmp_path,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    kids, left = _killed(proc, 2)
    assert not left, f"{len(left)} of {len(kids)} processes outlived legopt sweep"
    owner = ("from legopt.designs import get_robot\nfrom legopt.optimize.objective import ObjectiveSpec, spec_objective\n"
             "from legopt.optimize.split import TaskSplit\nimport time\nrobot = get_robot('dog-v2-femur')\n"
             "pool = TaskSplit(spec_objective(robot, ObjectiveSpec(steps=100), robot.defaults()), 2)\ntime.sleep(600)\n")
    proc = subprocess.Popen([sys.executable, "-c", owner], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    kids, left = _killed(proc, 2)
    assert not left, f"{len(left)} of {len(kids)} processes outlived a TaskSplit's owner"


POOL = ("import legopt, jax.numpy as jnp, pathlib\n"
        "jnp.linalg.qr(jnp.ones((64, 30, 30)))[0].block_until_ready()\n"
        "print(sum(p.read_text().strip() == 'tf_XLAEigen' for p in pathlib.Path('/proc/self/task').glob('*/comm')))\n")


def test_xla_cpu_pool_has_one_thread():
    """The deadlock's cause removed: legopt runs XLA:CPU's pool on one thread (PJRT_NPROC=1, before JAX
    makes its client), where jaxlib's LAPACK kernels never split a batch over it (legopt/__init__.py)."""
    env = {k: v for k, v in os.environ.items() if k != "PJRT_NPROC"}
    r = subprocess.run([sys.executable, "-c", POOL], capture_output=True, text=True, env=env, timeout=120)
    assert r.returncode == 0 and r.stdout.strip() == "1", r.stderr


@pytest.mark.slow
def test_a_large_batch_does_not_deadlock():
    """256 (design, task) pairs of the femur in one batched rollout (it hung from 224 with two pool threads)."""
    code = ("import numpy as np, jax.numpy as jnp\nfrom legopt.designs import get_robot\n"
            "from legopt.optimize import objective as ob\nrobot = get_robot('dog-v2-femur')\n"
            "obj = ob.spec_objective(robot, ob.ObjectiveSpec(steps=10), robot.defaults())\n"
            "X = np.linspace(0.2, 0.3, 64)[:, None]\n"
            "P = jnp.asarray(np.stack([obj.full(x) for x in X])); G = jnp.asarray(np.stack([obj.guess(x) for x in X]))\n"
            "v, _ = ob._batch_value(obj.problem, obj.barrier, P, obj._w, G)\nprint(np.isfinite(np.asarray(v)).all())\n")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=600)
    assert r.returncode == 0 and r.stdout.strip() == "True", r.stderr[-2000:]
