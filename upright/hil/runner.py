"""The HIL loop: the rig makes a sample, the transport carries it, the DUT
answers with a torque, the rig applies it.

  lockstep   the rig waits for the reply to each sample: deterministic, faster than real time
  realtime   a 1 kHz wall clock: the torque that has arrived by the next tick is applied;
             latency, jitter and deadline misses are recorded

A DUT that stops answering raises DutSilent (with the DUT's log tail), never hangs.

What a run leaves in its directory, on every exit path, a run that dies included:
  summary.json  written atomically: outcome (completed, fell, dut_fault, aborted), and
                for an aborted run abort_reason (dut_exited, link_error, silence,
                interrupted, harness_error, config) and its detail; passed, fell and
                when (and when the reference model said it would), ticks and the last
                tick's time, phases with the final and expected theta and the final
                integrand of (30), frames sent, received, rejected and lost, a DUT fault
                that is not a fall (the watchdog), the DUT's last status and messages,
                and for real-time runs latency, jitter and deadline misses
  trace.csv     streamed as the run goes: t, theta, theta_dot, tau, tau_theta, K_f tau_f,
                F_T, F_H, the plate angle, flags, state, contacts, the torque across the ankle
  bus.tlog      the link's frames (MAVLink), or bus.asc / bus.blf (CAN, python-can's
                formats), closed on every exit
  scenario.json the scenario as run, every key resolved
  fig5.png      the three panels of the paper's Fig. 5
  dut.log       the DUT's own output (SIL, PIL)
  run.mcap      all of it in one file for Foxglove and PlotJuggler (upright/hil/record/;
                `upright run --no-mcap` leaves it out)
A DUT process that exits is noticed at once, not after the silence timeout.
"""

from __future__ import annotations

import collections
import csv
import json
import math
import os
import sys
import time
from dataclasses import dataclass, field
from itertools import pairwise
from pathlib import Path
from typing import Any

import numpy as np

from upright import lib as upright_lib
from upright.rig.rig import Rig

from . import faults as fl
from . import proto
from .dut import Dut, make_dut, param_in_force
from .dut.base import restart_hook
from .scenario import Scenario, to_dict
from .transports import DutExited, LinkError, MavlinkTransport, Reply, Transport

FALL_FLAG = upright_lib.FLAGS["FALL"]
WATCHDOG_FLAG = proto.APP_FLAG_WATCHDOG  # from the dialect, as the firmware's
STATE_ACTIVE, STATE_FAULT = proto.STATE_ACTIVE, proto.STATE_FAULT


class DutSilent(LinkError):
    pass


class Trace:
    """The run's columns, kept in numpy blocks of CHUNK rows (14 doubles a
    tick: an hour's soak at 1 kHz is 400 MB, not the 2 GB of Python tuples)."""

    cols = (
        "t_s",
        "theta_rad",
        "theta_dot_radps",
        "tau_nm",
        "tau_theta_nm",
        "tau_force_nm",
        "f_toe_n",
        "f_heel_n",
        "plate_rad",
        "flags",
        "state",
        "toe_contact",
        "heel_contact",
        "tau_ankle_nm",
    )  # the torque across the ankle: the motor's (lagged, limited) plus a passive ankle's
    CHUNK = 65536

    def __init__(self) -> None:
        self._blocks: list[np.ndarray] = []
        self.n = 0

    def __len__(self) -> int:
        return self.n

    def add(self, *vals: float) -> None:
        i = self.n % self.CHUNK
        if i == 0:
            self._blocks.append(np.empty((self.CHUNK, len(self.cols))))
        self._blocks[-1][i] = vals
        self.n += 1

    def arrays(self) -> dict[str, np.ndarray]:
        """Every column as a float array."""
        a = np.concatenate(self._blocks)[: self.n] if self._blocks else np.empty((0, len(self.cols)))
        return {c: a[:, i] for i, c in enumerate(self.cols)}


def theta_expected(sc: Scenario, plate_rad: float) -> float:
    """Where the controller that runs rests for a plate angle and the
    scenario's constant force. With force feedback (K_f != 0), theta_f of
    eq. (9), from the library: the body's total force (gravity plus flow,
    world frame) expressed in the foot's frame gives alpha and beta of
    (7)-(8). With the PD law alone (K_f = 0) the body rests elsewhere, at
    theta_0 of (15): the rest point of the paper's model with that law
    (upright/hil/reference.py, the nonlinear form of (15))."""
    if sc.controller.kf == 0 and sc.robot.passive.kind == "none":
        from dataclasses import replace

        from . import reference

        plant, law = reference.from_scenario(sc)
        frozen = replace(plant, plate=((0.0, plate_rad),), plate_blend_s=0.0, ramp_s=0.0, pushes=())
        return float(reference.equilibrium(frozen, law)[0])
    m, g = sc.robot.body_mass_kg, sc.environment.gravity_mps2
    gx, gy = sc.environment.fx_n, sc.environment.fy_n - m * g
    c, s = math.cos(plate_rad), math.sin(plate_rad)
    x_f = gx * c + gy * s
    y_f = -gx * s + gy * c
    return upright_lib.theta_f(x_f / (m * g), -y_f / (m * g))


def phases(profile: list[Any], duration_s: float, min_s: float = 3.0) -> list[dict[str, float]]:
    """Stretches of constant plate angle lasting at least min_s."""
    pts = [(float(t), float(a)) for t, a in profile]
    if pts[0][0] > 0:
        pts.insert(0, (0.0, pts[0][1]))
    if pts[-1][0] < duration_s:
        pts.append((duration_s, pts[-1][1]))
    out: list[dict[str, float]] = []
    for (t0, a0), (t1, a1) in pairwise(pts):
        t1 = min(t1, duration_s)
        if a0 == a1 and t1 - t0 >= min_s:
            if out and out[-1]["t_end_s"] == t0 and out[-1]["plate_rad"] == a0:
                out[-1]["t_end_s"] = t1
            else:
                out.append({"t_start_s": t0, "t_end_s": t1, "plate_rad": a0})
    return out


def eq30_integrand(sc: Scenario, f_toe: np.ndarray, f_heel: np.ndarray, theta: np.ndarray | None = None) -> np.ndarray:
    """The integrand of (30) (or (16)) for these loads, computed by the library
    itself (upr_controller_error_f32) with the controller's idea of the robot."""
    md = sc.model()
    ctl = upright_lib.Controller(
        "float",
        toe_m=md["toe_m"],
        heel_m=md["heel_m"],
        foot_com_m=md["foot_com_m"],
        foot_mass_kg=md["foot_mass_kg"],
        gravity_mps2=sc.environment.gravity_mps2,
        compensate_asymmetry=sc.controller.compensate_asymmetry,
        **sc.options(),
    )
    th = np.zeros_like(f_toe) if theta is None else theta
    return np.array(
        [ctl.force_error(a, b, c) for a, b, c in zip(f_toe.tolist(), f_heel.tolist(), th.tolist(), strict=True)],
        dtype=float,
    )


FALL_TOL = 0.25  # a predicted fall happens within 25 % of the reference model's time


def predicted_fall_s(sc: Scenario) -> float | None:
    """When the paper's model (upright/hil/reference.py) says this scenario falls: a
    fall criterion checks the time, so that a dead controller, which falls
    at once, does not pass for one whose oscillation grows (violates_18)."""
    from . import reference

    plant, law = reference.from_scenario(sc)
    r = reference.simulate(
        plant, law, sc.scenario.duration_s, theta0=sc.scenario.theta0_rad, theta_limit=sc.controller.theta_limit_rad
    )
    return r.fell_at_s


class Progress:
    """The run's progress on stderr (tqdm): redrawn 4 times a second on a
    terminal, a line every 5 s in a log, nothing when disabled."""

    def __init__(self, total: int, enabled: bool, label: str):
        from tqdm import tqdm

        tty = sys.stderr.isatty()
        self.bar = tqdm(
            total=total,
            desc=label,
            unit="tick",
            disable=not enabled,
            file=sys.stderr,
            mininterval=0.25 if tty else 5.0,
            dynamic_ncols=tty,
            leave=True,
        )
        self.k = 0

    def update(self, k: int, force: bool = False) -> None:
        if k > self.k:
            self.bar.update(k - self.k)
            self.k = k
        if force:
            self.bar.close()


def _state(link: Transport, r: Reply) -> int:
    # MAVLink replies carry the state; over CAN it comes with STATUS frames
    return r.state if isinstance(link, MavlinkTransport) else int(link.status.get("state", r.state))


def _arm(dut: Dut, rig: Rig, sc: Scenario, timeout_s: float) -> int:
    """Send samples until the DUT answers, clear a FAULT left by an earlier
    session, ARM it, and wait for ACTIVE. The rig is held meanwhile (it does
    not step). Returns the next sample index."""
    link = dut.link
    assert link is not None  # a node's DUT has its link from the start
    s = rig.sample()
    idx = 0

    def exchange(t: float = timeout_s) -> Reply | None:
        nonlocal idx
        link.send_sample(idx, s.encoder_count, s.loadcell_counts)
        if link.sim_clock:
            link.send_tick()
        idx += 1
        return link.recv_reply(t)

    r = None
    for k in range(3):  # a node still synchronised to an earlier sender rejects the first frames once
        r = exchange(min(1.0, timeout_s) if k < 2 else timeout_s)
        if r is not None:
            break
    if r is None:
        raise DutSilent(f"the DUT did not answer the first samples within {timeout_s} s each")
    for k in range(40):
        state = _state(link, r)
        if state == STATE_ACTIVE:
            return idx
        if k % 5 == 0:
            link.command(proto.CMD_CLEAR_FAULT if state == STATE_FAULT else proto.CMD_ARM)
        r = exchange()
        if r is None:
            raise DutSilent(f"the DUT stopped answering while arming (timeout {timeout_s} s)")
    texts = "; ".join(link.texts[-3:]) or "no reason given"
    raise LinkError(f"the DUT did not become ACTIVE after ARM: {texts}")


@dataclass
class RunState:
    """What a run has gathered so far: enough to write its record on any exit."""

    sc: Scenario
    out: Path
    dt: float
    trace: "TraceWriter"
    fell: bool = False
    fell_t: float | None = None
    dut_fault: str | None = None
    interrupted: bool = False
    abort_reason: str | None = None  # dut_exited, link_error, silence, interrupted, harness_error
    abort_detail: str | None = None
    lat: list[Any] = field(default_factory=list)
    outstanding_max: int = 0  # most samples awaiting a reply at once (match_reply)
    jit: list[Any] = field(default_factory=list)
    misses: int = 0
    counters: dict[str, Any] = field(default_factory=lambda: {"sent": 0, "received": 0, "rejected": 0, "lost": 0})
    dut_status: dict[str, Any] = field(default_factory=dict)
    dut_health: dict[str, Any] = field(default_factory=dict)
    fault_causes: list[Any] = field(default_factory=list)
    fall_truth: dict[str, Any] | None = None
    dut_resets: int = 0
    fault_events: list[Any] = field(default_factory=list)
    texts: list[Any] = field(default_factory=list)
    t_wall0: float = field(default_factory=time.monotonic)
    loop_wall_s: float | None = None  # the tick loop alone, without setup, arming and teardown


class TraceWriter(Trace):
    """The trace, streamed to trace.csv as the run goes and flushed every
    flush_ticks rows (100 ms of simulated time), so a run that dies keeps
    it up to its last flushed tick; the rows stay in memory for the summary."""

    def __init__(self, path: Path, flush_ticks: int, recorder: Any = None) -> None:
        super().__init__()
        self.recorder = recorder  # run.mcap (upright/hil/record/): each row too, flushed with the csv
        self.f = open(path, "w", newline="")
        csv.writer(self.f).writerow(self.cols)
        self.flush_ticks = max(1, flush_ticks)
        self._formats: dict[tuple[type, ...], str] = {}

    def _format(self, kinds: tuple[type, ...]) -> str:
        """The row format for values of these types: a float as %.6g, anything
        else as its int (%d), as a csv writer would write the row (no field
        needs quoting; the excel dialect ends a row with CR LF)."""
        fmt = ",".join("%.6g" if issubclass(k, float) else "%d" for k in kinds) + "\r\n"
        self._formats[kinds] = fmt
        return fmt

    def add(self, *vals: float) -> None:
        super().add(*vals)
        kinds = tuple(map(type, vals))
        self.f.write((self._formats.get(kinds) or self._format(kinds)) % vals)
        if self.recorder is not None:
            self.recorder.tick(vals)
        if self.n % self.flush_ticks == 0:
            self.f.flush()
            if self.recorder is not None:
                self.recorder.flush()

    def close(self) -> None:
        if not self.f.closed:
            self.f.flush()
            os.fsync(self.f.fileno())
            self.f.close()


def _json_value(v: object) -> object:
    """numpy scalars and arrays as JSON: a summary must always be writable."""
    if isinstance(v, np.generic):
        return v.item()
    if isinstance(v, np.ndarray):
        return v.tolist()
    return str(v)


def write_atomic(path: Path, text: str) -> None:
    """Write a temporary file beside path, then rename: readers see the old
    file or the new one, never half of one."""
    tmp = path.with_name(f".{path.name}.tmp")
    with open(tmp, "w") as f:
        f.write(text)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


def run(
    sc: Scenario,
    out_dir: str | Path,
    progress: bool | None = None,
    realtime_stats: bool = True,
    figure: bool = True,
    arrays: dict[str, Any] | None = None,
    mcap: bool = True,
    live: tuple[str, int] | None = None,
) -> dict[str, Any]:
    """Run one scenario: setup, arm, loop, teardown, report. Writes
    scenario.json at once, streams trace.csv, and writes summary.json
    atomically on every exit, with its outcome and, for a run that ended
    early, abort_reason: dut_exited, link_error, silence, interrupted or
    harness_error. Ctrl-C returns the summary (interrupted); any other abort
    writes the record and re-raises. When arrays is a dict it receives the
    trace's columns as numpy arrays. mcap: write run.mcap as well
    (upright/hil/record/); live (HOST, PORT): serve its channels over
    Foxglove's WebSocket protocol while the run goes (upright/hil/live.py)."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    write_atomic(out / "scenario.json", json.dumps(to_dict(sc), indent=2, default=str) + "\n")
    cfg = sc.rig_config()
    dt = cfg.physics.dt_s
    recorder = None
    if mcap:
        from .record import Geometry, Recorder

        recorder = Recorder(out / "run.mcap", Trace.cols, Geometry.of(sc), dt)
    elif live is not None:
        raise ValueError("live: the live view serves run.mcap's channels: it needs mcap")
    if recorder is not None and live is not None:
        try:
            port = recorder.serve(*live)
        except BaseException:
            recorder.finish(out, None)
            raise
        print(f"live       ws://{live[0]}:{port}  (Foxglove: Open connection, Foxglove WebSocket)", file=sys.stderr)
    st = RunState(sc, out, dt, TraceWriter(out / "trace.csv", int(round(0.1 / dt)), recorder))
    error: BaseException | None = None
    try:
        rig = Rig(cfg, theta0_rad=sc.scenario.theta0_rad)
        with make_dut(sc, rig, out) as dut:
            try:
                idx = _arm(dut, rig, sc, sc.dut.timeout_s) if dut.needs_arming else 0
                t_loop = time.monotonic()
                try:
                    _loop(st, dut, rig, idx, progress)
                finally:
                    st.loop_wall_s = time.monotonic() - t_loop
            finally:
                _teardown(st, dut)
    except KeyboardInterrupt:
        st.interrupted, st.abort_reason = True, "interrupted"
    except DutExited as e:
        st.abort_reason, st.abort_detail, error = "dut_exited", str(e), e
    except DutSilent as e:
        st.abort_reason, st.abort_detail, error = "silence", str(e), e
    except LinkError as e:
        st.abort_reason, st.abort_detail, error = "link_error", str(e), e
    except Exception as e:  # the harness itself: keep the record, then let it surface
        st.abort_reason, st.abort_detail, error = "harness_error", f"{type(e).__name__}: {e}", e
    finally:
        st.trace.close()
        cols = st.trace.arrays()
        summary = _report(st, cols, realtime_stats)
        text = json.dumps(summary, indent=2, default=_json_value)
        write_atomic(out / "summary.json", text + "\n")
        if recorder is not None:
            from .record import state_changes

            recorder.finish(out, json.loads(text), state_changes(cols["t_s"], cols["state"]))  # as written
    if arrays is not None:
        arrays.update(cols)
    if error is not None:
        raise error
    if figure and len(st.trace):
        from .report import fig5

        fig5(out)
    return summary


def _recv_tick(dut: Dut, timeout_s: float) -> Reply | None:
    """The reply to the tick just sent to a sim-clock node. A tick whose frame
    was lost (a truncated frame before it swallows it) is sent again after
    50 ms; the node answers a repeated tick idempotently, and a reply to an
    older tick is skipped by its tick number."""
    link = dut.link
    assert link is not None and link.sim_clock  # UPR_SIM_TICK over MAVLink, SIM_TICK over CAN
    deadline = time.monotonic() + timeout_s
    while True:
        left = deadline - time.monotonic()
        if left <= 0:
            return None
        r = _recv(dut, min(0.05, left))
        if r is None:
            link.send_tick(again=True)
        elif r.tick == link.sim_ticks:
            return r


def _recv(dut: Dut, timeout_s: float) -> Reply | None:
    """A reply within timeout_s; a DUT process that has exited is noticed at
    once (the link is polled in slices and the process checked between)."""
    link = dut.link
    assert link is not None
    deadline = time.monotonic() + timeout_s
    while True:
        left = deadline - time.monotonic()
        r = link.recv_reply(min(left, 0.05) if left > 0 else 0.0)
        if r is not None:
            return r
        why = dut.exited()
        if why:
            raise DutExited(why)
        if left <= 0:
            return None


def _command_code(cmd: str | int) -> int:
    """An injector's command: "clear", "arm", or a test-hook code."""
    if cmd == "clear":
        return int(proto.CMD_CLEAR_FAULT)
    if cmd == "arm":
        return int(proto.CMD_ARM)
    if isinstance(cmd, int):
        return cmd
    raise ValueError(f"not a command: {cmd!r}")


REPLY_INDEX_SPAN = 16  # what every link's reply carries of its sample's index (CAN's TORQUE: 4 bits)


def _same_index(a: int, b: int) -> bool:
    """Two sample indices alike in the bits a reply carries of them."""
    return a % REPLY_INDEX_SPAN == b % REPLY_INDEX_SPAN


def match_reply(pending: collections.deque[Any], got: Reply, st: RunState) -> None:
    """The real-time loop's reply to its sample, for the latency. Replies
    come in order, so the oldest outstanding sample with the reply's index
    is the one it answers (the older ones were never answered). The index
    has 4 bits: once more than 16 samples are outstanding, two share it,
    and a reply 16 or more ticks late cannot be told from a prompt one (its
    latency and its miss are then wrong); the summary's index_wrapped says
    that this happened, outstanding_max how far."""
    st.outstanding_max = max(st.outstanding_max, len(pending))
    while pending and not _same_index(pending[0][0], got.sample_idx):
        pending.popleft()  # never answered
    if pending:
        st.lat.append(got.t_rx - pending.popleft()[1])


def _loop(st: RunState, dut: Dut, rig: Rig, idx: int, progress: bool | None) -> None:
    sc, dt = st.sc, st.dt
    n = int(round(sc.scenario.duration_s / dt))
    realtime = sc.scenario.loop == "realtime"
    link = dut.link  # None: an in-process DUT with dut.link = "direct" (the library called, no frames)
    timeout = sc.dut.timeout_s
    prog = Progress(
        n,
        (sc.scenario.duration_s > 3.0) if progress is None else progress,
        f"upright {sc.scenario.name} ({sc.dut.kind}, {sc.dut.link if sc.dut.kind == 'inproc' else sc.transport.kind})",
    )
    pending: collections.deque[Any] = collections.deque()  # (sample index, send time) awaiting a reply
    tau = 0.0
    t_next = time.perf_counter()
    silent_since = None
    delay = int(round(sc.rig.sensor_delay_s / dt))
    queue: collections.deque[Any] = collections.deque(maxlen=delay + 1)
    inj = fl.Injector(sc.faults, dt, sc.scenario.seed, rig, on_reset=restart_hook(dut)) if sc.faults else None
    # a DUT that decodes its samples itself takes the faults on its inputs; any other on its frames
    on_frames = inj is not None and not dut.set_input_filter(inj.decoded) and link is not None
    if inj is not None and on_frames and link is not None:
        link.tx_filter = inj.frames
        inj.layout = link.frame_layout
    last_r: Reply | None = None  # the last reply: what a held tick reports
    try:
        for k in range(n):
            cmds = inj.begin_tick(k) if inj is not None else []
            s = rig.sample()
            queue.append(s)
            s_tx = queue[0]  # what reaches the controller: the sample of `delay` periods ago
            # its age, as the sensor stamps it (its latency before the frame goes out): the
            # node rejects a sample stale by its age (MAX_AGE), the library zeroes its torque
            age_us = int(round((len(queue) - 1) * dt * 1e6))
            if inj is not None:
                s_tx = inj.sample(s_tx)
            if link is None:
                r = dut.step(idx, s_tx, age_us)
            else:
                for cmd in cmds:
                    link.command(_command_code(cmd))
                if realtime:
                    now = time.perf_counter()
                    while now < t_next:
                        if t_next - now > 0.0015:
                            time.sleep(t_next - now - 0.001)
                        now = time.perf_counter()
                    st.jit.append(now - t_next)
                t_send = time.monotonic()
                link.send_sample(idx, s_tx.encoder_count, s_tx.loadcell_counts, age_us)
                if link.sim_clock:
                    link.send_tick()  # one reply per tick: the motor command in force
                if realtime:
                    # The torque that has arrived by the next tick is applied (a motor
                    # driver holds the latest command). A reply is matched to its own
                    # sample for the latency; one that comes after its tick is a miss.
                    pending.append((idx, t_send))
                    t_next += dt
                    r = None
                    while True:
                        got = link.recv_reply(max(0.0, t_next - time.perf_counter() - 0.0001))
                        if got is None:
                            break
                        match_reply(pending, got, st)
                        r = got
                        if _same_index(got.sample_idx, idx):
                            break
                    if r is None or not _same_index(r.sample_idx, idx):
                        st.misses += 1
                    if r is None:
                        why = dut.exited()
                        if why:
                            raise DutExited(why)
                        silent_since = silent_since or time.monotonic()
                        if time.monotonic() - silent_since > timeout:
                            raise DutSilent(f"no reply for {timeout} s in real time (tick {k})")
                    else:
                        silent_since = None
                elif link.sim_clock:
                    r = _recv_tick(dut, timeout)  # one reply per tick, whatever reached the node
                elif not link.reply_expected:
                    # a frame fault kept the sample from the node: no reply will come, and
                    # the motor holds its last command, the trace its last reported state
                    # (a late reply is skipped by its index)
                    r = last_r
                    link.reply_expected = True
                elif inj is not None and inj.frames_unsettled(k):
                    # the node may reject an intact frame just after a fault (over CAN the
                    # first one after a gap beyond MaxDeltaCounter): wait briefly, then hold
                    r = _recv(dut, 0.1)
                    while r is not None and not _same_index(r.sample_idx, idx):
                        r = _recv(dut, 0.1)
                    r = r or last_r
                else:
                    r = _recv(dut, timeout)
                    while r is not None and not _same_index(r.sample_idx, idx):
                        r = _recv(dut, timeout)  # a stale reply to an earlier sample
                    if r is None:
                        raise DutSilent(f"the DUT stopped answering at tick {k} (no reply within {timeout} s)")
            idx += 1
            last_r = r or last_r
            if r is not None:
                tau = r.tau_nm
                parts = (r.tau_theta_nm, r.tau_force_nm, r.flags, r.state)
            else:
                parts = (float("nan"), float("nan"), 0, -1)
            st.trace.add(
                s.t_s,
                s.theta_rad,
                s.theta_dot_radps,
                tau,
                parts[0],
                parts[1],
                s.f_toe_n,
                s.f_heel_n,
                s.plate_rad,
                parts[2],
                parts[3],
                s.toe_contact,
                s.heel_contact,
                s.tau_applied_nm,
            )
            rig.step(tau)
            # a fall: the body beyond the limit, or the library's fall latch (in a fault scenario
            # the latch may answer an injected sensor fault: there only the body's angle counts)
            if abs(s.theta_rad) > sc.controller.theta_limit_rad or (
                inj is None and r is not None and r.flags & FALL_FLAG
            ):
                st.fell, st.fell_t = True, s.t_s
                # what the truth was when the fall was called: a latch that trips while the
                # body is within the limit and both contacts hold is a false detection
                st.fall_truth = {
                    "by": "truth" if abs(s.theta_rad) > sc.controller.theta_limit_rad else "controller",
                    "theta_rad": float(s.theta_rad),
                    "toe_contact": bool(s.toe_contact),
                    "heel_contact": bool(s.heel_contact),
                }
                break
            if r is not None and r.state == STATE_FAULT and st.dut_fault is None:
                # a FAULT that is not a fall (the watchdog): zero torque from here on
                st.dut_fault = "watchdog" if r.flags & WATCHDOG_FLAG else "fault"
                st.fell_t = s.t_s
                if inj is None:
                    break  # a fault scenario runs on: its expectations judge what follows
            prog.update(k)
    finally:
        prog.update(len(st.trace), force=True)
        if inj is not None:
            st.fault_events = inj.events
            if on_frames and dut.link is not None:
                dut.link.tx_filter = None


def _teardown(st: RunState, dut: Dut) -> None:
    """Disarm (to IDLE, not a watchdog FAULT) and collect the link's counters;
    a link that is gone already is no error here."""
    link = dut.link
    if link is None:
        return
    if not dut.exited():
        try:
            link.command(proto.CMD_DISARM)
            if link.sim_clock:
                # 0.1 s more of simulated time, without samples (IDLE now): the node's
                # periodic UPR_TELEMETRY and UPR_HEALTH bring its final counters
                for _ in range(int(round(0.1 / st.dt)) + 1):
                    link.send_tick()
            link.drain(0.15)
        except Exception:
            pass
    c = link.counters
    st.counters = {"sent": c.sent, "received": c.received, "rejected": c.rejected, "lost": c.lost}
    st.dut_status = dict(link.status)
    st.dut_health = {k: v for k, v in link.health.items() if k != "mavpackettype"}
    st.fault_causes = [proto.FAULTS.get(c, str(c)) for c in link.fault_causes]
    st.dut_resets = link.resets
    st.texts = list(link.texts)


LATENCY_EDGES_US = [0.0, 25.0, 50.0, 100.0, 200.0, 400.0, 700.0, 1000.0, 2000.0, 5000.0, 10000.0, 1e9]


def _report(st: RunState, cols: dict[str, Any], realtime_stats: bool) -> dict[str, Any]:
    sc, dt, trace = st.sc, st.dt, st.trace
    wall = time.monotonic() - st.t_wall0
    t, theta = cols["t_s"], cols["theta_rad"]
    ft, fh = cols["f_toe_n"], cols["f_heel_n"]
    e30 = eq30_integrand(sc, ft, fh, theta)
    fell, interrupted, aborted = st.fell, st.interrupted, st.abort_reason is not None
    ph_out: list[dict[str, Any]] = []
    ok = not fell and not aborted and st.dut_fault is None
    for ph in phases(sc.scenario.plate, sc.scenario.duration_s):
        sel = (t >= ph["t_end_s"] - 1.0) & (t < ph["t_end_s"])
        exp = theta_expected(sc, ph["plate_rad"])
        if sel.sum() < 0.9 / dt:  # the run ended (fell) before this phase's last second
            ph_out.append({**ph, "theta_final_rad": None, "theta_expected_rad": exp, "force_error_final_n": None})
            ok = False
            continue
        th_f = float(theta[sel].mean())
        ph_out.append(
            {**ph, "theta_final_rad": th_f, "theta_expected_rad": exp, "force_error_final_n": float(e30[sel].mean())}
        )
        ok = ok and abs(th_f - exp) <= sc.scenario.tolerance_rad
    fall_pred = None
    if sc.scenario.expect == "fall":
        try:
            fall_pred = predicted_fall_s(sc)
        except Exception:  # the record must land even if the prediction cannot be made
            fall_pred = None
    fall_ok = (
        fell
        and not aborted
        and fall_pred is not None
        and st.fell_t is not None
        and abs(st.fell_t - fall_pred) <= FALL_TOL * fall_pred
    )
    # a fault scenario's FAULTs are what it provokes: its run completes unless it fell or died
    outcome = (
        "aborted" if aborted else "fell" if fell else "dut_fault" if st.dut_fault and not sc.faults else "completed"
    )
    fault_rows = []
    if sc.faults:
        counters = dict(st.dut_health)
        counters.update({f"rej_{k}": v for k, v in st.dut_status.get("rejects", {}).items()})
        fault_rows = (
            fl.evaluate(
                sc.faults,
                cols,
                dt,
                counters,
                st.fault_causes,
                STATE_FAULT,
                STATE_ACTIVE,
                proto.STATE_IDLE,
                param_in_force(sc, "TAU_LIMIT", sc.controller.torque_limit_nm),
            )
            if len(t)
            else []
        )
        faults_ok = bool(fault_rows) and all(r["passed"] for r in fault_rows) and not aborted
        # a fault scenario that expects to stand must also recover its posture: the phases,
        # and no fall; one that expects 'fault' is judged by the node's responses alone
        ok = faults_ok and (
            sc.scenario.expect == "fault"
            or (
                not fell
                and all(
                    p["theta_final_rad"] is not None
                    and abs(p["theta_final_rad"] - p["theta_expected_rad"]) <= sc.scenario.tolerance_rad
                    for p in ph_out
                )
            )
        )
    summary = {
        "scenario": sc.scenario.name,
        "source": sc.source,
        "outcome": outcome,
        "abort_reason": st.abort_reason,
        "abort_detail": st.abort_detail,
        "passed": bool(ok),
        "fell": fell,
        "fell_at_s": st.fell_t if fell else None,
        "fall_truth": st.fall_truth,
        "false_fall": bool(
            fell
            and st.fall_truth is not None
            and st.fall_truth["by"] == "controller"
            and st.fall_truth["toe_contact"]
            and st.fall_truth["heel_contact"]
        ),
        "dut_fault": st.dut_fault,
        "dut_fault_at_s": st.fell_t if st.dut_fault else None,
        "expect": sc.scenario.expect,
        "fall_expected_at_s": fall_pred,
        "as_expected": {
            "stand": bool(ok),
            "fall": bool(fall_ok),
            "fault": bool(ok),
            "offset": not fell and not aborted and st.dut_fault is None and not ok,
        }[sc.scenario.expect],
        "faults": fault_rows,
        "fault_causes": st.fault_causes,
        "fault_events": [list(e) for e in st.fault_events[:200]],
        "interrupted": interrupted,
        "ticks": len(trace),
        "last_tick_s": float(t[-1]) if t.size else None,
        "dut": sc.dut.kind,
        # in-process: "mavlink" (frames on the in-memory link) or None (dut.link = "direct")
        "transport": (None if sc.dut.link == "direct" else "mavlink-inproc")
        if sc.dut.kind == "inproc"
        else sc.transport.kind,
        "loop": sc.scenario.loop,
        "variant": sc.controller.variant,
        "phases": ph_out,
        "frames": st.counters,
        "dut_status": st.dut_status,
        "dut_health": st.dut_health,
        "dut_resets": st.dut_resets,
        "dut_messages": st.texts[-10:],
        "wall_s": wall,
        "real_time_factor": (len(trace) * dt / wall) if wall > 0 else None,
        # the tick loop alone: what one more scenario second costs, without the DUT's start
        "loop_real_time_factor": (len(trace) * dt / st.loop_wall_s) if st.loop_wall_s else None,
        "loop_wall_s": st.loop_wall_s,  # the tick loop alone: without setup, arming, teardown and the record
    }
    if sc.scenario.loop == "realtime" and realtime_stats:
        la = np.array(st.lat) * 1e6
        ji = np.array(st.jit) * 1e6
        summary["realtime"] = {
            # more than 16 samples awaited a reply at once: beyond that the 4-bit
            # index wraps, and the latency and the misses are not to be trusted
            "outstanding_max": st.outstanding_max,
            "index_wrapped": st.outstanding_max > REPLY_INDEX_SPAN,
            "deadline_misses": st.misses,
            "deadline_misses_per_10k": 1e4 * st.misses / len(trace) if len(trace) else None,
            "latency_us": {
                "mean": float(la.mean()) if la.size else None,
                "p50": float(np.percentile(la, 50)) if la.size else None,
                "p99": float(np.percentile(la, 99)) if la.size else None,
                "max": float(la.max()) if la.size else None,
            },
            # sample sent to its reply received, on log-spaced bins (the last bin is open)
            "latency_hist_us": {
                "edges": LATENCY_EDGES_US,
                "counts": np.histogram(np.clip(la, 0, LATENCY_EDGES_US[-1]), bins=LATENCY_EDGES_US)[0].tolist()
                if la.size
                else [],
            },
            "jitter_us": {
                "mean": float(ji.mean()) if ji.size else None,
                "p99": float(np.percentile(ji, 99)) if ji.size else None,
                "max": float(ji.max()) if ji.size else None,
            },
        }
    return summary
