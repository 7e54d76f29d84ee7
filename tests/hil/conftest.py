"""HIL tests: every shipped scenario over every DUT and transport this
machine can run. UPRIGHT_HIL selects the combinations (comma separated):

  inproc          the C library in-process (no link)
  sil-serial      the host firmware over a pty (MAVLink)
  sil-socket      the host firmware over a UNIX socket pair, spinning 200 us (MAVLink)
  sil-socketcan   the host firmware over SocketCAN vcan0 (needs a kernel with vcan)
  pil             the mps2-an386 image in qemu-system-arm over its UART
  pil-stm32       the STM32F4 port's image on QEMU's netduinoplus2 (STM32F405), MAVLink on USART2
  pil-microbit    the micro:bit port's image (nRF51822, Cortex-M0, fixed point) on QEMU's microbit, over its UART
  ext-socketcand  an external node on SocketCAN, reached through python-can's socketcand
                  interface at $UPRIGHT_SOCKETCAND (HOST:PORT): the vcan tier's guest kernel
  ext-socketcand-sim  the same for a node started in sim-clock mode (its time from the
                  harness's SIM_TICK), at $UPRIGHT_SOCKETCAND_SIM: the guest's vcan1

`make test-hil` runs inproc and sil-serial, `make test-vcan` sil-socketcan
(in a guest kernel when the host has no CAN), `make test-pil` pil.
"""

import os

import pytest

ALL = (
    "inproc",
    "sil-serial",
    "sil-socket",
    "sil-socketcan",
    "pil",
    "pil-stm32",
    "pil-microbit",
    "ext-socketcand",
    "ext-socketcand-sim",
)


def selected() -> list:
    v = os.environ.get("UPRIGHT_HIL", "inproc,sil-serial")
    out = [x.strip() for x in v.split(",") if x.strip()]
    bad = [x for x in out if x not in ALL]
    if bad:
        raise pytest.UsageError(f"UPRIGHT_HIL: unknown {bad}; known: {', '.join(ALL)}")
    return out


def overrides(kind: str) -> dict:
    return {
        "inproc": {"dut.kind": "inproc"},
        "sil-serial": {"dut.kind": "sil", "transport.kind": "serial", "transport.device": "pty"},
        "sil-socket": {
            "dut.kind": "sil",
            "transport.kind": "serial",
            "transport.device": "socket",
            "transport.spin_us": 200,
        },
        "sil-socketcan": {"dut.kind": "sil", "transport.kind": "socketcan", "transport.channel": "vcan0"},
        "pil": {"dut.kind": "pil", "transport.kind": "serial", "dut.timeout_s": 20.0},
        "pil-stm32": {
            "dut.kind": "pil",
            "dut.board": "netduinoplus2",
            "transport.kind": "serial",
            "dut.timeout_s": 20.0,
        },
        "pil-microbit": {"dut.kind": "pil", "dut.board": "microbit", "transport.kind": "serial", "dut.timeout_s": 20.0},
        "ext-socketcand": {
            "dut.kind": "external",
            "transport.kind": "socketcand",
            "transport.channel": "vcan0",
            "transport.host": os.environ.get("UPRIGHT_SOCKETCAND", "127.0.0.1:29536"),
            "dut.timeout_s": 20.0,
        },
        "ext-socketcand-sim": {
            "dut.kind": "external",
            "transport.kind": "socketcand",
            "transport.channel": "vcan1",
            "transport.host": os.environ.get("UPRIGHT_SOCKETCAND_SIM", "127.0.0.1:29537"),
            "transport.sim_clock": True,
            "dut.timeout_s": 20.0,
        },
    }[kind]


def pytest_generate_tests(metafunc):
    if "link" in metafunc.fixturenames:
        skip = getattr(metafunc.module, "EXCLUDE_LINKS", ())  # placements a module does not run on
        metafunc.parametrize("link", [k for k in selected() if k not in skip])
