#!/usr/bin/env python3
"""What the fuzz corpus reaches: run each coverage-built target over its
corpus (the seeds plus what the fuzzer kept), merge the profiles with
llvm-profdata, and require that every path below was executed at least
once, by its source line. A fuzzer that never reaches PARAM_SET, a command,
or one of the reject causes has not tested it, however long it ran.

usage: tools/fuzz_coverage.py BUILD_DIR   (after make test-fuzz: BUILD_DIR/fuzz/corpus_*)
Writes BUILD_DIR/fuzzcov/report.txt (llvm-cov report of firmware/app).
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

# (file, a substring of the line, what reaching it proves). Every line that
# contains the substring must have run.
REQUIRED = [
    ("firmware/app/upr_link_can.c", "ok = upr_app_param_set(app, upr_param_name(in.index), v, why);", "CAN PARAM_SET"),
    ("firmware/app/upr_link_mav.c", "if (!upr_app_param_set(app, id, m.param_value, why)) {", "MAVLink PARAM_SET"),
    ("firmware/app/upr_link_can.c", "upr_app_command(app, (upr_cmd_t)c.cmd, UPR_LINK_CAN);", "CAN COMMAND"),
    ("firmware/app/upr_link_mav.c", "upr_app_command(app, (upr_cmd_t)m.command, UPR_LINK_MAV);", "MAVLink COMMAND"),
    ("firmware/app/upr_command.c", "if (!upr_app_params_begin(app, why)) {", "PARAM_BEGIN"),
    ("firmware/app/upr_command.c", "const bool ok = upr_app_params_commit(app, why);", "PARAM_COMMIT"),
    (
        "firmware/app/upr_link_mav.c",
        "upr_app_sim_tick(app, (uint32_t)m.time_us, m.tick);",
        "UPR_SIM_TICK in sim-clock mode",
    ),
    (
        "firmware/app/upr_link_can.c",
        "upr_app_sim_tick(app, m.time_us, app->sim_tick + 1u);",
        "CAN SIM_TICK in sim-clock mode",
    ),
    ("firmware/app/upr_command.c", "set_state(app, UPR_STATE_ACTIVE, UPR_FAULT_NONE);", "ARM accepted: ACTIVE"),
    ("firmware/app/upr_link_can.c", "rej[UPR_REJ_UNKNOWN]++;", "reject: unknown id (CAN)"),
    ("firmware/app/upr_link_mav.c", "rej[UPR_REJ_UNKNOWN]++;", "reject: unknown id (MAVLink)"),
    ("firmware/app/upr_link_can.c", "rej[UPR_REJ_LENGTH]++;", "reject: length (CAN)"),
    ("firmware/app/upr_link_mav.c", "rej[UPR_REJ_LENGTH]++;", "reject: length (MAVLink)"),
    ("firmware/app/upr_link_can.c", "rej[st == UPR_E2E_ERROR ? UPR_REJ_CRC : UPR_REJ_SEQ]++;", "reject: CAN E2E"),
    ("firmware/app/upr_link_mav.c", "rej[UPR_REJ_CRC]++;", "reject: MAVLink CRC"),
    ("firmware/app/upr_link_mav.c", "rej[UPR_REJ_SEQ]++;", "reject: MAVLink sample sequence"),
    ("firmware/app/upr_state.c", "app->health.rej_range++;", "reject: sample out of range"),
    ("firmware/app/upr_state.c", "app->health.rej_glitch++;", "reject: encoder glitch"),
    ("firmware/app/upr_state.c", "app->health.rej_age++;", "reject: sample stale by its age"),
    ("firmware/app/upr_state.c", "app->health.stale_events++;", "a stuck loadcell: STALE"),
    ("firmware/app/upr_link_can.c", "upr_app_stale(app, was);", "a cell stuck on CAN's per-cell frames"),
    ("firmware/app/upr_state.c", "set_state(app, UPR_STATE_FAULT, UPR_FAULT_WATCHDOG);", "the watchdog"),
    ("firmware/app/upr_link_mav.c", "app->health.unhandled++; /* HEARTBEAT", "valid, unhandled MAVLink"),
    ("firmware/app/upr_e2e.c", "return UPR_E2E_REPEATED;", "E2E REPEATED"),
    (
        "firmware/app/upr_e2e.c",
        "return delta <= rx->max_delta ? UPR_E2E_OK_SOME_LOST : UPR_E2E_WRONG_SEQUENCE;",
        "E2E OK_SOME_LOST / WRONG_SEQUENCE",
    ),
    ("firmware/app/upr_e2e.c", "rx->invalid = true;", "an E2E channel made invalid"),
    ("firmware/app/upr_mav_frame.c", "/* the whole frame in this read: in place */", "a MAVLink frame read in place"),
    (
        "firmware/app/upr_mav_frame.c",
        "*result = frame_done(rx, rx->buf, status, msg, entry);",
        "a MAVLink frame buffered",
    ),
    ("firmware/app/upr_mav_frame.c", "*bad = true;", "MAVLink 2 incompatibility flags unknown"),
    ("firmware/app/upr_mav_frame.c", "status->flags |= MAVLINK_STATUS_FLAG_IN_MAVLINK1;", "a MAVLink 1 frame"),
    (
        "firmware/app/upr_mav_frame.c",
        "ok = mavlink_signature_check(status->signing, status->signing_streams, msg);",
        "a signed MAVLink frame's signature checked",
    ),
    ("firmware/app/upr_mav_frame.c", "r = MAVLINK_FRAMING_BAD_SIGNATURE; /* unsigned,", "unsigned, on a signing link"),
]


def tool(name: str) -> str:
    for cand in (name, f"{name}-14"):
        for d in os.environ.get("PATH", "").split(":"):
            if (Path(d) / cand).exists():
                return cand
    raise SystemExit(f"fuzz-coverage: {name} not found (Debian package llvm)")


def main() -> int:
    build = Path(sys.argv[1] if len(sys.argv) > 1 else ROOT / "build")
    cov = build / "fuzzcov"
    profiles = []
    for t in ("fuzz_can", "fuzz_mav"):
        corpus = build / "fuzz" / f"corpus_{t}"
        if not corpus.is_dir():
            corpus = ROOT / "firmware" / "fuzz" / "corpus" / t
        raw = cov / f"{t}.profraw"
        env = dict(os.environ, LLVM_PROFILE_FILE=str(raw))
        r = subprocess.run([str(cov / t), "-runs=0", str(corpus)], env=env, capture_output=True, text=True, timeout=600)
        if r.returncode != 0:
            print(r.stderr[-2000:])
            return 1
        profiles.append(str(raw))
    data = cov / "merged.profdata"
    subprocess.run([tool("llvm-profdata"), "merge", "-sparse", "-o", str(data), *profiles], check=True)
    objs = [str(cov / "fuzz_can"), "-object", str(cov / "fuzz_mav")]
    srcs = sorted(str(p) for p in (ROOT / "firmware" / "app").glob("*.c"))
    report = subprocess.run(
        [tool("llvm-cov"), "report", "-instr-profile", str(data), *objs, *srcs],
        capture_output=True,
        text=True,
        check=True,
    )
    (cov / "report.txt").write_text(report.stdout)
    counts: dict = {}  # resolved path -> {line: executions}
    for src in srcs:
        show = subprocess.run(
            [
                tool("llvm-cov"),
                "show",
                "-instr-profile",
                str(data),
                *objs,
                src,
                "-show-line-counts",
                "-use-color=false",
            ],
            capture_output=True,
            text=True,
            check=True,
        )
        per = counts.setdefault(str(Path(src).resolve()), {})
        for row in show.stdout.splitlines():
            parts = row.split("|", 2)
            if len(parts) < 3 or not parts[0].strip().isdigit():
                continue
            n = parts[1].strip().upper()
            if n:
                mult = {"K": 1e3, "M": 1e6, "G": 1e9}.get(n[-1], 1)
                per[int(parts[0])] = int(float(n.rstrip("KMG")) * mult)
    missed = []
    for rel, needle, what in REQUIRED:
        path = str((ROOT / rel).resolve())
        per = counts.get(path)
        lines = [i + 1 for i, s in enumerate((ROOT / rel).read_text().splitlines()) if needle in s]
        if per is None or not lines:
            missed.append(f"{what}: {rel} {'has no coverage data' if per is None else 'no longer has the line'}")
            continue
        for ln in lines:
            if per.get(ln, 0) == 0:
                missed.append(f"{what}: {rel}:{ln} never ran")
    total = [ln for ln in report.stdout.splitlines() if ln.startswith("TOTAL")]
    print("fuzz-coverage: firmware/app " + (total[0] if total else ""))
    if missed:
        for m in missed:
            print(f"fuzz-coverage: NOT REACHED {m}")
        return 1
    print(f"fuzz-coverage: all {len(REQUIRED)} required paths reached (report: {cov / 'report.txt'})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
