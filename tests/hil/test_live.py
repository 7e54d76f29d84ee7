"""`upright run --live`: a client speaking Foxglove's WebSocket protocol
(the SDK's subprotocol foxglove.sdk.v1, the ws-protocol v1 messages: serverInfo, advertise, subscribe, then binary
message data) sees the run while it goes, and the server goes with it."""

import json
import socket
import struct
import threading
import time
from pathlib import Path

import psutil
import pytest
from websockets.exceptions import ConnectionClosed

from upright.hil import record, runner
from upright.hil import scenario as scn
from upright.hil.live import parse_address


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def _connect(port: int, deadline: float):
    from websockets.sync.client import connect

    while True:
        try:
            return connect(f"ws://127.0.0.1:{port}", subprotocols=["foxglove.sdk.v1"], open_timeout=2)
        except OSError:
            if time.monotonic() > deadline:
                raise
            time.sleep(0.05)


def test_a_foxglove_client_watches_the_run(tmp_path):
    port = _free_port()
    # foxglove-sdk runs its servers on one runtime a process, made with the first and kept for
    # the next: started once here, so that what the run leaves is measured against it
    from upright.hil.live import LiveView

    LiveView("127.0.0.1", 0, {}).stop()
    threads_before = psutil.Process().num_threads() - sum(1 for x in threading.enumerate() if x.name == "tqdm_monitor")
    # lockstep, faster than real time: long enough to outlast the client's 1.5 s of watching
    sc = scn.load("push_recovery", {"scenario.duration_s": 120.0})
    done: dict = {}
    th = threading.Thread(
        target=lambda: done.update(s=runner.run(sc, tmp_path, progress=False, figure=False, live=("127.0.0.1", port)))
    )
    th.start()
    got: dict[str, list] = {record.TRACE_TOPIC: [], record.SCENE_TOPIC: []}
    try:
        ws = _connect(port, time.monotonic() + 10)
        with ws:
            chans = {}
            deadline = time.monotonic() + 10
            while len(chans) < 2 and time.monotonic() < deadline:
                m = json.loads(ws.recv(timeout=5))
                if m.get("op") == "advertise":
                    chans.update({c["topic"]: c for c in m["channels"] if c["topic"] in got})
            assert set(chans) == set(got), chans
            assert chans[record.SCENE_TOPIC]["schemaName"] == "foxglove.SceneUpdate"
            subs = {1: record.TRACE_TOPIC, 2: record.SCENE_TOPIC}
            ws.send(
                json.dumps(
                    {
                        "op": "subscribe",
                        "subscriptions": [{"id": i, "channelId": chans[t]["id"]} for i, t in subs.items()],
                    }
                )
            )
            deadline = time.monotonic() + 1.5
            while time.monotonic() < deadline:
                try:
                    data = ws.recv(timeout=0.5)
                except TimeoutError:
                    continue
                except ConnectionClosed:
                    break  # the run ended (its server stopped) before the watching did
                if isinstance(data, bytes) and data[0] == 0x01:
                    sub, ts = struct.unpack_from("<IQ", data, 1)
                    got[subs[sub]].append((ts, json.loads(data[13:])))
    finally:
        th.join(60)
    assert not th.is_alive() and done["s"]["outcome"] == "completed"
    # a lockstep or real-time run is rate-limited to what a viewer takes: at most 100 trace messages a second
    assert 20 <= len(got[record.TRACE_TOPIC]) <= 1.5 * 100 + 5, len(got[record.TRACE_TOPIC])
    assert got[record.SCENE_TOPIC] and {e["id"] for e in got[record.SCENE_TOPIC][0][1]["entities"]} >= {"body", "f_toe"}
    # the values are the trace's, tick for tick
    rows = (tmp_path / "trace.csv").read_text().splitlines()
    cols = rows[0].split(",")
    by_t = {round(float(r.split(",")[0]), 6): dict(zip(cols, r.split(","), strict=True)) for r in rows[1:]}
    for ts, m in got[record.TRACE_TOPIC]:
        assert ts == round(m["t_s"] * 1e9)
        row = by_t[round(m["t_s"], 6)]
        for c in ("theta_rad", "tau_nm", "f_toe_n", "plate_rad"):
            assert m[c] == pytest.approx(float(row[c]), rel=2e-5, abs=1e-9), c
    # the server stopped with the run: nothing of this process listens on its port (the closed
    # connections' TIME_WAIT is the kernel's), a server may bind it again, and no thread of its is left
    me = psutil.Process()
    assert not [c for c in me.net_connections(kind="tcp") if c.laddr and c.laddr.port == port and c.status == "LISTEN"]
    with socket.socket() as s:
        s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        s.bind(("127.0.0.1", port))

    def others() -> int:  # the process's threads but tqdm's monitor, which the runner's progress bar may start
        return psutil.Process().num_threads() - sum(1 for x in threading.enumerate() if x.name == "tqdm_monitor")

    for _ in range(50):
        if others() <= threads_before:
            break
        time.sleep(0.1)
    names = sorted(Path(f"/proc/self/task/{x.id}/comm").read_text().strip() for x in psutil.Process().threads())
    assert others() <= threads_before, (names, threading.enumerate())
    assert [x for x in threading.enumerate() if x.name not in ("MainThread", "tqdm_monitor")] == []


def test_live_addresses_are_checked():
    assert parse_address(None) == ("127.0.0.1", 8765)
    assert parse_address(":9000") == ("127.0.0.1", 9000)
    assert parse_address("127.0.0.1:0") == ("127.0.0.1", 0)
    for bad in ("host:port", "127.0.0.1:70000"):
        with pytest.raises(ValueError, match="--live"):
            parse_address(bad)
