"""Child processes of the placements that launch one (SIL, PIL): each in a
process group of its own, ended whole."""

from __future__ import annotations

import os
import signal
import socket
import subprocess
from pathlib import Path
from typing import Any

from ..._paths import CHECKOUT

# build/ of the checkout (an installed package looks for images and binaries from the working directory)
ROOT = CHECKOUT if CHECKOUT is not None else Path.cwd()


def terminate(proc: subprocess.Popen[Any], grace_s: float = 2.0) -> None:
    if proc.poll() is not None:
        return
    try:
        os.killpg(proc.pid, signal.SIGTERM)
    except ProcessLookupError:
        return
    try:
        proc.wait(grace_s)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])
