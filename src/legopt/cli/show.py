"""The commands' results as text for a person (the same dicts are printed as JSON with --json)."""

from __future__ import annotations

from pathlib import Path

from .. import metrics as mt


def _num(v, fmt: str, missing: str = "-") -> str:
    return missing if v is None else format(v, fmt)


def info(d: dict):
    print(f"{d['robot']}: {d['description']}")
    print(f"  nq = {d['nq']}, nv = {d['nv']}, actuators = {d['actuators']} ({', '.join(d['actuated_joints'])})")
    limits = sorted(set(d["torque_limits_Nm"].values()))
    own = f" (the model file's inertials: {d['file_mass_kg']:.6f} kg)" if d.get("file_mass_kg") is not None else ""
    print(f"  torque limits {', '.join(f'{t:g}' for t in limits)} N m; total mass {d['total_mass_kg']:.6f} kg{own}; "
          f"stance height {d['nominal_height_m']:g} m; foot radius {d['foot_radius_m']:g} m")
    if d["loops"]:
        print(f"  closed chains: {len(d['loops'])}; closure residual at the stance pose {d['closure_residual_m']:.2e} m")
        for name in d["loops"]:
            print(f"    {name:24s} residual {d['loop_residuals_m'][name]:.2e} m, "
                  f"cond(J_CKC) {d['loop_condition_numbers'][name]:.2f}")
    print("  degrees of freedom per leg: " + ", ".join(f"{leg} {n}" for leg, n in d["dof_per_leg"].items()))
    print("  parameters (value [lower, upper]):")
    for name, v in d["params"].items():
        lo, hi, unit = d["bounds"][name]
        print(f"    {name:{max(map(len, d['params']))}s} = {v:8.4f} {unit:3s}  [{lo:g}, {hi:g}]")
    if d["presets"]:
        print(f"  presets: {', '.join(d['presets'])}")
    g = d["gait"]
    print(f"  tasks ({d['steps_per_task']} steps of {d['step_s'] * 1e3:g} ms; trot: stride {g['stride_period']:.3f} s, "
          f"duty {g['duty_factor']:g}, swing height {g['swing_height'] * 1e3:.0f} mm, Raibert gain {g['raibert_gain']:.3f} s):")
    for t in d["tasks"]:
        print(f"    {t['name']:14s} {t['gait']:5s} height {t['height_m']:.2f} m, speed {t['speed_m_s']:.2f} m/s, "
              f"weight {t['weight']:.2f}")


def robot(d: dict):
    own = "" if d["file_mass_kg"] is None else f" (the file's inertials: {d['file_mass_kg']:.6g} kg)"
    print(f"wrote {d['out']}: robot {d['robot']} from {Path(d['model']).name}, {d['total_mass_kg']:.6g} kg{own}, "
          f"stands at {d['stance_height_m']:g} m")
    for line in d["found"]:
        print(f"  found:   {line}")
    for line in d["guessed"]:
        print(f"  guessed: {line}")
    print("  parameters: " + ", ".join(f"{k} = {v:.4g} m" for k, v in d["params"].items()))


def export(d: dict):
    ground = ""
    if d["slope_deg"] or d["cross_slope_deg"]:
        ground = f", on the ground of {d['task']}: slope {d['slope_deg']:g}°, cross slope {d['cross_slope_deg']:g}°"
    print(f"wrote {d['out']} ({d['bytes']} bytes){ground}")


def _unit(m) -> str:
    return "" if m.unit == "1" else f"[{m.unit}]"


def _shown(rows) -> list[str]:
    """The metrics a table shows: the paper's, and each other one some row has a value of (a robot
    without motors shows no electrical metric)."""
    return [k for k in mt.METRICS if k in mt.PAPER or any(r.get(k) is not None for r in rows)]


def _heads(shown) -> str:
    return " ".join(f"{mt.METRICS[k].label + _unit(mt.METRICS[k]):>10s}" for k in shown)


def _cells(values: dict, shown) -> str:
    return " ".join(f"{mt.text(k, values.get(k)):>10s}" for k in shown)


def _header(shown) -> str:
    return f"  {'task':14s} {_heads(shown)} τmax   dz[mm] rp[°]  dv[m/s] drift[mm] loop[m]  status"


def _tracking_row(name, d, shown):
    m, tr = d["metrics"], d["tracking"]
    speed = _num(tr.get("stride_speed_error_max_m_s"), ".3f", "   - ")
    print(f"  {name:14s} {_cells(m, shown)} {m['peak_torque_Nm']:6.1f} "
          f"{tr['height_error_max_m'] * 1e3:7.2f} {tr['roll_pitch_max_deg']:6.2f} {speed:>6s} "
          f"{tr['stance_drift_max_m'] * 1e3:6.2f} {_num(tr['loop_residual_max_m'], '8.1e'):>8s}  {d['status']}")
    if tr.get("qp_failure"):
        f = tr["qp_failure"]
        print(f"    ! QP did not converge at step {f['step']} (t = {f['t']:.3f} s): primal residual "
              f"{f['primal_residual']:.1e}, dual residual {f['dual_residual']:.1e}; figures after it are not physical")


def simulate(d: dict):
    print(f"{d['robot']} — {d['task']}, {d['steps']} steps")
    shown = _shown([d["metrics"]])
    print(_header(shown))
    _tracking_row(d["task"], d, shown)
    if "saved" in d:
        print(f"  saved {d['saved']['npz']} and {d['saved']['png']}")


def evaluate(d: dict):
    print(f"{d['robot']}: {d['steps']} steps per task")
    shown = _shown([t["metrics"] for t in d["tasks"].values()])
    print(_header(shown))
    for name, t in d["tasks"].items():
        _tracking_row(name, t, shown)
    w = d["weighted"]
    print("  weighted: " + ", ".join(f"{m.label} {mt.text(k, w.get(k))}{' ' + m.unit if m.unit != '1' else ''}"
                                     for k, m in ((k, mt.METRICS[k]) for k in shown)))
    if "scenarios" in d:  # our simulator's disturbed worlds (sim/scenarios.py)
        print(f"in {len(d['scenarios'])} scenarios (rigid contacts: a stance foot that needs more friction than the "
              f"ground's, or pulls, would slip or lift):")
        for name, s in d["scenarios"].items():
            w = s["weighted"]
            bad = [f"{t} {r['status']}" for t, r in s["tasks"].items() if r["status"] != "tracked"]
            bad += [f"{t} slips (needs μ {r['friction_demand']:.2f})" if r["friction_demand"] is not None else
                    f"{t} lifts a stance foot" for t, r in s["tasks"].items() if r["slips"]]
            print(f"  {name:22s} " + ", ".join(f"{mt.METRICS[k].label} {mt.text(k, w.get(k))}" for k in shown)
                  + (f"   ({'; '.join(bad)})" if bad else ""))
        r = d["robust"]
        print(f"  {r['mode']} over the scenarios: " + ", ".join(f"{mt.METRICS[k].label} {mt.text(k, r['weighted'].get(k))}"
                                                             for k in shown))


def gradient(d: dict):
    print(f"{d['robot']}: L_{d['metric']} = {d['value']:.6g} ({len(d['tasks'])} tasks × {d['steps']} steps, "
          f"mode {d['mode']})")
    for name, g in d["gradient"].items():
        extra = ""
        if "fd" in d:
            scheme = d["fd"]["schemes"][name]
            extra = f"   (step {d['fd']['step']:g}, {scheme}; at 2×step {d['fd']['gradient_at_2step'][name]: .6e})"
        print(f"  dL/d{name:4s} = {g: .6e}{extra}")
    extra = f", {d['wall_time_compiled_s']:.2f} s compiled" if "wall_time_compiled_s" in d else ""
    print(f"  wall time {d['wall_time_s']:.2f} s{extra}")


def optimize(d: dict):
    if "starts" in d:  # --starts K
        return optimize_starts(d)
    print(f"{d['robot']} {mt.metric(d['metric']).label}: {d['status']} ({d['message']}) after {d['iterations']} iterations, "
          f"{d['evaluations']} evaluations ({d['rejected']} rejected), {d['elapsed_s']:.0f} s")
    for name in d["final"]["params"]:
        a, b = d["initial"]["params"][name], d["final"]["params"][name]
        print(f"  {name:4s} {a: .5f} → {b: .5f}" + ("" if name in d["free"] else "  (fixed)"))
    for k in ("L", *mt.METRICS, "cond_max"):
        print(f"  {k:8s} {_num(d['initial'].get(k), ' .6g')} → {_num(d['final'].get(k), ' .6g')}")


def table(d: dict, fmt: str = "text"):
    from ..report.table import format_table

    print(format_table(d["columns"], fmt), end="")


def draw(d: dict):
    print(f"wrote {d['out']} ({len(d['runs'])} runs)")


def validate(d: dict):
    if "csv" in d:
        print(f"wrote {d['out']} and {d['csv']}")
        for k, r in d["designs"].items():
            m = r["metrics"]
            fell = f"  FELL at {r['fall_time']:.2f} s: {r['cause']}" if r["fell"] else ""
            fell += "  (not plotted: no whole stride)" if k in d["skipped"] else ""
            print(f"  {k:24s} {mt.line(m)}{fell}")
        return
    print(f"{d['robot']} in MuJoCo, {d['steps']} steps")
    shown = _shown([r["metrics"] for r in d["tasks"].values()])
    print(f"  {'task':16s} {_heads(shown)} {'dz[mm]':>7s} {'dv[m/s]':>7s} {'rp[°]':>6s} {'loop[mm]':>8s}")
    for task, r in d["tasks"].items():
        m, tk = r["metrics"], r["tracking"]
        dz, loop = tk.get("height_error_max_m"), tk.get("loop_residual_max_m")
        print(f"  {task:16s} {_cells(m, shown)} "
              f"{_num(None if dz is None else dz * 1e3, '7.2f'):>7s} "
              f"{_num(tk.get('stride_speed_error_max_m_s'), '.3f'):>7s} {_num(tk.get('roll_pitch_max_deg'), '6.2f'):>6s} "
              f"{_num(None if loop is None else loop * 1e3, '8.3f'):>8s}  "
              f"{'FELL at %.2f s: %s' % (r['fall_time'], r['cause']) if r['fell'] else 'ok'}")
    for task, runs in d.get("scenarios", {}).items():
        s = d["robustness"][task]
        print(f"{task} under {s['scenarios']} scenarios: {s['falls']} fell"
              + (f" ({', '.join(s['fell'])})" if s["fell"] else ""))
        for k in ("smav", "pzr"):
            if k in s:
                spread = f" (spread {s[k]['spread']:.0%} of the nominal world's)" if "spread" in s[k] else ""
                print(f"  {mt.metric(k).label} {s[k]['min']:.4g} … {s[k]['max']:.4g}{spread} over those that stood")
        for name, r in runs.items():
            m = r["metrics"]
            print(f"  {name:22s} {_cells(m, shown)}  "
                  f"{'FELL at %.2f s: %s' % (r['fall_time'], r['cause']) if r['fell'] else 'ok'}")


def report(d: dict):
    for name, r in d["runs"].items():
        print(f"{name}: {r['state']}, shown as optimized: {r['shown_as_optimized']}")
        for m in r["missing"]:
            print(f"  missing: {m}")
    print(f"report: {d['out']} ({d['bytes'] / 1e6:.1f} MB, {d['wall_time_s']:.0f} s)")


def optimize_starts(d: dict):
    print(f"{d['k']} starts ({d['method']}, seed {d['seed']}; refused and redrawn: {d['refused']['stance']} stances, "
          f"{d['refused']['rollout']} rollouts), {mt.metric(d['metric']).label}:")
    for s in d["starts"]:
        tail = (f"L {s['L0']:.6g} → {s['L']:.6g}  {s['run_status']} after {s['iterations']} iterations"
                if "L" in s else s.get("error", ""))
        print(f"  {s['name']}{' (best)' if s['name'] == d['best'] else ''}  {tail}")
    sp = d["spread"]
    if sp:
        print(f"optima: best {sp['best']:.6g}, median {sp['median']:.6g}, worst {sp['worst']:.6g} "
              f"(range {sp['relative_range']:.1%} of the best) → {d['out']}")


def sweep(d: dict):
    for j in d["jobs"]:
        extra = f"{j['run_status']} after {j['iterations']} iterations" if j["status"] == "finished" else j["error"]
        print(f"{j['name']:24s} {j['status']:9s} {extra}")
    if d["columns"]:
        from ..report.table import format_table

        print(format_table(d["columns"]), end="")
    print(f"{len(d['jobs'])} jobs in {d['wall_time_s']:.0f} s → {d['out']} (table.txt, table.csv, sweep.json)")
