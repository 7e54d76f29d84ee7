"""SIL over a UNIX socket pair (transport.device = "socket": the host
firmware's --serial fd:N, as a simulator hands a SITL its serial ports as
sockets), with and without the bounded spin (transport.spin_us, the
firmware's --spin-us). The same firmware on another byte stream must give
the pty's trace bit for bit; the spin must leave an idle node asleep; the
node's end of the pair must be handed over again when a reset restarts
it; bad options are refused by name."""

import json
import os
import socket
import subprocess
import time
from pathlib import Path

import numpy as np
import pytest

from upright.hil import runner
from upright.hil import scenario as scn
from upright.hil.transports import DutExited

ROOT = Path(__file__).resolve().parents[2]
FW = ROOT / "build" / "host" / "upright_fw_host"
PTY = {"dut.kind": "sil", "transport.kind": "serial", "transport.device": "pty"}
SOCKET = {"dut.kind": "sil", "transport.kind": "serial", "transport.device": "socket"}
COLUMNS = ("theta_rad", "tau_nm", "tau_theta_nm", "tau_force_nm", "f_toe_n", "f_heel_n", "flags", "state")

pytestmark = pytest.mark.skipif(not FW.exists(), reason="build the SIL firmware with make fw-host")


@pytest.mark.parametrize("spin_us", [0, 200])
def test_a_socket_run_is_bit_identical_to_the_pty_run(spin_us, tmp_path):
    ref, got = {}, {}
    o = {"scenario.duration_s": 12.0}
    s_ref = runner.run(scn.load("push_recovery", {**PTY, **o}), tmp_path / "pty", progress=False, arrays=ref)
    s = runner.run(
        scn.load("push_recovery", {**SOCKET, **o, "transport.spin_us": spin_us}),
        tmp_path / "socket",
        progress=False,
        arrays=got,
    )
    assert s["as_expected"] and s_ref["as_expected"]
    assert len(got["t_s"]) == len(ref["t_s"]) == 12000
    for col in COLUMNS:
        assert np.array_equal(ref[col], got[col]), (col, float(np.abs(ref[col] - got[col]).max()))
    f = s["frames"]
    assert f["rejected"] == 0 and f["lost"] == 0 and f["received"] >= s["ticks"]
    assert (tmp_path / "socket" / "bus.tlog").stat().st_size > 0


@pytest.mark.parametrize("name", ["dut_reset", "corrupt_frames"])
def test_fault_scenarios_over_the_socket_pair(name, tmp_path):
    """A reset kills the node and starts it again: it must get its end of
    the pair again. Corrupted frames go through the same filter as on the pty."""
    sc = scn.load(scn.SCENARIO_DIR / "faults" / f"{name}.toml", {**SOCKET, "transport.spin_us": 200})
    s = runner.run(sc, tmp_path, progress=False, figure=False)
    bad = [(r["kind"], c) for r in s["faults"] for c in r["checks"] if not c["passed"]]
    assert s["as_expected"] and not bad, (bad, s["outcome"])
    assert s["outcome"] == "completed" and s["ticks"] == round(sc.scenario.duration_s / sc.rig.dt_s)


def _cpu_s(pid: int) -> float:
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")  # utime + stime


def _start(args: list[str], peer: socket.socket) -> subprocess.Popen:
    proc = subprocess.Popen(
        [str(FW), "--serial", f"fd:{peer.fileno()}", *args],
        pass_fds=(peer.fileno(),),
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
    )
    assert proc.stderr is not None
    line = proc.stderr.readline()
    assert "ready on serial fd:" in line, line
    return proc


def test_a_spinning_node_sleeps_while_its_link_is_idle():
    """The spin is bounded: with nothing arriving, the node reads for at
    most spin_us after the last bytes and then waits in poll; it does not
    keep a core busy. (A spin before every poll used half a core here, one
    without its bound a whole one.) Closing the harness's end ends the node."""
    ours, peer = socket.socketpair()
    proc = _start(["--lockstep", "--spin-us", "1000", "--quiet"], peer)
    try:
        peer.close()
        ours.sendall(b"\xfd\x00")  # bytes came (a frame's start): the spin runs once, then the node sleeps
        time.sleep(0.3)
        c0, t0 = _cpu_s(proc.pid), time.monotonic()
        time.sleep(1.5)
        cpu, wall = _cpu_s(proc.pid) - c0, time.monotonic() - t0
        assert cpu < 0.3 * wall, (cpu, wall)
        ours.close()  # the harness is gone: the node sees the end of its stream
        assert proc.wait(5) == 0
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()


@pytest.mark.parametrize(
    "args, says",
    [
        (["--serial", "fd:0", "--lockstep"], "not an open stream socket"),
        (["--serial", "fd:x", "--lockstep"], "--serial fd:"),
        (["--serial", "fd:70000", "--lockstep"], "--serial fd:"),
        (["--serial", "PEER", "--free-running", "--spin-us", "100"], "--spin-us is for a lockstep node"),
        (["--serial", "PEER", "--lockstep", "--spin-us", "1001"], "--spin-us"),
        (["--can", "vcan0", "--lockstep", "--spin-us", "100"], "--spin-us is for a lockstep node"),
    ],
)
def test_bad_link_options_are_refused_by_name(args, says):
    ours, peer = socket.socketpair()
    with ours, peer:
        args = [a.replace("PEER", f"fd:{peer.fileno()}") for a in args]
        r = subprocess.run(
            [str(FW), *args], pass_fds=(peer.fileno(),), stdin=subprocess.DEVNULL, capture_output=True, text=True
        )
    assert r.returncode != 0 and says in r.stderr, r.stderr


def test_a_socket_node_that_dies_is_noticed_at_once(tmp_path):
    """The harness keeps its copy of the node's end (a reset needs it), so
    the node's death closes nothing: it is noticed from the process, as on
    the pty, well before the silence timeout, and the record is left."""
    stub = tmp_path / "stub_fw.sh"
    stub.write_text(f'#!/bin/sh\nexec timeout -s KILL 1.5 {FW} "$@"\n')
    stub.chmod(0o755)
    o = {**SOCKET, "transport.spin_us": 200, "dut.binary": str(stub), "dut.timeout_s": 5.0}
    sc = scn.load("push_recovery", {**o, "scenario.duration_s": 600.0})  # far longer than 1.5 s at any speed
    with pytest.raises(DutExited, match="signal 9"):
        runner.run(sc, tmp_path / "out", progress=False)
    s = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert s["abort_reason"] == "dut_exited"
    # the tick loop ended with the process (1.5 s of wall time), not after the 5 s of silence;
    # the loop alone: the record written after it (run.mcap's frames) is not the notice's time
    assert s["loop_wall_s"] < 4.5, s["loop_wall_s"]


def test_a_spinning_node_on_tcp_keeps_its_loop_going():
    """--spin-us on a TCP link: the socket is non-blocking, so a spin that
    finds nothing returns to the loop, which goes on sending its HEARTBEATs
    (a blocking read there would hold the loop, and its watchdog, until the
    peer spoke again)."""
    from pymavlink import mavutil

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    gcs = mavutil.mavlink_connection(f"tcpin:127.0.0.1:{port}", source_system=200)
    proc = subprocess.Popen(
        [str(FW), "--serial", f"tcp:127.0.0.1:{port}", "--lockstep", "--spin-us", "1000", "--quiet"],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    try:
        assert gcs.wait_heartbeat(timeout=3.0) is not None, "no HEARTBEAT at all"
        gcs.write(b"\xfd\x00")  # bytes came: the node spins once, then finds nothing
        t0 = time.monotonic()
        heard = 0
        while heard < 2 and time.monotonic() - t0 < 5.0:
            heard += gcs.recv_match(type="HEARTBEAT", blocking=True, timeout=0.5) is not None
        assert heard == 2, "the node's loop stopped after the spin"
    finally:
        proc.terminate()
        proc.wait(5)
        gcs.close()
