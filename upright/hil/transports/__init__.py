"""Transports: how samples reach the DUT and torques come back, one module
per link. Both kinds count frames sent, received, rejected (failed our
checks) and lost.

  base      the Transport interface, Reply, Counters, LinkError, DutExited
  streams   byte streams: PtyStream, SocketPairStream, TcpStream, SerialStream, open_stream
  loopback  LoopbackStream: an in-memory stream to a peer in this process (the in-process DUT)
  mavlink   MavlinkTransport, MAVLink 2 over a stream; logs a .tlog
  canbus    CanTransport, python-can with the DBC's codec and E2E; logs .asc or .blf
"""

from .base import Counters, DutExited, LinkError, Reply, Transport
from .canbus import CanTransport
from .loopback import LoopbackStream
from .mavlink import MavlinkTransport
from .streams import PtyStream, SerialStream, SocketPairStream, TcpStream, open_stream

__all__ = [
    "CanTransport",
    "Counters",
    "DutExited",
    "LinkError",
    "LoopbackStream",
    "MavlinkTransport",
    "PtyStream",
    "SocketPairStream",
    "Reply",
    "SerialStream",
    "TcpStream",
    "Transport",
    "open_stream",
]
