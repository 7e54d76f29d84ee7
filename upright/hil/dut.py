"""Devices under test, as context managers that leave no process behind.

InprocDut    the C library through its Python binding, in this process, behind an in-memory
             MAVLink link or called directly (upright/hil/inproc.py)
SilDut       the host firmware process (build/host/upright_fw_host), over a pty or SocketCAN
PilDut       the Cortex-M4 image in qemu-system-arm -M mps2-an386, MAVLink on UART0 over TCP
ExternalDut  a real MCU already on the bus: nothing to launch
"""

from __future__ import annotations

import math
import os
import shutil
import signal
import socket
import subprocess
import time
from pathlib import Path
from typing import Any, TypedDict

from upright import lib as upright_lib
from upright.rig.rig import Rig

from .._paths import CHECKOUT
from . import params, proto
from .scenario import Scenario
from .transports import (
    CanTransport,
    LinkError,
    MavlinkTransport,
    PtyStream,
    SocketPairStream,
    TcpStream,
    Transport,
    open_stream,
)

# build/ of the checkout (an installed package looks for images and binaries from the working directory)
ROOT = CHECKOUT if CHECKOUT is not None else Path.cwd()


def param_in_force(sc: Scenario, name: str, derived: float) -> float:
    """What a node runs with for one parameter: the scenario's `[dut] params`
    over what the harness derives. The run's checks read their limits through
    here; firmware_params applies the same rule to the whole set at once."""
    return float(sc.dut.params.get(name, derived))


def firmware_params(sc: Scenario, rig: Rig, sim_clock: bool = False) -> dict[str, Any]:
    """Parameters the firmware needs for this scenario: gains, limits, the
    robot it must check Theorem 1 against, and the rig's sensor calibration.
    sim_clock: the node keeps the harness's time, so its watchdog keeps the
    scenario's value even in lockstep."""
    c, r = sc.controller, sc.robot
    md, opt = sc.model(), sc.options()
    env = upright_lib.env_magnitude(
        sc.environment.fx_n, sc.environment.fy_n, md["body_mass_kg"], sc.environment.gravity_mps2
    )
    out = {
        "GAIN_CHECK": 1.0 if c.gain_check and r.passive.kind == "none" else 0.0,
        # with a passive ankle the harness checks Theorem 1 for the whole ankle (scenario.py): the node
        # sees only its own part, which in force_only mode has no PD term
        "KP": c.kp,
        "KD": c.kd,
        "KF": c.kf,
        "THETA_D": c.theta_d_rad,
        "TAU_LIMIT": c.torque_limit_nm,
        "RATE_FC": c.rate_cutoff_hz,
        "THETA_LIMIT": c.theta_limit_rad,
        "CONTACT_MIN": c.contact_min_n,
        # In lockstep the harness sets the pace, and a shared or emulated host can pause it
        # for longer than 20 ms: a node on its own wall clock then gets its watchdog widened
        # to the harness's silence timeout. A sim-clock node and real-time runs keep the
        # scenario's watchdog.
        "WDG_MS": c.watchdog_ms
        if sc.scenario.loop == "realtime" or sim_clock
        else max(c.watchdog_ms, 1000.0 * sc.dut.timeout_s),
        "COMP_ASYM": 1.0 if c.compensate_asymmetry else 0.0,
        "TOE_M": md["toe_m"],
        "HEEL_M": md["heel_m"],
        "FOOT_COM_M": md["foot_com_m"],
        "FOOT_MASS": md["foot_mass_kg"],
        "BODY_MASS": md["body_mass_kg"],
        "BODY_COM": md["body_com_m"],
        "BODY_INERTIA": md["body_inertia_kgm2"],
        "ENV_MAX": max(1.0, math.ceil(env * 1000) / 1000),
        "ENC_CPR": float(r.encoder.counts_per_rev),
        "LC_NPC": rig.calibration.n_per_count,
        "LC_ZERO": float(rig.calibration.zero_count),
        "ANKLE_H": opt["ankle_height_m"],
        "FOOT_COM_H": opt["foot_com_height_m"],
        "COMP_SLOPE": 1.0 if opt["compensate_slope"] else 0.0,
        # A rig whose loadcell noise is below two ADC counts repeats values honestly:
        # the stuck-value check would call that STALE, so it is off there.
        "STUCK_N": 100.0 if r.loadcell.noise_n >= 2 * rig.calibration.n_per_count else 0.0,
    }
    out.update({k: float(v) for k, v in sc.dut.params.items()})  # [dut] params: the scenario's own word
    # every other parameter at the table's default: a node flashed with other values
    # then still runs exactly this scenario
    table = params.table()
    unknown = set(out) - {p.name for p in table}
    if unknown:
        raise LinkError(f"firmware_params: {sorted(unknown)} are not in firmware/app/upr_params.def")
    # GAIN_CHECK first: set at launch, the gains that follow are then checked against it
    order = ["GAIN_CHECK"] + [p.name for p in table if p.name != "GAIN_CHECK"]
    defaults = {p.name: p.default for p in table}
    return {k: out.get(k, defaults[k]) for k in order}


class Dut:
    kind = "dut"
    link: Transport | None = None

    def __enter__(self) -> Dut:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def close(self) -> None:
        if self.link is not None:
            self.link.close()
            self.link = None

    def exited(self) -> str | None:
        """Why the DUT's process is gone (exit status, signal, the log's tail), or None while it runs."""
        proc = getattr(self, "proc", None)
        if proc is None or proc.poll() is None:
            return None
        rc = proc.returncode
        how = f"killed by signal {-rc} ({signal.Signals(-rc).name})" if rc < 0 else f"exit status {rc}"
        tail = ""
        log = getattr(self, "log_path", None)
        if log is not None and log.exists():
            lines = log.read_text(errors="replace").strip().splitlines()[-3:]
            tail = ("; log: " + " | ".join(lines)) if lines else ""
        return f"the {self.kind} DUT's process ended ({how}){tail}"


def _terminate(proc: subprocess.Popen[Any], grace_s: float = 2.0) -> None:
    if proc.poll() is not None:
        return
    try:
        os.killpg(proc.pid, signal.SIGTERM)
    except ProcessLookupError:
        return
    try:
        proc.wait(grace_s)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()


def _transport(
    sc: Scenario, out_dir: Path, device: str | None = None, sim_clock_period_us: int | None = None
) -> Transport:
    t = sc.transport
    if t.kind == "serial":
        stream = open_stream(device or t.device)
        log = out_dir / "bus.tlog" if t.log != "none" else None
        key = bytes.fromhex(t.mav_key) if t.mav_key else None
        return MavlinkTransport(stream, log, sim_clock_period_us=sim_clock_period_us, key=key)
    ext = "blf" if t.log == "blf" else "asc"
    log = out_dir / f"bus.{ext}" if t.log != "none" else None
    link = CanTransport(t.kind, t.channel, t.bitrate, log, socketcand=t.host, sim_clock_period_us=sim_clock_period_us)
    link.sync()
    return link


def explain_gains(sc: Scenario) -> str:
    """Which of Theorem 1's conditions the scenario's gains fail, from the library."""
    c, r = sc.controller, sc.robot
    env = upright_lib.env_magnitude(
        sc.environment.fx_n, sc.environment.fy_n, r.body_mass_kg, sc.environment.gravity_mps2
    )
    m = upright_lib.gain_check(
        c.kp,
        c.kd,
        c.kf,
        max(1.0, env),
        robot={
            "body_mass_kg": r.body_mass_kg,
            "body_com_m": r.body_com_m,
            "body_inertia_kgm2": r.body_inertia_kgm2,
            "toe_m": r.toe_m,
            "heel_m": r.heel_m,
        },
    )
    bad = [
        name
        for name, v in (("(18)", m.m18), ("(19)", min(m.m19_upper, m.m19_lower)), ("(20)", m.m20), ("(29)", m.hurwitz))
        if not v > 0
    ]
    return ("the library's gain check fails " + ", ".join(bad)) if bad else "the gains pass Theorem 1"


def push_params(link: Transport, sc: Scenario, rig: Rig, sim_clock: bool = False) -> None:
    """Every parameter as one push (Transport.push_params): the node checks the
    complete set once, and a push that dies half way changes nothing."""
    try:
        link.push_params(firmware_params(sc, rig, sim_clock), timeout_s=sc.dut.timeout_s)
    except LinkError as e:
        raise LinkError(f"{e}; {explain_gains(sc)}") from None


class SilDut(Dut):
    """The host firmware as a child process in its own process group."""

    kind = "sil"

    def __init__(self, sc: Scenario, rig: Rig, out_dir: Path) -> None:
        binary = (
            Path(sc.dut.binary)
            if sc.dut.binary
            else ROOT
            / "build"
            / "host"
            / ("upright_fw_host" if sc.controller.variant == "fixed" else "upright_fw_host_f32")
        )
        if not binary.exists():
            raise LinkError(f"SIL firmware {binary} not found: build it with `make fw-host`")
        self.sc = sc
        self.log_path = out_dir / "dut.log"
        self.log_file = open(self.log_path, "w")
        args = [str(binary)]
        args.append("--lockstep")  # in real time too the node answers each sample; the harness keeps the clock
        period_us = int(round(rig.dt * 1e6))
        args += ["--period-us", str(period_us)]
        # lockstep over serial, or over CAN with faults: the node keeps the simulator's time
        # (UPR_SIM_TICK, SIM_TICK), so its watchdog and timeouts run on simulated time,
        # deterministically (scenario.keeps_sim_clock)
        sim_clock = sc.keeps_sim_clock()
        if sim_clock:
            args.append("--sim-clock")
        for k, v in firmware_params(sc, rig, sim_clock).items():  # the node checks the set whole
            args += ["--param", f"{k}={v:.9g}"]
        if sc.transport.mav_key:
            args += ["--mav-key", sc.transport.mav_key]
        if any(f.kind in ("bus_off", "error_passive") for f in sc.faults):
            args.append(
                "--test-hooks"
            )  # the CAN controller states vcan cannot produce, through the HAL's path  # provisioning over a trusted path: the command line
        pass_fds: tuple[int, ...] = ()
        if sc.transport.spin_us:
            args += ["--spin-us", str(sc.transport.spin_us)]
        if sc.transport.kind == "serial":  # transport.device is "pty" or "socket" (Scenario.validate)
            link = _transport(sc, out_dir, sim_clock_period_us=period_us if sim_clock else None)
            self.link = link
            stream = link.stream if isinstance(link, MavlinkTransport) else None
            if isinstance(stream, PtyStream):
                args += ["--serial", stream.slave_path]
            elif isinstance(stream, SocketPairStream):
                stream.spin_s = sc.transport.spin_us * 1e-6
                args += ["--serial", f"fd:{stream.peer_fd}"]
                pass_fds = (stream.peer_fd,)
            else:
                raise LinkError("a SIL DUT over serial needs the harness's pty or socket pair")
        elif sc.transport.kind == "socketcan":
            self.link = _transport(sc, out_dir, sim_clock_period_us=period_us if sim_clock else None)
            args += ["--can", sc.transport.channel]
        else:
            raise LinkError(f"a SIL DUT speaks serial or socketcan, not {sc.transport.kind!r}")
        self.args = args
        self.pass_fds = pass_fds
        try:
            self.proc = subprocess.Popen(
                args,
                stdout=self.log_file,
                stderr=subprocess.PIPE,
                text=True,
                start_new_session=True,
                pass_fds=pass_fds,
            )
            self._wait_ready(5.0)
        except BaseException:
            # a firmware that does not start leaves its link closed and its bus log readable
            if self.link is not None:
                self.link.close()
                self.link = None
            self.log_file.close()
            raise

    def restart(self, hard: bool = True) -> None:
        """A DUT reset mid-run (a fault kind): the process is killed (SIGKILL:
        nothing it could do on its way out) and started again with the same
        command line, on the same link, as a watchdog reset or a power cycle
        would restart a board. It comes back IDLE, with its parameters."""
        if hard:
            try:
                os.killpg(self.proc.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
            self.proc.wait()
        else:
            _terminate(self.proc)
        rest = self.proc.stderr.read() if self.proc.stderr else ""
        self.log_file.write(rest + "--- restarted by the harness (a reset fault) ---\n")
        self.proc = subprocess.Popen(
            self.args,
            stdout=self.log_file,
            stderr=subprocess.PIPE,
            text=True,
            start_new_session=True,
            pass_fds=self.pass_fds,
        )
        self._wait_ready(5.0)

    def _wait_ready(self, timeout_s: float) -> None:
        deadline = time.monotonic() + timeout_s
        lines: list[str] = []
        assert self.proc.stderr is not None  # Popen(stderr=PIPE)
        while time.monotonic() < deadline:
            line = self.proc.stderr.readline()
            if line:
                lines.append(line)
                self.log_file.write(line)
                if "ready" in line:
                    self.log_file.flush()
                    return
            elif self.proc.poll() is not None:
                break
        err = "".join(lines).strip() or "(no output)"
        _terminate(self.proc)
        if "unsafe gains" in err:
            err += f" ({explain_gains(self.sc)})"
        raise LinkError(f"SIL firmware did not start: {err}")

    def close(self) -> None:
        try:
            super().close()
        finally:
            _terminate(self.proc)
            rest = self.proc.stderr.read() if self.proc.stderr else ""
            if rest:
                self.log_file.write(rest)
            self.log_file.close()


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


# PIL boards under qemu-system-arm: the image, and the -serial arguments that put the
# node's MAVLink UART on the TCP port (QEMU gives the board's UARTs in order).
class Board(TypedDict):
    image: str
    sim_image: str | None
    serial_before: list[str]
    icount: bool


BOARDS: dict[str, Board] = {
    "mps2-an386": {
        "image": "mps2/upright_fw_mps2-an386.elf",
        "sim_image": "mps2/upright_fw_mps2-an386_simclock.elf",
        "serial_before": [],
        "icount": True,
    },
    # the STM32F4 port built for the emulator (no RCC, bxCAN or IWDG in QEMU's model): USART2 is the second UART
    "netduinoplus2": {
        "image": "stm32f4/upright_fw_stm32f4_qemu.elf",
        "sim_image": None,
        "serial_before": ["-serial", "null"],
        # no watchdog in this build, and under -icount QEMU 7.2's model of this board delivered
        # nothing on USART2: it runs on QEMU's default clock
        "icount": False,
    },
    # the micro:bit (nRF51822, Cortex-M0): the fixed-point firmware on ARMv6-M; its one UART
    "microbit": {
        "image": "microbit/upright_fw_microbit.elf",
        "sim_image": "microbit/upright_fw_microbit_simclock.elf",
        "serial_before": [],
        "icount": True,
    },
}


class PilDut(Dut):
    """A firmware image under qemu-system-arm (dut.board: mps2-an386, the
    Cortex-M4 MPS2 board, netduinoplus2, the STM32F405, or microbit, the
    nRF51822's Cortex-M0); the node's UART on
    a local TCP port (server=on, wait=on, nodelay=on: one byte in ~0.2 ms, not 40 ms)."""

    kind = "pil"

    def __init__(self, sc: Scenario, rig: Rig, out_dir: Path) -> None:
        board = BOARDS[sc.dut.board]
        # a fault scenario in lockstep judges the node's timing to the millisecond: it runs the
        # test image on the simulator's clock; every other run, the production image
        self.sim_clock = sc.keeps_sim_clock()
        name = board["sim_image"] if self.sim_clock else board["image"]
        if name is None:
            raise LinkError(
                f"fault scenarios in PIL need a sim-clock image, which {sc.dut.board} has not: "
                'use dut.board = "mps2-an386" or "microbit"'
            )
        image = Path(sc.dut.image) if sc.dut.image else ROOT / "build" / name
        if not image.exists():
            raise LinkError(
                f"PIL image {image} not found: build it with `make cross` "
                f"(the sim-clock test image: make {image.relative_to(ROOT) if image.is_relative_to(ROOT) else image})"
            )
        qemu = shutil.which("qemu-system-arm")
        if qemu is None:
            raise LinkError("qemu-system-arm not found (Debian package qemu-system-arm)")
        port = _free_port()
        self.log_path = out_dir / "dut.log"
        self.log_file = open(self.log_path, "w")
        self.proc = subprocess.Popen(
            # -icount: the guest's clocks (SysTick, the CMSDK watchdog) advance with the instructions it
            # runs, 1 ns each, never while the host has QEMU descheduled: a loaded host would otherwise
            # let 10 ms of the watchdog's time pass while the guest ran none, and reset it for nothing
            [
                qemu,
                "-M",
                sc.dut.board,
                "-nographic",
                "-monitor",
                "none",
                *(["-icount", "shift=0,align=off,sleep=off"] if board["icount"] else []),
                "-kernel",
                str(image),
                *board["serial_before"],
                "-serial",
                f"tcp:127.0.0.1:{port},server=on,wait=on,nodelay=on",
            ],
            stdout=self.log_file,
            stderr=subprocess.STDOUT,
            start_new_session=True,
        )
        try:
            stream = TcpStream("127.0.0.1", port, connect_timeout_s=10.0)
        except BaseException:  # any failure: no emulator is left running behind it
            _terminate(self.proc)
            raise
        log = out_dir / "bus.tlog" if sc.transport.log != "none" else None
        self.link = MavlinkTransport(
            stream, log, sim_clock_period_us=int(round(rig.dt * 1e6)) if self.sim_clock else None
        )
        try:
            self.link.wait_heartbeat(sc.dut.timeout_s)  # the node announces itself at boot: its UART is up
            push_params(self.link, sc, rig, sim_clock=self.sim_clock)
        except BaseException:  # a refused parameter, an interrupt, a bug: close QEMU and the link, then surface it
            self.close()
            raise

    def close(self) -> None:
        try:
            super().close()
        finally:
            _terminate(self.proc)
            self.log_file.close()


class ExternalDut(Dut):
    kind = "external"

    def __init__(self, sc: Scenario, rig: Rig, out_dir: Path) -> None:
        # a node started in sim-clock mode (transport.sim_clock) keeps the harness's time
        sim_clock = sc.keeps_sim_clock()
        self.link = _transport(sc, out_dir, sim_clock_period_us=int(round(rig.dt * 1e6)) if sim_clock else None)
        try:
            push_params(self.link, sc, rig, sim_clock=sim_clock)
        except BaseException:
            self.close()
            raise


def make_dut(sc: Scenario, rig: Rig, out_dir: Path) -> Dut:
    kind = sc.dut.kind
    if kind == "inproc":
        from .inproc import InprocDut  # it builds on Dut

        return InprocDut(sc, rig, out_dir)
    if kind == "sil":
        return SilDut(sc, rig, out_dir)
    if kind == "pil":
        return PilDut(sc, rig, out_dir)
    return ExternalDut(sc, rig, out_dir)


__all__ = ["Dut", "SilDut", "PilDut", "ExternalDut", "make_dut", "firmware_params", "proto"]
