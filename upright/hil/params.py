"""The firmware's parameter table, read from its one source,
firmware/app/upr_params.def (the X-macro list the C code includes): name,
index, default, range, kind, unit and whether Theorem 1's check uses it."""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

from .._paths import SCHEMA_DIR, in_checkout

# the checkout's file, or the copy an installed package carries (setup.py)
DEF_FILE = in_checkout("firmware", "app", "upr_params.def") or SCHEMA_DIR / "upr_params.def"
_LINE = re.compile(
    r"^UPR_PARAM\(\s*(\w+)\s*,\s*([-+0-9.eE]+)f\s*,\s*([-+0-9.eE]+)f\s*,\s*([-+0-9.eE]+)f\s*,"
    r'\s*(REAL|INT)\s*,\s*"([^"]*)"\s*,\s*(GAINS|ROBOT|NONE)\s*,\s*"([^"]*)"\s*\)\s*$'
)


@dataclass(frozen=True)
class Param:
    index: int
    name: str
    default: float
    min: float
    max: float
    integer: bool
    unit: str
    theorem1: str  # GAINS, ROBOT or NONE
    text: str


@lru_cache(maxsize=1)
def table(path: str | None = None) -> tuple[Param, ...]:
    """Every parameter, in index order. A line that starts UPR_PARAM but does
    not parse is an error naming the line, not a silently shorter table."""
    out: list[Param] = []
    for n, line in enumerate(Path(path or DEF_FILE).read_text().splitlines(), 1):
        if not line.startswith("UPR_PARAM("):
            continue
        m = _LINE.match(line)
        if m is None:
            raise ValueError(f"{path or DEF_FILE}:{n}: not a UPR_PARAM(...) entry: {line!r}")
        name, d, lo, hi, kind, unit, th, text = m.groups()
        out.append(Param(len(out), name, float(d), float(lo), float(hi), kind == "INT", unit, th, text))
    return tuple(out)


def names() -> list[str]:
    return [p.name for p in table()]


def by_name(name: str) -> Param:
    for p in table():
        if p.name == name:
            return p
    raise KeyError(f"{name}: not a firmware parameter (known: {', '.join(names())})")
