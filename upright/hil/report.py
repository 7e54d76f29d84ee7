"""Reports in the form of the paper's figures: fig5.png with the three panels
of Fig. 5 (theta; tau, tau_theta and K_f tau_f; F_T and F_H), re-plottable
from a run directory with `upright report DIR`."""

from __future__ import annotations

import csv
import json
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def load(out_dir: Path) -> dict[str, Any]:
    with open(Path(out_dir) / "trace.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise ValueError(f"{out_dir}/trace.csv is empty")
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def fig5(out_dir: str | Path) -> Path:
    out = Path(out_dir)
    tr = load(out)
    summary = json.loads((out / "summary.json").read_text()) if (out / "summary.json").exists() else {}
    t = tr["t_s"]
    fig, ax = plt.subplots(3, 1, figsize=(7, 8), sharex=True, dpi=110)
    ax[0].plot(t, tr["theta_rad"], color="k", lw=1.2, label="θ (true)")
    ax[0].plot(t, tr["plate_rad"], color="0.6", lw=1, ls="--", label="plate angle")
    for ph in summary.get("phases", []):
        ax[0].hlines(ph["theta_expected_rad"], ph["t_start_s"], ph["t_end_s"], colors="tab:green", lw=2, alpha=0.5)
    ax[0].set_ylabel("(a) ankle angle θ [rad]")
    ax[0].legend(loc="upper right", fontsize=8)
    ax[1].plot(t, tr["tau_nm"], color="k", lw=1.2, label="τ")
    ax[1].plot(t, tr["tau_theta_nm"], color="tab:blue", lw=1, label="τ_θ")
    ax[1].plot(t, tr["tau_force_nm"], color="tab:red", lw=1, label="K_f τ_f")
    ax[1].set_ylabel("(b) controller output [N m]")
    ax[1].legend(loc="upper right", fontsize=8)
    ax[2].plot(t, tr["f_toe_n"], color="tab:green", lw=1, label="F_T")
    ax[2].plot(t, tr["f_heel_n"], color="tab:purple", lw=1, label="F_H")
    ax[2].set_ylabel("(c) ground reaction force [N]")
    ax[2].set_xlabel("time [s]")
    ax[2].legend(loc="upper right", fontsize=8)
    for a in ax:
        a.grid(alpha=0.3)
    title = summary.get("scenario", "")
    if summary:
        verdict = "passed" if summary.get("passed") else ("fell" if summary.get("fell") else "failed")
        title += f"  ({summary.get('dut')}, {summary.get('transport') or 'no link'}: {verdict})"
    fig.suptitle(f"Upright — Fig. 5 — {title}", fontsize=10)
    fig.tight_layout()
    p = out / "fig5.png"
    fig.savefig(p)
    plt.close(fig)
    return p
