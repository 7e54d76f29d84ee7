"""Transports: how samples reach the DUT and torques come back.

A Transport has few methods (python-can's BusABC pattern): send_sample,
recv_reply, command, set_param, close. Two kinds:

  MavlinkTransport  MAVLink 2 over a byte stream: a pty the harness creates,
                    a tty (pyserial), or tcp:HOST:PORT (TCP_NODELAY). Logs a .tlog.
  CanTransport      python-can: SocketCAN (vcan0, can0) or any other interface
                    (slcan, pcan, ...). Logs .asc or .blf.

Both count frames sent, received, rejected (failed our checks) and lost.
"""

from __future__ import annotations

import os
import pty
import select
import socket
import struct
import termios
import time
import tty
from abc import ABC, abstractmethod
from dataclasses import dataclass
from pathlib import Path

from . import proto


class LinkError(RuntimeError):
    """A link that cannot be opened or used; the message says why."""


@dataclass
class Reply:
    sample_idx: int
    tau_nm: float
    tau_theta_nm: float
    tau_force_nm: float
    flags: int
    state: int
    t_rx: float = 0.0
    tick: int = 0  # a sim-clock node: the UPR_SIM_TICK this answers


@dataclass
class Counters:
    sent: int = 0
    received: int = 0
    rejected: int = 0
    lost: int = 0


class DutExited(LinkError):
    """The DUT's process ended (or its emulator did): noticed from the process, not from the silence."""


class Transport(ABC):
    name = "transport"

    sim_clock = False  # True: the node keeps the harness's time (send_tick after each tick's frames)

    def __init__(self):
        self.counters = Counters()
        self.replies: list = []  # torque replies not yet taken
        self.status: dict = {}  # latest DUT status: state, flags, rejects
        self.texts: list = []  # STATUSTEXTs received
        self.health: dict = {}  # latest UPR_HEALTH: the node's counters and fault cause
        self.fault_causes: list = []  # every FAULT cause UPR_HEALTH reported, in order (changes only)
        self.resets = 0  # times the node's uptime went back

    @abstractmethod
    def send_sample(self, idx: int, enc: int, lc: tuple, age_us: int = 0) -> None: ...

    @abstractmethod
    def _pump(self, timeout_s: float) -> None:
        """Read what arrives within timeout_s (at least one read) and handle it."""

    def recv_reply(self, timeout_s: float) -> Reply | None:
        """The next torque reply, or None after timeout_s."""
        deadline = time.monotonic() + timeout_s
        while not self.replies:
            left = deadline - time.monotonic()
            if left <= 0:
                return None
            self._pump(left)
        return self.replies.pop(0)

    def drain(self, t_s: float = 0.05) -> None:
        """Handle whatever arrives for t_s (status, late replies)."""
        end = time.monotonic() + t_s
        while True:
            left = end - time.monotonic()
            if left <= 0:
                return
            self._pump(left)

    @abstractmethod
    def command(self, cmd: int) -> None: ...

    def send_tick(self) -> None:
        """Advance a sim-clock node by one period; it answers with one reply."""
        raise LinkError(f"{self.name}: this link has no simulated clock")

    def set_param(self, name: str, value: float, timeout_s: float = 2.0) -> tuple:
        """(accepted, value in force, reason). Links without parameters raise."""
        raise LinkError(f"{self.name}: this link carries no parameters; pass them to the DUT at launch")

    def _commit(self, timeout_s: float) -> dict:
        """Send PARAM_COMMIT and collect {name: value in force} of every parameter."""
        raise LinkError(f"{self.name}: this link carries no parameters")

    def push_params(self, params: dict, timeout_s: float = 2.0) -> None:
        """Set a whole parameter set as one push: PARAM_BEGIN, a PARAM_SET each,
        PARAM_COMMIT. The node checks the set whole, so an intermediate
        combination never needs to pass, and a push that dies half way leaves
        the old, checked set in force (and the gain check as it was). Raises
        LinkError, naming the parameters, when the set in force is not this one."""
        self.command(proto.CMD_PARAM_BEGIN)
        for k, v in params.items():
            ok, got, why = self.set_param(k, v, timeout_s=timeout_s)
            if not ok:
                self.command(proto.CMD_PARAM_ABORT)
                raise LinkError(f"the DUT refused {k}={v:.6g} (kept {got:.6g}): {why}")
        n_txt = len(self.texts)
        in_force = self._commit(timeout_s)
        bad = {
            k: (v, in_force.get(k))
            for k, v in params.items()
            if k not in in_force or abs(in_force[k] - v) > 1e-6 * max(1.0, abs(v))
        }
        if bad:
            why = " ".join(self.texts[n_txt:]) or "no reason given"
            raise LinkError(
                f"the DUT refused the parameter set ({why}); wanted, in force: "
                + ", ".join(f"{k} {w:.6g}, {g}" for k, (w, g) in sorted(bad.items()))
            )

    def close(self) -> None:  # noqa: B027 - a default: a transport without resources has nothing to close
        pass

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


# ------------------------------------------------------------------ byte streams


class _Stream:
    def read(self, timeout_s: float) -> bytes: ...
    def write(self, data: bytes) -> None: ...
    def close(self) -> None: ...


class PtyStream(_Stream):
    """A pty pair the harness owns: the DUT opens `slave_path`."""

    def __init__(self):
        self.master, self.slave = pty.openpty()
        tty.setraw(self.slave)
        attrs = termios.tcgetattr(self.slave)
        attrs[3] &= ~termios.ECHO
        termios.tcsetattr(self.slave, termios.TCSANOW, attrs)
        self.slave_path = os.ttyname(self.slave)
        os.set_blocking(self.master, False)

    def read(self, timeout_s):
        try:
            r, _, _ = select.select([self.master], [], [], timeout_s)
        except (OSError, ValueError) as e:
            raise LinkError(f"pty {self.slave_path}: the link is gone ({e})") from None
        if not r:
            return b""
        try:
            return os.read(self.master, 65536)
        except (BlockingIOError, OSError):
            return b""

    def write(self, data):
        view = memoryview(data)
        while view:
            try:
                n = os.write(self.master, view)
                view = view[n:]
            except BlockingIOError:
                select.select([], [self.master], [], 0.1)
            except OSError as e:
                raise LinkError(f"pty {self.slave_path}: the link is gone ({e.strerror})") from None

    def close(self):
        for fd in (self.master, self.slave):
            try:
                os.close(fd)
            except OSError:
                pass


class TcpStream(_Stream):
    def __init__(self, host: str, port: int, connect_timeout_s: float = 10.0):
        deadline = time.monotonic() + connect_timeout_s
        last = None
        while time.monotonic() < deadline:
            try:
                self.sock = socket.create_connection((host, port), timeout=1.0)
                break
            except OSError as e:
                last = e
                time.sleep(0.05)
        else:
            raise LinkError(f"tcp:{host}:{port}: cannot connect: {last}")
        self.sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)  # 0.2 ms, not 40 ms, per exchange
        self.sock.setblocking(False)

    def read(self, timeout_s):
        r, _, _ = select.select([self.sock], [], [], timeout_s)
        if not r:
            return b""
        try:
            data = self.sock.recv(65536)
        except BlockingIOError:
            return b""
        if not data:
            raise LinkError("tcp peer closed the connection")
        return data

    def write(self, data):
        try:
            self.sock.setblocking(True)
            self.sock.sendall(data)
            self.sock.setblocking(False)
        except OSError as e:
            raise LinkError(f"tcp: the link is gone ({e.strerror or e})") from None

    def close(self):
        self.sock.close()


class SerialStream(_Stream):
    def __init__(self, device: str, baud: int = 921600):
        import serial  # pyserial

        try:
            self.ser = serial.Serial(device, baud, timeout=0)
        except serial.SerialException as e:
            raise LinkError(f"serial {device}: {e}") from None

    def read(self, timeout_s):
        deadline = time.monotonic() + timeout_s
        while True:
            data = self.ser.read(65536)
            if data or time.monotonic() >= deadline:
                return data
            time.sleep(0.0002)

    def write(self, data):
        self.ser.write(data)

    def close(self):
        self.ser.close()


def open_stream(device: str) -> _Stream:
    if device == "pty":
        return PtyStream()
    if device.startswith("tcp:"):
        host, _, port = device[4:].rpartition(":")
        if not host or not port.isdigit():
            raise LinkError(f"{device}: expected tcp:HOST:PORT")
        return TcpStream(host, int(port))
    return SerialStream(device)


# ------------------------------------------------------------------ MAVLink


class MavlinkTransport(Transport):
    name = "serial (MAVLink)"

    def __init__(
        self,
        stream: _Stream,
        log_path: Path | None = None,
        sysid: int = 255,
        sim_clock_period_us: int | None = None,
        key: bytes | None = None,
    ):
        super().__init__()
        self.stream = stream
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
        self.tlog = open(log_path, "wb") if log_path else None
        self.params: dict = {}
        self.telemetry: dict = {}
        self.heartbeats = 0
        self._dut_seq: int | None = None

    def _log(self, raw: bytes) -> None:
        if self.tlog:
            self.tlog.write(struct.pack(">Q", int(time.time() * 1e6)) + raw)

    tx_filter = None  # fault injection: callable(raw bytes of a sample) -> the byte strings to write now

    def _send(self, msg, sample: bool = False) -> None:
        raw = msg.pack(self.mav)
        self.mav.seq = (self.mav.seq + 1) % 256
        out = self.tx_filter(raw) if sample and self.tx_filter is not None else [raw]
        for b in out:
            self.stream.write(b)
            self._log(b)
            self.counters.sent += 1

    def _pump(self, timeout_s: float) -> None:
        data = self.stream.read(timeout_s)
        if not data:
            return
        now = time.monotonic()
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
            seq = m.get_seq()
            if self._dut_seq is not None and seq != (self._dut_seq + 1) % 256:
                self.counters.lost += (seq - self._dut_seq - 1) % 256
            self._dut_seq = seq
            self.counters.received += 1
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

    def send_sample(self, idx, enc, lc, age_us=0):
        self._send(
            self.mod.MAVLink_upr_sensor_sample_message(idx & 0xFFFFFFFF, int(enc), list(lc), int(age_us)), sample=True
        )

    def command(self, cmd):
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

    def send_tick(self, again: bool = False):
        """Advance the node's clock by one period (again: repeat the last tick,
        whose frame was lost; the node answers it once more, idempotently)."""
        if not again:
            self.sim_us += self.sim_period_us
            self.sim_ticks += 1
        self._send(self.mod.MAVLink_upr_sim_tick_message(self.sim_us, self.sim_ticks))

    def set_param(self, name, value, timeout_s=2.0):
        self.params.pop(name, None)
        n_txt = len(self.texts)
        self._send(self.mod.MAVLink_param_set_message(1, 1, name.encode(), float(value), 9))
        deadline = time.monotonic() + timeout_s
        while name not in self.params:
            left = deadline - time.monotonic()
            if left <= 0:
                raise LinkError(f"PARAM_SET {name}: no PARAM_VALUE within {timeout_s} s")
            self._pump(left)
        got = self.params[name]
        accepted = abs(got - value) <= 1e-6 * max(1.0, abs(value))
        reason = " ".join(self.texts[n_txt:]) if not accepted else ""
        return accepted, got, reason

    def _commit(self, timeout_s):
        from . import params as ptable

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

    def close(self):
        try:
            self.stream.close()
        finally:
            if self.tlog:
                self.tlog.close()


# ------------------------------------------------------------------ CAN


class CanTransport(Transport):
    name = "CAN"

    @staticmethod
    def _open_socketcand(can, channel: str, kwargs: dict, tries: int = 3):
        """python-can's socketcand bus, whose socket is closed when its handshake
        fails (python-can leaves it open, and a daemon that serves one client
        then never frees the port: every later connection timed out). A bridge
        behind a virtio-serial port can miss a quick reconnect and greet the
        next client with the last session's frames; the closed socket is the
        hang-up it needs, so the open is retried, at most `tries` times."""
        from can.interfaces.socketcand import SocketCanDaemonBus

        last: Exception | None = None
        for k in range(tries):
            bus = SocketCanDaemonBus.__new__(SocketCanDaemonBus)
            try:
                bus.__init__(channel=channel, **kwargs)
                return bus
            except Exception as e:
                last = e
                sock = bus.__dict__.get("_SocketCanDaemonBus__socket")
                if sock is not None:
                    sock.close()
                time.sleep(0.5 * (k + 1))
        assert last is not None
        raise last

    def __init__(
        self,
        interface: str,
        channel: str,
        bitrate: int | None = None,
        log_path: Path | None = None,
        socketcand: str | None = None,
    ):
        super().__init__()
        import can

        self.can = can
        kwargs = {}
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
            if interface == "socketcand":
                self.bus = self._open_socketcand(can, channel, kwargs)
            else:
                self.bus = can.Bus(interface=interface, channel=channel, receive_own_messages=False, **kwargs)
        except Exception as e:  # python-can raises several types by backend
            raise LinkError(f"CAN {interface}:{channel}: cannot open: {e}") from None
        finally:
            socket.setdefaulttimeout(old)
        self.codec = proto.CanCodec()
        self.interface = interface
        self.writer = None
        if log_path is not None:
            self.writer = can.Logger(str(log_path))
        self.param_replies: dict = {}
        idx = proto.dbc().get_message_by_name("PARAM_SET").get_signal_by_name("INDEX").choices
        self.param_index = {str(v): int(k) for k, v in idx.items()}
        self.name = f"CAN ({interface}:{channel})"

    def _send(self, name: str, **fields) -> None:
        fid, data = self.codec.encode(name, **fields)
        msg = self.can.Message(arbitration_id=fid, data=data, is_extended_id=False)
        self.bus.send(msg)
        if self.writer:
            msg.timestamp = time.time()
            self.writer.on_message_received(msg)
        self.counters.sent += 1

    def send_sample(self, idx, enc, lc, age_us=0):
        i = idx & 0x0F
        self._send("SENSOR_A", SAMPLE_IDX=i, ENC_COUNT=int(enc), LC1_COUNT=lc[0], LC2_COUNT=lc[1])
        self._send("SENSOR_B", SAMPLE_IDX=i, LC3_COUNT=lc[2], LC4_COUNT=lc[3], AGE_US=min(65535, int(age_us)))

    def _handle(self, msg) -> None:
        if self.writer:
            self.writer.on_message_received(msg)
        if msg.is_extended_id or msg.is_error_frame:
            self.counters.rejected += 1
            return
        try:
            name, f, e2e = self.codec.decode(msg.arbitration_id, bytes(msg.data))
        except KeyError:
            return  # another node's frame (or our own echo): not for us
        except Exception:
            self.counters.rejected += 1
            return
        if name in ("SENSOR_A", "SENSOR_B", "COMMAND", "PARAM_SET"):
            return  # host-to-node frames seen on the bus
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
            self.replies.append(
                Reply(
                    f["SAMPLE_IDX"],
                    f["TAU"],
                    f["TAU_THETA"],
                    f["TAU_FORCE"],
                    self.status.get("flags", 0),
                    self.status.get("state", 0),
                    time.monotonic(),
                )
            )
        elif name == "PARAM_VALUE":
            self.param_replies[f["INDEX"]] = (
                bool(f["ACCEPTED"]),
                struct.unpack("<f", struct.pack("<I", f["VALUE_BITS"]))[0],
            )
        elif name == "STATUS":
            self.status = {
                "state": f["STATE"],
                "flags": f["FLAGS"],
                "rejects": {"unknown": f["REJ_ID"], "length": f["REJ_LEN"], "crc": f["REJ_CRC"], "seq": f["REJ_SEQ"]},
            }

    def _pump(self, timeout_s):
        msg = self.bus.recv(timeout=timeout_s)
        if msg is not None:
            self._handle(msg)

    def command(self, cmd):
        self._send("COMMAND", CMD=cmd, ARG=0)

    def sync(self) -> None:
        """Start of a session: a node keeps its E2E receive counters from the
        last sender, so the first frame of each id from a new sender is
        rejected once (a counter jump) and resynchronises it. Spend that
        rejection on frames that do nothing: a NOP command, an invalid
        PARAM_SET index and a sample pair whose reply is dropped."""
        for _ in range(2):
            self._send("COMMAND", CMD=proto.CMD_NOP, ARG=0)
            self._send("PARAM_SET", INDEX=255, VALUE_BITS=0)
            # a sample pair with an index the harness never uses first (15): its reply is discarded
            self._send("SENSOR_A", SAMPLE_IDX=15, ENC_COUNT=0, LC1_COUNT=0, LC2_COUNT=0)
            self._send("SENSOR_B", SAMPLE_IDX=15, LC3_COUNT=0, LC4_COUNT=0, AGE_US=0)
        self.drain(0.25)  # socketcand daemons hold frames back briefly after rawmode
        self.param_replies.clear()
        self.replies.clear()
        self.counters = Counters()

    def set_param(self, name, value, timeout_s=2.0):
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

    def _commit(self, timeout_s):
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

    def close(self):
        try:
            self.bus.shutdown()
        finally:
            if self.writer:
                self.writer.stop()
            if self.interface == "socketcand":
                time.sleep(0.3)  # let the daemon see the hang-up before a next session connects
