"""The socketcand handshake against a bridge that greets late: the last
session's frames ahead of "< hi >" (what QEMU's virtio-serial port hands a new
connection), a greeting split across reads, one that never comes, and one
that is wrong. A fake daemon on 127.0.0.1 plays the bridge."""

from __future__ import annotations

import socket
import threading
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager

import can
import pytest
from can.interfaces.socketcand import SocketCanDaemonBus

from upright.hil.transports.socketcand import open_socketcand

STALE = "< frame 181 1797329804.402177 0615000000000015 >< frame 180 1797329804.403001 01020304 >"
AFTER = "< frame 123 1797329805.000000 AABB >"


def _serve(conn: socket.socket, greeting: list[str]) -> None:
    for part in greeting:
        conn.sendall(part.encode())
        time.sleep(0.02)
    buf = b""
    conn.settimeout(5.0)
    answered = 0
    while answered < 2:  # "< open vcan0 >", "< rawmode >"
        chunk = conn.recv(256)
        if not chunk:
            return
        buf += chunk
        while b">" in buf:
            _, buf = buf.split(b">", 1)
            conn.sendall(b"< ok >")
            answered += 1
    time.sleep(0.05)
    conn.sendall(AFTER.encode())
    time.sleep(0.5)


@contextmanager
def fake_daemon(greet: Callable[[int], list[str] | None]) -> Iterator[tuple[int, list[int]]]:
    """A one-client-at-a-time daemon; `greet(n)` is the n-th connection's
    greeting (None: it says nothing and waits for the client to hang up)."""
    lst = socket.socket()
    lst.bind(("127.0.0.1", 0))
    lst.listen(4)
    lst.settimeout(0.2)
    seen: list[int] = []
    stop = threading.Event()

    def run() -> None:
        n = 0
        while not stop.is_set() and n < 10:
            try:
                conn, _ = lst.accept()
            except TimeoutError:
                continue
            with conn:
                seen.append(n)
                g = greet(n)
                n += 1
                if g is None:
                    conn.settimeout(10.0)
                    try:
                        while conn.recv(256):
                            pass
                    except OSError:
                        pass
                    continue
                try:
                    _serve(conn, g)
                except OSError:
                    pass

    t = threading.Thread(target=run, daemon=True)
    t.start()
    try:
        yield lst.getsockname()[1], seen
    finally:
        stop.set()
        t.join(timeout=15.0)
        lst.close()


def _kwargs(port: int) -> dict[str, object]:
    return {"host": "127.0.0.1", "port": port, "tcp_tune": True}


def _first_frame(bus: can.BusABC) -> can.Message | None:
    end = time.monotonic() + 3.0
    while time.monotonic() < end:
        m = bus.recv(timeout=0.2)
        if m is not None:
            return m
    return None


def test_stale_frames_ahead_of_the_greeting_are_dropped() -> None:
    with fake_daemon(lambda n: [STALE, "< hi >"]) as (port, seen):
        bus = open_socketcand("vcan0", _kwargs(port), greet_s=2.0)
        try:
            m = _first_frame(bus)
        finally:
            bus.shutdown()
    assert seen == [0], "opened at the first connection"
    assert m is not None and m.arbitration_id == 0x123 and bytes(m.data) == b"\xaa\xbb", (
        "the session's own frame arrives, none of the last session's"
    )


def test_python_cans_own_handshake_fails_on_the_same_bridge() -> None:
    """The negative control: without the tolerant step the open fails, as the
    vcan tier once did."""
    with fake_daemon(lambda n: [STALE, "< hi >"]) as (port, _):
        old = socket.getdefaulttimeout()
        socket.setdefaulttimeout(5.0)
        try:
            with pytest.raises(can.CanError, match="Expected '< hi >' got: '< frame 181"):
                SocketCanDaemonBus(channel="vcan0", **_kwargs(port))  # type: ignore[no-untyped-call]
        finally:
            socket.setdefaulttimeout(old)


def test_a_greeting_split_across_reads() -> None:
    with fake_daemon(lambda n: ["< frame 181 1.0 00 >< h", "i >"]) as (port, seen):
        bus = open_socketcand("vcan0", _kwargs(port), greet_s=2.0)
        bus.shutdown()
    assert seen == [0]


def test_a_bridge_that_never_greets_is_reconnected() -> None:
    """The bridge missed the hang-up: no greeting; the client hangs up and
    comes back, and the second connection is greeted."""
    with fake_daemon(lambda n: None if n == 0 else ["< hi >"]) as (port, seen):
        bus = open_socketcand("vcan0", _kwargs(port), greet_s=0.5)
        bus.shutdown()
    assert seen == [0, 1]


def test_a_wrong_greeting_is_an_error_not_a_frame() -> None:
    with fake_daemon(lambda n: ["< error unknown >"]) as (port, seen):
        with pytest.raises(can.CanError, match="Expected '< hi >' got: '< error unknown >'"):
            open_socketcand("vcan0", _kwargs(port), tries=2, greet_s=0.5)
    assert seen == [0, 1], "each try a connection of its own"


def test_silence_ends_in_an_error_within_the_bound() -> None:
    with fake_daemon(lambda n: None) as (port, seen):
        with pytest.raises(can.CanError, match="no '< hi >' within 0.3 s"):
            open_socketcand("vcan0", _kwargs(port), tries=2, greet_s=0.3)
    assert len(seen) == 2
