"""SIL: the host firmware (build/host/upright_fw_host) as a child process,
over a pty, a UNIX socket pair or SocketCAN."""

from __future__ import annotations

import os
import signal
import subprocess
import time
from pathlib import Path

from upright.rig.rig import Rig

from ..scenario import Plan
from ..transports import LinkError, MavlinkTransport, PtyStream, SocketPairStream
from .base import Dut
from .firmware import explain_gains, firmware_params, open_transport
from .process import ROOT, terminate


class SilDut(Dut):
    """The host firmware as a child process in its own process group."""

    kind = "sil"

    def __init__(self, plan: Plan, rig: Rig, out_dir: Path) -> None:
        binary = (
            Path(plan.dut.binary)
            if plan.dut.binary
            else ROOT
            / "build"
            / "host"
            / ("upright_fw_host" if plan.controller.variant == "fixed" else "upright_fw_host_f32")
        )
        if not binary.exists():
            raise LinkError(f"SIL firmware {binary} not found: build it with `make fw-host`")
        self.plan = plan
        self.log_path = out_dir / "dut.log"
        self.log_file = open(self.log_path, "w")
        args = [str(binary)]
        args.append("--lockstep")  # in real time too the node answers each sample; the harness keeps the clock
        period_us = int(round(rig.dt * 1e6))
        args += ["--period-us", str(period_us)]
        # lockstep over serial, or over CAN with faults: the node keeps the simulator's time
        # (UPR_SIM_TICK, SIM_TICK), so its watchdog and timeouts run on simulated time,
        # deterministically (scenario.keeps_sim_clock)
        sim_clock = plan.link.sim_clock
        if sim_clock:
            args.append("--sim-clock")
        for k, v in firmware_params(plan, rig, sim_clock).items():  # the node checks the set whole
            args += ["--param", f"{k}={v:.9g}"]
        if plan.link.mav_key is not None:
            args += ["--mav-key", plan.link.mav_key.hex()]
        if any(f.kind in ("bus_off", "error_passive") for f in plan.faults):
            args.append(
                "--test-hooks"
            )  # the CAN controller states vcan cannot produce, through the HAL's path  # provisioning over a trusted path: the command line
        pass_fds: tuple[int, ...] = ()
        if plan.link.spin_us:
            args += ["--spin-us", str(plan.link.spin_us)]
        if plan.link.kind == "serial":  # transport.device is "pty" or "socket" (Scenario.validate)
            link = open_transport(plan, out_dir, sim_clock_period_us=period_us if sim_clock else None)
            self.link = link
            stream = link.stream if isinstance(link, MavlinkTransport) else None
            if isinstance(stream, PtyStream):
                args += ["--serial", stream.slave_path]
            elif isinstance(stream, SocketPairStream):
                stream.spin_s = plan.link.spin_us * 1e-6
                args += ["--serial", f"fd:{stream.peer_fd}"]
                pass_fds = (stream.peer_fd,)
            else:
                raise LinkError("a SIL DUT over serial needs the harness's pty or socket pair")
        elif plan.link.kind == "socketcan":
            self.link = open_transport(plan, out_dir, sim_clock_period_us=period_us if sim_clock else None)
            args += ["--can", plan.link.channel]
        else:
            raise LinkError(f"a SIL DUT speaks serial or socketcan, not {plan.link.kind!r}")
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
            terminate(self.proc)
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
        terminate(self.proc)
        if "unsafe gains" in err:
            err += f" ({explain_gains(self.plan)})"
        raise LinkError(f"SIL firmware did not start: {err}")

    def close(self) -> None:
        try:
            super().close()
        finally:
            terminate(self.proc)
            rest = self.proc.stderr.read() if self.proc.stderr else ""
            if rest:
                self.log_file.write(rest)
            self.log_file.close()
