"""The figures of the report: one panel set per claim, the run, its reference and its bounds."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np


# ---------------------------------------------------------------- figures
def _plt() -> Any:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def fig_runs(path: Path, title: str, panels: list[Any]) -> str:
    """panels: [(ylabel, [(t, y, label, style), ...]), ...]"""
    plt = _plt()
    fig, ax = plt.subplots(len(panels), 1, figsize=(7.5, 2.4 * len(panels) + 0.6), sharex=True, dpi=100, squeeze=False)
    for a, (ylabel, lines) in zip(ax[:, 0], panels, strict=True):
        for t, y, label, style in lines:
            a.plot(t, y, label=label, **style)
        a.set_ylabel(ylabel)
        a.grid(alpha=0.3)
        a.legend(fontsize=7, loc="best")
    ax[-1, 0].set_xlabel("time [s]")
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return path.name


# a line of a figure: (t, y, label, matplotlib style)
Line = tuple[np.ndarray, np.ndarray, str, dict[str, Any]]
K = {"color": "k", "lw": 1.2}
REF = {"color": "tab:orange", "lw": 1.0, "ls": "--"}
GREY = {"color": "0.6", "lw": 1.0, "ls": ":"}


def map_marks(
    a: Any, xs: np.ndarray, ys: np.ndarray, st: np.ndarray, predicted: np.ndarray, words: tuple[str, str]
) -> None:
    """A stability map's points: the rig's outcome (st, words for stable and
    not), and a square where it disagrees with the prediction."""
    a.scatter(xs[st], ys[st], marker="o", s=14, facecolors="none", edgecolors="tab:green", label=words[0])
    a.scatter(xs[~st], ys[~st], marker="x", s=14, color="tab:red", label=words[1])
    bad = st != predicted
    if bad.any():
        a.scatter(xs[bad], ys[bad], marker="s", s=50, facecolors="none", edgecolors="k", label="disagrees")
