"""CAN through python-can: SocketCAN (vcan0, can0), socketcand, or any other
interface (slcan, pcan, virtual, ...), the DBC's codec and E2E; logs .asc
or .blf."""

from __future__ import annotations

import socket
import struct
import time
from pathlib import Path
from typing import TYPE_CHECKING, Any

from .. import proto
from .asclog import AscLog
from .base import Counters, LinkError, Reply, Transport
from .socketcand import open_socketcand

if TYPE_CHECKING:
    import can


class CanTransport(Transport):
    name = "CAN"
    frame_layout = (1, 0, 0)  # E2E: the CRC in byte 0, the counter and the signals after it

    def __init__(
        self,
        interface: str,
        channel: str,
        bitrate: int | None = None,
        log_path: Path | None = None,
        socketcand: str | None = None,
        sim_clock_period_us: int | None = None,
        bus: can.BusABC | None = None,
    ) -> None:
        """bus: a python-can bus already open (the in-process firmware's,
        upright/hil/dut/fwsim.py); interface and channel then only name it."""
        super().__init__()
        import can

        self.can = can
        kwargs: dict[str, Any] = {}
        if interface == "socketcand":
            host, _, port = (socketcand or "127.0.0.1:29536").rpartition(":")
            kwargs.update(host=host or "127.0.0.1", port=int(port), tcp_tune=True)
        elif interface != "socketcan" and bitrate:
            kwargs["bitrate"] = bitrate
        old = socket.getdefaulttimeout()
        try:
            # python-can's socketcand client waits for the daemon's greeting
            # without a timeout: bound it, so a silent daemon is an error, not a hang
            socket.setdefaulttimeout(10.0)
            if bus is not None:
                self.bus = bus
            elif interface == "socketcand":
                self.bus = open_socketcand(channel, kwargs)
            else:
                self.bus = can.Bus(interface=interface, channel=channel, receive_own_messages=False, **kwargs)
        except Exception as e:  # python-can raises several types by backend
            raise LinkError(f"CAN {interface}:{channel}: cannot open: {e}") from None
        finally:
            socket.setdefaulttimeout(old)
        self.codec = proto.CanCodec()
        self.interface = interface
        self.writer: Any = None  # a python-can listener: AscLog for .asc, python-can's for .blf
        self.asc: AscLog | None = None  # the same writer, when it takes raw frames (tick())
        if log_path is not None:
            if Path(log_path).suffix == ".asc":
                self.writer = self.asc = AscLog(log_path)
            else:
                self.writer = can.Logger(str(log_path))
        self.param_replies: dict[int, tuple[bool, float]] = {}
        self.cells_every = proto.cycle_ratio("SENSOR_CELLS_A", "SENSOR")
        self.sample_of_ctr: dict[int, int] = {}  # SENSOR's E2E counter -> the harness's sample index
        self.parts = (float("nan"), float("nan"))  # the latest TORQUE_PARTS: held until the next
        self.rejects_base: dict[str, int] | None = None  # STATUS's counters at the session's start
        idx: dict[int, Any] = proto.dbc().get_message_by_name("PARAM_SET").get_signal_by_name("INDEX").choices or {}
        self.param_index = {str(v): int(k) for k, v in idx.items()}
        self.name = f"CAN ({interface}:{channel})"
        # a node in sim-clock mode: SIM_TICK after each tick's frames, one TORQUE per tick
        # named by the tick's E2E counter
        self.sim_clock = sim_clock_period_us is not None
        self.sim_period_us = sim_clock_period_us or 0
        self.sim_us = 0
        self.sim_ticks = 0
        self.tick_of_ctr: dict[int, int] = {}
        self.last_sample_idx = -1
        # the in-process firmware's tick in C (upright/hil/native/fl_can.c), set by its DUT
        # (dut/fwsim.py): a CanTick on this codec's E2E state, bound to the node; None: in Python
        self.fast: Any = None

    def _send(self, name: str, sample: bool = False, **fields: int) -> None:
        self._send_frame(*self.codec.encode(name, **fields), sample=sample)

    def _send_frame(self, fid: int, data: bytes, sample: bool = False) -> None:
        out = [data]
        if sample and self.tx_filter is not None:
            out = self.tx_filter(data)  # dropped, repeated, held back, or corrupted (a short one: a wrong DLC)
            self.reply_expected = data in out
        for b in out:
            msg = self.can.Message(arbitration_id=fid, data=b, dlc=len(b), is_extended_id=False, is_rx=False)
            self.bus.send(msg)
            if self.writer:
                msg.timestamp = time.time()
                self.writer.on_message_received(msg)
            self.counters.sent += 1

    def _sample_values(
        self, idx: int, enc: int, lc: tuple[int, int, int, int], age_us: int
    ) -> list[tuple[str, tuple[int, ...]]]:
        """A sample's frames as (message, its values by position), SENSOR
        last: one SENSOR frame of summed forces; with every 20th sample (the
        DBC's cycle times) first the raw cells, for the node's per-cell stuck
        check. The node's TORQUE names its sample by SENSOR's E2E counter."""
        frames: list[tuple[str, tuple[int, ...]]] = []
        if idx % self.cells_every == 0:
            frames.append(("SENSOR_CELLS_A", (lc[0], lc[1])))
            frames.append(("SENSOR_CELLS_B", (lc[2], lc[3])))
        self.sample_of_ctr[self.codec.tx_counter.get("SENSOR", 0)] = idx
        self.last_sample_idx = idx
        age = min(15, max(0, int(age_us)) // 1000)
        frames.append(("SENSOR", (age, int(enc), proto.sensor_sum(lc[0], lc[2]), proto.sensor_sum(lc[1], lc[3]))))
        return frames

    def _sample_frames(self, idx: int, enc: int, lc: tuple[int, int, int, int], age_us: int) -> list[tuple[int, bytes]]:
        """The sample's frames (_sample_values) encoded."""
        pack = self.codec.pack
        return [pack(name, values) for name, values in self._sample_values(idx, enc, lc, age_us)]

    def _tick_values(self) -> tuple[str, tuple[int, ...]]:
        """SIM_TICK at the clock as it stands, its counter naming the tick."""
        self.tick_of_ctr[self.codec.tx_counter.get("SIM_TICK", 0)] = self.sim_ticks
        return ("SIM_TICK", (self.sim_us & 0xFFFFFFFF,))

    def _tick_frame(self) -> tuple[int, bytes]:
        return self.codec.pack(*self._tick_values())

    def send_sample(self, idx: int, enc: int, lc: tuple[int, int, int, int], age_us: int = 0) -> None:
        *cells, sensor = self._sample_frames(idx, enc, lc, age_us)
        for fid, data in cells:
            self._send_frame(fid, data)
        self._send_frame(*sensor, sample=True)

    def one_pass(self) -> bool:
        return (
            self.synchronous
            and self.tx_filter is None
            and hasattr(self.bus, "exchange")
            and (self.writer is None or self.asc is not None)
        )

    def tick(self, idx: int, enc: int, lc: tuple[int, int, int, int], age_us: int) -> Reply | None:
        """Transport.tick: the frames send_sample and send_tick send, encoded
        alike (the same counters, the same log), handed to the in-memory bus
        in one call (SimCanBus.exchange) and its frames taken without
        python-can's Message objects."""
        if self.fast is not None and self.bus.idle():  # type: ignore[attr-defined]  # SimCanBus
            return self._fast_tick(idx, enc, lc, age_us)
        frames = self._sample_frames(idx, enc, lc, age_us)
        if self.sim_clock:
            self._advance_clock()
            frames.append(self._tick_frame())
        t_tx = time.time()
        self.counters.sent += len(frames)
        got: list[tuple[int, bytes]] = self.bus.exchange(frames)  # type: ignore[attr-defined]  # SimCanBus
        if self.asc is not None:
            self.asc.exchange(t_tx, frames, time.time(), got)
        for fid, data in got:
            self._frame(fid, data)
        return self._this_ticks(idx)

    def _fast_tick(self, idx: int, enc: int, lc: tuple[int, int, int, int], age_us: int) -> Reply | None:
        """tick() by the C side (CanTick): the same frames, counters, log
        lines and decoding, on the codec's own E2E state."""
        frames = self._sample_values(idx, enc, lc, age_us)
        if self.sim_clock:
            self._advance_clock()
            frames.append(self._tick_values())
        asc = self.asc
        if asc is not None and asc.started is None:
            asc.begin(time.time())
        taken, text = self.fast.tick(tuple(frames), asc.started if asc is not None else None)
        self.counters.sent += len(frames)
        if text:
            asc.write(text)  # type: ignore[union-attr]  # lines come only with a log
        decoded = self._decoded
        for got in taken:
            if got is not None:  # None: an id the DBC does not have (not for us)
                decoded(*got)
        return self._this_ticks(idx)

    def _handle(self, msg: can.Message) -> None:
        if self.writer:
            self.writer.on_message_received(msg)
        if msg.is_extended_id or msg.is_error_frame:
            self.counters.rejected += 1
            return
        self._frame(msg.arbitration_id, bytes(msg.data))

    def _frame(self, fid: int, data: bytes) -> None:
        """A standard frame received (logged already), by the DBC."""
        try:
            name, f, e2e = self.codec.decode(fid, data)
        except KeyError:
            return  # another node's frame (or our own echo): not for us
        except Exception:
            self.counters.rejected += 1
            return
        self._decoded(name, f, e2e)

    def _decoded(self, name: str, f: dict[str, Any], e2e: str) -> None:
        """A frame the DBC has, decoded (CanCodec.decode's triple)."""
        if name in self.codec.host_to_node:
            return  # host-to-node frames seen on the bus
        if name == "HEARTBEAT":  # no E2E; its fault cause (sent at once on a FAULT, and each second)
            self.counters.received += 1
            cause = int(f["FAULT_CAUSE"])
            if cause and (not self.fault_causes or self.fault_causes[-1] != cause):
                self.fault_causes.append(cause)
            self.health["fault_cause"] = cause
            return
        if e2e == "crc":
            self.counters.rejected += 1
            return
        if e2e == "skipped":
            self.counters.lost += 1  # the frame is good; one before it went missing
        elif e2e == "repeated":
            self.counters.rejected += 1
            return
        self.counters.received += 1
        if name == "TORQUE":
            # the parts (and the flags, from STATUS) are those last received:
            # they come every 10th tick, so a trace holds each for up to 10.
            # A sim-clock node's TORQUE answers a SIM_TICK (its counter), not a sample.
            ctr = f["SAMPLE_CTR"]
            self.replies.append(
                Reply(
                    self.last_sample_idx if self.sim_clock else self.sample_of_ctr.get(ctr, -1),
                    f["TAU"],
                    self.parts[0],
                    self.parts[1],
                    self.status.get("flags", 0),
                    self.status.get("state", 0),
                    time.monotonic(),
                    tick=self.tick_of_ctr.get(ctr, -1) if self.sim_clock else 0,
                )
            )
        elif name == "TORQUE_PARTS":
            self.parts = (f["TAU_THETA"], f["TAU_FORCE"])
        elif name == "PARAM_VALUE":
            self.param_replies[f["INDEX"]] = (
                bool(f["ACCEPTED"]),
                struct.unpack("<f", struct.pack("<I", f["VALUE_BITS"]))[0],
            )
        elif name == "STATUS":
            # the counters are mod 256 and a node outlives a session (an external one):
            # report them since the session's start, as a fresh node would
            raw = {"unknown": f["REJ_ID"], "length": f["REJ_LEN"], "crc": f["REJ_CRC"], "seq": f["REJ_SEQ"]}
            if self.rejects_base is None:
                self.rejects_base = raw
            base = self.rejects_base
            self.status = {
                "state": f["STATE"],
                "flags": f["FLAGS"],
                "rejects": {k: (v - base[k]) % 256 for k, v in raw.items()},
            }

    def _pump(self, timeout_s: float) -> None:
        msg = self.bus.recv(timeout=timeout_s)
        while msg is not None:
            self._handle(msg)
            # a synchronous bus (the in-process node) has all of its answer already: take it whole
            msg = self.bus.recv(timeout=0.0) if self.synchronous else None

    def command(self, cmd: int) -> None:
        self._send("COMMAND", CMD=cmd, ARG=0)

    def send_tick(self, again: bool = False) -> None:
        """Advance a sim-clock node's clock by one period (again: the same tick
        once more, its reply lost or late; a new frame, whose counter names the
        same tick, and the node's periodic work at an unchanged time does
        nothing twice)."""
        if not again:
            self._advance_clock()
        self._send_frame(*self._tick_frame())

    def sync(self) -> None:
        """Start of a session: a node keeps its E2E receive counters from the
        last sender, so the first frame of each id from a new sender is
        rejected once (a counter jump) and resynchronises it. Spend that
        rejection on frames that do nothing: a NOP command, an invalid
        PARAM_SET index, cells that move and a sample at the rails, which
        the node rejects as out of range."""
        for k in range(2):
            self._send("COMMAND", CMD=proto.CMD_NOP, ARG=0)
            self._send("PARAM_SET", INDEX=255, VALUE_BITS=0)
            # cells that move, and a sample at the rails (out of range: it feeds nothing);
            # its counter maps to no sample of the run
            self._send("SENSOR_CELLS_A", LC1_COUNT=32768 + k, LC2_COUNT=32768)
            self._send("SENSOR_CELLS_B", LC3_COUNT=32768 + k, LC4_COUNT=32768)
            self.sample_of_ctr[self.codec.tx_counter.get("SENSOR", 0)] = -1
            self._send("SENSOR", AGE_MS=0, ENC_COUNT=0, FT_SUM=proto.SUM_LOW, FH_SUM=proto.SUM_LOW)
            if self.sim_clock:  # the clock at 0, the session's start; its replies name no tick
                self.tick_of_ctr[self.codec.tx_counter.get("SIM_TICK", 0)] = -1
                self._send("SIM_TICK", TIME_US=0)
        self.drain(0.25)  # socketcand daemons hold frames back briefly after rawmode
        self.param_replies.clear()
        self.replies.clear()
        self.counters = Counters()
        self.parts = (float("nan"), float("nan"))
        # the rejects of the synchronisation above are the session's start, not its faults
        self.rejects_base = None
        self.status.pop("rejects", None)

    def set_param(self, name: str, value: float, timeout_s: float = 2.0) -> tuple[bool, float, str]:
        """PARAM_SET by index, resent up to three times (a frame can be lost
        on a bus, as MAVLink's parameter protocol also assumes)."""
        index = self.param_index.get(name)
        if index is None:
            raise LinkError(f"PARAM_SET {name}: not in the DBC's INDEX value table")
        bits = struct.unpack("<I", struct.pack("<f", float(value)))[0]
        for _attempt in range(3):
            self.param_replies.pop(index, None)
            self._send("PARAM_SET", INDEX=index, VALUE_BITS=bits)
            deadline = time.monotonic() + timeout_s / 3
            while index not in self.param_replies:
                left = deadline - time.monotonic()
                if left <= 0:
                    break
                self._pump(left)
            if index in self.param_replies:
                accepted, got = self.param_replies.pop(index)
                return (
                    accepted,
                    got,
                    "" if accepted else "refused by the node (CAN carries no reason; see its MAVLink STATUSTEXT)",
                )
        raise LinkError(f"PARAM_SET {name}: no PARAM_VALUE within {timeout_s} s (3 tries)")

    def _commit(self, timeout_s: float) -> dict[str, float]:
        names = {i: n for n, i in self.param_index.items()}
        self.param_replies.clear()
        self.command(proto.CMD_PARAM_COMMIT)
        deadline = time.monotonic() + timeout_s
        while not set(names) <= set(self.param_replies):
            left = deadline - time.monotonic()
            if left <= 0:
                raise LinkError(f"PARAM_COMMIT: values in force not reported within {timeout_s} s")
            self._pump(left)
        return {names[i]: v for i, (_acc, v) in self.param_replies.items() if i in names}

    def close(self) -> None:
        if self.fast is not None:  # no tick reaches a node after its link is closed
            self.fast.bind(0)
            self.fast = None
        try:
            self.bus.shutdown()
        finally:
            if self.writer:
                self.writer.stop()
            if self.interface == "socketcand":
                time.sleep(0.3)  # let the daemon see the hang-up before a next session connects
