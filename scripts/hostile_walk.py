"""The hostile walk of issue 28, re-runnable: the `legopt` command as a careless or hostile user meets
it — bad robot and task files, bad Ray addresses, corrupted and edited run folders, absurd horizons,
job names that climb out of a sweep, repeated names, kill -9 of a command with workers, a multi-start
of 40 — each checked against the contract (one line on stderr naming the culprit, exit 2, no
traceback, nothing new left behind; or the command finishes; or no process outlives its parent).

    python scripts/hostile_walk.py [--out out/hostile-walk.json] [--quick]

--quick leaves out the 40-start multi-start (several minutes). Prints one line a case and writes the
JSON; exits 1 if any case breaks. Needs `make setup` (the venv's `legopt`), ~5 min with --quick.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
LEGOPT = [sys.executable, "-m", "legopt.cli"]
GO2 = (ROOT / "robots" / "go2.toml").read_text()
RUN = ["--robot", "dog-v2-femur", "--steps", "100", "--tasks", "nominal-trot"]  # a small real run
SWEEP_JOB = '[defaults]\nrobot = "dog-v2-femur"\nsteps = 100\ntasks = ["nominal-trot"]\n[defaults.optimizer]\nmax_iter = 1\n'


def files(root: Path) -> set[str]:
    return {str(p.relative_to(root)) for p in root.rglob("*")}


def refused(cmd, here: Path, culprit: str, timeout: float = 120, keeps=()) -> dict:
    """The contract: exit 2, one line on stderr that names the culprit, no traceback, no new file
    (but those in `keeps`: a sweep's summary of what it did)."""
    before = files(here.parent)
    t0 = time.perf_counter()
    try:
        r = subprocess.run(LEGOPT + cmd, capture_output=True, text=True, timeout=timeout, cwd=here)
    except subprocess.TimeoutExpired:
        return {"ok": False, "why": f"no answer in {timeout:g} s (a hang)"}
    lines = r.stderr.strip().splitlines()
    new = sorted(files(here.parent) - before - set(keeps))
    why = []
    if r.returncode != 2:
        why.append(f"exit {r.returncode}")
    if "Traceback" in r.stderr or len(lines) != 1:
        why.append(f"{len(lines)} lines on stderr" + (" (a traceback)" if "Traceback" in r.stderr else ""))
    if lines and culprit not in lines[-1]:
        why.append(f"does not name {culprit!r}")
    if new:
        why.append(f"left {', '.join(new[:3])}")
    return {"ok": not why, "why": "; ".join(why), "stderr": r.stderr.strip()[-400:], "wall_s": time.perf_counter() - t0}


def children(pid: int) -> set[int]:
    """Every descendant of pid (from /proc)."""
    kids = {}
    for d in Path("/proc").iterdir():
        if d.name.isdigit():
            try:
                ppid = int((d / "stat").read_text().rsplit(")", 1)[1].split()[1])
            except (OSError, IndexError, ValueError):
                continue
            kids.setdefault(ppid, set()).add(int(d.name))
    out, todo = set(), [pid]
    while todo:
        for c in kids.get(todo.pop(), ()):
            if c not in out:
                out.add(c)
                todo.append(c)
    return out


def alive(pids) -> set[int]:
    out = set()
    for p in pids:
        try:
            state = Path(f"/proc/{p}/stat").read_text().rsplit(")", 1)[1].split()[0]
        except OSError:
            continue
        if state != "Z":
            out.add(p)
    return out


def orphans(cmd, here: Path, workers: int = 2, wait: float = 10.0) -> dict:
    """kill -9 the command once its workers run; no process of its may live `wait` s later."""
    proc = subprocess.Popen(LEGOPT + cmd, cwd=here, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    t0, kids = time.time(), set()
    while time.time() - t0 < 120 and len(kids) < workers:
        time.sleep(0.5)
        kids = children(proc.pid)
    if len(kids) < workers:
        proc.kill()
        return {"ok": False, "why": f"only {len(kids)} worker processes came up in 120 s"}
    time.sleep(3)  # the workers import and start compiling
    kids = children(proc.pid)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    time.sleep(wait)
    left = alive(kids)
    for p in left:
        os.kill(p, signal.SIGKILL)
    return {"ok": not left, "why": f"{len(left)} of {len(kids)} processes outlived the parent" if left else "",
            "processes": len(kids)}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", default=str(ROOT / "out" / "hostile-walk.json"))
    ap.add_argument("--quick", action="store_true", help="leave out the 40-start multi-start")
    args = ap.parse_args()
    top = Path(tempfile.mkdtemp(prefix="legopt-hostile-"))
    here = top / "work"
    here.mkdir()
    cases: dict[str, dict] = {}

    def case(name, result):
        cases[name] = result
        print(f"{'ok   ' if result['ok'] else 'BREAK'} {name}" + (f": {result['why']}" if result["why"] else ""), flush=True)

    # robot files
    model = 'model = "example-robot-data:robots/go2_description/urdf/go2.urdf"'
    (here / "neg.toml").write_text(GO2.replace("height = 0.32 ", "height = -0.32"))
    (here / "legs.toml").write_text(GO2.replace("radius = 0.022 ", 'legs = ["FL", "FL", "HL", "HR"]\nradius = 0.022 '))
    (here / "tau.toml").write_text(GO2.replace("[[parameters]]", "[actuators]\ntorque_limits = 0\n\n[[parameters]]", 1))
    assert model in GO2
    case("robot file: negative stance height", refused(["info", "--robot", "neg.toml"], here, "[stance] height"))
    case("robot file: a leg twice", refused(["info", "--robot", "legs.toml"], here, "'FL' twice"))
    case("robot file: torque limit 0", refused(["info", "--robot", "tau.toml"], here, "torque limit must be > 0"))
    # task files and name lists
    (here / "zero.toml").write_text('[[task]]\nname = "a"\ngait = "stand"\nweight = 0\n'
                                    '[[task]]\nname = "b"\ngait = "trot"\nspeed = 0.4\nweight = 0\n')
    case("task file: all weights 0", refused(["evaluate", "--tasks", "zero.toml", "--steps", "100"], here, "all 0"))
    case("--tasks stand,,stand", refused(["evaluate", "--tasks", "stand,,stand"], here, "empty name"))
    case("--tasks stand,stand", refused(["evaluate", "--tasks", "stand,stand"], here, "stand is given twice"))
    case("--control x,x", refused(["simulate", "--control", "swing_height,swing_height"], here, "given twice"))
    # horizons
    case("--steps 1e20", refused(["evaluate", "--steps", "99999999999999999999", "--tasks", "stand"], here, "steps ="))
    case("--steps 2e9", refused(["simulate", "--steps", "2000000000", "--task", "stand"], here, "steps = 2000000000"))
    case("validate --steps 2e9", refused(["validate", "--steps", "2000000000", "--task", "stand"], here, "steps = 2000000000"))
    # sweep files and Ray addresses
    for label, name in (("../../escape", "../../escape"), ("./a", "./a"), ("empty", "")):
        (here / "esc.toml").write_text(f'out = "sw"\n{SWEEP_JOB}[[run]]\nname = "a"\n[[run]]\nname = "{name}"\n')
        case(f"sweep job named {label!r}", refused(["sweep", "esc.toml"], here, "name ="))
    (here / "one.toml").write_text(f'out = "sw"\n{SWEEP_JOB}[[run]]\nname = "a"\n')
    case("sweep --ray unreachable", refused(["sweep", "one.toml", "--ray", "127.0.0.1:1"], here, "no Ray cluster answers"))
    case("sweep --ray not-a-host:abc", refused(["sweep", "one.toml", "--ray", "not-a-host:abc"], here, "expected host:port"))
    case("sweep --ray ray://", refused(["sweep", "one.toml", "--ray", "ray://127.0.0.1:10001"], here, "--ray ray://"))

    # a real run folder, then corrupted copies of it
    r = subprocess.run(LEGOPT + ["optimize", *RUN, "--max-iter", "1", "--out", "run"], cwd=here, capture_output=True,
                       text=True)
    if r.returncode != 0:
        print(r.stderr)
        return 1

    def copy(name, edit):
        shutil.copytree(here / "run", here / name)
        edit(here / name)
        return name

    def binary(f):
        (f / "evaluations.jsonl").write_bytes(b"\xff\xfe\x00garbage\n" * 3)
        (f / "result.json").unlink()  # as if killed: --resume continues from the journal

    def garbage(f):
        (f / "result.json").write_text("{not json")

    def edited_L(f):
        lines = (f / "evaluations.jsonl").read_text().splitlines()
        rec = json.loads(lines[1])
        lines[1] = lines[1].replace(json.dumps(rec["L"]), json.dumps(rec["L"] * 0.5), 1)
        (f / "evaluations.jsonl").write_text("\n".join(lines) + "\n")
        (f / "result.json").unlink()

    def bare_nan(f):
        lines = (f / "evaluations.jsonl").read_text().splitlines()
        rec = json.loads(lines[1])
        lines[1] = lines[1].replace(f'"L": {json.dumps(rec["L"])}', '"L": NaN', 1)
        (f / "evaluations.jsonl").write_text("\n".join(lines) + "\n")
        (f / "result.json").unlink()

    b = copy("binary", binary)
    case("binary journal: --resume", refused(["optimize", "--resume", "--out", b], here, "not UTF-8"))
    case("binary journal: report", refused(["report", b, "--no-mujoco", "--out", "rep"], here, "not UTF-8"))
    g = copy("garbage", garbage)
    case("garbage result.json: report", refused(["report", g, "--no-mujoco", "--out", "rep"], here, "result.json"))
    case("garbage result.json: --resume", refused(["optimize", "--resume", "--out", g], here, "result.json"))
    case("garbage result.json: table", refused(["table", g], here, "result.json"))
    (here / "sw").mkdir()
    shutil.copytree(here / g, here / "sw" / "a")
    (here / "two.toml").write_text(f'out = "sw"\n{SWEEP_JOB}[[run]]\nname = "a"\n')
    res = refused(["sweep", "two.toml", "--workers", "1"], here, "a: ", keeps={"work/sw/sweep.json"})
    res["ok"] = res["ok"] and "result.json" in res.get("stderr", "")
    case("garbage result.json: sweep names the job", res)
    shutil.rmtree(here / "sw")
    e = copy("edited", edited_L)
    case("journal with an edited L: --resume", refused(["optimize", "--resume", "--out", e], here, "checksum"))
    n = copy("nan", bare_nan)
    case("journal with a bare NaN: --resume", refused(["optimize", "--resume", "--out", n], here, "not strict JSON"))

    # processes: no worker outlives its parent
    (here / "k.toml").write_text(f'out = "ksw"\nworkers = 2\n{SWEEP_JOB}[grid]\nmetric = ["smav", "pzr"]\n')
    case("kill -9 of sweep", orphans(["sweep", "k.toml"], here))
    case("kill -9 of optimize --starts", orphans(["optimize", *RUN, "--max-iter", "1", "--starts", "2", "--out", "kst"],
                                                 here))
    case("kill -9 of optimize --task-workers 2", orphans(["optimize", "--robot", "dog-v2-femur", "--steps", "100",
                                                          "--task-workers", "2", "--out", "ktw"], here))
    if not args.quick:
        t0 = time.perf_counter()
        try:
            r = subprocess.run(LEGOPT + ["optimize", "--config", str(ROOT / "examples" / "femur-smav.toml"), "--starts",
                                         "40", "--max-iter", "1", "--out", str(here / "s40")], capture_output=True,
                               text=True, timeout=1800)
            case("optimize --starts 40 --max-iter 1", {"ok": r.returncode == 0, "why": "" if r.returncode == 0 else
                                                       f"exit {r.returncode}: {r.stderr.strip()[-300:]}",
                                                       "wall_s": time.perf_counter() - t0})
        except subprocess.TimeoutExpired:
            case("optimize --starts 40 --max-iter 1", {"ok": False, "why": "no end in 30 min (a hang)"})

    broken = [k for k, v in cases.items() if not v["ok"]]
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps({"cases": cases, "broken": broken}, indent=2) + "\n")
    print(f"{len(cases) - len(broken)} of {len(cases)} cases keep the contract; {args.out}")
    shutil.rmtree(top, ignore_errors=True)
    return 1 if broken else 0


if __name__ == "__main__":
    sys.exit(main())
