"""The firmware in-process: the app built as a host library (the sim port,
firmware/ports/sim/), loaded with ctypes and driven over its own link.

The default in-process placement (dut.kind = "inproc", dut.link = "mavlink"
or "can"). It is the same node as the SIL host port, from the same sources:
the state machine, the receive guard, E2E, the watchdog, the parameter table
and its gain check, the fault latch and both links. Only the board is
replaced: an in-memory HAL takes what the node writes.

  mavlink  the harness's MavlinkTransport over an in-memory stream: every
           byte it writes goes into the node's MAVLink link, and what the
           node writes comes back (transports/loopback.py)
  can      the harness's CanTransport over an in-memory python-can bus
           (SimCanBus): each frame into the node's CAN link, the node's
           frames back

A lockstep tick whose frames no fault touches is carried by the transport's
side in C (upright.hil._fastlink, upright/hil/native/: MavTick, CanTick),
one call that packs the tick's frames, hands them to the node's own exchange
entry point, takes its answer and returns the bus log's records; the
transport then reports it as its Python path would. Everything else (arming,
commands, parameters, every faulted frame) goes the Python way.

The clock is the SIL node's: the simulator's ticks when the scenario keeps
it (Plan.link.sim_clock: always over MAVLink, with faults over CAN),
else the host's monotonic clock. Parameters are pushed at start as one set,
as the host port's --param does; a refused set is refused with the node's
reason. A reset fault destroys the node and makes it again with the same
parameters, as a SIL node's process is killed and started again.
"""

from __future__ import annotations

import ctypes as C
import struct
import time
from pathlib import Path
from typing import Any

from upright._paths import PACKAGE, in_checkout
from upright.rig.rig import Rig

from .. import proto
from ..scenario import Plan
from ..transports import CanTransport, LinkError, LoopbackStream, MavlinkTransport
from .base import Dut
from .firmware import explain_gains, firmware_params

ABI = 1  # UPR_SIM_ABI of firmware/ports/sim/upr_sim.h
LINK_CAN, LINK_MAV = 0, 1
TX_CAP = 16384  # UPR_SIM_TX_CAP: one exchange returns at most this many bytes
CAN_MAX = 256  # UPR_SIM_CAN_CAP


class Frame(C.Structure):
    _fields_ = [("id", C.c_uint16), ("dlc", C.c_uint8), ("data", C.c_uint8 * 8)]


FRAME = struct.Struct("<HB8sx")  # upr_sim_frame_t as bytes: id, dlc, data, the padding
assert FRAME.size == C.sizeof(Frame)


_LIBS: dict[str, C.CDLL] = {}


def library_path(variant: str) -> Path:
    """The sim port's shared library of this variant ("fixed" or "float"):
    the checkout's build (make fw-sim), or the one an installed package carries."""
    name = "libupright_fw_sim" + ("_f32" if variant == "float" else "")
    built = in_checkout("build", "sim", name + ".so")
    if built is not None:
        return built
    found = sorted((PACKAGE / "hil").glob(f"_fwsim{'_f32' if variant == 'float' else ''}.*.so"))
    return found[0] if found else PACKAGE / "hil" / f"_fwsim{'_f32' if variant == 'float' else ''}.so"


def load(variant: str) -> C.CDLL:
    """The sim port of this variant, loaded once and checked (ABI, variant)."""
    if variant in _LIBS:
        return _LIBS[variant]
    path = library_path(variant)
    if not path.exists():
        raise LinkError(f"the in-process firmware {path} is not built: `make fw-sim`")
    lib = C.CDLL(str(path))
    P = C.c_void_p
    lib.upr_sim_abi.restype = C.c_uint32
    lib.upr_sim_variant_f32.restype = C.c_int
    lib.upr_sim_create.argtypes = [C.c_uint32, C.c_int, C.c_int, C.c_uint8, C.c_int]
    lib.upr_sim_create.restype = P
    lib.upr_sim_destroy.argtypes = [P]
    lib.upr_sim_destroy.restype = None
    lib.upr_sim_set_signing_key.argtypes = [P, C.c_char_p]
    lib.upr_sim_set_signing_key.restype = None
    for f in ("upr_sim_params_begin", "upr_sim_params_commit"):
        getattr(lib, f).argtypes = [P, C.c_char_p]
        getattr(lib, f).restype = C.c_int
    lib.upr_sim_param_set.argtypes = [P, C.c_char_p, C.c_float, C.c_char_p]
    lib.upr_sim_param_set.restype = C.c_int
    lib.upr_sim_set_time_us.argtypes = [P, C.c_uint32]
    lib.upr_sim_set_time_us.restype = None
    lib.upr_sim_poll.argtypes = [P]
    lib.upr_sim_poll.restype = None
    lib.upr_sim_serial_exchange.argtypes = [P, C.c_char_p, C.c_size_t, C.c_char_p, C.c_size_t]
    lib.upr_sim_serial_exchange.restype = C.c_size_t
    # the frame arrays by address (the node's own buffers, made once): a ctypes array
    # converted to a POINTER argument each call cost more than the call
    lib.upr_sim_can_exchange.argtypes = [P, C.c_void_p, C.c_size_t, C.c_void_p, C.c_size_t]
    lib.upr_sim_can_exchange.restype = C.c_size_t
    lib.upr_sim_can_bus_state.argtypes = [P, C.c_int]
    lib.upr_sim_can_bus_state.restype = None
    lib.upr_sim_info.argtypes = [P, C.c_char_p, C.c_size_t]
    lib.upr_sim_info.restype = C.c_size_t
    if lib.upr_sim_abi() != ABI:
        raise LinkError(f"{path}: sim port ABI {lib.upr_sim_abi()}, the harness speaks {ABI}: rebuild (make fw-sim)")
    if bool(lib.upr_sim_variant_f32()) != (variant == "float"):
        raise LinkError(f"{path}: not the {variant} variant")
    _LIBS[variant] = lib
    return lib


def fastlink() -> Any:
    """The harness's side of the one-pass tick in C (upright/hil/native/fastlink.c,
    the module upright.hil._fastlink): the checkout's build (make fw-sim), or the
    one an installed package carries."""
    global _FASTLINK
    if _FASTLINK is None:
        import importlib.util
        import sysconfig

        built = in_checkout("build", "sim", "_fastlink" + str(sysconfig.get_config_var("EXT_SUFFIX")))
        if built is not None and built.exists():
            spec = importlib.util.spec_from_file_location("upright.hil._fastlink", built)
            assert spec is not None and spec.loader is not None
            mod = importlib.util.module_from_spec(spec)
            spec.loader.exec_module(mod)
        else:
            try:
                import upright.hil._fastlink as mod  # type: ignore[import-not-found,no-redef]
            except ImportError:
                raise LinkError(
                    "the in-process firmware's tick (upright.hil._fastlink) is not built: `make fw-sim`"
                ) from None
        if mod.ABI != FASTLINK_ABI:
            raise LinkError(f"upright.hil._fastlink: ABI {mod.ABI}, the harness speaks {FASTLINK_ABI}: `make fw-sim`")
        _FASTLINK = mod
    return _FASTLINK


FASTLINK_ABI = 1
_FASTLINK: Any = None


class SimNode:
    """One firmware node in this process (upr_sim_t): a context manager."""

    def __init__(
        self,
        variant: str,
        period_us: int,
        link: int,
        sim_clock: bool,
        params: dict[str, float],
        key: bytes | None = None,
        test_hooks: bool = False,
        sysid: int = 1,
    ) -> None:
        self.lib = load(variant)
        self.h = self.lib.upr_sim_create(period_us, link, int(sim_clock), sysid, int(test_hooks))
        if not self.h:
            raise LinkError(f"the in-process firmware refused its configuration (period {period_us} us)")
        self._out = C.create_string_buffer(TX_CAP)
        self._frames_out = (Frame * CAN_MAX)()
        self._in_raw = bytearray(FRAME.size * CAN_MAX)
        self._frames_in = (Frame * CAN_MAX).from_buffer(self._in_raw)
        self._in_at = C.addressof(self._frames_in)
        self._out_at = C.addressof(self._frames_out)
        self._out_view = memoryview(self._frames_out).cast("B")  # what the node queued, read in place
        self._can_x = self.lib.upr_sim_can_exchange
        if key is not None:
            self.lib.upr_sim_set_signing_key(self.h, key)
        self.push(params)

    def push(self, params: dict[str, float]) -> None:
        """The parameters as one set (the host port's --param): all, or LinkError with the node's reason."""
        if not params:
            return
        why = C.create_string_buffer(51)
        self.lib.upr_sim_params_begin(self.h, why)  # IDLE after create: cannot be refused
        for k, v in params.items():
            if not self.lib.upr_sim_param_set(self.h, k.encode(), float(v), why):
                raise LinkError(f"--param {k}={v:.9g} refused: {why.value.decode(errors='replace')}")
        if not self.lib.upr_sim_params_commit(self.h, why):
            raise LinkError(f"--param set refused: {why.value.decode(errors='replace')}")

    def serial(self, data: bytes) -> bytes:
        """These bytes into the node's MAVLink link, one poll, and what it wrote."""
        n = self.lib.upr_sim_serial_exchange(self.h, data, len(data), self._out, TX_CAP)
        out = C.string_at(self._out, n)  # the n bytes written (.raw would copy the whole buffer)
        while n == TX_CAP:  # more was held than one call returns
            n = self.lib.upr_sim_serial_exchange(self.h, b"", 0, self._out, TX_CAP)
            out += C.string_at(self._out, n)
        return out

    def can(self, frames: list[tuple[int, bytes]]) -> list[tuple[int, bytes]]:
        """These frames (id, data) into the node's CAN link, in order, one
        poll, and the frames it queued. The frames cross as upr_sim_frame_t
        packed by struct (FRAME), not field by field through ctypes."""
        out: list[tuple[int, bytes]] = []
        pack, raw, size, x, h = FRAME.pack_into, self._in_raw, FRAME.size, self._can_x, self.h
        for k in range(0, max(1, len(frames)), CAN_MAX):
            part = frames[k : k + CAN_MAX] if len(frames) > CAN_MAX else frames
            for i, (fid, data) in enumerate(part):
                pack(raw, i * size, fid if fid <= 0x7FF else 0xFFFF, len(data), data)
            n = x(h, self._in_at, len(part), self._out_at, CAN_MAX)
            out += self._taken(n)
            while n == CAN_MAX:  # more was queued than one call returns
                n = x(h, self._in_at, 0, self._out_at, CAN_MAX)
                out += self._taken(n)
        return out

    def _taken(self, n: int) -> list[tuple[int, bytes]]:
        return [(fid, data[:dlc]) for fid, dlc, data in FRAME.iter_unpack(self._out_view[: n * FRAME.size])]

    def info(self) -> str:
        buf = C.create_string_buffer(256)
        n = self.lib.upr_sim_info(self.h, buf, 256)
        return buf.raw[:n].decode(errors="replace")

    def close(self) -> None:
        if self.h:
            self.lib.upr_sim_destroy(self.h)
            self.h = None

    def __enter__(self) -> SimNode:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def _sim_can_bus(owner: FirmwareInprocDut) -> Any:
    """A python-can bus whose other end is the in-process node: what is sent
    goes into the node at once, and what the node queued is what recv gives."""
    import can

    class SimCanBus(can.BusABC):
        channel_info = "upright in-process firmware"

        def __init__(self) -> None:
            super().__init__(channel="fwsim")
            self.tx: list[tuple[int, bytes]] = []  # sent since the last receive: the node takes them in one call
            self.rx: list[tuple[int, bytes]] = []

        def send(self, msg: can.Message, timeout: float | None = None) -> None:
            del timeout
            self.tx.append((msg.arbitration_id, bytes(msg.data)))

        def idle(self) -> bool:
            """Nothing sent and not yet handed to the node, nothing of its own not yet received."""
            return not self.tx and not self.rx

        def exchange(self, frames: list[tuple[int, bytes]]) -> list[tuple[int, bytes]]:
            """These frames (id, data) into the node after any sent through
            send(), in one call, and every frame it has queued, before any
            not yet received: the frames of CanTransport.tick, as raw pairs."""
            tx, self.tx = self.tx + frames, []
            out = owner.node.can(tx)
            if self.rx:
                out, self.rx = self.rx + out, []
            return out

        def _recv_internal(self, timeout: float | None) -> tuple[can.Message | None, bool]:
            del timeout
            if self.tx:  # what was sent since the last call, in one exchange (as over MAVLink)
                tx, self.tx = self.tx, []
                self.rx += owner.node.can(tx)
            if not self.rx:
                return None, False
            fid, data = self.rx.pop(0)
            return can.Message(arbitration_id=fid, data=data, is_extended_id=False, timestamp=time.time()), False

        def shutdown(self) -> None:
            super().shutdown()

    return SimCanBus()


class FirmwareInprocDut(Dut):
    """The firmware's app in this process (the sim port), over MAVLink or CAN in memory."""

    kind = "inproc"

    def __init__(self, plan: Plan, rig: Rig, out_dir: Path | None = None) -> None:
        self.plan = plan
        self.period_us = int(round(rig.dt * 1e6))
        self.sim_clock = plan.link.sim_clock
        self.params = firmware_params(plan, rig, self.sim_clock)
        self.key = plan.link.mav_key
        self.test_hooks = any(f.kind in ("bus_off", "error_passive") for f in plan.faults)
        self.link_kind = LINK_CAN if plan.dut.link == "can" else LINK_MAV
        self.log_path = out_dir / "dut.log" if out_dir is not None else None
        self.log_file = open(self.log_path, "w") if self.log_path is not None else None
        try:
            self.node = self._make()
        except LinkError as e:
            if "refused" in str(e):
                e = LinkError(f"{e} ({explain_gains(plan)})")
            self._log(f"upright_fw_sim: {e}")
            self._close_log()
            raise e from None
        sim_period = self.period_us if self.sim_clock else None
        t = plan.link
        if self.link_kind == LINK_MAV:
            log = out_dir / "bus.tlog" if out_dir is not None and t.log is not None else None
            mav = MavlinkTransport(LoopbackStream(self._serial), log, sim_clock_period_us=sim_period, key=self.key)
            if mav.hot is not None:  # an unsigned link: its one-pass tick in C, straight into the node
                lib = self.node.lib
                mav.fast = fastlink().MavTick(
                    C.cast(lib.upr_sim_serial_exchange, C.c_void_p).value,
                    mav.mav.srcSystem,
                    mav.mav.srcComponent,
                    *mav.hot.layouts(),
                )
                mav.fast.bind(self.node.h)
            self.link = mav
        else:
            ext = "blf" if t.log == "blf" else "asc"
            log = out_dir / f"bus.{ext}" if out_dir is not None and t.log is not None else None
            link = CanTransport("fwsim", "fwsim", None, log, sim_clock_period_us=sim_period, bus=_sim_can_bus(self))
            link.synchronous = True
            link.sync()
            codec = link.codec  # its one-pass tick in C, on the codec's own E2E state
            link.fast = fastlink().CanTick(
                C.cast(self.node.lib.upr_sim_can_exchange, C.c_void_p).value,
                codec.tables(),
                codec.tx_ctr,
                codec.rx_last,
                proto.COUNTER_MOD,
            )
            link.fast.bind(self.node.h)
            self.link = link

    def _make(self) -> SimNode:
        node = SimNode(
            self.plan.controller.variant,
            self.period_us,
            self.link_kind,
            self.sim_clock,
            self.params,
            key=self.key,
            test_hooks=self.test_hooks,
        )
        self._log(
            f"upright_fw_sim: ready on {'can' if self.link_kind == LINK_CAN else 'serial'} in-process "
            f"(lockstep{', sim clock' if self.sim_clock else ''}, {self.plan.controller.variant} variant, "
            f"period {self.period_us} us)"
        )
        return node

    def _serial(self, data: bytes) -> bytes:
        return self.node.serial(data)

    def _log(self, line: str) -> None:
        if self.log_file is not None:
            self.log_file.write(line + "\n")
            self.log_file.flush()

    def _close_log(self) -> None:
        if self.log_file is not None:
            self.log_file.close()
            self.log_file = None

    def restart(self, hard: bool = True) -> None:
        """A reset fault: the node is destroyed and made again with the same
        parameters, on the same link (a SIL node's process killed and started
        again). It comes back IDLE."""
        del hard
        self._log(f"upright_fw_sim: exit: {self.node.info()}")
        fast = getattr(self.link, "fast", None)
        if fast is not None:
            fast.bind(0)
        self.node.close()
        self._log("--- restarted by the harness (a reset fault) ---")
        self.node = self._make()
        fast = getattr(self.link, "fast", None)
        if fast is not None:
            fast.bind(self.node.h)

    def close(self) -> None:
        try:
            super().close()
        finally:
            node = getattr(self, "node", None)
            if node is not None and node.h:
                self._log(f"upright_fw_sim: exit: {node.info()}")
                node.close()
            self._close_log()
