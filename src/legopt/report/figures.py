"""The report's plots, as PNG bytes: convergence of a run, and tracking over time per task.

Records are `sim.record.Record`s of either engine (our simulator's rollout, MuJoCo's loop).
"""

from __future__ import annotations

import io

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure  # no pyplot: no global backend is touched

from ..sim.tracking import roll_pitch_deg

# a design × engine's line style, the same in every plot of the report
STYLE = {("initial", "legopt"): dict(color="0.55", ls="-"), ("initial", "MuJoCo"): dict(color="0.55", ls=":"),
         ("optimized", "legopt"): dict(color="C0", ls="-"), ("optimized", "MuJoCo"): dict(color="C3", ls=":")}


def png(fig: Figure, dpi: int = 110) -> bytes:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi)
    return buf.getvalue()


def _figure(w, h, rows=1, cols=1, **kw):
    fig = Figure(figsize=(w, h))
    FigureCanvasAgg(fig)
    return fig, fig.subplots(rows, cols, squeeze=False, **kw)


def convergence(iterations, title: str) -> bytes:
    """Objective, projected gradient and refused trial points per L-BFGS iteration."""
    fig, ax = _figure(11, 3.0, 1, 3)
    ax = ax[0]
    k = [it["iter"] for it in iterations]
    ax[0].plot(k, [it["L"] for it in iterations], "o-", ms=3)
    ax[0].set_title("objective L", fontsize=10)
    pg = [max(it.get("projected_grad_scaled_inf") or 0.0, 1e-16) for it in iterations]
    ax[1].semilogy(k, pg, "o-", ms=3, color="C1")
    ax[1].set_title("projected gradient (scaled, ∞-norm)", fontsize=10)
    rejected = np.diff([0] + [it.get("rejected", 0) for it in iterations])
    evals = np.diff([0] + [it.get("evaluations", 0) for it in iterations])
    ax[2].bar(k, evals, color="0.8", label="evaluations")
    ax[2].bar(k, rejected, color="C3", label="refused trial points")
    ax[2].set_title("evaluations per iteration", fontsize=10)
    ax[2].legend(fontsize=8)
    for a in ax:
        a.set_xlabel("iteration")
        a.grid(alpha=0.3)
    fig.suptitle(title, fontsize=11)
    fig.tight_layout()
    return png(fig)


def _stance_height(rec):
    """Per step, the worst height of a stance foot above the ground it stood on at the start, mm."""
    z = np.asarray(rec.feet_pos)[..., 2]
    c = np.asarray(rec.contact) > 0.5
    return np.where(c, np.abs(z - z[:1]), 0.0).max(axis=-1) * 1e3


def tracking(records: dict, tasks, loops: bool) -> bytes:
    """One column per task: base height, forward speed, roll and pitch, stance feet (and loop gaps),
    one line per (design, engine) of `records[(design, engine)][task]`."""
    rows = ["base height (m)", "forward speed (m/s)", "|roll|, |pitch| (°)", "stance foot off ground (mm)"]
    rows += ["loop closure gap (mm)"] if loops else []
    fig, ax = _figure(3.4 * len(tasks), 1.9 * len(rows), len(rows), len(tasks), sharex="col")
    for j, task in enumerate(tasks):
        ref_drawn = False
        for key, per_task in records.items():
            rec = per_task.get(task)
            if rec is None or len(rec.t) == 0:
                continue
            st, lab = STYLE[key], " ".join(key)
            t = np.asarray(rec.t)
            if not ref_drawn:
                ax[0][j].plot(t, np.asarray(rec.base_ref)[:, 2], color="k", lw=0.8, ls="--", label="reference")
                ax[1][j].plot(t, np.asarray(rec.base_vel_ref)[:, 0], color="k", lw=0.8, ls="--")
                ref_drawn = True
            q = np.asarray(rec.q)
            ax[0][j].plot(t, q[:, 2], lw=1.1, label=lab, **st)
            ax[1][j].plot(t, np.asarray(rec.u)[:, 0], lw=0.9, **st)
            ax[2][j].plot(t, np.abs(roll_pitch_deg(q)).max(axis=1), lw=0.9, **st)
            ax[3][j].plot(t, _stance_height(rec), lw=0.9, **st)
            if loops:
                ax[4][j].plot(t, np.asarray(rec.loop_residual) * 1e3, lw=0.9, **st)
        ax[0][j].set_title(task, fontsize=10)
        ax[-1][j].set_xlabel("t (s)")
    for i, r in enumerate(rows):
        ax[i][0].set_ylabel(r, fontsize=8)
        for a in ax[i]:
            a.grid(alpha=0.3)
            a.tick_params(labelsize=7)
    ax[0][0].legend(fontsize=7)
    fig.tight_layout()
    return png(fig, 100)
