"""Clients this project did not write: pymavlink's mavutil as a ground
station hears the SIL node's HEARTBEAT without speaking first."""

import socket
import subprocess
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
FW = ROOT / "build" / "host" / "upright_fw_host"


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.mark.skipif(not FW.exists(), reason="build the SIL firmware with make fw-host")
def test_ground_station_hears_heartbeat_within_1_5_s():
    from pymavlink import mavutil

    port = free_port()
    gcs = mavutil.mavlink_connection(f"tcpin:127.0.0.1:{port}", source_system=200)
    proc = subprocess.Popen(
        [str(FW), "--serial", f"tcp:127.0.0.1:{port}", "--free-running", "--quiet"],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        t0 = time.monotonic()
        hb = gcs.wait_heartbeat(timeout=3.0)
        dt = time.monotonic() - t0
        assert hb is not None, "no HEARTBEAT"
        assert dt <= 1.5, dt
        assert hb.get_srcSystem() == 1 and hb.system_status in (mavutil.mavlink.MAV_STATE_STANDBY,)
    finally:
        proc.terminate()
        proc.wait(5)
        gcs.close()
