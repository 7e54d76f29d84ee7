"""`upright run --live [HOST:PORT]`: run.mcap's channels served live over
Foxglove's WebSocket protocol (foxglove-sdk), so that Foxglove shows the
robot and its plots while the run goes.

The server listens on 127.0.0.1 unless told otherwise, and stops with the
run. A lockstep run goes many times faster than real time and a viewer
cannot take a message a tick: each topic is sent at most RATE_HZ times a
second of wall time (the latest message wins; the file keeps every one).
"""

from __future__ import annotations

import time
from typing import Any

RATE_HZ = {"/upright/trace": 100.0, "/tf": 30.0, "/upright/scene": 30.0}
DEFAULT_RATE_HZ = 100.0
DEFAULT = ("127.0.0.1", 8765)


def parse_address(text: str | None) -> tuple[str, int]:
    """HOST:PORT, :PORT or HOST (the port 8765); None: 127.0.0.1:8765."""
    if not text:
        return DEFAULT
    host, sep, port = text.rpartition(":")
    if not sep:
        host, port = text, str(DEFAULT[1])
    try:
        p = int(port)
    except ValueError:
        raise ValueError(f"--live: {text!r}: the port must be a number") from None
    if not 0 <= p <= 65535:
        raise ValueError(f"--live: {text!r}: the port must be 0..65535")
    return host or DEFAULT[0], p


class LiveView:
    """A Foxglove WebSocket server on its own context, with one channel a
    topic of run.mcap's; the Recorder hands it each message it writes."""

    def __init__(self, host: str, port: int, schemas: dict[str, tuple[str, bytes]]) -> None:
        import foxglove

        self._ctx = foxglove.Context()
        self.server = foxglove.start_server(name="upright", host=host, port=port, context=self._ctx)
        self.port = int(self.server.port)
        self._channels: dict[str, Any] = {
            topic: foxglove.Channel(
                topic,
                schema=foxglove.Schema(name=name, encoding="jsonschema", data=data),
                message_encoding="json",
                context=self._ctx,
            )
            for topic, (name, data) in schemas.items()
        }
        self._next: dict[str, float] = {}

    def due(self, topic: str) -> bool:
        """A message on topic would be sent now (the recorder makes the
        trace's JSON only for those)."""
        return time.monotonic() >= self._next.get(topic, 0.0)

    def publish(self, topic: str, log_time_ns: int, data: bytes) -> None:
        now = time.monotonic()
        if now < self._next.get(topic, 0.0):
            return
        self._next[topic] = now + 1.0 / RATE_HZ.get(topic, DEFAULT_RATE_HZ)
        ch = self._channels.get(topic)
        if ch is not None:
            ch.log(data, log_time=log_time_ns)

    def stop(self) -> None:
        for ch in self._channels.values():
            ch.close()
        self._channels.clear()
        self.server.stop()
