/*
 * upright.hil._fastlink: the harness's side of one in-process lockstep tick
 * over MAVLink, in C.
 *
 * The in-process firmware (firmware/ports/sim/, upright/hil/dut/fwsim.py)
 * answers a tick within a function call, so what is left of a tick's time is
 * the harness's own: packing UPR_SENSOR_SAMPLE and UPR_SIM_TICK, the tlog
 * records, and taking UPR_TORQUE back. In Python (transports/mav_hot.py)
 * that is about 9 us of the 20 us a tick has at 50x real time. This module
 * does the same work in one call:
 *
 *   - the frames are packed from the dialect's layout as pymavlink's
 *     generated module states it (each message's struct format, id and
 *     CRC_EXTRA, handed over at construction): no layout is written here;
 *   - the bytes go into the node through the sim port's own entry point
 *     (upr_sim_serial_exchange, by address), and what it wrote comes back;
 *   - the whole, unsigned, CRC-good UPR_TORQUE frames at the front of it are
 *     taken, as mav_hot.HotFrames.torque takes them; the first byte that is
 *     not one, and everything after it, is handed back for pymavlink, so the
 *     stream's state, the rejects and every other message stay pymavlink's;
 *   - the tlog records of both directions are returned as one bytes object
 *     (an 8-byte big-endian time in microseconds before each frame).
 *
 * tests/py/test_fastlink.py holds it byte for byte to mav_hot.HotFrames
 * (which tests/py/test_mav_hot.py holds to pymavlink) and reply for reply to
 * its parse, damaged frames included. SIL and PIL keep the Python codec.
 *
 * Not thread-safe (one transport's state); each call is bounded: the node's
 * output is read at most FL_RX_CAP bytes at a time, until it has no more.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>

#include <stdint.h>
#include <string.h>
#include <time.h>

#define FL_STX_V2     0xFDu
#define FL_HEADER_LEN 10u /* STX, LEN, INCOMPAT, COMPAT, SEQ, SYSID, COMPID, MSGID (3) */
#define FL_MAX_FIELDS 16u /* fields a message's layout may have (the tick's have 7 at most) */
#define FL_MAX_FRAME  (FL_HEADER_LEN + 255u + 2u)
#define FL_RX_CAP     16384u /* UPR_SIM_TX_CAP: what one exchange returns at most */

typedef size_t (*fl_exchange_fn)(void *sim, const uint8_t *in, size_t len, uint8_t *out, size_t cap);

/* One message's layout: its fields' struct codes in wire order, its id and CRC_EXTRA. */
typedef struct {
    char code[FL_MAX_FIELDS];
    unsigned n;
    unsigned size; /* the payload's length, untruncated */
    uint32_t msgid;
    uint8_t extra;
} fl_layout_t;

typedef struct {
    PyObject_HEAD fl_exchange_fn exchange;
    void *sim;
    uint8_t sysid, compid;
    fl_layout_t sample, sim_tick, torque;
    uint8_t rx[FL_RX_CAP];
} MavTick;

/* CRC-16/MCRF4XX (X.25), as MAVLink and pymavlink compute it. */
static uint16_t fl_crc(const uint8_t *p, size_t n, uint16_t crc)
{
    for (size_t i = 0; i < n; i++) {
        uint8_t t = (uint8_t)(p[i] ^ (uint8_t)(crc & 0xFFu));
        t = (uint8_t)(t ^ (uint8_t)(t << 4));
        crc = (uint16_t)((crc >> 8) ^ ((uint16_t)t << 8) ^ ((uint16_t)t << 3) ^ ((uint16_t)t >> 4));
    }
    return crc;
}

static unsigned fl_code_size(char c)
{
    switch (c) {
    case 'b':
    case 'B': return 1;
    case 'h':
    case 'H': return 2;
    case 'i':
    case 'I':
    case 'f': return 4;
    case 'q':
    case 'Q':
    case 'd': return 8;
    default: return 0;
    }
}

/* A layout from (struct format, msgid, crc_extra): "<" then codes, each with an optional count. */
static int fl_layout(PyObject *spec, fl_layout_t *l, const char *what)
{
    const char *fmt;
    unsigned long msgid;
    int extra;
    if (!PyArg_ParseTuple(spec, "ski", &fmt, &msgid, &extra)) {
        return -1;
    }
    memset(l, 0, sizeof *l);
    l->msgid = (uint32_t)(msgid & 0xFFFFFFu);
    l->extra = (uint8_t)extra;
    if (*fmt != '<') {
        PyErr_Format(PyExc_ValueError, "%s: layout %s is not little-endian", what, fmt);
        return -1;
    }
    for (const char *p = fmt + 1; *p;) {
        unsigned count = 0;
        while (*p >= '0' && *p <= '9') {
            count = count * 10u + (unsigned)(*p++ - '0');
        }
        if (count == 0) {
            count = 1;
        }
        unsigned sz = fl_code_size(*p);
        if (sz == 0 || l->n + count > FL_MAX_FIELDS) {
            PyErr_Format(PyExc_ValueError, "%s: layout %s has a field this codec does not take", what, fmt);
            return -1;
        }
        for (unsigned k = 0; k < count; k++) {
            l->code[l->n++] = *p;
            l->size += sz;
        }
        p++;
    }
    return 0;
}

/* One field into the payload at p, by its code, as struct.pack does (a value out of range is an error). */
static int fl_put(uint8_t *p, char code, PyObject *v)
{
    if (code == 'f' || code == 'd') {
        double d = PyFloat_AsDouble(v);
        if (d == -1.0 && PyErr_Occurred()) {
            return -1;
        }
        if (code == 'f') {
            float f = (float)d;
            memcpy(p, &f, 4);
        } else {
            memcpy(p, &d, 8);
        }
        return 0;
    }
    int overflow = 0;
    long long x = PyLong_AsLongLongAndOverflow(v, &overflow);
    if (x == -1 && PyErr_Occurred()) {
        return -1;
    }
    unsigned long long u = (unsigned long long)x;
    int ok = !overflow;
    unsigned sz = fl_code_size(code);
    switch (code) {
    case 'B': ok = ok && x >= 0 && x <= 0xFF; break;
    case 'b': ok = ok && x >= -128 && x <= 127; break;
    case 'H': ok = ok && x >= 0 && x <= 0xFFFF; break;
    case 'h': ok = ok && x >= -32768 && x <= 32767; break;
    case 'I': ok = ok && x >= 0 && x <= 0xFFFFFFFFLL; break;
    case 'i': ok = ok && x >= INT32_MIN && x <= INT32_MAX; break;
    case 'q': break;
    case 'Q':
        if (overflow > 0) { /* above LLONG_MAX: take it unsigned */
            PyErr_Clear();
            u = PyLong_AsUnsignedLongLong(v);
            if (PyErr_Occurred()) {
                return -1;
            }
            ok = 1;
        } else {
            ok = ok && x >= 0;
        }
        break;
    default: ok = 0; break;
    }
    if (!ok) {
        PyErr_Format(PyExc_OverflowError, "'%c' format requires a value in its range", code);
        return -1;
    }
    for (unsigned k = 0; k < sz; k++) {
        p[k] = (uint8_t)(u >> (8u * k));
    }
    return 0;
}

/* A MAVLink 2 frame of this layout and these values (in wire order) at out: its length, or 0 on error. */
static size_t fl_frame(const MavTick *self, const fl_layout_t *l, uint8_t seq, PyObject *const *vals, uint8_t *out)
{
    uint8_t *payload = out + FL_HEADER_LEN;
    unsigned at = 0;
    for (unsigned i = 0; i < l->n; i++) {
        if (fl_put(payload + at, l->code[i], vals[i]) < 0) {
            return 0;
        }
        at += fl_code_size(l->code[i]);
    }
    unsigned len = l->size;
    while (len > 1u && payload[len - 1u] == 0u) { /* MAVLink 2 drops trailing zeros, keeping one byte */
        len--;
    }
    out[0] = FL_STX_V2;
    out[1] = (uint8_t)len;
    out[2] = 0;
    out[3] = 0;
    out[4] = seq;
    out[5] = self->sysid;
    out[6] = self->compid;
    out[7] = (uint8_t)(l->msgid & 0xFFu);
    out[8] = (uint8_t)((l->msgid >> 8) & 0xFFu);
    out[9] = (uint8_t)(l->msgid >> 16);
    uint16_t crc = fl_crc(out + 1, FL_HEADER_LEN - 1u + len, 0xFFFFu);
    crc = fl_crc(&l->extra, 1, crc);
    out[FL_HEADER_LEN + len] = (uint8_t)(crc & 0xFFu);
    out[FL_HEADER_LEN + len + 1u] = (uint8_t)(crc >> 8);
    return FL_HEADER_LEN + len + 2u;
}

/* The length of the whole, unsigned, CRC-good frame of layout l at p (n bytes there), or 0. */
static size_t fl_is_frame(const fl_layout_t *l, const uint8_t *p, size_t n)
{
    if (n < FL_HEADER_LEN + 2u || p[0] != FL_STX_V2 || p[2] != 0u) {
        return 0;
    }
    size_t plen = p[1];
    size_t end = FL_HEADER_LEN + plen + 2u;
    uint32_t msgid = (uint32_t)p[7] | (uint32_t)p[8] << 8 | (uint32_t)p[9] << 16;
    if (n < end || plen == 0u || plen > l->size || msgid != l->msgid) {
        return 0;
    }
    uint16_t crc = fl_crc(p + 1, FL_HEADER_LEN - 1u + plen, 0xFFFFu);
    crc = fl_crc(&l->extra, 1, crc);
    if (crc != (uint16_t)(p[end - 2u] | (uint16_t)p[end - 1u] << 8)) {
        return 0;
    }
    return end;
}

/* The frame's fields (its payload zero-extended) and its seq as one tuple. */
static PyObject *fl_fields(const fl_layout_t *l, const uint8_t *frame)
{
    uint8_t payload[256] = { 0 };
    memcpy(payload, frame + FL_HEADER_LEN, frame[1]);
    PyObject *t = PyTuple_New((Py_ssize_t)l->n + 1);
    if (t == NULL) {
        return NULL;
    }
    unsigned at = 0;
    for (unsigned i = 0; i < l->n; i++) {
        const uint8_t *q = payload + at;
        uint64_t u = 0;
        unsigned sz = fl_code_size(l->code[i]);
        for (unsigned k = 0; k < sz; k++) {
            u |= (uint64_t)q[k] << (8u * k);
        }
        PyObject *v;
        switch (l->code[i]) {
        case 'f': {
            float f;
            uint32_t w = (uint32_t)u;
            memcpy(&f, &w, 4);
            v = PyFloat_FromDouble((double)f);
            break;
        }
        case 'd': {
            double d;
            memcpy(&d, &u, 8);
            v = PyFloat_FromDouble(d);
            break;
        }
        case 'b': v = PyLong_FromLong((long)(int8_t)u); break;
        case 'h': v = PyLong_FromLong((long)(int16_t)u); break;
        case 'i': v = PyLong_FromLong((long)(int32_t)u); break;
        case 'q': v = PyLong_FromLongLong((long long)u); break;
        default: v = PyLong_FromUnsignedLongLong(u); break;
        }
        if (v == NULL) {
            Py_DECREF(t);
            return NULL;
        }
        PyTuple_SET_ITEM(t, (Py_ssize_t)i, v);
        at += sz;
    }
    PyObject *seq = PyLong_FromLong(frame[4]);
    if (seq == NULL) {
        Py_DECREF(t);
        return NULL;
    }
    PyTuple_SET_ITEM(t, (Py_ssize_t)l->n, seq);
    return t;
}

static uint64_t fl_now_us(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    return (uint64_t)ts.tv_sec * 1000000u + (uint64_t)ts.tv_nsec / 1000u;
}

static void fl_stamp(uint8_t *p, uint64_t us)
{
    for (unsigned k = 0; k < 8u; k++) {
        p[k] = (uint8_t)(us >> (56u - 8u * k));
    }
}

static int MavTick_init(MavTick *self, PyObject *args, PyObject *kw)
{
    unsigned long long fn;
    int sysid, compid;
    PyObject *sample, *tick, *torque;
    static char *names[] = { "exchange", "sysid", "compid", "sample", "sim_tick", "torque", NULL };
    if (!PyArg_ParseTupleAndKeywords(args, kw, "KiiO!O!O!", names, &fn, &sysid, &compid, &PyTuple_Type, &sample,
                                     &PyTuple_Type, &tick, &PyTuple_Type, &torque)) {
        return -1;
    }
    if (fn == 0u || sysid < 0 || sysid > 255 || compid < 0 || compid > 255) {
        PyErr_SetString(PyExc_ValueError, "MavTick: no exchange function, or an address out of range");
        return -1;
    }
    if (fl_layout(sample, &self->sample, "sample") < 0 || fl_layout(tick, &self->sim_tick, "sim_tick") < 0 ||
        fl_layout(torque, &self->torque, "torque") < 0) {
        return -1;
    }
    self->exchange = (fl_exchange_fn)(uintptr_t)fn;
    self->sysid = (uint8_t)sysid;
    self->compid = (uint8_t)compid;
    self->sim = NULL;
    return 0;
}

static PyObject *MavTick_bind(MavTick *self, PyObject *arg)
{
    void *h = PyLong_AsVoidPtr(arg);
    if (h == NULL && PyErr_Occurred()) {
        return NULL;
    }
    self->sim = h;
    Py_RETURN_NONE;
}

/*
 * tick(seq, sample_fields, sim_tick_fields or None, log) -> (replies, rest, log_bytes)
 *
 * sample_fields: UPR_SENSOR_SAMPLE's values in wire order, as HotFrames.sample
 * packs them (the loadcells flattened); sim_tick_fields likewise or None;
 * seq: the first frame's sequence number (the next one's is seq + 1, mod 256).
 * replies: a tuple of the UPR_TORQUE frames taken, each its fields in wire
 * order and its seq; rest: the node's bytes from the first that is not one
 * (b"" when none); log_bytes: the tlog records (b"" when log is false).
 */
static PyObject *MavTick_tick(MavTick *self, PyObject *const *args, Py_ssize_t nargs)
{
    if (nargs != 4) {
        PyErr_SetString(PyExc_TypeError, "tick(seq, sample_fields, sim_tick_fields, log)");
        return NULL;
    }
    if (self->sim == NULL) {
        PyErr_SetString(PyExc_RuntimeError, "MavTick: no node bound");
        return NULL;
    }
    long seq = PyLong_AsLong(args[0]);
    if (seq == -1 && PyErr_Occurred()) {
        return NULL;
    }
    int log = PyObject_IsTrue(args[3]);
    if (log < 0) {
        return NULL;
    }
    uint8_t tx[2u * (FL_MAX_FRAME + 8u)];
    size_t txn[2] = { 0, 0 };
    const fl_layout_t *lay[2] = { &self->sample, &self->sim_tick };
    PyObject *fields[2] = { args[1], args[2] };
    unsigned frames = args[2] == Py_None ? 1u : 2u;
    size_t at = 0;
    for (unsigned f = 0; f < frames; f++) {
        PyObject *v = fields[f];
        if (!PyTuple_Check(v) || (size_t)PyTuple_GET_SIZE(v) != lay[f]->n) {
            PyErr_Format(PyExc_TypeError, "tick: %s fields: a tuple of %u values", f ? "sim_tick" : "sample",
                         lay[f]->n);
            return NULL;
        }
        txn[f] =
            fl_frame(self, lay[f], (uint8_t)((unsigned long)(seq + (long)f) & 0xFFu), &PyTuple_GET_ITEM(v, 0), tx + at);
        if (txn[f] == 0u) {
            return NULL;
        }
        at += txn[f];
    }
    size_t n = self->exchange(self->sim, tx, at, self->rx, FL_RX_CAP);
    PyObject *more = NULL; /* what a node wrote beyond one call's cap (never in a tick; kept whole) */
    uint8_t *rx = self->rx;
    if (n == FL_RX_CAP) {
        more = PyBytes_FromStringAndSize((const char *)self->rx, (Py_ssize_t)n);
        while (more != NULL && n == FL_RX_CAP) {
            n = self->exchange(self->sim, tx, 0, self->rx, FL_RX_CAP);
            PyObject *part = PyBytes_FromStringAndSize((const char *)self->rx, (Py_ssize_t)n);
            PyBytes_ConcatAndDel(&more, part);
        }
        if (more == NULL) {
            return NULL;
        }
        rx = (uint8_t *)PyBytes_AS_STRING(more);
        n = (size_t)PyBytes_GET_SIZE(more);
    }
    /* the UPR_TORQUE frames at the front */
    size_t taken[64];
    unsigned k = 0;
    size_t pos = 0;
    while (pos < n && k < 64u) {
        size_t len = fl_is_frame(&self->torque, rx + pos, n - pos);
        if (len == 0u) {
            break;
        }
        taken[k++] = pos;
        pos += len;
    }
    PyObject *replies = PyTuple_New((Py_ssize_t)k);
    PyObject *rest = PyBytes_FromStringAndSize((const char *)rx + pos, (Py_ssize_t)(n - pos));
    PyObject *logb = NULL;
    if (replies == NULL || rest == NULL) {
        goto fail;
    }
    for (unsigned i = 0; i < k; i++) {
        PyObject *t = fl_fields(&self->torque, rx + taken[i]);
        if (t == NULL) {
            goto fail;
        }
        PyTuple_SET_ITEM(replies, (Py_ssize_t)i, t);
    }
    if (log) {
        size_t need = at + (size_t)8u * frames + pos + (size_t)8u * k;
        logb = PyBytes_FromStringAndSize(NULL, (Py_ssize_t)need);
        if (logb == NULL) {
            goto fail;
        }
        uint8_t *w = (uint8_t *)PyBytes_AS_STRING(logb);
        uint64_t t_tx = fl_now_us(); /* written together: one time for both, as MavlinkTransport.tick */
        size_t off = 0;
        for (unsigned f = 0; f < frames; f++) {
            fl_stamp(w, t_tx);
            memcpy(w + 8, tx + off, txn[f]);
            w += 8u + txn[f];
            off += txn[f];
        }
        uint64_t t_rx = fl_now_us();
        for (unsigned i = 0; i < k; i++) {
            size_t len = (i + 1u < k ? taken[i + 1u] : pos) - taken[i];
            fl_stamp(w, t_rx);
            memcpy(w + 8, rx + taken[i], len);
            w += 8u + len;
        }
    } else {
        logb = PyBytes_FromStringAndSize(NULL, 0);
        if (logb == NULL) {
            goto fail;
        }
    }
    PyObject *res = PyTuple_New(3);
    if (res == NULL) {
        goto fail;
    }
    Py_XDECREF(more);
    PyTuple_SET_ITEM(res, 0, replies); /* the tuple takes the references */
    PyTuple_SET_ITEM(res, 1, rest);
    PyTuple_SET_ITEM(res, 2, logb);
    return res;
fail:
    Py_XDECREF(replies);
    Py_XDECREF(rest);
    Py_XDECREF(logb);
    Py_XDECREF(more);
    return NULL;
}

static PyMethodDef MavTick_methods[] = {
    { "bind", (PyCFunction)MavTick_bind, METH_O, "bind(handle): the node (upr_sim_t *) the ticks go to" },
    { "tick", (PyCFunction)(void (*)(void))MavTick_tick, METH_FASTCALL,
      "tick(seq, sample_fields, sim_tick_fields, log) -> (replies, rest, log_bytes)" },
    { NULL, NULL, 0, NULL },
};

static PyTypeObject MavTickType = {
    PyVarObject_HEAD_INIT(NULL, 0).tp_name = "upright.hil._fastlink.MavTick",
    .tp_basicsize = sizeof(MavTick),
    .tp_flags = Py_TPFLAGS_DEFAULT,
    .tp_doc = "One in-process lockstep tick over MAVLink, the harness's side in C.",
    .tp_new = PyType_GenericNew,
    .tp_init = (initproc)MavTick_init,
    .tp_methods = MavTick_methods,
};

static struct PyModuleDef fastlink_module = {
    PyModuleDef_HEAD_INIT,
    "_fastlink",
    "The harness's side of an in-process tick, in C (see fastlink.c).",
    -1,
    NULL,
    NULL,
    NULL,
    NULL,
    NULL,
};

PyMODINIT_FUNC PyInit__fastlink(void)
{
    if (PyType_Ready(&MavTickType) < 0) {
        return NULL;
    }
    PyObject *m = PyModule_Create(&fastlink_module);
    if (m == NULL) {
        return NULL;
    }
    Py_INCREF(&MavTickType);
    if (PyModule_AddObject(m, "MavTick", (PyObject *)&MavTickType) < 0) {
        Py_DECREF(&MavTickType);
        Py_DECREF(m);
        return NULL;
    }
    if (PyModule_AddIntConstant(m, "ABI", 1) < 0) {
        Py_DECREF(m);
        return NULL;
    }
    return m;
}
