"""Byte streams for the MAVLink transport: a pty the harness creates, a tty
(pyserial), or tcp:HOST:PORT (TCP_NODELAY)."""

from __future__ import annotations

import os
import pty
import select
import socket
import termios
import time
import tty
from abc import ABC, abstractmethod

from .base import LinkError


def _write_all(fd: int, data: bytes, what: str) -> None:
    """All of data to a non-blocking fd, waiting while it is full."""
    view = memoryview(data)
    while view:
        try:
            view = view[os.write(fd, view) :]
        except BlockingIOError:
            select.select([], [fd], [], 0.1)
        except OSError as e:
            raise LinkError(f"{what}: the link is gone ({e.strerror})") from None


class _Stream(ABC):
    synchronous = False  # True: a peer in this process answers within write(); reads never wait

    @abstractmethod
    def read(self, timeout_s: float) -> bytes:
        """What arrives within timeout_s; b"" when nothing does."""

    @abstractmethod
    def write(self, data: bytes) -> None: ...

    @abstractmethod
    def close(self) -> None: ...


class PtyStream(_Stream):
    """A pty pair the harness owns: the DUT opens `slave_path`."""

    def __init__(self) -> None:
        self.master, self.slave = pty.openpty()
        tty.setraw(self.slave)
        attrs = termios.tcgetattr(self.slave)
        attrs[3] &= ~termios.ECHO
        termios.tcsetattr(self.slave, termios.TCSANOW, attrs)
        self.slave_path = os.ttyname(self.slave)
        os.set_blocking(self.master, False)

    def read(self, timeout_s: float) -> bytes:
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

    def write(self, data: bytes) -> None:
        _write_all(self.master, data, f"pty {self.slave_path}")

    def close(self) -> None:
        for fd in (self.master, self.slave):
            try:
                os.close(fd)
            except OSError:
                pass


class SocketPairStream(_Stream):
    """A connected pair of UNIX stream sockets the harness owns: the DUT is
    given `peer_fd` (the host firmware's --serial fd:N), as a simulator hands
    a SITL its serial ports as sockets. With spin_s > 0 a read tries again
    without sleeping for up to spin_s before it waits in select: a lockstep
    peer's answer is then taken without a wake-up (the cost is a core kept
    busy for that long)."""

    def __init__(self, spin_s: float = 0.0) -> None:
        self.sock, self.peer = socket.socketpair(socket.AF_UNIX, socket.SOCK_STREAM)
        self.sock.setblocking(False)
        self.fd = self.sock.fileno()
        self.peer_fd = self.peer.fileno()
        self.spin_s = spin_s

    def _read_now(self) -> bytes | None:
        """What is waiting, or None when nothing is."""
        try:
            data = os.read(self.fd, 65536)
        except BlockingIOError:
            return None
        except OSError as e:
            raise LinkError(f"socket link: the link is gone ({e.strerror})") from None
        if not data:
            raise LinkError("socket link: the DUT closed its end")
        return data

    def read(self, timeout_s: float) -> bytes:
        if self.spin_s > 0.0:
            end = time.perf_counter() + min(self.spin_s, timeout_s)
            while True:
                data = self._read_now()
                if data is not None:
                    return data
                if time.perf_counter() >= end:
                    break
        try:
            r, _, _ = select.select([self.fd], [], [], timeout_s)
        except (OSError, ValueError) as e:
            raise LinkError(f"socket link: the link is gone ({e})") from None
        return (self._read_now() or b"") if r else b""

    def write(self, data: bytes) -> None:
        _write_all(self.fd, data, "socket link")

    def close(self) -> None:
        # the peer's end stays open here while the DUT lives: a DUT restarted mid-run
        # is given the same end again
        self.sock.close()
        self.peer.close()


class TcpStream(_Stream):
    def __init__(self, host: str, port: int, connect_timeout_s: float = 10.0) -> None:
        deadline = time.monotonic() + connect_timeout_s
        last: OSError | None = None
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

    def read(self, timeout_s: float) -> bytes:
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

    def write(self, data: bytes) -> None:
        try:
            self.sock.setblocking(True)
            self.sock.sendall(data)
            self.sock.setblocking(False)
        except OSError as e:
            raise LinkError(f"tcp: the link is gone ({e.strerror or e})") from None

    def close(self) -> None:
        self.sock.close()


class SerialStream(_Stream):
    def __init__(self, device: str, baud: int = 921600) -> None:
        import serial  # pyserial

        try:
            self.ser = serial.Serial(device, baud, timeout=0)
        except serial.SerialException as e:
            raise LinkError(f"serial {device}: {e}") from None

    def read(self, timeout_s: float) -> bytes:
        deadline = time.monotonic() + timeout_s
        while True:
            data = self.ser.read(65536)
            if data or time.monotonic() >= deadline:
                return bytes(data)
            time.sleep(0.0002)

    def write(self, data: bytes) -> None:
        self.ser.write(data)

    def close(self) -> None:
        self.ser.close()


def open_stream(device: str) -> _Stream:
    if device == "pty":
        return PtyStream()
    if device == "socket":
        return SocketPairStream()
    if device.startswith("tcp:"):
        host, _, port = device[4:].rpartition(":")
        if not host or not port.isdigit():
            raise LinkError(f"{device}: expected tcp:HOST:PORT")
        return TcpStream(host, int(port))
    return SerialStream(device)


# ------------------------------------------------------------------ MAVLink
