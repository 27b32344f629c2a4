"""The paper's Fig. 6: the SMAV, PQ and PZR integrands (metrics.py) over one NOMINAL TROT stride
of MuJoCo validation runs, one line per design."""

from __future__ import annotations

import csv
from pathlib import Path
from types import SimpleNamespace
from typing import Mapping

import jax.numpy as jnp
import numpy as np

from .. import metrics as mt
from ..control.planner import GaitConfig
from ..files import atomic
from ..sim.tasks import H
from ..validate.loop import ValidationResult
from ..validate.model import ValidationError


def stride_integrands(result: ValidationResult, gait: GaitConfig | None = None) -> dict:
    """Per-step integrands of every metric over the last whole stride of a MuJoCo validation run."""
    tr = result.traces
    return integrands_over_stride(tr.t, tr.u, tr.tau, result.actuated_dofs, result.gait if gait is None else gait,
                                  f"{result.robot}{' (it fell)' if result.fell else ''}")


def integrands_over_stride(t, u, tau, actuated_dofs, gait: GaitConfig, who: str = "the run") -> dict:
    """Per-step integrands of every metric over the last whole stride after the velocity ramp, of a
    record t, u, tau (MuJoCo's trace or our simulator's trajectory).

    Each metric is the time mean of its integrand (metrics.integrands). phase runs 0…1 over the
    stride, whose start is on the gait's grid (settle_time + n·stride_period), so designs line up.
    """
    t = np.asarray(t)
    first = gait.settle_time + gait.ramp_time  # trotting at the full speed from here on
    T = gait.stride_period
    # strides sit on the gait's grid [settle + nT, settle + (n+1)T); take the last one whose
    # samples were all simulated (samples i … j−1)
    n = int(np.floor((len(t) * H - gait.settle_time) / T + 1e-9)) - 1
    while n >= 0 and int(round((gait.settle_time + (n + 1) * T) / H)) > len(t):
        n -= 1
    start = gait.settle_time + n * T
    if n < 0 or start < first - 1e-9:
        raise ValidationError(f"{who}: no whole stride after t = {first:.2f} s in {len(t) * H:.2f} s simulated")
    i, j = int(round(start / H)), int(round((start + T) / H))
    rec = SimpleNamespace(u=jnp.asarray(np.asarray(u)[i:j]), tau=jnp.asarray(np.asarray(tau)[i:j]))
    parts = mt.integrands(rec, mt.Context(tuple(actuated_dofs), None, H))  # (the integrands need no mass)
    return {"t": t[i:j], "phase": (t[i:j] - start) / T, **{k: np.asarray(v) for k, v in parts.items()}}


def stride_figure(data: Mapping[str, dict], title: str = "NOMINAL TROT in MuJoCo, one stride"):
    """SMAV (log y), PQ, PZR integrands over one stride, one line per label (`integrands_over_stride`)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure  # no pyplot: no global backend is touched

    fig = Figure(figsize=(13, 3.8))
    FigureCanvasAgg(fig)
    shown = [m for m in mt.METRICS.values() if m.integrand is not None]  # the time means of an integrand
    axes = fig.subplots(1, len(shown))
    for ax, m in zip(axes, shown):
        for lab, s in data.items():
            ax.plot(s["phase"], s[m.name], label=lab, lw=1.3, ls=s.get("ls", "-"), color=s.get("color"))
        ax.set_title(f"{m.label} integrand [{m.unit}]", fontsize=10)
        ax.set_xlabel("stride phase")
        ax.grid(alpha=0.3)
    axes[0].set_yscale("log")
    axes[0].legend(fontsize=8)
    fig.suptitle(title)
    fig.tight_layout()
    return fig


def stride_plot(results_by_label: Mapping[str, ValidationResult], out_png,
                gait: GaitConfig | None = None) -> tuple[Path, Path]:
    """SMAV (log y), PQ, PZR integrands over one NOMINAL TROT stride, one line per design; PNG plus
    a CSV beside it (label, phase, t, smav, pq, pzr)."""
    out_png = Path(out_png)
    data = {lab: stride_integrands(r, gait) for lab, r in results_by_label.items()}
    fig = stride_figure(data)
    with atomic(out_png) as tmp:
        fig.savefig(tmp, dpi=130)
    out_csv = out_png.with_suffix(".csv")
    with atomic(out_csv) as tmp, open(tmp, "w", newline="") as f:
        w = csv.writer(f)
        names = [k for k, m in mt.METRICS.items() if m.integrand is not None]
        w.writerow(["label", "phase", "t", *names])
        for lab, s in data.items():
            for r in range(len(s["t"])):
                w.writerow([lab, f"{s['phase'][r]:.6f}", f"{s['t'][r]:.6f}"] + [f"{s[k][r]:.10g}" for k in names])
    return out_png, out_csv
