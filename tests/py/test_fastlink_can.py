"""The in-process CAN tick's harness side in C (CanTick, upright/hil/native/
fl_can.c) must be the Python codec's (proto.CanCodec, itself held to
cantools): the same frames with the same E2E counters and CRCs, the same
decoding and E2E verdicts of what a node sends, damaged frames included, on
the codec's own E2E state; the same bus.asc lines (transports/asclog.py);
and a CanTransport ticking through it reports what one ticking in Python
does. The node is a ctypes callback in the sim port's CAN signature."""

import ctypes as C
import dataclasses
import random

import can
import pytest

from upright.hil import proto
from upright.hil.dut.fwsim import CAN_MAX, FRAME, Frame, fastlink
from upright.hil.transports import CanTransport
from upright.hil.transports.asclog import AscLog

EXCHANGE = C.CFUNCTYPE(C.c_size_t, C.c_void_p, C.c_void_p, C.c_size_t, C.c_void_p, C.c_size_t)


class FakeNode:
    """upr_sim_can_exchange's signature: records the frames, answers the next
    of `answers` (held over calls beyond the cap, as the sim port holds them)."""

    def __init__(self, answers: list[list[tuple[int, bytes]]] | None = None) -> None:
        self.got: list[list[tuple[int, bytes]]] = []
        self.answers = list(answers or [])
        self.held: list[tuple[int, bytes]] = []
        self.fn = EXCHANGE(self._exchange)
        self.addr = C.cast(self.fn, C.c_void_p).value

    def _exchange(self, sim, inp, n, out, cap):
        raw = C.string_at(inp, n * FRAME.size) if n else b""
        self.got.append([(fid, data[:dlc]) for fid, dlc, data in FRAME.iter_unpack(raw)])
        if n and self.answers:
            self.held += self.answers.pop(0)
        give, self.held = self.held[:cap], self.held[cap:]
        for i, (fid, data) in enumerate(give):
            C.memmove(out + i * FRAME.size, FRAME.pack(fid, len(data), data), FRAME.size)
        return len(give)

    def frames(self, frames: list[tuple[int, bytes]]) -> list[tuple[int, bytes]]:  # the Python path's node
        self.got.append(list(frames))
        out, self.held = self.held + (self.answers.pop(0) if frames and self.answers else []), []
        return out


def _can_tick(node: FakeNode, codec: proto.CanCodec, tables=None, tx=None):
    t = fastlink().CanTick(
        node.addr, tables or codec.tables(), codec.tx_ctr if tx is None else tx, codec.rx_last, proto.COUNTER_MOD
    )
    t.bind(1)
    return t


def _tick_frames(rnd: random.Random, cells: bool, sim: bool):
    lc = [rnd.randrange(65536) for _ in range(4)]
    out = []
    if cells:
        out += [("SENSOR_CELLS_A", (lc[0], lc[1])), ("SENSOR_CELLS_B", (lc[2], lc[3]))]
    sums = (proto.sensor_sum(lc[0], lc[2]), proto.sensor_sum(lc[1], lc[3]))
    out.append(("SENSOR", (rnd.randrange(16), rnd.randrange(-32768, 32768), *sums)))
    if sim:
        out.append(("SIM_TICK", (rnd.randrange(2**32),)))
    return out


@pytest.mark.parametrize("seed", range(20))
def test_the_frames_are_the_python_codecs(seed):
    """Ticks of every shape, long enough for the counters to wrap: the same
    ids and bytes, and the codec's counters moved on as its own pack moves them."""
    rnd = random.Random(seed)
    ref, codec, node = proto.CanCodec(), proto.CanCodec(), FakeNode()
    t = _can_tick(node, codec)
    for k in range(40):
        frames = _tick_frames(rnd, k % 3 == 0, k % 2 == 0)
        t.tick(tuple(frames), None)
        assert node.got[-1] == [ref.pack(name, v) for name, v in frames]
        assert codec.tx_ctr == ref.tx_ctr


def test_a_counter_kept_apart_or_a_wrong_data_id_gives_other_frames():
    """Negative controls: a CanTick counting on an array of its own leaves
    the codec's counters behind, so the next frame the codec sends repeats a
    counter the node has seen; one whose table has another data ID sends a
    CRC the codec would not."""
    rnd = random.Random(1)
    frames = tuple(_tick_frames(rnd, False, True))
    ref, codec, node = proto.CanCodec(), proto.CanCodec(), FakeNode()
    _can_tick(node, codec, tx=bytearray(len(codec.names))).tick(frames, None)
    first = [ref.pack(name, v) for name, v in frames]
    assert node.got[-1] == first  # the frames themselves are right
    assert codec.pack(*frames[0]) == first[0] != ref.pack(*frames[0])  # but the sequence is not
    tables = [list(m) for m in codec.tables()]
    tables[codec.index["SENSOR"]][3] ^= 1
    _can_tick(node, proto.CanCodec(), tables=tuple(map(tuple, tables))).tick(frames, None)
    assert node.got[-1][0] != first[0] and node.got[-1][1] == first[1]


def test_bad_values_are_refused_as_the_codec_refuses_them():
    codec = proto.CanCodec()
    t = _can_tick(FakeNode(), codec)
    with pytest.raises(ValueError, match="ENC_COUNT"):
        codec.pack("SENSOR", (0, 40000, 40000, 40000))
    with pytest.raises(ValueError, match="SENSOR.ENC_COUNT"):
        t.tick((("SENSOR", (0, 40000, 40000, 40000)),), None)
    with pytest.raises(KeyError):
        t.tick((("NO_SUCH", (0,)),), None)
    with pytest.raises(ValueError, match="by position"):
        t.tick((("SENSOR", (0, 1)),), None)
    assert codec.tx_ctr == bytearray(len(codec.names))  # nothing counted for the refused frames
    with pytest.raises(RuntimeError, match="no node"):
        fastlink().CanTick(FakeNode().addr, codec.tables(), codec.tx_ctr, codec.rx_last, 15).tick((), None)


def _node_frames(rnd: random.Random, node: proto.CanCodec, n: int) -> list[tuple[int, bytes]]:
    """What a node sends: its messages with their counters, some damaged,
    repeated, cut short, skipped, or of an id the DBC does not have."""
    out = []
    names = [m.name for m in node.db.messages]
    for _ in range(n):
        name = rnd.choice(names)
        lay = node.by_name[name]
        vals = {}
        for sname, _start, length, signed, scale, offset, lo, hi, _mask in lay.sigs:
            raw = rnd.randrange(1 << length) - ((1 << (length - 1)) if signed else 0)
            v = raw * scale + offset if (scale != 1 or offset) else raw
            if lo is not None and hi is not None:
                v = min(max(v, lo), hi)
            vals[sname] = v
        fid, data = node.encode(name, **vals)
        k = rnd.random()
        if k < 0.08:
            data = bytes([data[0] ^ 0x40]) + data[1:]
        elif k < 0.12:
            data = data[: rnd.randrange(len(data))]
        elif k < 0.16:
            out.append((fid, data))  # repeated
        elif k < 0.2:
            node.tx_ctr[node.index[name]] = (node.tx_ctr[node.index[name]] + 3) % proto.COUNTER_MOD
        elif k < 0.23:
            fid = 0x7AB
        out.append((fid, data))
    return out


@pytest.mark.parametrize("seed", range(30))
def test_what_a_node_sends_is_decoded_as_the_codec_decodes_it(seed):
    rnd = random.Random(seed)
    frames = _node_frames(rnd, proto.CanCodec(), 40)
    ref, codec = proto.CanCodec(), proto.CanCodec()
    want = []
    for fid, data in frames:
        try:
            want.append(ref.decode(fid, data))
        except KeyError:
            want.append(None)
    taken, text = _can_tick(FakeNode([frames]), codec).tick((("COMMAND", (proto.CMD_NOP, 0)),), None)
    assert repr(list(taken)) == repr(want)  # repr: floats alike to the bit, ints apart from floats
    assert codec.rx_last == ref.rx_last and text == ""


def test_the_asc_lines_are_the_writers(tmp_path):
    """bus.asc's lines from the C side: each AscLog's own for the same frame,
    direction and time (the time is the C side's clock, read back)."""
    rnd = random.Random(3)
    codec = proto.CanCodec()
    answers = [_node_frames(rnd, proto.CanCodec(), 5)]
    log = AscLog(tmp_path / "bus.asc")
    log.begin(1.7e9)
    sent = _tick_frames(rnd, True, True)
    _, text = _can_tick(FakeNode(answers), codec).tick(tuple(sent), log.started)
    ref = proto.CanCodec()
    frames = [(ref.pack(n, v), "Tx") for n, v in sent] + [((fid, d), "Rx") for fid, d in answers[0]]
    lines = text.splitlines(keepends=True)
    assert len(lines) == len(frames)
    for line, ((fid, data), d) in zip(lines, frames, strict=True):
        ts = float(line.split()[0])
        assert line == log._lines(log.started + ts, [(fid, data)], d), line
    log.stop()


class _Bus(can.BusABC):
    """An in-memory bus to a FakeNode, as SimCanBus is to the sim port."""

    channel_info = "fake"

    def __init__(self, node: FakeNode) -> None:
        super().__init__(channel="fake")
        self.node, self.tx, self.rx = node, [], []

    def send(self, msg, timeout=None):
        self.tx.append((msg.arbitration_id, bytes(msg.data)))

    def idle(self):
        return not self.tx and not self.rx

    def exchange(self, frames):
        tx, self.tx = self.tx + frames, []
        out, self.rx = self.rx + self.node.frames(tx), []
        return out

    def _recv_internal(self, timeout):
        if self.tx:
            tx, self.tx = self.tx, []
            self.rx += self.node.frames(tx)
        if not self.rx:
            return None, False
        fid, data = self.rx.pop(0)
        return can.Message(arbitration_id=fid, data=data, is_extended_id=False), False


@pytest.mark.parametrize("sim_clock", [False, True])
@pytest.mark.parametrize("seed", range(8))
def test_a_transport_ticking_in_c_reports_what_one_in_python_does(seed, sim_clock, tmp_path):
    seen = []
    for fast in (False, True):
        rnd = random.Random(seed)
        src = proto.CanCodec()
        answers = [_node_frames(rnd, src, rnd.randrange(0, 4)) for _ in range(80)]
        node = FakeNode(answers)
        t = CanTransport("fake", "fake", None, tmp_path / f"{fast}.asc", 1000 if sim_clock else None, bus=_Bus(node))
        t.synchronous = True
        if fast:
            c = t.codec
            t.fast = fastlink().CanTick(node.addr, c.tables(), c.tx_ctr, c.rx_last, proto.COUNTER_MOD)
            t.fast.bind(1)
        got = []
        for k in range(80):
            lc = (rnd.randrange(1, 65535), 2, 3, rnd.randrange(1, 65535))
            r = t.tick(k, rnd.randrange(-1000, 1000), lc, 1000 * (k % 3))
            got.append(None if r is None else dataclasses.replace(r, t_rx=0.0))
        t.close()
        lines = [" ".join(ln.split()[1:]) for ln in (tmp_path / f"{fast}.asc").read_text().splitlines()[5:]]
        seen.append(
            (
                repr(got),
                dataclasses.asdict(t.counters),
                t.status,
                t.health,
                t.fault_causes,
                repr(t.parts),
                t.param_replies,
                node.got,
                lines,
                bytes(t.codec.tx_ctr),
                bytes(t.codec.rx_last),
            )
        )
    assert seen[0] == seen[1]
    assert seen[0][1]["received"] > 0 and seen[0][1]["rejected"] + seen[0][1]["lost"] > 0  # it saw both


def test_the_sim_ports_frame_is_the_one_packed_here():
    assert C.sizeof(Frame) == FRAME.size and CAN_MAX == 256
