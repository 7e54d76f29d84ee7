"""An MCAP writer for the run's recording: messages in batches, written from
the format's specification (mcap.dev/spec) with struct and zlib.

Why not Foxglove's `mcap` Writer: it builds a record object for every
message and writes it field by field, about 2.6 us a message here, which at
one trace message a tick was a tenth of the in-process loop's whole budget
at 50x real time. This writer takes a tick's messages, or a flush's, in one
call: each message's record header is one struct pack, a chunk is one join,
one zlib CRC and one zstd call. Foxglove's reader still checks every file
it writes (record/reader.py, every CRC, and the indexed reader over the
summary), so the two implementations are held to each other.

What it writes, in this order: the magic, Header, the schemas and channels,
then Chunks (each followed by its channels' MessageIndex records), DataEnd
with the data section's CRC, and the summary (the schemas and channels again,
Statistics, one ChunkIndex a chunk, the SummaryOffset records), Footer, and
the magic. A file cut off before finish() is readable up to its last
written chunk by a streaming reader.
"""

from __future__ import annotations

import struct
import zlib
from collections.abc import Iterable
from typing import IO

import numpy as np
import zstandard

MAGIC = b"\x89MCAP0\r\n"
# opcodes (the specification's record types)
OP_HEADER, OP_FOOTER, OP_SCHEMA, OP_CHANNEL, OP_MESSAGE = 0x01, 0x02, 0x03, 0x04, 0x05
OP_CHUNK, OP_MESSAGE_INDEX, OP_CHUNK_INDEX, OP_STATISTICS = 0x06, 0x07, 0x08, 0x0B
OP_SUMMARY_OFFSET, OP_DATA_END = 0x0E, 0x0F

_RECORD = struct.Struct("<BQ")  # opcode, content length
# a Message record's header: opcode, length, channel id, sequence, log time, publish time
_MESSAGE = struct.Struct("<BQHIQQ")
_MESSAGE_FIXED = _MESSAGE.size - _RECORD.size  # the content before the data: 22 bytes
_INDEX_ENTRY = struct.Struct("<QQ")  # a MessageIndex entry: log time, offset in the chunk's records


def _string(s: str) -> bytes:
    b = s.encode()
    return struct.pack("<I", len(b)) + b


def _record(op: int, content: bytes) -> bytes:
    return _RECORD.pack(op, len(content)) + content


class McapFile:
    """Writes one MCAP file to f. schema() and channel() before the first
    message; add_many() and add_packed() buffer messages into the open chunk,
    which is written once it holds chunk_size bytes, and at finish()."""

    def __init__(
        self,
        f: IO[bytes],
        profile: str = "",
        library: str = "",
        chunk_size: int = 256 * 1024,
        zstd_level: int = 1,
    ) -> None:
        self.f = f
        self.chunk_size = chunk_size
        self._z = zstandard.ZstdCompressor(level=zstd_level)
        self._pos = 0
        self._crc = 0  # of every byte written so far: the data section's CRC at DataEnd
        self._schemas: list[bytes] = []  # the records, repeated in the summary
        self._channels: list[bytes] = []
        self._chunk_indexes: list[bytes] = []
        self._counts: dict[int, int] = {}  # channel id -> messages
        self._n_messages = 0
        self._t0: int | None = None  # the file's first and last log time
        self._t1 = 0
        # the open chunk: its records' bytes, their length, each channel's (time, offset) pairs
        self._parts: list[bytes] = []
        self._len = 0
        self._index: dict[int, list[bytes]] = {}  # channel id -> its (time, offset) entries, packed
        self._c0: int | None = None
        self._c1 = 0
        self._finished = False
        self._write(MAGIC)
        self._write(_record(OP_HEADER, _string(profile) + _string(library)))

    def _write(self, b: bytes) -> None:
        self.f.write(b)
        self._pos += len(b)
        self._crc = zlib.crc32(b, self._crc)

    def schema(self, name: str, encoding: str, data: bytes) -> int:
        sid = len(self._schemas) + 1  # 0 is "no schema"
        rec = _record(OP_SCHEMA, struct.pack("<H", sid) + _string(name) + _string(encoding) + _u32_bytes(data))
        self._schemas.append(rec)
        self._write(rec)
        return sid

    def channel(self, topic: str, message_encoding: str, schema_id: int) -> int:
        cid = len(self._channels)
        meta = struct.pack("<I", 0)  # an empty map<string, string>
        rec = _record(
            OP_CHANNEL, struct.pack("<HH", cid, schema_id) + _string(topic) + _string(message_encoding) + meta
        )
        self._channels.append(rec)
        self._counts[cid] = 0
        self._write(rec)
        return cid

    def add_many(self, channel_id: int, messages: Iterable[tuple[int, bytes, int]]) -> None:
        """Messages (log time ns, data, sequence) on one channel, in time order."""
        pack, index, parts = _MESSAGE.pack, _INDEX_ENTRY.pack, self._parts
        ix = self._index.setdefault(channel_id, [])
        n = 0
        off = self._len
        first = last = None
        for t, data, seq in messages:
            head = pack(OP_MESSAGE, _MESSAGE_FIXED + len(data), channel_id, seq, t, t)
            parts.append(head)
            parts.append(data)
            ix.append(index(t, off))
            off += len(head) + len(data)
            if first is None:
                first = t
            last = t
            n += 1
        if first is not None and last is not None:
            self._added(channel_id, n, off - self._len, first, last)

    def add_packed(self, channel_id: int, rec: np.ndarray, times_ns: np.ndarray, first_seq: int) -> None:
        """Messages as a numpy array of whole Message records (message_dtype()),
        their data fields filled, in time order: the records' headers (opcode,
        length, channel, sequences from first_seq, log and publish time) are
        filled here, and the batch's index entries computed, not packed one
        by one."""
        n = len(rec)
        if n == 0:
            return
        size = rec.dtype.itemsize
        rec["op"] = OP_MESSAGE
        rec["len"] = size - _RECORD.size  # the record's content: all of it after opcode and length
        rec["channel"] = channel_id
        rec["seq"] = np.arange(first_seq, first_seq + n)
        rec["log"] = times_ns
        rec["pub"] = times_ns
        entries = np.empty((n, 2), dtype="<u8")
        entries[:, 0] = times_ns
        entries[:, 1] = self._len + size * np.arange(n, dtype="<u8")
        self._parts.append(rec.tobytes())
        self._index.setdefault(channel_id, []).append(entries.tobytes())
        self._added(channel_id, n, n * size, int(times_ns[0]), int(times_ns[-1]))

    def _added(self, channel_id: int, n: int, nbytes: int, first: int, last: int) -> None:
        self._len += nbytes
        self._counts[channel_id] += n
        self._n_messages += n
        self._c0 = first if self._c0 is None else min(self._c0, first)
        self._c1 = max(self._c1, last)
        if self._len >= self.chunk_size:
            self._close_chunk()

    def _close_chunk(self) -> None:
        if not self._parts or self._c0 is None:
            return
        records = b"".join(self._parts)
        body = self._z.compress(records)
        start = self._pos
        head = struct.pack("<QQQI", self._c0, self._c1, len(records), zlib.crc32(records))
        self._write(_record(OP_CHUNK, head + _string("zstd") + struct.pack("<Q", len(body)) + body))
        chunk_len = self._pos - start
        offsets = []
        for cid, ix in sorted(self._index.items()):
            if not ix:
                continue
            offsets.append(struct.pack("<HQ", cid, self._pos))
            entries = b"".join(ix)
            self._write(_record(OP_MESSAGE_INDEX, struct.pack("<HI", cid, len(entries)) + entries))
        index_len = self._pos - start - chunk_len
        om = b"".join(offsets)
        self._chunk_indexes.append(
            _record(
                OP_CHUNK_INDEX,
                struct.pack("<QQQQ", self._c0, self._c1, start, chunk_len)
                + struct.pack("<I", len(om))
                + om
                + struct.pack("<Q", index_len)
                + _string("zstd")
                + struct.pack("<QQ", len(body), len(records)),
            )
        )
        self._t0 = self._c0 if self._t0 is None else min(self._t0, self._c0)
        self._t1 = max(self._t1, self._c1)
        self._parts, self._len, self._index, self._c0, self._c1 = [], 0, {}, None, 0

    def flush(self) -> None:
        """The file's buffers to the OS (the open chunk stays open)."""
        self.f.flush()

    def finish(self) -> None:
        """The last chunk, DataEnd, the summary, Footer and the magic (idempotent)."""
        if self._finished:
            return
        self._finished = True
        self._close_chunk()
        self._write(_record(OP_DATA_END, struct.pack("<I", self._crc)))
        summary_start = self._pos
        crc = 0
        groups: list[tuple[int, int, int]] = []

        def group(op: int, recs: list[bytes]) -> None:
            nonlocal crc
            if not recs:
                return
            at = self._pos
            for r in recs:
                self._write(r)
                crc = zlib.crc32(r, crc)
            groups.append((op, at, self._pos - at))

        counts = b"".join(struct.pack("<HQ", c, n) for c, n in sorted(self._counts.items()))
        stats = _record(
            OP_STATISTICS,
            struct.pack(
                "<QHIIIIQQ",
                self._n_messages,
                len(self._schemas),
                len(self._channels),
                0,  # attachments
                0,  # metadata
                len(self._chunk_indexes),
                self._t0 or 0,
                self._t1,
            )
            + struct.pack("<I", len(counts))
            + counts,
        )
        group(OP_SCHEMA, self._schemas)
        group(OP_CHANNEL, self._channels)
        group(OP_STATISTICS, [stats])
        group(OP_CHUNK_INDEX, self._chunk_indexes)
        offset_start = self._pos
        group(OP_SUMMARY_OFFSET, [_record(OP_SUMMARY_OFFSET, struct.pack("<BQQ", *g)) for g in list(groups)])
        # Footer: summary start, summary offset start, and the CRC of the summary up to its own CRC field
        footer_head = _RECORD.pack(OP_FOOTER, 20) + struct.pack("<QQ", summary_start, offset_start)
        crc = zlib.crc32(footer_head, crc)
        self._write(footer_head + struct.pack("<I", crc))
        self._write(MAGIC)
        self.f.flush()


def message_dtype(payload: list[tuple[str, str]]) -> np.dtype:
    """A numpy record of one whole Message record whose data is these
    fields, packed (no padding): the record's header (opcode, length,
    channel, sequence, log time, publish time), then the payload's fields.
    Filled a column at a time, a batch of them is its bytes at once."""
    head = [("op", "u1"), ("len", "<u8"), ("channel", "<u2"), ("seq", "<u4"), ("log", "<u8"), ("pub", "<u8")]
    return np.dtype(head + payload)


def _u32_bytes(b: bytes) -> bytes:
    return struct.pack("<I", len(b)) + b
