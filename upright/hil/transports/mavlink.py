"""MAVLink 2 over a byte stream (upright/hil/transports/streams.py), with the
project's dialect; logs a .tlog."""

from __future__ import annotations

import struct
import time
from pathlib import Path
from typing import Any

from .. import proto
from .base import LinkError, Reply, Transport
from .mav_hot import HotFrames
from .streams import _Stream

_TLOG_TIME = struct.Struct(">Q")


class MavlinkTransport(Transport):
    name = "serial (MAVLink)"

    def __init__(
        self,
        stream: _Stream,
        log_path: Path | None = None,
        sysid: int = 255,
        sim_clock_period_us: int | None = None,
        key: bytes | None = None,
        hot: bool = True,
    ) -> None:
        super().__init__()
        self.stream = stream
        self.synchronous = bool(getattr(stream, "synchronous", False))  # any object with read/write/close will do
        self.sim_clock = sim_clock_period_us is not None
        self.sim_period_us = sim_clock_period_us or 0
        self.sim_us = 0
        self.sim_ticks = 0
        mod = proto.mavlink_module()
        self.mod = mod
        self.mav = mod.MAVLink(None, srcSystem=sysid, srcComponent=0)
        self.mav.robust_parsing = True
        if key is not None:  # MAVLink 2 signing: sign everything, accept only signed frames back
            self.mav.signing.secret_key = key
            self.mav.signing.sign_outgoing = True
            self.mav.signing.timestamp = int((time.time() - 1420070400) * 1e5)  # 10 us since 2015, as the spec
        # the tick's frames packed and taken without pymavlink's objects (mav_hot.py);
        # signed links go through pymavlink whole
        self.hot = HotFrames(mod, self.mav) if hot and key is None else None
        # the in-process firmware's tick in C (upright/hil/native/fastlink.c), set by its DUT
        # (dut/fwsim.py): a MavTick bound to the node, or None for the tick in Python
        self.fast: Any = None
        self.tlog = open(log_path, "wb") if log_path else None
        self.params: dict[str, float] = {}
        self.telemetry: dict[str, Any] = {}
        self.heartbeats = 0
        self._dut_seq: int | None = None

    def _log(self, raw: bytes) -> None:
        if self.tlog:
            self.tlog.write(_TLOG_TIME.pack(int(time.time() * 1e6)) + raw)

    def _send(self, msg: Any, sample: bool = False) -> None:
        self._send_raw(msg.pack(self.mav), sample)

    def _send_raw(self, raw: bytes, sample: bool = False) -> None:
        self.mav.seq = (self.mav.seq + 1) % 256
        out = self.tx_filter(raw) if sample and self.tx_filter is not None else [raw]
        for b in out:
            self.stream.write(b)
            self._log(b)
            self.counters.sent += 1

    def _received(self, seq: int) -> None:
        """A frame from the node, whichever path took it: counted, and the
        frames its sequence number says were lost on the way."""
        if self._dut_seq is not None and seq != (self._dut_seq + 1) % 256:
            self.counters.lost += (seq - self._dut_seq - 1) % 256
        self._dut_seq = seq
        self.counters.received += 1

    def _hot_replies(self, data: bytes, now: float) -> bytes:
        """Takes the whole, valid UPR_TORQUE frames at the front of data (the
        lockstep reply, mav_hot.py) and returns what is left, from the first
        byte that is not one, for pymavlink. Only called while pymavlink holds
        no bytes of its own, so it sees every byte it would have."""
        hot = self.hot
        assert hot is not None
        at = 0
        while at < len(data):
            got = hot.torque(data, at)
            if got is None:
                break
            (idx, tau, tau_theta, tau_force, flags, state, tick), seq, n = got
            if self.tlog:
                self._log(data[at : at + n])
            self._received(seq)
            self.replies.append(Reply(idx, tau, tau_theta, tau_force, flags, state, now, tick))
            at += n
        return data[at:] if at else data

    def _pump(self, timeout_s: float) -> None:
        self._take(self.stream.read(timeout_s))

    def _take(self, data: bytes) -> None:
        """What was read: the tick's replies by the fast path, the rest by pymavlink."""
        if not data:
            return
        now = time.monotonic()
        if self.hot is not None and self.mav.buf_len() == 0:
            data = self._hot_replies(data, now)
            if not data:
                return
        try:
            msgs = self.mav.parse_buffer(data) or []
        except self.mod.MAVError:
            self.counters.rejected += 1
            msgs = []
        for m in msgs:
            t = m.get_type()
            if t == "BAD_DATA":
                self.counters.rejected += 1
                continue
            self._log(m.get_msgbuf())
            self._received(m.get_seq())
            if t == "UPR_TORQUE":
                self.replies.append(
                    Reply(
                        m.sample_idx,
                        m.tau_nm,
                        m.tau_theta_nm,
                        m.tau_force_nm,
                        m.flags,
                        m.state,
                        now,
                        getattr(m, "tick", 0),
                    )
                )
            elif t == "UPR_TELEMETRY":
                self.telemetry = m.to_dict()
                self.status = {
                    "state": m.state,
                    "flags": m.flags,
                    "rejects": {"unknown": m.rej_unknown, "length": m.rej_length, "crc": m.rej_crc, "seq": m.rej_seq},
                }
            elif t == "HEARTBEAT":
                self.heartbeats += 1
            elif t == "UPR_HEALTH":
                if self.health and m.uptime_ms < self.health.get("uptime_ms", 0):
                    self.resets += 1  # the node's uptime went back: it restarted
                self.health = m.to_dict()
                if m.fault_cause and (not self.fault_causes or self.fault_causes[-1] != m.fault_cause):
                    self.fault_causes.append(m.fault_cause)
            elif t == "STATUSTEXT":
                txt = m.text.decode(errors="replace") if isinstance(m.text, bytes) else m.text
                self.texts.append(txt.rstrip("\x00"))
            elif t == "PARAM_VALUE":
                pid = m.param_id.decode() if isinstance(m.param_id, bytes) else m.param_id
                self.params[pid.rstrip("\x00")] = m.param_value

    def send_sample(self, idx: int, enc: int, lc: tuple[int, int, int, int], age_us: int = 0) -> None:
        if self.hot is not None:
            self._send_raw(self.hot.sample(idx & 0xFFFFFFFF, int(enc), lc, int(age_us)), sample=True)
            return
        self._send(
            self.mod.MAVLink_upr_sensor_sample_message(idx & 0xFFFFFFFF, int(enc), list(lc), int(age_us)), sample=True
        )

    def one_pass(self) -> bool:
        return self.synchronous and self.hot is not None and self.tx_filter is None and hasattr(self.stream, "exchange")

    def tick(self, idx: int, enc: int, lc: tuple[int, int, int, int], age_us: int) -> Reply | None:
        """Transport.tick: the frames send_sample and send_tick write, packed
        alike (the same sequence numbers, the same tlog), in one write."""
        hot, mav = self.hot, self.mav
        assert hot is not None
        if self.fast is not None and self.stream.idle() and mav.buf_len() == 0:  # type: ignore[attr-defined]
            return self._fast_tick(idx, enc, lc, age_us)
        raw = hot.sample(idx & 0xFFFFFFFF, int(enc), lc, int(age_us))
        mav.seq = (mav.seq + 1) % 256
        frames: tuple[bytes, ...] = (raw,)
        if self.sim_clock:
            self._advance_clock()
            tick = hot.sim_tick(self.sim_us, self.sim_ticks)
            mav.seq = (mav.seq + 1) % 256
            frames = (raw, tick)
            raw = raw + tick
        if self.tlog:
            stamp = _TLOG_TIME.pack(int(time.time() * 1e6))  # written together: one time for both
            self.tlog.write(stamp + stamp.join(frames))
        self.counters.sent += len(frames)
        self._take(self.stream.exchange(raw))  # type: ignore[attr-defined]  # synchronous: a LoopbackStream
        return self._this_ticks(idx)

    def _fast_tick(self, idx: int, enc: int, lc: tuple[int, int, int, int], age_us: int) -> Reply | None:
        """tick() by the C side (MavTick): the same frames, sequence numbers,
        tlog records and replies, the node's other frames to pymavlink."""
        mav = self.mav
        tick_fields = None
        if self.sim_clock:
            self._advance_clock()
            tick_fields = (self.sim_us, self.sim_ticks)
        replies, rest, log = self.fast.tick(
            mav.seq,
            (idx & 0xFFFFFFFF, int(enc), lc[0], lc[1], lc[2], lc[3], int(age_us)),
            tick_fields,
            self.tlog is not None,
        )
        sent = 1 if tick_fields is None else 2
        mav.seq = (mav.seq + sent) % 256
        self.counters.sent += sent
        if log:
            self.tlog.write(log)  # type: ignore[union-attr]  # log_bytes come only with a tlog
        if replies:
            now = time.monotonic()
            for r_idx, tau, tau_theta, tau_force, flags, state, tick, seq in replies:
                self._received(seq)
                self.replies.append(Reply(r_idx, tau, tau_theta, tau_force, flags, state, now, tick))
        if rest:
            self._take(rest)
        return self._this_ticks(idx)

    def command(self, cmd: int) -> None:
        self._send(self.mod.MAVLink_upr_command_message(1, 1, cmd))

    def wait_heartbeat(self, timeout_s: float) -> None:
        """Wait for the node's first HEARTBEAT: a board's UART may drop what
        arrives before its firmware has enabled it (QEMU's STM32 USART does),
        so nothing is sent until the node has announced itself."""
        deadline = time.monotonic() + timeout_s
        while not self.heartbeats:
            left = deadline - time.monotonic()
            if left <= 0:
                raise LinkError(f"no HEARTBEAT from the node within {timeout_s} s of connecting")
            self._pump(left)

    def send_tick(self, again: bool = False) -> None:
        """Advance the node's clock by one period (again: repeat the last tick,
        whose frame was lost; the node answers it once more, idempotently)."""
        if not again:
            self._advance_clock()
        if self.hot is not None:
            self._send_raw(self.hot.sim_tick(self.sim_us, self.sim_ticks))
            return
        self._send(self.mod.MAVLink_upr_sim_tick_message(self.sim_us, self.sim_ticks))

    def set_param(self, name: str, value: float, timeout_s: float = 2.0) -> tuple[bool, float, str]:
        self.params.pop(name, None)
        n_txt = len(self.texts)
        self._send(self.mod.MAVLink_param_set_message(1, 1, name.encode(), float(value), 9))
        deadline = time.monotonic() + timeout_s
        while name not in self.params:
            left = deadline - time.monotonic()
            if left <= 0:
                raise LinkError(f"PARAM_SET {name}: no PARAM_VALUE within {timeout_s} s")
            self._pump(left)
        got = float(self.params[name])
        accepted = abs(got - value) <= 1e-6 * max(1.0, abs(value))
        reason = " ".join(self.texts[n_txt:]) if not accepted else ""
        return accepted, got, reason

    def _commit(self, timeout_s: float) -> dict[str, float]:
        from .. import params as ptable

        names = {p.name for p in ptable.table()}
        self.params.clear()
        self.command(proto.CMD_PARAM_COMMIT)
        deadline = time.monotonic() + timeout_s
        while not names <= set(self.params):
            left = deadline - time.monotonic()
            if left <= 0:
                raise LinkError(
                    f"PARAM_COMMIT: {len(names - set(self.params))} values in force not reported within {timeout_s} s"
                )
            self._pump(left)
        return dict(self.params)

    def close(self) -> None:
        if self.fast is not None:  # no tick reaches a node after its link is closed
            self.fast.bind(0)
            self.fast = None
        try:
            self.stream.close()
        finally:
            if self.tlog:
                self.tlog.close()


# ------------------------------------------------------------------ CAN
