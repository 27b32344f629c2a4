"""Figures of a rollout."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def plot_trajectory(traj, joint_names, title: str, path) -> None:
    """Base height and forward velocity against their references, and the joint torques."""
    t = np.asarray(traj.t)
    fig, ax = plt.subplots(3, 1, figsize=(9, 8), sharex=True)
    ax[0].plot(t, np.asarray(traj.q[:, 2]), label="base height")
    ax[0].plot(t, np.asarray(traj.base_ref[:, 2]), "--", label="reference")
    ax[0].set_ylabel("z [m]")
    ax[1].plot(t, np.asarray(traj.u[:, 0]), label="forward velocity")
    ax[1].plot(t, np.asarray(traj.base_vel_ref[:, 0]), "--", label="reference")
    ax[1].set_ylabel("vx [m/s]")
    tau = np.asarray(traj.tau)
    for j in range(tau.shape[1]):
        ax[2].plot(t, tau[:, j], lw=0.8, label=joint_names[j])
    ax[2].set_ylabel("τ [N m]")
    ax[2].set_xlabel("t [s]")
    for a in ax[:2]:
        a.legend(loc="best", fontsize=8)
    ax[2].legend(loc="upper right", fontsize=6, ncol=4)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
