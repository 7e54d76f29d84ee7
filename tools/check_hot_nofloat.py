#!/usr/bin/env python3
"""The fixed-point firmware's hot path calls no float helper: a check of the
cross tier.

Runs the firmware tick program (bench/mcu/bench_tick.c, the app compiled as
the Cortex-M0 board image compiles it) on QEMU's microbit and reads which
functions executed between its marker calls, from QEMU's single-step
execution log (tools/bench_mcu.py counts the same windows): a tick is a
sample frame in (framing, CRC, E2E, guard, step) and the reply out, over
MAVLink and over CAN, TORQUE_PARTS included. Any soft-float or soft-double
helper of libgcc in any tick window fails the check, named with its count.

The parameters are floats on the wire and convert on their cold path (a
push, a commit, a telemetry frame): those are outside the windows.

  check_hot_nofloat.py ELF            0: no float helper in any tick
  check_hot_nofloat.py --expect-float ELF
                                      0 only when one is found (the
                                      negative control: the check must see
                                      a float operation put back)
"""

from __future__ import annotations

import argparse
import re
import sys
import tempfile
from collections import Counter
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import bench_mcu as B  # noqa: E402

# libgcc's soft-float and soft-double entry points (ARM EABI names and GCC's own)
FLOAT_HELPER = re.compile(
    r"^__aeabi_(f|d|[iul]*2[fd]|[fd]2)|^__(add|sub|mul|div|neg|cmp|eq|ne|lt|le|gt|ge|unord|fix|float|extend|trunc)[sdt]f"
)


def tick_windows(elf: Path) -> list[tuple[str, Counter[str]]]:
    """Each tick window of the program: (its path name, instructions by symbol)."""
    sm = B.SymbolMap(B.symbols(elf))
    with tempfile.TemporaryDirectory() as td:
        log = Path(td) / "exec.log"
        out = B.qemu("microbit", elf, ["-d", "exec,nochain", "-singlestep", "-D", str(log)])
        windows, _ = B.count_windows(log, sm)
    names = [m.group(2) for m in map(B.PATH_LINE.match, out.splitlines()) if m]
    if len(names) != len(windows):
        raise B.BenchError(f"{elf}: {len(names)} paths reported, {len(windows)} windows in the log")
    return [(n, w) for n, w in zip(names, windows, strict=True) if not n.endswith("_warmup")]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("elf", type=Path)
    ap.add_argument("--expect-float", action="store_true", help="the negative control: succeed only if one is found")
    a = ap.parse_args()
    try:
        wins = tick_windows(a.elf)
    except B.BenchError as e:
        print(f"check_hot_nofloat: {e}", file=sys.stderr)
        return 2
    if not wins:
        print(f"check_hot_nofloat: {a.elf}: no tick window", file=sys.stderr)
        return 2
    found = {n: {s: c for s, c in w.items() if FLOAT_HELPER.match(s)} for n, w in wins}
    found = {n: f for n, f in found.items() if f}
    for n, w in wins:
        f = found.get(n, {})
        what = ", ".join(f"{s} {c}" for s, c in sorted(f.items())) if f else "none"
        print(f"check_hot_nofloat: {a.elf.name} tick {n}: {sum(w.values())} instructions, float helpers: {what}")
    if a.expect_float:
        if not found:
            print("check_hot_nofloat: the negative control found no float helper: the check is broken")
            return 1
        print("check_hot_nofloat: negative control: the float operation put back is found, as it must be")
        return 0
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
