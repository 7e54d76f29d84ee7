"""PIL: a firmware image under qemu-system-arm, MAVLink on the board's UART
over a local TCP port (mps2-an386, the STM32F4 port on netduinoplus2, the
micro:bit)."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path
from typing import TypedDict

from upright.rig.rig import Rig

from ..scenario import Plan
from ..transports import LinkError, MavlinkTransport, TcpStream
from .base import Dut
from .firmware import push_params
from .process import ROOT, free_port, terminate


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

    def __init__(self, plan: Plan, rig: Rig, out_dir: Path) -> None:
        board = BOARDS[plan.dut.board]
        # a fault scenario in lockstep judges the node's timing to the millisecond: it runs the
        # test image on the simulator's clock; every other run, the production image
        self.sim_clock = plan.link.sim_clock
        name = board["sim_image"] if self.sim_clock else board["image"]
        if name is None:
            raise LinkError(
                f"fault scenarios in PIL need a sim-clock image, which {plan.dut.board} has not: "
                'use dut.board = "mps2-an386" or "microbit"'
            )
        image = Path(plan.dut.image) if plan.dut.image else ROOT / "build" / name
        if not image.exists():
            raise LinkError(
                f"PIL image {image} not found: build it with `make cross` "
                f"(the sim-clock test image: make {image.relative_to(ROOT) if image.is_relative_to(ROOT) else image})"
            )
        qemu = shutil.which("qemu-system-arm")
        if qemu is None:
            raise LinkError("qemu-system-arm not found (Debian package qemu-system-arm)")
        port = free_port()
        self.log_path = out_dir / "dut.log"
        self.log_file = open(self.log_path, "w")
        self.proc = subprocess.Popen(
            # -icount: the guest's clocks (SysTick, the CMSDK watchdog) advance with the instructions it
            # runs, 1 ns each, never while the host has QEMU descheduled: a loaded host would otherwise
            # let 10 ms of the watchdog's time pass while the guest ran none, and reset it for nothing
            [
                qemu,
                "-M",
                plan.dut.board,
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
            terminate(self.proc)
            raise
        log = out_dir / "bus.tlog" if plan.link.log is not None else None
        self.link = MavlinkTransport(
            stream, log, sim_clock_period_us=int(round(rig.dt * 1e6)) if self.sim_clock else None
        )
        try:
            self.link.wait_heartbeat(plan.dut.timeout_s)  # the node announces itself at boot: its UART is up
            push_params(self.link, plan, rig, sim_clock=self.sim_clock)
        except BaseException:  # a refused parameter, an interrupt, a bug: close QEMU and the link, then surface it
            self.close()
            raise

    def close(self) -> None:
        try:
            super().close()
        finally:
            terminate(self.proc)
            self.log_file.close()
