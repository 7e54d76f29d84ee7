"""A python-can socketcand client that survives what a bridge behind an
emulator's virtio-serial port does: frames of the last session before the
greeting, and a missed reconnect (the vcan tier's guest). CanTransport opens
its socketcand buses here."""

from __future__ import annotations

import functools
import socket
import time
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    import can


def expect_after_stale(bus: Any, want: str, deadline_s: float = 3.0) -> None:
    """python-can's handshake step, tolerant of the last session's frames.

    A bridge behind a virtio-serial port writes frames until it sees the
    host hang up; QEMU holds those it cannot deliver and hands them to the
    next connection, ahead of the bridge's "< hi >". They belong to nobody
    and are dropped (python-can's own step takes the first read as the
    answer, and failed the vcan tier once on a stale STATUS frame).
    Anything else is still a handshake error; no answer in `deadline_s`
    too (the bridge never saw the hang-up: the caller reconnects)."""
    import can

    sock: socket.socket = bus.__dict__["_SocketCanDaemonBus__socket"]
    buf, stale = "", 0
    end = time.monotonic() + deadline_s
    old = sock.gettimeout()
    try:
        while True:
            while (close := buf.find(">")) >= 0:
                msg, buf = buf[: close + 1].strip(), buf[close + 1 :]
                if msg == want:
                    if buf.strip():  # what followed it: python-can's to parse
                        bus.__dict__["_SocketCanDaemonBus__receive_buffer"] += buf
                    return
                if not msg.startswith("< frame "):
                    raise can.CanError(f"Expected '{want}' got: '{msg}'")
                stale += 1
            left = end - time.monotonic()
            if left <= 0:
                raise can.CanError(f"no '{want}' within {deadline_s} s ({stale} stale frames dropped)")
            sock.settimeout(left)
            try:
                chunk = sock.recv(256)
            except TimeoutError:
                continue
            if not chunk:
                raise can.CanError(f"connection closed before '{want}'")
            buf += chunk.decode("ascii", errors="replace")
    finally:
        sock.settimeout(old)


def open_socketcand(channel: str, kwargs: dict[str, Any], tries: int = 3, greet_s: float = 3.0) -> can.BusABC:
    """python-can's socketcand bus, with a handshake that drops the last
    session's frames (`expect_after_stale`), and whose socket is closed
    when its handshake fails (python-can leaves it open, and a daemon that
    serves one client then never frees the port: every later connection
    timed out). A bridge behind a virtio-serial port can also miss a quick
    reconnect and never greet; the closed socket is the hang-up it needs,
    so the open is retried, at most `tries` times."""
    from can.interfaces.socketcand import SocketCanDaemonBus

    last: Exception | None = None
    for k in range(tries):
        bus = SocketCanDaemonBus.__new__(SocketCanDaemonBus)
        bus._expect_msg = functools.partial(expect_after_stale, bus, deadline_s=greet_s)  # type: ignore[method-assign]
        try:
            SocketCanDaemonBus.__init__(bus, channel=channel, **kwargs)  # type: ignore[no-untyped-call]
            return bus
        except Exception as e:
            last = e
            sock = bus.__dict__.get("_SocketCanDaemonBus__socket")
            if sock is not None:
                sock.close()
            time.sleep(0.5 * (k + 1))
    assert last is not None
    raise last
