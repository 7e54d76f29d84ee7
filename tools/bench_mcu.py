#!/usr/bin/env python3
"""Benchmark (not a test): executed instructions and stack per control step
on real instruction sets, by emulation.

Runs bench/mcu's bare-metal program (build/bench_mcu/bench_{m4,m0}.elf, made
by `make bench-mcu`) on QEMU's mps2-an386 (Cortex-M4F) and microbit
(Cortex-M0, ARMv6-M like the M0+), and counts:

  * instructions per call, from QEMU's single-step execution log
    (-d exec,nochain -singlestep: one line per executed instruction), between
    the program's marker calls; every instruction outside the harness's own
    functions counts, so libgcc helpers are included, and split by symbol;
  * the same region once more by a second method, SysTick under
    -icount shift=0 (one instruction per nanosecond of guest time), over a
    loop of nominal fixed-point steps: the two must agree within one SysTick
    period, or the run fails;
  * stack bytes per call, measured by painting (the program reports it), and
    the static worst case from GCC's -fcallgraph-info=su call graph.

Prints a table and, with --json, writes the figures as JSON.
"""

from __future__ import annotations

import argparse
import json
import re
import subprocess
import sys
import tempfile
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
BUILD = ROOT / "build" / "bench_mcu"

# machine, core label, SysTick clock of the processor in QEMU 7.2
CORES = {
    "m4": {"machine": "mps2-an386", "core": "Cortex-M4F (ARMv7E-M)", "clock_hz": 25_000_000},
    "m0": {"machine": "microbit", "core": "Cortex-M0 (ARMv6-M; code built for the M0+)", "clock_hz": 16_000_000},
}
# left out of every count: the harness, and the tick program's stub HAL
HARNESS = re.compile(r"^(bench_|main$|Reset_Handler$|upr_hal_)")
TRACE = re.compile(r"\[[0-9a-f]+/([0-9a-f]+)/")
PATH_LINE = re.compile(r"^upr-bench path (\S+) (\S+) flags=([0-9a-f]+) want=([0-9a-f]+) stack=(\d+)( MISMATCH)?$")
LOOP_LINE = re.compile(r"^upr-bench loop (\S+) (\S+) n=(\d+) ticks=(\d+)$")
TIMEOUT_S = 120


class BenchError(RuntimeError):
    pass


def symbols(elf: Path) -> list[tuple[int, int, str]]:
    out = subprocess.run(
        ["arm-none-eabi-nm", "-S", "--defined-only", str(elf)], capture_output=True, text=True, check=True
    ).stdout
    syms = []
    for line in out.splitlines():
        p = line.split()
        if len(p) == 4 and p[2] in ("t", "T"):
            syms.append((int(p[0], 16) & ~1, int(p[1], 16), p[3]))
    return sorted(syms)


class SymbolMap:
    def __init__(self, syms: list[tuple[int, int, str]]):
        self._syms = syms
        self._cache: dict[int, str] = {}
        self.addr = {n: a for a, _, n in syms}

    def name(self, pc: int) -> str:
        n = self._cache.get(pc)
        if n is None:
            n = "?"
            for a, s, nm in self._syms:
                if a <= pc < a + s:
                    n = nm
                    break
            self._cache[pc] = n
        return n


def qemu(machine: str, elf: Path, extra: list[str]) -> str:
    cmd = [
        "qemu-system-arm",
        "-M",
        machine,
        "-nographic",
        "-monitor",
        "none",
        "-serial",
        "none",
        "-semihosting-config",
        "enable=on,target=native",
        "-kernel",
        str(elf),
        *extra,
    ]
    try:
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=TIMEOUT_S)
    except subprocess.TimeoutExpired as e:
        raise BenchError(f"{machine}: QEMU did not finish within {TIMEOUT_S} s") from e
    text = r.stdout + r.stderr  # QEMU writes the semihosting console to either, by version
    if r.returncode != 0 or "upr-bench done" not in text:
        raise BenchError(f"{machine}: the benchmark program failed (rc {r.returncode}):\n{text}")
    return text


def count_windows(log: Path, sm: SymbolMap) -> tuple[list[Counter[str]], int]:
    """Per marker window, the instructions by symbol (harness left out), and
    the loop window's count of every instruction."""
    begin, end = sm.addr["bench_mark_begin"], sm.addr["bench_mark_end"]
    lbegin, lend = sm.addr.get("bench_loop_begin", -1), sm.addr.get("bench_loop_end", -1)
    windows: list[Counter[str]] = []
    cur: Counter[str] | None = None
    loop_n = -1
    in_loop = False
    with open(log, encoding="ascii", errors="replace") as f:
        for line in f:
            m = TRACE.search(line)
            if m is None:
                continue
            pc = int(m.group(1), 16)
            if pc == end and cur is not None:
                windows.append(cur)
                cur = None
            elif pc == lend and in_loop:
                in_loop = False
            if cur is not None:
                n = sm.name(pc)
                if not HARNESS.match(n):
                    cur[n] += 1
            if in_loop:
                loop_n += 1
            if pc == begin:
                cur = Counter()
            elif pc == lbegin:
                in_loop, loop_n = True, 0
    return windows, loop_n


INDIRECT = "__indirect_call"


def link_ops() -> set[str]:
    """Every function a link puts in its upr_link_ops_t table: the targets of
    the firmware core's indirect calls, read from the tables themselves."""
    names: set[str] = set()
    for src in (ROOT / "firmware" / "app").glob("*.c"):
        for body in re.findall(r"upr_link_ops_t\s+\w+\s*=\s*\{(.*?)\};", src.read_text(), re.S):
            names |= {n for n in re.findall(r"=\s*(\w+)\s*,", body) if n != "NULL"}
    return names


def static_stack(ci_files: list[Path], roots: list[str]) -> dict[str, dict[str, object]]:
    """Worst stack depth from each root over GCC's call graph (.ci files):
    the largest sum of frames along any call chain. An indirect call is
    taken to reach the worst of the links' table entries (link_ops), the
    only function pointers the firmware calls on its own; functions without
    a frame size (libgcc helpers, other indirect calls) are listed as unknown."""
    frame: dict[str, int] = {}
    edges: dict[str, set[str]] = {}
    node_re = re.compile(r'node: \{ title: "([^"]+)" label: "[^"]*?\\n(?:[^"]*?\\n)?(\d+) bytes')
    edge_re = re.compile(r'edge: \{ sourcename: "([^"]+)" targetname: "([^"]+)"')
    for ci in ci_files:
        text = ci.read_text()
        for m in node_re.finditer(text):
            frame[m.group(1)] = int(m.group(2))
        for m in edge_re.finditer(text):
            edges.setdefault(m.group(1), set()).add(m.group(2))

    def short(n: str) -> str:
        return n.rsplit(":", 1)[-1]

    ops = link_ops()
    if INDIRECT in frame or any(INDIRECT in t for t in edges.values()):
        frame[INDIRECT] = 0
        edges[INDIRECT] = {k for k in frame if short(k) in ops}

    def worst(
        n: str, seen: frozenset[str], memo: dict[str, tuple[int, list[str]]], unknown: set[str]
    ) -> tuple[int, list[str]]:
        if n in memo:
            return memo[n]
        if n in seen:
            raise BenchError(f"recursion through {short(n)}: no static bound")
        best: tuple[int, list[str]] = (0, [])
        for t in edges.get(n, ()):
            if t not in frame:
                unknown.add(short(t))
                continue
            d, chain = worst(t, seen | {n}, memo, unknown)
            if d > best[0]:
                best = (d, chain)
        r = (frame.get(n, 0) + best[0], [short(n), *best[1]])
        memo[n] = r
        return r

    result: dict[str, dict[str, object]] = {}
    for root in roots:
        unknown: set[str] = set()
        key = next((k for k in frame if short(k) == root), None)
        if key is None:
            raise BenchError(f"no call graph node for {root}")
        depth, chain = worst(key, frozenset(), {}, unknown)
        result[root] = {"bytes": depth, "chain": chain, "unknown_callees": sorted(unknown)}
    return result


def run_program(key: str, program: str, stack_roots: list[str], ci_dirs: list[Path]) -> dict[str, object]:
    """One bare-metal program on one core: counts per marker window, and the
    SysTick cross-check when the program has a loop window."""
    spec = CORES[key]
    elf = BUILD / f"{program}_{key}.elf"
    if not elf.exists():
        raise BenchError(f"{elf} is missing: run `make bench-mcu` first")
    sm = SymbolMap(symbols(elf))
    with tempfile.TemporaryDirectory() as td:
        log = Path(td) / "exec.log"
        out = qemu(spec["machine"], elf, ["-d", "exec,nochain", "-singlestep", "-D", str(log)])
        windows, loop_insns = count_windows(log, sm)
    paths = []
    for line in out.splitlines():
        m = PATH_LINE.match(line)
        if m:
            if m.group(6):
                raise BenchError(
                    f"{key}: path {m.group(1)}/{m.group(2)} returned flags {m.group(3)}, "
                    f"not {m.group(4)}: it is not the path it names"
                )
            paths.append((m.group(1), m.group(2), int(m.group(3), 16), int(m.group(5))))
    if len(paths) != len(windows):
        raise BenchError(f"{key}: {len(paths)} paths reported but {len(windows)} marker windows in the log")
    res: dict[str, object] = {"machine": spec["machine"], "core": spec["core"], "paths": {}}
    for (variant, name, flags, stack), win in zip(paths, windows, strict=True):
        if name.endswith("_warmup"):
            continue
        res["paths"].setdefault(variant, {})[name] = {  # type: ignore[union-attr]
            "instructions": sum(win.values()),
            "stack_bytes": stack,
            "flags": flags,
            "by_symbol": dict(win.most_common(8)),
        }
    cis = sorted(ci for d in ci_dirs for ci in d.glob("*.ci"))
    if cis and stack_roots:
        res["static_stack"] = static_stack(cis, stack_roots)
    if loop_insns >= 0:
        # the second method, on its own run: SysTick under -icount shift=0
        out2 = qemu(spec["machine"], elf, ["-icount", "shift=0,align=off,sleep=off"])
        lm = next((LOOP_LINE.match(ln) for ln in out2.splitlines() if LOOP_LINE.match(ln)), None)
        if lm is None:
            raise BenchError(f"{key}: no loop line in the icount run")
        ticks = int(lm.group(4))
        ns_per_tick = 1e9 / float(spec["clock_hz"])
        by_systick = ticks * ns_per_tick
        if abs(by_systick - loop_insns) > ns_per_tick + 2:
            raise BenchError(
                f"{key}: the two counting methods disagree: {loop_insns} instructions in the log, "
                f"{by_systick:.0f} by SysTick ({ticks} ticks)"
            )
        res["cross_check"] = {
            "what": f"{int(lm.group(3))} nominal fixed-point steps, loop included",
            "log_instructions": loop_insns,
            "systick_ticks": ticks,
            "systick_instructions": round(by_systick),
            "resolution_instructions": ns_per_tick,
        }
    return res


def run_core(key: str) -> dict[str, object]:
    """The step program, and the firmware tick program, on one core."""
    res = run_program(key, "bench", ["upr_controller_step_q", "upr_controller_step_f32"], [BUILD / key / "lib"])
    tick = run_program(
        key, "tick", ["upr_link_can_rx", "upr_link_mav_rx", "upr_app_poll"], [BUILD / key / "lib", BUILD / key / "fw"]
    )
    res["paths"].update(tick["paths"])  # type: ignore[union-attr]
    res["tick_static_stack"] = tick.get("static_stack", {})
    return res


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--json", type=Path, help="write the figures here")
    ap.add_argument("--cores", default="m4,m0", help="comma-separated: m4, m0")
    args = ap.parse_args()
    results: dict[str, object] = {}
    try:
        for key in args.cores.split(","):
            results[key] = run_core(key)
    except BenchError as e:
        print(f"bench-mcu: {e}", file=sys.stderr)
        return 1
    for r in results.values():
        assert isinstance(r, dict)
        print(f"instructions per call, {r['core']} on QEMU {r['machine']} (stack bytes measured):")
        for variant, paths in r["paths"].items():
            cells = ", ".join(f"{n} {p['instructions']} ({p['stack_bytes']} B)" for n, p in paths.items())
            print(f"  {variant:8s} {cells}")
        for root, st in {**r.get("static_stack", {}), **r.get("tick_static_stack", {})}.items():
            unknown = st["unknown_callees"]
            print(
                f"  static stack bound of {root}: {st['bytes']} B via {' > '.join(st['chain'])}"
                + (f" (+ {len(unknown)} callees without a frame size: libgcc, libc, indirect)" if unknown else "")
            )
        cc = r["cross_check"]
        print(
            f"  cross-check: {cc['log_instructions']} instructions in the log, "
            f"{cc['systick_instructions']} by SysTick/icount (resolution {cc['resolution_instructions']:.1f})"
        )
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(results, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
