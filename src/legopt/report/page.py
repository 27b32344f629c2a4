"""The report as one HTML file that works offline, opened from disk: plots inlined as PNG data,
the animation drawn on a canvas by the page's own script from inlined stick-figure frames
(report/frames.py) — no network, no GPU, no display needed to make it.
"""

from __future__ import annotations

import html
import json
from datetime import datetime, timezone

from .. import __version__
from .. import metrics as mt
from ..optimize.starts import spread_of
from ..sim import tasks as tk

SECTIONS = ("status", "configuration", "comparison", "convergence", "legs", "stride", "tracking", "robustness",
            "animation")

_CSS = """
body{font:14px/1.45 system-ui,sans-serif;margin:0 auto;max-width:1200px;padding:0 18px 40px;color:#222}
h1{font-size:22px;margin:18px 0 4px} h2{font-size:18px;border-bottom:1px solid #ddd;padding-bottom:3px;margin-top:28px}
h3{font-size:15px;margin:16px 0 6px} table{border-collapse:collapse;margin:6px 0} td,th{border:1px solid #ddd;padding:3px 8px}
th{background:#f4f4f4;text-align:left} td.n{text-align:right;font-variant-numeric:tabular-nums} .own{font-weight:600}
.better{color:#1a7f37} .worse{color:#b42318} .note{color:#555;font-size:13px} .missing{background:#fff4e5;border:1px solid #f0c36d;
padding:6px 10px;margin:6px 0} img{max-width:100%;border:1px solid #eee} .state-finished{color:#1a7f37}
.state-running{color:#9a6700} .state-stopped{color:#b42318} #viewer canvas{border:1px solid #ccc;background:#fbfbfb;cursor:grab;
max-width:100%} #viewer .controls{margin:6px 0;display:flex;gap:10px;flex-wrap:wrap;align-items:center} code{background:#f4f4f4;padding:0 3px}
"""


def _e(x) -> str:
    return html.escape(str(x))


def _num(v, unit: str = "") -> str:
    if v is None:
        return "—"
    if unit == "m":
        return f"{v * 1e3:.1f} mm"
    if unit == "rad":
        return f"{v:.4f} rad"
    return f"{v:.4g}"


def _change(a, b, sense) -> str:
    """The relative change a → b, coloured by whether it improves the metric (sense −1: larger is better)."""
    if a is None or b is None or a == 0:
        return ""
    rel = (b - a) / abs(a)
    good = rel * sense < 0
    return f' <span class="{"better" if good else "worse"}">({rel:+.1%})</span>' if abs(rel) > 5e-4 else " (=)"


def _status(run) -> str:
    v = run["view"]
    res = v.result
    if res is not None:
        txt = (f"{res['status']} after {res['iterations']} iterations, {res['evaluations']} evaluations "
               f"({res['rejected']} refused), {res['elapsed_s']:.0f} s of evaluations; {_e(res['message'])}")
    else:
        n_ok = sum(e.get("status") == "ok" for e in v.evaluations)
        txt = (f"{len(v.iterations)} iterations and {len(v.evaluations)} evaluations ({len(v.evaluations) - n_ok} "
               f"refused) so far")
    return f'<p><b>{_e(v.name)}</b>: <span class="state-{v.state}">{v.state}</span> — {txt}</p>'


def _starts(run, runs) -> str:
    """A multi-start's starts: each one's objective from its initial design to its optimum (or best so far),
    the spread, and the best start against the other runs of the same problem in this report."""
    v, ms = run["view"], run["view"].starts
    if ms is None:
        return ""
    best = v.best_L if ms.best is not None else None
    rows = []
    for s in ms.runs:
        L0 = s.iterations[0]["L"] if s.iterations else None
        own = ' class="own"' if s.name == ms.best else ""
        vs = "" if s.best_L is None or best is None else "best" if s.name == ms.best else _rel(s.best_L, best)
        rows.append(f'<tr{own}><td>{_e(s.name)}</td>'
                    f'<td class="state-{s.state}">{_e(s.result["status"] if s.result else s.state)}</td>'
                    f'<td class="n">{len(s.iterations) - 1 if s.iterations else 0}</td><td class="n">{_num(L0)}</td>'
                    f'<td class="n">{_num(s.best_L)}{"" if s.result or s.best_L is None else " (so far)"}</td>'
                    f'<td class="n">{vs}</td></tr>')
    rows += [f'<tr><td>{_e(name)}</td><td class="state-stopped" colspan="5">{_e(why)}</td></tr>' for name, why in ms.absent]
    sp, n = spread_of(ms.values), len(ms.values)
    spread = (f"L: best {_num(sp['best'])}, median {_num(sp['median'])}, worst {_num(sp['worst'])}; the optima "
              f"spread by {sp['relative_range']:.1%} of the best"
              + ("" if n == ms.k else f" ({n} of {ms.k} starts have a value)") + ".") if sp else ""
    drawn = {"lhs": "a Latin hypercube in the bounds", "perturb": "perturbations of the initial design"}.get(
        ms.method, "drawn in a way starts.json does not say")
    shown = (f"this page shows the best, <b>{_e(ms.best)}</b>." if ms.best else
             f"no start has an iterate yet; this page shows <b>{_e(ms.runs[0].name)}</b>.")
    same = [r["view"] for r in runs if r["view"].starts is not ms and _same_problem(r["view"], v)
            and r["view"].best_L is not None]
    against = "".join(f"<li>{_e(o.name)}: L {_num(o.best_L)}; the best start's is {_rel(best, o.best_L)}"
                      f"{'' if o.state == 'finished' else ' (that run has not finished)'}</li>"
                      for o in same if best is not None)
    seed = "" if ms.seed is None else f", seed {ms.seed}"
    return (f'<p>Multi-start <code>{_e(ms.path.name)}</code>: {ms.k} starts ({drawn}{seed}); {shown} {spread}</p>'
            '<table><tr><th>start</th><th>status</th><th>iterations</th><th>L initial</th><th>L optimized</th>'
            f'<th>against the best</th></tr>{"".join(rows)}</table>'
            + (f"<p>Against the other runs of the same problem here (the same robot and parameters, metric "
               f"{mt.metric(v.config.spec.metric).label}, tasks and weights, horizon, barrier and fixed set):</p><ul>{against}</ul>"
               if against else ""))


def _rel(a, b) -> str:
    """a against b in words: "7.4 % lower"."""
    r = (a - b) / abs(b)
    return "the same" if abs(r) < 5e-4 else f"{abs(r):.1%} {'lower' if r < 0 else 'higher'}"


def _same_problem(a, b) -> bool:
    """Two runs whose L values compare: one robot with the same parameters (control ones too), one spec."""
    ca, cb = a.config, b.config
    return (ca.robot.name == cb.robot.name and ca.robot.names == cb.robot.names and ca.spec == cb.spec
            and set(ca.fixed) == set(cb.fixed))


def _configuration(run) -> str:
    v = run["view"]
    cfg, spec = v.config, v.config.spec
    gait = v.problem.gait
    rows = [("robot", f"{cfg.robot.name} — {cfg.robot.description}" + (f" (robot file {cfg.robot.source})"
                                                                        if cfg.robot.source else "")),
            ("metric", mt.metric(spec.metric).label), ("initial design", cfg.init_name or "the robot's defaults"),
            ("free parameters", ", ".join(n for n in cfg.robot.names if n not in cfg.fixed)),
            ("fixed", ", ".join(cfg.fixed) or "none"),
            ("tasks (weights)", ", ".join(f"{t} ({w:g})" for t, w in zip(v.problem.names, v.problem.weights))),
            ("horizon", f"{spec.steps} steps of {tk.H * 1e3:g} ms ({spec.steps * tk.H:.2f} s) per task"),
            ("gait", f"stride {gait.stride_period:g} s, swing height {gait.swing_height * 1e3:g} mm, "
                     f"Raibert gain {gait.raibert_gain:g}"),
            ("barrier", f"κ threshold {spec.cond_threshold:g}, weight {spec.barrier_weight:g}" if spec.barrier else "off"),
            ("optimizer", ", ".join(f"{k} {val}" for k, val in vars(cfg.options).items()))]
    body = "".join(f"<tr><th>{_e(k)}</th><td>{_e(val)}</td></tr>" for k, val in rows)
    return f"<h3>{_e(v.name)}</h3><table>{body}</table>"


def _comparison(runs) -> str:
    """Table II side by side: for every run, initial → optimized (or best so far) and the change."""
    head = "".join(f'<th colspan="2">{_e(r["view"].name)}: {_e(r["comparison"]["labels"][0])} → '
                   f'{_e(r["comparison"]["labels"][-1])}</th>' for r in runs)
    quantities = []
    for r in runs:
        for row in r["comparison"]["rows"]:
            if row["quantity"] not in quantities:
                quantities.append(row["quantity"])

    body = []
    for q in quantities:
        cells, own = [], False
        for r in runs:
            row = next((x for x in r["comparison"]["rows"] if x["quantity"] == q), None)
            if row is None:
                cells.append('<td></td><td></td>')
                continue
            own |= row.get("own", False)
            vals = row["values"]
            a = vals[0]
            b = vals[-1] if len(vals) > 1 else None
            if "metric" in row:
                ch = _change(a, b, mt.METRICS[row["metric"]].sense)
                cells.append(f'<td class="n">{_num(a)}</td><td class="n">{_num(b)}{ch}</td>')
            else:
                fixed = " (fixed)" if row["fixed"] else ""
                cells.append(f'<td class="n">{_num(a, row["unit"])}</td><td class="n">{_num(b, row["unit"])}{fixed}</td>')
        unit = next((x["unit"] for r in runs for x in r["comparison"]["rows"] if x["quantity"] == q), "")
        label = q if unit in ("m", "rad") else f"{q} ({unit})"
        body.append(f'<tr class="{"own" if own else ""}"><th>{_e(label)}</th>{"".join(cells)}</tr>')
    notes = []
    for r in runs:
        rel = r["comparison"]["journal_reproduced_rel"]
        if rel is not None:
            notes.append(f"{_e(r['view'].name)}: our simulator's {mt.metric(r['view'].config.spec.metric).label} of the "
                         f"optimized design equals the run's journal to {rel:.1e} (relative)")
        for d in r["designs"]:
            for task, cause in d.falls.items():
                notes.append(f"{_e(r['view'].name)}, {d.role} design, {task}: <b>fell in MuJoCo</b> ({_e(cause)}); "
                             f"its MuJoCo metrics are not weighted")
    return (f'<table><tr><th></th>{head}</tr>{"".join(body)}</table>'
            '<p class="note">Metrics are the weighted means over the run\'s tasks (with the run\'s weights), '
            + ", ".join(f"{m.label} in {m.unit}" for m in mt.METRICS.values()) + '; bold: the metric the run '
            'optimized. Green: better, red: worse. '
            'MuJoCo: the same planner and controller on the exported MJCF with soft contacts.</p>'
            + "".join(f'<p class="note">{n}</p>' for n in notes))


TRACKING_ROWS = (("height_error_max_m", "base height error, max (mm)", 1e3),
                 ("stride_speed_error_max_m_s", "stride speed error, max (m/s)", 1.0),
                 ("roll_pitch_max_deg", "|roll|, |pitch|, max (°)", 1.0),
                 ("stance_height_error_max_m", "stance foot off the ground, max (mm)", 1e3),
                 ("swing_penetration_max_m", "swing foot below the ground, max (mm)", 1e3),
                 ("loop_residual_max_m", "closed-chain gap, max (mm)", 1e3),
                 ("torque_max_Nm", "torque, max (N m)", 1.0))


def _tracking_table(run) -> str:
    """The tracking figures of every task, per design and engine (sim/tracking.py)."""
    cols = [(d, e) for d in run["designs"] for e in ("legopt", "MuJoCo") if d.tracking[e]]
    if not cols:
        return ""
    head = "".join(f"<th>{_e(d.role)}, {e}</th>" for d, e in cols)
    body = []
    for task in tk.names(run["view"].config.spec.tasks):
        body.append(f'<tr><th colspan="{len(cols) + 1}">{_e(task)}</th></tr>')
        for key, label, k in TRACKING_ROWS:
            vals = [d.tracking[e].get(task, {}).get(key) for d, e in cols]
            if all(v is None for v in vals):
                continue
            cells = "".join(f'<td class="n">{"—" if v is None else f"{v * k:.3g}"}</td>' for v in vals)
            body.append(f"<tr><td>{_e(label)}</td>{cells}</tr>")
        falls = [f"{d.role}: {d.falls[task]}" for d, e in cols if e == "MuJoCo" and task in d.falls]
        if falls:
            body.append(f'<tr><td>fell in MuJoCo</td><td colspan="{len(cols)}">{_e("; ".join(falls))}</td></tr>')
    return f"<table><tr><th></th>{head}</tr>{''.join(body)}</table>"


def _robustness(run, worlds) -> str:
    """Per disturbed world, each design's falls (which tasks) or its own metric's weighted value."""
    designs = [d for d in run["designs"] if d.worlds]
    if not designs:
        return ""
    view = run["view"]
    metric = mt.metric(view.config.spec.metric)
    names = view.problem.names
    head = "".join(f"<th>{_e(d.role)}</th>" for d in designs)
    body, falls = [], {d.role: 0 for d in designs}
    for w in ["nominal", *worlds]:
        cells = []
        for d in designs:
            runs = {t: ({"fell": t in d.falls, "metrics": d.metrics["MuJoCo"].get(t) or {}} if w == "nominal"
                        else d.worlds.get(t, {}).get(w)) for t in names}
            fell = [t for t, r in runs.items() if r is None or r["fell"]]
            falls[d.role] += len(fell)
            if fell:
                cells.append(f'<td class="worse">fell: {_e(", ".join(fell))}</td>')
            else:
                counted = mt.counted(names, view.problem.weights, view.problem.moving)[metric.name]
                vals = [runs[t]["metrics"].get(metric.name) for t, _ in counted]
                v = None if not counted or None in vals else sum(s * x for (_, s), x in zip(counted, vals))
                cells.append(f'<td class="n">{_num(v)}</td>')
        body.append(f"<tr><th>{_e(w)}</th>{''.join(cells)}</tr>")
    total = (len(worlds) + 1) * len(names)
    summary = "; ".join(f"{_e(r)}: {n} of {total} runs fell" for r, n in falls.items())
    return (f'<h3>{_e(view.name)}</h3><table><tr><th>world</th>{head}</tr>{"".join(body)}</table>'
            f'<p class="note">{summary}. A cell is the run\'s weighted {_e(metric.label)} ({_e(metric.unit)}) in that '
            f'world where every task stood, else the tasks that fell.</p>')


def _img(uri, alt: str, cls: str) -> str:
    return f'<img class="{cls}" alt="{_e(alt)}" src="{uri}">'


_VIEWER_JS = r"""
(function(){
const data = JSON.parse(document.getElementById('anim-data').textContent);
const runs = Object.keys(data);
const $ = id => document.getElementById(id);
const cv = $('anim-canvas'), g = cv.getContext('2d');
let yaw = -0.6, pitch = 0.35, frame = 0, playing = true, last = null, drag = null;
function fill(sel, items){ sel.innerHTML=''; items.forEach(x=>{const o=document.createElement('option');o.value=o.textContent=x;sel.appendChild(o);}); }
fill($('anim-run'), runs);
function tasks(){ return Object.keys(data[$('anim-run').value]); }
function clips(){ return data[$('anim-run').value][$('anim-task').value] || {}; }
function refreshTasks(){ fill($('anim-task'), tasks()); frame = 0; }
refreshTasks();
$('anim-run').onchange = refreshTasks; $('anim-task').onchange = ()=>{frame=0;};
$('anim-play').onclick = ()=>{ playing=!playing; $('anim-play').textContent = playing?'pause':'play'; };
const styles = {'initial':'#8a8a8a','optimized':'#1f6fb4'};
function shown(){
  const eng = $('anim-engine').value, c = clips(), out = [];
  ['initial','optimized'].forEach(role=>{ const k = role+'|'+eng; if (c[k] && c[k].points.length) out.push([role,c[k]]); });
  return out;
}
function nframes(){ return Math.max(1, ...shown().map(([r,c])=>c.points.length)); }
function project(p, cx, cy, s, tx){
  const x=(p[0]-tx)/1000, y=p[1]/1000, z=p[2]/1000;
  const u = x*Math.cos(yaw) - y*Math.sin(yaw), d = x*Math.sin(yaw) + y*Math.cos(yaw);
  return [cx + s*u, cy - s*(z*Math.cos(pitch) - d*Math.sin(pitch))];
}
function draw(){
  const list = shown(), W = cv.width, H = cv.height;
  g.clearRect(0,0,W,H); g.fillStyle='#fbfbfb'; g.fillRect(0,0,W,H);
  if (!list.length){ g.fillStyle='#555'; g.font='14px sans-serif'; g.fillText('no '+$('anim-engine').value+' record of this task', 20, 30); return; }
  const n = nframes(); frame = frame % n;
  // camera: follows the robots' mean trunk x; scale from the first frame's height
  let tx = 0, zmax = 0.1, cnt = 0;
  list.forEach(([r,c])=>{ const P = c.points[Math.min(frame, c.points.length-1)]; c.trunk.forEach(i=>{tx+=P[i][0];cnt++;}); c.points[0].forEach(p=>{zmax=Math.max(zmax,p[2]/1000);}); });
  tx /= cnt; const s = Math.min(W, H) / (3.2*zmax), cx = W/2, cy = H*0.72;
  // ground grid (0.1 m)
  g.strokeStyle = '#e2e2e2'; g.lineWidth = 1;
  const step = 100, x0 = Math.round(tx/step)*step;
  for (let k=-12;k<=12;k++){ const xa=x0+k*step;
    let a=project([xa,-1200,0],cx,cy,s,tx), b=project([xa,1200,0],cx,cy,s,tx); g.beginPath(); g.moveTo(...a); g.lineTo(...b); g.stroke();
    a=project([x0-1200,k*step,0],cx,cy,s,tx); b=project([x0+1200,k*step,0],cx,cy,s,tx); g.beginPath(); g.moveTo(...a); g.lineTo(...b); g.stroke(); }
  list.forEach(([role,c], idx)=>{
    const P = c.points[Math.min(frame, c.points.length-1)].map(p=>[p[0], p[1] + (idx - (list.length-1)/2)*700, p[2]]);
    const pr = P.map(p=>project(p,cx,cy,s,tx));
    g.strokeStyle = styles[role]; g.fillStyle = styles[role];
    g.globalAlpha = 0.25; g.beginPath(); c.trunk.forEach((i,j)=>{ j?g.lineTo(...pr[i]):g.moveTo(...pr[i]); }); g.closePath(); g.fill();
    g.globalAlpha = 1; g.lineWidth = 2.5; g.stroke();
    g.lineWidth = 2.2; c.segments.forEach(([a,b])=>{ g.beginPath(); g.moveTo(...pr[a]); g.lineTo(...pr[b]); g.stroke(); });
    c.feet.forEach(i=>{ g.beginPath(); g.arc(pr[i][0], pr[i][1], 3.5, 0, 2*Math.PI); g.fill(); });
    const ended = frame >= c.points.length ? ' (its record ends at t = ' + ((c.points.length-1)*(c.every||1)*%(h)s).toFixed(2) + ' s)' : '';
    g.font='13px sans-serif'; g.fillText(role + ended, pr[c.trunk[0]][0]-20, pr[c.trunk[0]][1]-30);
  });
  const every = list[0][1].every || 1;
  $('anim-time').textContent = 't = ' + (frame*every*%(h)s).toFixed(2) + ' s';
  $('anim-slider').max = n-1; $('anim-slider').value = frame;
}
$('anim-slider').oninput = e=>{ frame = +e.target.value; draw(); };
$('anim-engine').onchange = draw;
cv.onmousedown = e=>{ drag=[e.clientX,e.clientY,yaw,pitch]; };
window.onmouseup = ()=>{ drag=null; };
window.onmousemove = e=>{ if(!drag) return; yaw = drag[2] + (e.clientX-drag[0])*0.01; pitch = Math.max(-0.2, Math.min(1.4, drag[3] + (e.clientY-drag[1])*0.01)); draw(); };
function tick(ts){
  if (last===null) last = ts;
  const every = shown().length ? (shown()[0][1].every||1) : 1;
  if (playing && ts - last >= 1000*every*%(h)s){ frame = (frame+1) %% nframes(); last = ts; }
  draw(); requestAnimationFrame(tick);
}
draw(); document.body.dataset.animationReady = '1';
requestAnimationFrame(tick);
})();
"""


def _viewer(runs) -> str:
    data = {r["view"].name: r["animation"] for r in runs}
    payload = json.dumps(data, separators=(",", ":")).replace("</", "<\\/")
    engines = "".join(f"<option>{e}</option>" for e in ("legopt", "MuJoCo"))
    return f"""<div id="viewer"><div class="controls">run <select id="anim-run"></select> task <select id="anim-task"></select>
engine <select id="anim-engine">{engines}</select> <button id="anim-play">pause</button>
<input id="anim-slider" type="range" min="0" max="0" value="0"> <span id="anim-time"></span></div>
<canvas id="anim-canvas" width="1000" height="460"></canvas>
<p class="note">Grey: the initial design, blue: the optimized one (side by side, the same task and engine), drawn as
stick figures from the recorded joint angles by the robot's own kinematics; the trunk is the polygon of the hips, dots
are the feet. Drag to turn the view. legopt: our simulator; MuJoCo: the exported MJCF under the same controller.</p>
<script id="anim-data" type="application/json">{payload}</script>
<script>{_VIEWER_JS.replace('%(h)s', repr(tk.H)).replace('%%', '%')}</script></div>"""


def render(report: dict) -> str:
    runs = report["runs"]
    names = ", ".join(r["view"].name for r in runs)
    missing = [m for r in runs for m in r["missing"]]
    parts = [f"<h1>legopt report: {_e(names)}</h1>",
             f'<p class="note">legopt {__version__}, made {datetime.now(timezone.utc):%Y-%m-%d %H:%M} UTC in '
             f'{report["wall_s"]:.0f} s. Every figure on this page was computed from the run folders named above: the '
             f'designs were rolled out again in our simulator{" and in MuJoCo" if report["mujoco"] else ""}.</p>',
             '<section id="status"><h2>Status</h2>' + "".join(_status(r) + _starts(r, runs) for r in runs)
             + "".join(f'<p class="missing">{_e(m)}</p>' for m in missing) + "</section>",
             '<section id="configuration"><h2>Configuration</h2>' + "".join(_configuration(r) for r in runs) + "</section>",
             '<section id="comparison"><h2>Initial and optimized (Table II)</h2>' + _comparison(runs) + "</section>"]
    conv = "".join(_img(r["convergence"], f"convergence of {r['view'].name}", "figure") if r["convergence"] else
                   f'<p class="missing">{_e(r["view"].name)}: no iteration logged yet</p>' for r in runs)
    parts.append('<section id="convergence"><h2>Convergence</h2>' + conv +
                 '<p class="note">Per L-BFGS iteration: the objective L (the metric plus the closed-chain barrier), the '
                 'projected gradient in range-scaled variables (the stopping test), and the evaluations each took, '
                 'refused trial points (a chain that cannot close, a QP that failed, a foot that left the ground) in '
                 'red.</p></section>')
    legs = (_img(report["fig5"], "leg drawings", "figure") if report["fig5"] else
            '<p class="missing">no optimized design yet to draw</p>')
    parts.append('<section id="legs"><h2>Legs at the stance pose (Fig. 5)</h2>' + legs +
                 '<p class="note">Initial dashed grey, optimized solid blue, in the leg\'s sagittal plane, hip at the '
                 'origin.</p></section>')
    strides = "".join(_img(r["stride"], f"stride integrands of {r['view'].name}", "figure") if r["stride"] else
                      f'<p class="missing">{_e(r["view"].name)}: no whole NOMINAL TROT stride to show (the task is not '
                      f'in the run, its horizon ends before a stride, or the robot fell)</p>' for r in runs)
    parts.append('<section id="stride"><h2>One NOMINAL TROT stride (Fig. 6)</h2>' + strides +
                 '<p class="note">The integrands whose time means are '
                 + ", ".join(m.label for m in mt.METRICS.values() if m.integrand is not None)
                 + ', over the last whole stride at full speed; solid: our simulator, dotted: MuJoCo.</p></section>')
    track = "".join(f'<h3>{_e(r["view"].name)}</h3>' + _img(r["tracking_png"], f"tracking of {r['view'].name}", "figure")
                    + _tracking_table(r) for r in runs)
    parts.append('<section id="tracking"><h2>Tracking per task</h2>' + track +
                 '<p class="note">Base height and forward speed against the planner\'s reference (dashed), the larger '
                 'of |roll| and |pitch|, the worst stance foot\'s height off the ground, and the largest closed-chain '
                 'gap.</p></section>')
    worlds = report.get("worlds", [])
    robust = "".join(_robustness(r, worlds) for r in runs) if worlds else \
        '<p class="note">Not run: `legopt report … --scenarios standard` runs every design in disturbed worlds.</p>'
    parts.append('<section id="robustness"><h2>Robustness in disturbed MuJoCo worlds</h2>' + robust +
                 '<p class="note">Pushes, payloads, friction, the trunk\'s mass and a control delay that the controller '
                 'does not know of (validate/scenarios.py); "nominal" is the validation above.</p></section>')
    parts.append('<section id="animation"><h2>The robot moving</h2>' + _viewer(runs) + "</section>")
    return (f'<!DOCTYPE html><html lang="en"><head><meta charset="utf-8"><title>legopt report: {_e(names)}</title>'
            f'<meta name="viewport" content="width=device-width, initial-scale=1"><style>{_CSS}</style></head>'
            f'<body>{"".join(parts)}</body></html>\n')
