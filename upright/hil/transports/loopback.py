"""An in-memory byte stream to a peer in the same process: the in-process
DUT's link (upright/hil/dut/inproc.py). The harness's MavlinkTransport runs over it
unchanged, so an in-process run packs and parses every frame with the
dialect's codec, counts and logs them, as it does over a pty or a UART."""

from __future__ import annotations

from collections.abc import Callable

from .base import LinkError
from .streams import _Stream


class LoopbackStream(_Stream):
    """What the harness writes goes to `peer(data)`, which returns the peer's
    answer bytes at once; read() hands them back. Synchronous: every answer
    is there when read() is called, so a read that finds nothing has nothing
    to wait for (the transport then does not wait). What is written between
    two reads reaches the peer in one call, as bytes written back to back
    reach a node in one read of its UART or socket."""

    synchronous = True

    def __init__(self, peer: Callable[[bytes], bytes]) -> None:
        self.peer = peer
        self._rx = bytearray()
        self._tx: list[bytes] = []
        self.closed = False

    def read(self, timeout_s: float) -> bytes:
        if self.closed:
            raise LinkError("loopback: the link is closed")
        if self._tx:
            out, self._tx = self._tx, []
            self._rx += self.peer(b"".join(out))
        data = bytes(self._rx)
        self._rx.clear()
        return data

    def write(self, data: bytes) -> None:
        if self.closed:
            raise LinkError("loopback: the link is closed")
        self._tx.append(bytes(data))

    def idle(self) -> bool:
        """Nothing written and not yet sent, nothing answered and not yet read."""
        return not self._tx and not self._rx

    def exchange(self, data: bytes) -> bytes:
        """write(data) then read(): what the peer answers to everything
        written since the last read, in one call."""
        self.write(data)
        return self.read(0.0)

    def close(self) -> None:
        self.closed = True
