"""upright: run the HIL harness.

upright run --config FILE.toml --out DIR [--set KEY=VALUE ...]
upright scenarios
upright report DIR
upright reproduce [--out DIR] [--quick] [--jobs N] [--defect KIND | --firmware] [--only ID ...]
upright tune --config FILE.toml [--margin M] [--step RAD] [--write OUT.toml] [--no-verify]
upright export DIR   (run.mcap from a run directory recorded without it)
"""

from __future__ import annotations

import argparse
import json
import logging
import signal
import sys
import tomllib
from pathlib import Path
from typing import Any

from . import scenario as scn


def _print_summary(s: dict[str, Any], out: Path) -> None:
    print(f"scenario   {s['scenario']}  ({s['dut']}, {s['transport'] or 'no link'}, {s['loop']}, {s['variant']})")
    fault = f"; DUT fault ({s['dut_fault']}) at {s['dut_fault_at_s']:.2f} s" if s.get("dut_fault") else ""
    print(
        f"result     {'PASSED' if s['passed'] else 'FAILED'}; fell: {s['fell']}"
        f"{' at %.2f s' % s['fell_at_s'] if s['fell'] else ''}{fault}; expected: {s['expect']}"
        f"{' at %.2f s (the reference model, +-25 %%)' % s['fall_expected_at_s'] if s.get('fall_expected_at_s') else ''} -> "
        f"{'as expected' if s['as_expected'] else 'NOT as expected'}"
    )
    lp = s.get("stability")
    if lp and lp.get("discrete_stable") is not None:
        print(
            f"model      Theorem 1 {'holds' if lp['theorem1_stable'] else 'fails'}; the sampled loop "
            f"({lp['delay_ticks']} ticks late) {'decays' if lp['discrete_stable'] else 'grows'}, "
            f"slowest mode {lp['slow_mode_per_s']:+.3f} 1/s"
            + ("" if lp["discrete_stable"] or s["expect"] != "stand" else "  (the scenario expects it to stand)")
        )
    print(f"ticks      {s['ticks']} ({s['real_time_factor']:.1f}x real time)" if s["real_time_factor"] else "")
    for p in s["phases"]:
        th = p["theta_final_rad"]
        fe = p["force_error_final_n"]
        print(
            f"phase      {p['t_start_s']:5.1f}-{p['t_end_s']:5.1f} s  plate {p['plate_rad']:+.3f} rad  "
            f"theta_final {'-' if th is None else f'{th:+.4f}'} rad  expected {p['theta_expected_rad']:+.4f} rad  "
            f"force error {'-' if fe is None else f'{fe:+.3f}'} N"
        )
    f = s["frames"]
    print(f"frames     sent {f['sent']}  received {f['received']}  rejected {f['rejected']}  lost {f['lost']}")
    if "realtime" in s:
        r = s["realtime"]
        print(
            f"realtime   deadline misses {r['deadline_misses']}; latency mean {r['latency_us']['mean']:.0f} us, "
            f"p99 {r['latency_us']['p99']:.0f} us; jitter p99 {r['jitter_us']['p99']:.0f} us"
        )
    print(f"summary    {out / 'summary.json'}")
    print(f"figure     {out / 'fig5.png'}")
    if (out / "run.mcap").exists():
        print(f"mcap       {out / 'run.mcap'}  (Foxglove, PlotJuggler: docs/foxglove.md)")


def _parse_set(items: list[Any]) -> dict[str, Any]:
    out = {}
    for it in items or []:
        if "=" not in it:
            raise scn.ScenarioError("--set", f"{it!r}: expected KEY=VALUE")
        k, v = it.split("=", 1)
        try:
            out[k] = tomllib.loads(f"v = {v}")["v"]
        except tomllib.TOMLDecodeError:
            out[k] = v
    return out


def _sweep(a: argparse.Namespace) -> int:
    from . import sweep

    try:
        if a.jobs < 1:
            raise sweep.SweepError("--jobs", "must be >= 1")
        varies = [sweep.parse_vary(v) for v in a.vary]
        s = sweep.sweep(
            a.config,
            varies,
            a.runs,
            a.seed,
            a.out,
            jobs=a.jobs,
            executor=a.executor,
            scheduler=a.scheduler,
            fixed=_parse_set(a.set),
        )
    except (sweep.SweepError, scn.ScenarioError) as e:
        print(f"upright sweep: {e}", file=sys.stderr)
        return 2
    print(
        f"sweep      {s['passed']}/{s['runs']} passed ({100 * s['pass_rate']:.1f} %), "
        f"{s['false_falls']} false fall detections, {s['runs_per_minute']:.0f} runs/min"
    )
    for f in s["failures"][:20]:
        print(
            f"failed     run {f['run']} ({f['outcome']}{': ' + f['error'] if f['error'] else ''}); replay: {f['replay']}"
        )
    print(f"summary    {Path(a.out) / 'summary.json'}")
    return 0 if s["passed"] == s["runs"] else 1


def _tune(a: argparse.Namespace) -> int:
    import tempfile

    from . import tune

    if not (0.0 <= a.margin < 10.0):
        print("upright tune: --margin must be in [0, 10)", file=sys.stderr)
        return 2
    if not (0.0 < a.step < 0.5):
        print("upright tune: --step must be in (0, 0.5) rad", file=sys.stderr)
        return 2
    try:
        sc = scn.load(a.config)
    except scn.ScenarioError as e:
        print(f"upright: bad scenario: {e}", file=sys.stderr)
        return 2
    try:
        best, own = tune.tune(sc, margin=a.margin, step_rad=a.step)
    except ValueError as e:
        print(f"upright tune: {e}", file=sys.stderr)
        return 1
    print("\n".join(tune.describe("tuned", best) + tune.describe("given", own)))
    print(f"speed-up  {tune.speedup(best, own)}")
    if not a.no_verify:
        with tempfile.TemporaryDirectory() as d:
            vt = tune.verify(sc, best, Path(d) / "tuned")
            vo = tune.verify(sc, own, Path(d) / "given")
        for name, v in (("tuned", vt), ("given", vo)):
            ph = "; ".join(tune.phase_line(p) for p in v["phases"])
            print(f"rig       {name}: {'passed' if v['passed'] else 'FAILED'}{', fell' if v['fell'] else ''}; {ph}")
        if not vt["passed"]:
            print("upright tune: the tuned gains failed on the rig", file=sys.stderr)
            return 1
    if a.write:
        tune.write_scenario(a.write, sc, a.config, best)
        print(f"written   {a.write}")
    return 0


def main(argv: list[str] | None = None) -> int:
    signal.signal(signal.SIGPIPE, signal.SIG_DFL)  # `upright scenarios | head` ends quietly
    ap = argparse.ArgumentParser(prog="upright", description="Upright HIL harness")
    ap.add_argument(
        "--log-level",
        default="info",
        choices=["debug", "info", "warning", "error"],
        help="what the harness logs on stderr (results go to stdout)",
    )
    sub = ap.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("run", help="run a scenario")
    r.add_argument("--config", required=True, help="scenario TOML file, or the name of a shipped scenario")
    r.add_argument("--out", required=True, help="output directory")
    r.add_argument("--set", action="append", metavar="KEY=VALUE", help='override a key, e.g. dut.kind="sil"')
    r.add_argument("--no-progress", action="store_true")
    r.add_argument("--no-mcap", action="store_true", help="no run.mcap (the trace, frames, events and 3-D scene)")
    r.add_argument(
        "--live",
        nargs="?",
        const="127.0.0.1:8765",
        metavar="HOST:PORT",
        help="serve run.mcap's channels over Foxglove's WebSocket protocol while the run goes (127.0.0.1:8765)",
    )
    sub.add_parser("scenarios", help="list the shipped scenarios")
    rep = sub.add_parser("report", help="re-plot a run directory")
    rep.add_argument("dir")
    ex = sub.add_parser("export", help="write run.mcap from a run directory recorded without it")
    ex.add_argument("dir")
    rp = sub.add_parser("reproduce", help="every claim of the paper on the simulated bench, with its report")
    rp.add_argument("--out", default="out/reproduction", help="output directory (report.md, figures, results.json)")
    rp.add_argument("--quick", action="store_true", help="coarser grids and fewer sweep points (what make test runs)")
    rp.add_argument("--jobs", type=int, default=None, help="worker processes (default: one per core)")
    rp.add_argument(
        "--defect",
        default="none",
        choices=["none", "zero_torque", "flip_kf", "frozen_integrator"],
        help="a negative control: run every claim with a broken controller",
    )
    rp.add_argument(
        "--firmware",
        action="store_true",
        help="run every simulation on the firmware in-process (the node every board runs), not the bare library",
    )
    rp.add_argument("--only", nargs="+", metavar="ID", help="only these claims (their numbers)")
    tu = sub.add_parser(
        "tune", help="gains for the loop as it runs (discrete check), with Theorem 1 margins, verified on the rig"
    )
    tu.add_argument(
        "--config", required=True, help="scenario TOML (its robot, limits and experiment), or a shipped name"
    )
    tu.add_argument("--margin", type=float, default=0.25, help="least relative margin on each of (18), (19), (20)")
    tu.add_argument("--step", type=float, default=0.05, help="design disturbance: a step off upright, rad")
    tu.add_argument("--write", metavar="OUT.toml", help="write a scenario file with the tuned gains")
    tu.add_argument("--no-verify", action="store_true", help="skip the check on the Box2D rig")
    sw = sub.add_parser("sweep", help="seeded Monte Carlo over robot and bench variation")
    sw.add_argument("--config", required=True, help="scenario TOML file, or the name of a shipped scenario")
    sw.add_argument(
        "--vary",
        action="append",
        default=[],
        metavar="KEY=RANGE",
        help="a key and its range: +-P%% (relative), +-X (absolute) or LO:HI; repeatable",
    )
    sw.add_argument("--runs", type=int, default=100)
    sw.add_argument("--seed", type=int, default=1, help="the sweep's seed: each run's follows from it")
    sw.add_argument("--jobs", type=int, default=1, help="worker processes (or Dask workers)")
    sw.add_argument("--executor", default="process", choices=["process", "dask"])
    sw.add_argument(
        "--scheduler", default=None, metavar="HOST:PORT", help="a Dask scheduler (default: a LocalCluster on 127.0.0.1)"
    )
    sw.add_argument("--set", action="append", metavar="KEY=VALUE", help="a key set the same in every run")
    sw.add_argument("--out", required=True, help="output directory (runs.csv, summary.json, sweep.png)")
    so = sub.add_parser("soak", help="the SIL firmware for a long time under random faults")
    so.add_argument("--seconds", type=float, default=3600.0, help="simulated seconds (at most 3600)")
    so.add_argument("--seed", type=int, default=1)
    so.add_argument("--out", required=True)
    so.add_argument("--mcap", action="store_true", help="write run.mcap too (slow at the end of a long soak)")
    a = ap.parse_args(argv)
    logging.basicConfig(
        level=getattr(logging, a.log_level.upper()),
        format="%(message)s" if a.log_level != "debug" else "%(levelname)s %(name)s: %(message)s",
    )

    if a.cmd == "soak":
        from . import soak

        try:
            v = soak.soak(a.seconds, a.seed, a.out, mcap=a.mcap)
        except scn.ScenarioError as e:
            print(f"upright soak: {e}", file=sys.stderr)
            return 2
        print(
            f"soak       {v['seconds']:g} s, {v['faults']} faults ({v['faults_failed']} failed), "
            f"{v['unexplained_resets']} resets, integrator drift {v['integrator_drift_nm']:.4f} N m, "
            f"RSS high-water growth {v['hwm_growth_kb_after_1min']} kB: {'passed' if v['passed'] else 'FAILED'}"
        )
        print(f"record     {Path(a.out) / 'soak.json'}")
        return 0 if v["passed"] else 1
    if a.cmd == "sweep":
        return _sweep(a)
    if a.cmd == "scenarios":
        for p in scn.shipped():
            print(f"{p.stem:28s} {scn.resolve(scn.load(p)).run.description}")
        return 0
    if a.cmd == "reproduce":
        from . import reproduce

        if a.jobs is not None and a.jobs < 1:
            print("upright reproduce: --jobs must be >= 1", file=sys.stderr)
            return 2
        if a.firmware and a.defect != "none":
            print(
                "upright reproduce: --defect builds a broken controller on the bare library: not with --firmware",
                file=sys.stderr,
            )
            return 2
        rs = reproduce.run_claims(
            Path(a.out), quick=a.quick, jobs=a.jobs, defect=a.defect, only=a.only, firmware=a.firmware
        )
        for c in rs["claims"]:
            print(f"claim {c['id']:>2}  {'passed' if c['passed'] else 'FAILED'}  {c['title']}")
            for k in c["checks"]:
                if not k["passed"]:
                    print(f"          failed: {k['name']}: expected {k['expected']}, measured {k['measured']}")
        ok, bad = reproduce.verdict(rs)
        for b in bad:
            print(f"upright reproduce: {b}", file=sys.stderr)
        print(f"report     {Path(a.out) / 'report.md'}  ({rs['wall_s']:.0f} s)")
        return 0 if ok else 1
    if a.cmd == "tune":
        return _tune(a)
    if a.cmd == "export":
        from .record import export

        try:
            print(f"mcap       {export(Path(a.dir))}")
        except (OSError, ValueError, KeyError) as e:
            print(f"upright export: {e}", file=sys.stderr)
            return 2
        return 0
    if a.cmd == "report":
        from .report import fig5

        d = Path(a.dir)
        if not (d / "trace.csv").exists():
            print(f"upright report: {d}/trace.csv not found", file=sys.stderr)
            return 2
        print(fig5(d))
        return 0
    out = Path(a.out)
    live = None
    if a.live is not None:
        from .live import parse_address

        try:
            live = parse_address(a.live)
        except ValueError as e:
            print(f"upright: {e}", file=sys.stderr)
            return 2
        if a.no_mcap:
            print("upright: --live serves run.mcap's channels: it cannot go with --no-mcap", file=sys.stderr)
            return 2
    try:
        sc = scn.load(a.config, _parse_set(a.set))
    except scn.ScenarioError as e:
        print(f"upright: bad scenario: {e}", file=sys.stderr)
        _aborted_record(out, "config", str(e), key=e.key)
        return 2
    signal.signal(signal.SIGTERM, lambda *_: (_ for _ in ()).throw(KeyboardInterrupt()))
    from .transports import LinkError

    try:
        from .runner import run
    except Exception as e:  # a broken build (say, a stale binding) still leaves the run's record
        _aborted_record(out, "harness_error", f"{type(e).__name__}: {e}")
        raise
    try:
        summary = run(sc, out, progress=not a.no_progress, mcap=not a.no_mcap, live=live)
    except KeyboardInterrupt:  # before the run had its record (the runner writes one from then on)
        _aborted_record(out, "interrupted", "interrupted before the run began")
        return 130
    except LinkError as e:
        print(f"upright: {e}", file=sys.stderr)
        print(f"summary    {out / 'summary.json'}")
        return 1
    _print_summary(summary, out)
    if summary["interrupted"]:
        return 130
    return 0 if summary["as_expected"] else 1


def _aborted_record(out: Path, reason: str, detail: str, key: str | None = None) -> None:
    """A run that never started still leaves summary.json saying why (written atomically)."""

    from .runner import write_atomic

    if (out / "summary.json").exists() and reason == "interrupted":
        return
    out.mkdir(parents=True, exist_ok=True)
    rec = {
        "outcome": "aborted",
        "abort_reason": reason,
        "abort_detail": detail,
        "key": key,
        "ticks": 0,
        "passed": False,
        "as_expected": False,
        "interrupted": reason == "interrupted",
    }
    write_atomic(out / "summary.json", json.dumps(rec, indent=2) + "\n")


if __name__ == "__main__":
    sys.exit(main())
