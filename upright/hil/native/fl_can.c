/*
 * upright.hil._fastlink.CanTick: the in-process CAN tick's harness side
 * (see fastlink.c).
 *
 * The frames are packed and decoded by the DBC's signal tables as
 * proto.FastLayout compiles them from cantools (handed over at
 * construction), with E2E profile 1 as proto.CanCodec applies it. The E2E
 * state is the codec's own: its transmit counters and the receive side's
 * last counters are two bytearrays the codec keeps by message index, which
 * this object reads and moves on in place, so a frame sent or taken in
 * Python and one here count in one sequence.
 */
#include "fl_can.h"

#include <math.h>
#include <string.h>

#define FL_CAN_MAX_MSGS 32u
#define FL_CAN_TX_MAX   8u /* frames one tick may send */

typedef size_t (*fl_can_fn)(void *sim, const upr_sim_frame_t *in, size_t count, upr_sim_frame_t *out, size_t max);

typedef struct {
    PyObject ob_base; /* PyObject_HEAD */
    fl_can_fn exchange;
    void *sim;
    unsigned n_msgs, counter_mod;
    fl_msg_t msg[FL_CAN_MAX_MSGS];
    PyObject *by_name;          /* name -> message index */
    PyObject *tx_ctr, *rx_last; /* the codec's bytearrays, by message index */
    PyObject *status[5];        /* "none", "ok", "crc", "repeated", "skipped" */
    upr_sim_frame_t in[FL_CAN_TX_MAX];
    upr_sim_frame_t out[UPR_SIM_CAN_CAP];
} CanTick;

static int CanTick_init(CanTick *self, PyObject *args, PyObject *kw)
{
    unsigned long long fn;
    PyObject *msgs, *tx_ctr, *rx_last;
    unsigned mod;
    static char *names[] = { "exchange", "messages", "tx_counters", "rx_last", "counter_mod", NULL };
    if (!PyArg_ParseTupleAndKeywords(args, kw, "KO!O!O!I", names, &fn, &PyTuple_Type, &msgs, &PyByteArray_Type, &tx_ctr,
                                     &PyByteArray_Type, &rx_last, &mod)) {
        return -1;
    }
    if (self->by_name != NULL) {
        PyErr_SetString(PyExc_RuntimeError, "CanTick: initialised once only");
        return -1;
    }
    Py_ssize_t n = PyTuple_GET_SIZE(msgs);
    if (fn == 0u || (size_t)n > FL_CAN_MAX_MSGS || PyByteArray_GET_SIZE(tx_ctr) != n ||
        PyByteArray_GET_SIZE(rx_last) != n || mod == 0u || mod > 16u) {
        PyErr_SetString(PyExc_ValueError, "CanTick: no exchange function, or the tables do not fit");
        return -1;
    }
    self->by_name = PyDict_New();
    if (self->by_name == NULL) {
        return -1;
    }
    for (Py_ssize_t i = 0; i < n; i++) {
        if (fl_can_msg(PyTuple_GET_ITEM(msgs, i), &self->msg[i]) < 0) {
            return -1;
        }
        self->n_msgs = (unsigned)i + 1u;
        PyObject *ix = PyLong_FromSsize_t(i);
        if (ix == NULL || PyDict_SetItem(self->by_name, self->msg[i].name, ix) < 0) {
            Py_XDECREF(ix);
            return -1;
        }
        Py_DECREF(ix);
    }
    static const char *status[5] = { "none", "ok", "crc", "repeated", "skipped" };
    for (unsigned k = 0; k < 5u; k++) {
        self->status[k] = PyUnicode_InternFromString(status[k]);
        if (self->status[k] == NULL) {
            return -1;
        }
    }
    self->exchange = (fl_can_fn)(uintptr_t)fn;
    self->tx_ctr = Py_NewRef(tx_ctr);
    self->rx_last = Py_NewRef(rx_last);
    self->counter_mod = mod;
    self->sim = NULL;
    return 0;
}

static void CanTick_dealloc(CanTick *self)
{
    for (unsigned i = 0; i < FL_CAN_MAX_MSGS; i++) {
        fl_can_msg_clear(&self->msg[i]);
    }
    for (unsigned k = 0; k < 5u; k++) {
        Py_XDECREF(self->status[k]);
    }
    Py_XDECREF(self->by_name);
    Py_XDECREF(self->tx_ctr);
    Py_XDECREF(self->rx_last);
    Py_TYPE(self)->tp_free((PyObject *)self);
}

static PyObject *CanTick_bind(CanTick *self, PyObject *arg)
{
    if (fl_handle(arg, &self->sim) < 0) {
        return NULL;
    }
    Py_RETURN_NONE;
}

/* The node's frames: for each, CanCodec.decode's (name, fields, e2e status), or None for an id not in the DBC. */
static PyObject *fl_can_taken(CanTick *self, const upr_sim_frame_t *got, size_t n)
{
    PyObject *out = PyTuple_New((Py_ssize_t)n);
    for (size_t i = 0; out != NULL && i < n; i++) {
        const upr_sim_frame_t *f = &got[i];
        unsigned mi = self->n_msgs;
        for (unsigned k = 0; k < self->n_msgs; k++) {
            if (self->msg[k].frame_id == f->id) {
                mi = k;
                break;
            }
        }
        PyObject *one;
        if (mi == self->n_msgs) {
            one = Py_NewRef(Py_None);
        } else {
            uint8_t *last = (uint8_t *)PyByteArray_AS_STRING(self->rx_last) + mi;
            int e2e = fl_can_e2e_rx(&self->msg[mi], f, last, self->counter_mod);
            PyObject *fields = fl_can_fields(&self->msg[mi], f);
            one = fields == NULL ? NULL : PyTuple_Pack(3, self->msg[mi].name, fields, self->status[e2e]);
            Py_XDECREF(fields);
        }
        if (one == NULL) {
            Py_CLEAR(out);
            break;
        }
        PyTuple_SET_ITEM(out, (Py_ssize_t)i, one);
    }
    return out;
}

/*
 * tick(frames, asc_started) -> (taken, asc_text)
 *
 * frames: the tick's frames in order, each (message name, its data signals'
 * values by position), as CanCodec.pack takes them; sent in one call to the
 * node. asc_started: bus.asc's start (time.time()) or None for no log.
 * taken: what the node queued, each as CanCodec.decode gives it, or None for
 * an id the DBC does not have; asc_text: the lines of both directions.
 */
static PyObject *CanTick_tick(CanTick *self, PyObject *const *args, Py_ssize_t nargs)
{
    if (nargs != 2 || !PyTuple_Check(args[0])) {
        PyErr_SetString(PyExc_TypeError, "tick(frames, asc_started)");
        return NULL;
    }
    if (self->sim == NULL) {
        PyErr_SetString(PyExc_RuntimeError, "CanTick: no node bound");
        return NULL;
    }
    int log = args[1] != Py_None;
    double started = log ? PyFloat_AsDouble(args[1]) : 0.0;
    if (log && started == -1.0 && PyErr_Occurred()) {
        return NULL;
    }
    Py_ssize_t nf = PyTuple_GET_SIZE(args[0]);
    if ((size_t)nf > FL_CAN_TX_MAX) {
        PyErr_SetString(PyExc_ValueError, "CanTick: more frames than a tick sends");
        return NULL;
    }
    for (Py_ssize_t i = 0; i < nf; i++) {
        PyObject *fr = PyTuple_GET_ITEM(args[0], i);
        PyObject *ix = PyTuple_Check(fr) && PyTuple_GET_SIZE(fr) == 2
                           ? PyDict_GetItemWithError(self->by_name, PyTuple_GET_ITEM(fr, 0))
                           : NULL;
        if (ix == NULL) {
            if (!PyErr_Occurred()) {
                PyErr_Format(PyExc_KeyError, "CanTick: frame %zd is not (a DBC message's name, values)", i);
            }
            return NULL;
        }
        long mi = PyLong_AsLong(ix);
        uint8_t *ctr = (uint8_t *)PyByteArray_AS_STRING(self->tx_ctr) + mi;
        if (fl_can_pack(&self->msg[mi], PyTuple_GET_ITEM(fr, 1), ctr, self->counter_mod, &self->in[i]) < 0) {
            return NULL;
        }
    }
    double t_tx = log ? fl_now_s() : 0.0;
    size_t n = self->exchange(self->sim, self->in, (size_t)nf, self->out, UPR_SIM_CAN_CAP);
    upr_sim_frame_t *got = self->out;
    upr_sim_frame_t *more = NULL; /* beyond one call's cap (never in a tick; kept whole) */
    if (n == UPR_SIM_CAN_CAP) {
        size_t total = n, m = n;
        more = PyMem_Malloc(sizeof *more * n);
        if (more != NULL) {
            memcpy(more, self->out, sizeof *more * n);
        }
        while (more != NULL && m == UPR_SIM_CAN_CAP) {
            m = self->exchange(self->sim, self->in, 0, self->out, UPR_SIM_CAN_CAP);
            upr_sim_frame_t *grown = PyMem_Realloc(more, sizeof *more * (total + m));
            if (grown == NULL) {
                PyMem_Free(more);
                more = NULL;
                break;
            }
            more = grown;
            memcpy(more + total, self->out, sizeof *more * m);
            total += m;
        }
        if (more == NULL) {
            return PyErr_NoMemory();
        }
        got = more;
        n = total;
    }
    double t_rx = log ? fl_now_s() : 0.0;
    PyObject *taken = fl_can_taken(self, got, n);
    PyObject *text = NULL;
    if (taken != NULL) {
        size_t cap = log ? FL_ASC_LINE * ((size_t)nf + n) + 1u : 1u;
        char *buf = PyMem_Malloc(cap);
        size_t at = 0;
        if (buf != NULL && log) {
            for (Py_ssize_t i = 0; i < nf; i++) {
                at += fl_asc_line(buf + at, cap - at, fmax(0.0, t_tx - started), &self->in[i], "Tx");
            }
            for (size_t i = 0; i < n; i++) {
                at += fl_asc_line(buf + at, cap - at, fmax(0.0, t_rx - started), &got[i], "Rx");
            }
        }
        text = buf == NULL ? PyErr_NoMemory() : PyUnicode_DecodeASCII(buf, (Py_ssize_t)at, NULL);
        PyMem_Free(buf);
    }
    PyMem_Free(more);
    if (text == NULL) {
        Py_XDECREF(taken);
        return NULL;
    }
    PyObject *res = PyTuple_Pack(2, taken, text);
    Py_DECREF(taken);
    Py_DECREF(text);
    return res;
}

static PyMethodDef CanTick_methods[] = {
    { "bind", (PyCFunction)CanTick_bind, METH_O, "bind(handle): the node (upr_sim_t *) the ticks go to" },
    { "tick", (PyCFunction)(void (*)(void))CanTick_tick, METH_FASTCALL,
      "tick(frames, asc_started) -> (taken, asc_text)" },
    { NULL, NULL, 0, NULL },
};

PyTypeObject fl_CanTickType = {
    PyVarObject_HEAD_INIT(NULL, 0).tp_name = "upright.hil._fastlink.CanTick",
    .tp_basicsize = sizeof(CanTick),
    .tp_flags = Py_TPFLAGS_DEFAULT,
    .tp_doc = "One in-process lockstep tick over CAN, the harness's side in C.",
    .tp_new = PyType_GenericNew,
    .tp_init = (initproc)CanTick_init,
    .tp_dealloc = (destructor)CanTick_dealloc,
    .tp_methods = CanTick_methods,
};
