"""Clients this project did not write: pymavlink's mavutil as a ground
station (HEARTBEAT without speaking first, the parameter protocol), and the
bus logs in the tools of their formats (python-can, cantools, mavlogdump)."""

import os
import socket
import subprocess
import sys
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


@pytest.mark.parametrize("ext", ["asc", "blf"])
def test_can_logs_open_in_python_can_and_cantools(ext, tmp_path):
    """The harness's CAN bus log, written by its own transport (python-can's
    virtual bus here), opens in python-can's LogReader, converts with
    python-can's can_logconvert to candump's format, and decodes with
    `cantools decode` and the project's DBC: every frame, signals by name."""
    import can

    from upright.hil import proto
    from upright.hil.transports import CanTransport

    log = tmp_path / f"bus.{ext}"
    t = CanTransport("virtual", "upr-eco", 1_000_000, log)
    try:
        for k in range(20):
            t.send_sample(k, 100 + k, (32768, 32800, 32768, 32800), age_us=10)
    finally:
        t.close()
    frames = [m for m in can.LogReader(str(log)) if not m.is_error_frame]
    # 20 SENSOR frames, and the cells with the 1st (index 0) only: every 20th
    assert len(frames) == 22 and {m.arbitration_id for m in frames} == {0x100, 0x102, 0x103}
    bindir = Path(sys.executable).parent
    candump = tmp_path / "bus.log"
    subprocess.run([str(bindir / "can_logconvert"), str(log), str(candump)], check=True, capture_output=True)
    out = subprocess.run(
        [sys.executable, "-m", "cantools", "decode", str(proto.DBC_PATH)],
        stdin=open(candump),
        capture_output=True,
        text=True,
        check=True,
    ).stdout
    assert out.count("SENSOR(") == 20 and out.count("SENSOR_CELLS_B(") == 1, out[:500]
    assert "ENC_COUNT: 119" in out and "FH_SUM: 65600" in out and "LC4_COUNT: 32800" in out


def test_tlog_opens_in_mavlogdump_with_the_dialect(tmp_path):
    """A SIL run's bus.tlog in pymavlink's mavlogdump.py: the project's
    dialect registered as pymavlink.dialects.v20.upright (a sitecustomize on
    the path, as a user would after generating it), every sample and torque."""
    from upright.hil import proto, runner
    from upright.hil import scenario as scn

    sc = scn.load("push_recovery", {"dut.kind": "sil", "scenario.duration_s": 1.0})
    runner.run(sc, tmp_path / "run", progress=False, figure=False)
    shim = tmp_path / "shim"
    shim.mkdir()
    mav = Path(proto.mavlink_module().__file__)
    (shim / "sitecustomize.py").write_text(
        "import importlib.util, sys\n"
        "import pymavlink.dialects.v20 as v20\n"
        f"spec = importlib.util.spec_from_file_location('pymavlink.dialects.v20.upright', {str(mav)!r})\n"
        "mod = importlib.util.module_from_spec(spec)\n"
        "spec.loader.exec_module(mod)\n"
        "sys.modules['pymavlink.dialects.v20.upright'] = mod\n"
        "v20.upright = mod\n"
    )
    env = dict(os.environ, PYTHONPATH=str(shim), MAVLINK20="1")
    out = subprocess.run(
        [
            sys.executable,
            str(Path(sys.executable).parent / "mavlogdump.py"),
            "--dialect",
            "upright",
            "--types",
            "UPR_SENSOR_SAMPLE,UPR_TORQUE",
            str(tmp_path / "run" / "bus.tlog"),
        ],
        env=env,
        capture_output=True,
        text=True,
        check=True,
    ).stdout
    assert out.count("UPR_SENSOR_SAMPLE {") >= 1000 and out.count("UPR_TORQUE {") >= 1000, out[:300]


@pytest.mark.skipif(not FW.exists(), reason="build the SIL firmware with make fw-host")
def test_ground_station_parameter_protocol():
    """pymavlink as a ground station (not our harness) does what a GCS does
    with parameters: the whole list, a refused unsafe PARAM_SET and an
    accepted safe one, reads by name and by index, an unknown name."""
    from pymavlink import mavutil

    from upright.hil import params

    port = free_port()
    gcs = mavutil.mavlink_connection(f"tcpin:127.0.0.1:{port}", source_system=200)
    proc = subprocess.Popen(
        [str(FW), "--serial", f"tcp:127.0.0.1:{port}", "--free-running", "--quiet"],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )

    def answer(timeout=3.0):
        """The next PARAM_VALUE, and the STATUSTEXTs that came before it (a refusal's reason)."""
        texts = []
        t_end = time.monotonic() + timeout
        while time.monotonic() < t_end:
            m = gcs.recv_match(type=["PARAM_VALUE", "STATUSTEXT"], blocking=True, timeout=0.5)
            if m is None:
                continue
            if m.get_type() == "PARAM_VALUE":
                return m, texts
            texts.append(m.text)
        return None, texts

    def value(name_or_index, timeout=3.0):
        if isinstance(name_or_index, int):
            gcs.mav.param_request_read_send(1, 1, b"", name_or_index)
        else:
            gcs.mav.param_request_read_send(1, 1, name_or_index.encode(), -1)
        return gcs.recv_match(type="PARAM_VALUE", blocking=True, timeout=timeout)

    try:
        assert gcs.wait_heartbeat(timeout=3.0) is not None
        table = params.table()
        gcs.mav.param_request_list_send(1, 1)
        got = {}
        t0 = time.monotonic()
        while len(got) < len(table) and time.monotonic() - t0 < 5.0:
            m = gcs.recv_match(type="PARAM_VALUE", blocking=True, timeout=1.0)
            if m is not None:
                got[m.param_id] = (m.param_index, m.param_value, m.param_count)
        assert set(got) == {p.name for p in table}
        assert all(c == len(table) for _, _, c in got.values())
        kp = got["KP"][1]
        # unsafe: K_p below M g L (18) is refused, and the value in force stays
        gcs.mav.param_set_send(1, 1, b"KP", 0.1, mavutil.mavlink.MAV_PARAM_TYPE_REAL32)
        m, texts = answer()
        assert m is not None and m.param_id == "KP" and m.param_value == pytest.approx(kp)
        assert any("KP refused" in t for t in texts), texts
        # safe: a K_d inside (19)
        gcs.mav.param_set_send(1, 1, b"KD", 1.6, mavutil.mavlink.MAV_PARAM_TYPE_REAL32)
        m, texts = answer()
        assert m is not None and m.param_id == "KD" and m.param_value == pytest.approx(1.6), texts
        by_name = value("KD")
        by_index = value(by_name.param_index)
        assert by_index.param_id == "KD" and by_index.param_value == pytest.approx(1.6)
        gcs.mav.param_request_read_send(1, 1, b"NO_SUCH_PARAM", -1)
        text = gcs.recv_match(type="STATUSTEXT", blocking=True, timeout=3.0)
        assert text is not None and "unknown parameter" in text.text
    finally:
        proc.terminate()
        proc.wait(5)
        gcs.close()


MAVPROXY = Path(sys.executable).parent / "mavproxy.py"


@pytest.mark.skipif(not FW.exists(), reason="build the SIL firmware with make fw-host")
def test_mavproxy_param_module(tmp_path):
    """MAVProxy's console and its param module, as an operator would use them
    (commands on its stdin): it detects the node from its HEARTBEAT, fetches
    the whole list (MAVProxy first tries MAVLink FTP: the node, which has no
    files, answers with a NAK at once, so MAVProxy falls back to
    PARAM_REQUEST_LIST without waiting out its FTP timeouts; the node's HEARTBEAT says
    MAV_AUTOPILOT_GENERIC, so MAVProxy makes it its target), shows a value, sets a safe
    K_d, and an unsafe K_p is refused with the node's reason while the value
    in force stays."""
    import queue
    import re
    import threading

    from upright.hil import params

    port = free_port()
    mp = subprocess.Popen(
        [sys.executable, "-u", str(MAVPROXY), f"--master=tcpin:127.0.0.1:{port}", "--source-system=201"],
        cwd=tmp_path,
        stdin=subprocess.PIPE,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        bufsize=1,
    )
    lines: queue.Queue[str] = queue.Queue()
    seen: list[str] = []
    threading.Thread(target=lambda: [lines.put(x) for x in mp.stdout], daemon=True).start()

    def expect(pattern: str, timeout_s: float) -> re.Match:
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            try:
                line = lines.get(timeout=0.2)
            except queue.Empty:
                continue
            seen.append(line.rstrip())
            m = re.search(pattern, line)
            if m:
                return m
        raise AssertionError(f"MAVProxy never printed /{pattern}/ in {timeout_s} s; it printed:\n" + "\n".join(seen))

    def send(cmd: str) -> None:
        mp.stdin.write(cmd + "\n")
        mp.stdin.flush()

    def shown(name: str) -> float:
        send(f"param show {name}")
        return float(expect(rf"\b{name}\s+(-?[0-9.]+)", 5.0).group(1))

    fw = None
    try:
        expect(r"Waiting for heartbeat", 30.0)
        fw = subprocess.Popen(
            [str(FW), "--serial", f"tcp:127.0.0.1:{port}", "--free-running", "--quiet"],
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
        )
        expect(r"Detected vehicle 1:1", 10.0)
        n = int(expect(r"Received (\d+) parameters", 15.0).group(1))
        assert n == len(params.table())
        assert not [x for x in seen if "FTP: request timed out" in x], seen
        kp, kd = shown("KP"), shown("KD")
        assert kd != pytest.approx(1.6)
        send("param set KD 1.6")
        for _ in range(20):
            if shown("KD") == pytest.approx(1.6):
                break
        else:
            raise AssertionError("K_d = 1.6 never came back from the node")
        send("param set KP 0.1")  # below M g L: fails (18)
        expect(r"KP refused", 5.0)
        assert shown("KP") == pytest.approx(kp)
    finally:
        # MAVProxy 1.8.75's `exit` fails on a vehicle whose mode it cannot name ("Mode(0x00000000)")
        mp.terminate()
        try:
            mp.wait(timeout=10.0)
        except subprocess.TimeoutExpired:
            mp.kill()
            mp.wait()
        if fw is not None:
            fw.terminate()
            fw.wait(5)
