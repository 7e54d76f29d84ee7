"""Pictures of the rig from a trace, like the paper's Fig. 4: plate, foot,
body, and the ground reaction forces as arrows at toe and heel.

    python -m upright.rig.render trace.csv OUTDIR [--frames 6] [--gif rig.gif]

The trace needs columns t_s, theta_rad, plate_rad, f_toe_n, f_heel_n (the
harness's trace.csv has them). Poses are rebuilt from the geometry in the
rig config (default robot unless --config names a scenario file's robot).
"""

from __future__ import annotations

import argparse
import csv
import math
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.animation import FuncAnimation, PillowWriter  # noqa: E402

from .config import RigConfig  # noqa: E402

ARROW_M_PER_N = 0.02  # arrow length per newton


Trace = dict[str, list[float]]


def load_trace(path: str | Path) -> Trace:
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise ValueError(f"{path}: empty trace")
    need = ("t_s", "theta_rad", "plate_rad", "f_toe_n", "f_heel_n")
    for k in need:
        if k not in rows[0]:
            raise ValueError(f"{path}: column {k!r} missing (have {', '.join(rows[0])})")
    return {k: [float(r[k]) for r in rows] for k in need}


def pose(cfg: RigConfig, theta: float, plate: float) -> dict[str, Any]:
    """World geometry with the plate hinged at pivot_x and the foot flat on it."""
    r = cfg.robot
    px = cfg.plate.pivot_x_m
    c, s = math.cos(plate), math.sin(plate)

    def on_plate(x: float, y: float = 0.0) -> tuple[float, float]:  # plate-local (from the pivot) to world
        return (px + c * x - s * y, s * x + c * y)

    ax = -px
    ankle = on_plate(ax, r.ankle_height_m)
    toe = on_plate(ax + r.toe_m)
    heel = on_plate(ax - r.heel_m)
    body_angle = plate - theta  # world angle, counter-clockwise
    head = (ankle[0] - math.sin(body_angle) * r.body_height_m, ankle[1] + math.cos(body_angle) * r.body_height_m)
    com = (ankle[0] - math.sin(body_angle) * r.body_com_m, ankle[1] + math.cos(body_angle) * r.body_com_m)
    return {
        "plate": [on_plate(0.0), on_plate(cfg.plate.length_m)],
        "ankle": ankle,
        "toe": toe,
        "heel": heel,
        "head": head,
        "com": com,
        "normal": (-s, c),
    }


def draw(ax: Any, cfg: RigConfig, theta: float, plate: float, f_toe: float, f_heel: float, t: float) -> None:
    p = pose(cfg, theta, plate)
    ax.clear()
    ax.set_aspect("equal")
    ax.set_xlim(-0.4, 0.4)
    ax.set_ylim(-0.1, 0.7)
    ax.axis("off")
    (x0, y0), (x1, y1) = p["plate"]
    ax.plot([x0, x1], [y0, y1], color="0.4", lw=6, solid_capstyle="butt")
    ax.plot([p["heel"][0], p["toe"][0]], [p["heel"][1], p["toe"][1]], color="tab:blue", lw=5)
    ax.plot([p["ankle"][0], p["head"][0]], [p["ankle"][1], p["head"][1]], color="tab:orange", lw=4)
    ax.plot(*p["com"], "o", color="k", ms=9)
    ax.plot(*p["ankle"], "o", color="tab:red", ms=6)
    nx, ny = p["normal"]
    for pt, f, col, name in ((p["toe"], f_toe, "tab:green", "F_T"), (p["heel"], f_heel, "tab:purple", "F_H")):
        ln = ARROW_M_PER_N * f
        ax.annotate(
            "", xy=pt, xytext=(pt[0] - nx * ln, pt[1] - ny * ln), arrowprops={"arrowstyle": "->", "color": col, "lw": 2}
        )
        ax.text(pt[0] + 0.01, pt[1] - ny * ln - 0.02, f"{name} {f:.2f} N", color=col, fontsize=8)
    ax.set_title(f"t = {t:5.1f} s   plate {plate:+.3f} rad   theta {theta:+.3f} rad", fontsize=9)


def frames(trace: Trace, out_dir: str | Path, n: int = 6, cfg: RigConfig | None = None) -> list[Path]:
    cfg = cfg or RigConfig()
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    fig, ax = plt.subplots(figsize=(4, 4), dpi=100)
    paths = []
    m = len(trace["t_s"])
    for i in range(n):
        k = min(m - 1, round(i * (m - 1) / max(1, n - 1)))
        draw(
            ax,
            cfg,
            trace["theta_rad"][k],
            trace["plate_rad"][k],
            trace["f_toe_n"][k],
            trace["f_heel_n"][k],
            trace["t_s"][k],
        )
        p = out / f"rig_{i:02d}.png"
        fig.savefig(p)
        paths.append(p)
    plt.close(fig)
    return paths


def gif(trace: Trace, path: str | Path, fps: int = 10, speed: float = 4.0, cfg: RigConfig | None = None) -> Path:
    """An animated GIF at `speed` times real time."""
    cfg = cfg or RigConfig()
    t = trace["t_s"]
    dt = t[1] - t[0] if len(t) > 1 else 1.0
    stride = max(1, round(speed / fps / dt))
    idx = list(range(0, len(t), stride))
    fig, ax = plt.subplots(figsize=(4, 4), dpi=80)

    def upd(j: int) -> None:
        k = idx[j]
        draw(ax, cfg, trace["theta_rad"][k], trace["plate_rad"][k], trace["f_toe_n"][k], trace["f_heel_n"][k], t[k])

    anim = FuncAnimation(fig, upd, frames=len(idx))
    anim.save(str(path), writer=PillowWriter(fps=fps))
    plt.close(fig)
    return Path(path)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m upright.rig.render", description=__doc__.splitlines()[0])
    ap.add_argument("trace")
    ap.add_argument("out_dir")
    ap.add_argument("--frames", type=int, default=6)
    ap.add_argument("--gif", default=None, help="also write an animated GIF here")
    a = ap.parse_args(argv)
    tr = load_trace(a.trace)
    for p in frames(tr, a.out_dir, a.frames):
        print(p)
    if a.gif:
        print(gif(tr, a.gif))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
