/*
 * upright.hil._fastlink.MavTick: the in-process MAVLink tick's harness side
 * (see fastlink.c), what MavlinkTransport.tick does in Python:
 *
 *   - UPR_SENSOR_SAMPLE and UPR_SIM_TICK packed by the layouts of
 *     pymavlink's generated module (struct format, id, CRC_EXTRA, from
 *     mav_hot.HotFrames.layouts()), with the transport's sequence numbers;
 *   - the whole, unsigned, CRC-good UPR_TORQUE frames at the front of what
 *     the node wrote taken, as HotFrames.torque takes them; the first byte
 *     that is not one, and every byte after it, handed back for pymavlink;
 *   - the tlog records of both directions (an 8-byte big-endian time in
 *     microseconds before each frame).
 */
#include "fl_mav.h"
#include "upr_sim.h"

#include <string.h>

#define FL_RX_CAP UPR_SIM_TX_CAP /* what one exchange returns at most */

typedef size_t (*fl_exchange_fn)(void *sim, const uint8_t *in, size_t len, uint8_t *out, size_t cap);

typedef struct {
    PyObject ob_base; /* PyObject_HEAD */
    fl_exchange_fn exchange;
    void *sim;
    uint8_t sysid, compid;
    fl_layout_t sample, sim_tick, torque;
    uint8_t rx[FL_RX_CAP];
} MavTick;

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
    if (fl_handle(arg, &self->sim) < 0) {
        return NULL;
    }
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
        txn[f] = fl_frame(lay[f], (uint8_t)((unsigned long)(seq + (long)f) & 0xFFu), self->sysid, self->compid,
                          &PyTuple_GET_ITEM(v, 0), tx + at);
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

PyTypeObject fl_MavTickType = {
    PyVarObject_HEAD_INIT(NULL, 0).tp_name = "upright.hil._fastlink.MavTick",
    .tp_basicsize = sizeof(MavTick),
    .tp_flags = Py_TPFLAGS_DEFAULT,
    .tp_doc = "One in-process lockstep tick over MAVLink, the harness's side in C.",
    .tp_new = PyType_GenericNew,
    .tp_init = (initproc)MavTick_init,
    .tp_methods = MavTick_methods,
};
