/*
 * The DBC's frames for CanTick (fl_can.h).
 */
#include "fl_can.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* CRC-8/SAE-J1850 (poly 0x1D, start 0xFF, xor 0xFF) over the data ID and bytes 1..len-1. */
uint8_t fl_e2e_crc(unsigned data_id, const uint8_t *frame, unsigned len)
{
    uint8_t b[9] = { (uint8_t)(data_id & 0xFFu), (uint8_t)(data_id >> 8) };
    unsigned n = 2;
    for (unsigned i = 1; i < len && i < 8u; i++) {
        b[n++] = frame[i];
    }
    uint8_t crc = 0xFF;
    for (unsigned i = 0; i < n; i++) {
        crc ^= b[i];
        for (unsigned k = 0; k < 8u; k++) {
            crc = (crc & 0x80u) ? (uint8_t)((crc << 1) ^ 0x1Du) : (uint8_t)(crc << 1);
        }
    }
    return (uint8_t)(crc ^ 0xFFu);
}

static int fl_opt_double(PyObject *v, int *has, double *out)
{
    *has = v != Py_None;
    *out = *has ? PyFloat_AsDouble(v) : 0.0;
    return (*has && *out == -1.0 && PyErr_Occurred()) ? -1 : 0;
}

/* One message: (name, frame_id, length, data_id, signals), each signal
 * (name, start, length, signed, scale, offset, minimum, maximum) as FastLayout.sigs. */
int fl_can_msg(PyObject *spec, fl_msg_t *m)
{
    PyObject *name, *sigs;
    unsigned fid, len, did;
    if (!PyArg_ParseTuple(spec, "UIIIO!", &name, &fid, &len, &did, &PyTuple_Type, &sigs)) {
        return -1;
    }
    Py_ssize_t n = PyTuple_GET_SIZE(sigs);
    if (fid > 0x7FFu || len > 8u || (size_t)n > FL_CAN_MAX_SIGS) {
        PyErr_Format(PyExc_ValueError, "CanTick: message %U: id, length or signal count out of range", name);
        return -1;
    }
    m->name = Py_NewRef(name);
    m->frame_id = (uint16_t)fid;
    m->length = len;
    m->data_id = did;
    m->n_sigs = 0;
    m->first_data = 0;
    for (Py_ssize_t i = 0; i < n; i++) {
        fl_sig_t *s = &m->sig[i];
        PyObject *lo, *hi, *scale, *offset;
        if (!PyArg_ParseTuple(PyTuple_GET_ITEM(sigs, i), "UIIpOOOO", &s->name, &s->start, &s->length, &s->is_signed,
                              &scale, &offset, &lo, &hi)) {
            return -1;
        }
        s->integral = PyLong_Check(scale) && PyLong_Check(offset);
        s->scale = PyFloat_AsDouble(scale);
        s->offset = PyFloat_AsDouble(offset);
        s->iscale = s->integral ? PyLong_AsLongLong(scale) : 0;
        s->ioffset = s->integral ? PyLong_AsLongLong(offset) : 0;
        if (PyErr_Occurred()) {
            return -1;
        }
        if (s->length == 0u || s->length > 64u || s->start + s->length > 64u) {
            PyErr_Format(PyExc_ValueError, "CanTick: %U.%U: bits out of range", name, s->name);
            return -1;
        }
        int has_lo, has_hi;
        if (fl_opt_double(lo, &has_lo, &s->lo) < 0 || fl_opt_double(hi, &has_hi, &s->hi) < 0) {
            return -1;
        }
        Py_INCREF(s->name);
        m->n_sigs++;
        s->checked = has_lo && has_hi;
        s->scaled = s->scale != 1.0 || s->offset != 0.0;
        s->mask = s->length == 64u ? UINT64_MAX : ((uint64_t)1 << s->length) - 1u;
        if (PyUnicode_CompareWithASCIIString(s->name, "CRC") == 0 ||
            PyUnicode_CompareWithASCIIString(s->name, "COUNTER") == 0) {
            m->first_data = (unsigned)i + 1u;
        }
    }
    return 0;
}

/* FastLayout.pack, then CanCodec._protected: the data signals by position, the E2E header. */
int fl_can_pack(const fl_msg_t *m, PyObject *vals, uint8_t *counter, unsigned mod, upr_sim_frame_t *f)
{
    unsigned n = m->n_sigs - m->first_data;
    if (!PyTuple_Check(vals) || (size_t)PyTuple_GET_SIZE(vals) != n) {
        PyErr_Format(PyExc_ValueError, "%U: %u values, by position", m->name, n);
        return -1;
    }
    uint64_t word = 0;
    for (unsigned i = 0; i < n; i++) {
        const fl_sig_t *s = &m->sig[m->first_data + i];
        PyObject *v = PyTuple_GET_ITEM(vals, i);
        double d = PyFloat_AsDouble(v);
        if (d == -1.0 && PyErr_Occurred()) {
            return -1;
        }
        if (s->checked && (d < s->lo - 1e-9 || d > s->hi + 1e-9)) {
            PyObject *lo = PyFloat_FromDouble(s->lo), *hi = PyFloat_FromDouble(s->hi);
            if (lo != NULL && hi != NULL) {
                PyErr_Format(PyExc_ValueError, "%U.%U: %R outside [%R, %R]", m->name, s->name, v, lo, hi);
            }
            Py_XDECREF(lo);
            Py_XDECREF(hi);
            return -1;
        }
        long long raw;
        if (s->scaled) {
            raw = (long long)nearbyint((d - s->offset) / s->scale); /* round(): to nearest, ties to even */
        } else {
            raw = PyLong_AsLongLong(v); /* int(v) of the integers these signals carry */
            if (raw == -1 && PyErr_Occurred()) {
                return -1;
            }
        }
        word |= ((uint64_t)raw & s->mask) << s->start;
    }
    f->id = m->frame_id;
    f->dlc = (uint8_t)m->length;
    memset(f->data, 0, sizeof f->data);
    for (unsigned k = 0; k < m->length; k++) {
        f->data[k] = (uint8_t)(word >> (8u * k));
    }
    if (m->data_id != 0u) {
        unsigned c = *counter;
        f->data[1] = (uint8_t)((f->data[1] & 0xF0u) | (c % mod));
        f->data[0] = fl_e2e_crc(m->data_id, f->data, m->length);
        *counter = (uint8_t)((c + 1u) % mod);
    }
    return 0;
}

/* proto.e2e_check, on the codec's receive state. */
int fl_can_e2e_rx(const fl_msg_t *m, const upr_sim_frame_t *f, uint8_t *last, unsigned mod)
{
    if (m->data_id == 0u) {
        return E2E_NONE;
    }
    if (f->dlc != m->length || f->dlc < 2u || f->data[0] != fl_e2e_crc(m->data_id, f->data, f->dlc)) {
        return E2E_CRC;
    }
    unsigned cnt = f->data[1] & 0x0Fu;
    if (cnt >= mod) {
        return E2E_SKIPPED;
    }
    unsigned prev = *last;
    *last = (uint8_t)cnt;
    if (prev == FL_CAN_RX_NONE) {
        return E2E_OK;
    }
    unsigned d = (cnt + mod - prev) % mod;
    return d == 1u ? E2E_OK : d == 0u ? E2E_REPEATED : E2E_SKIPPED;
}

/* FastLayout.decode: every signal, as an int, or when scaled as its arithmetic gives it (a float, or an int of ints). */
PyObject *fl_can_fields(const fl_msg_t *m, const upr_sim_frame_t *f)
{
    uint64_t word = 0;
    for (unsigned k = 0; k < f->dlc && k < 8u; k++) {
        word |= (uint64_t)f->data[k] << (8u * k);
    }
    PyObject *d = PyDict_New();
    if (d == NULL) {
        return NULL;
    }
    for (unsigned i = 0; i < m->n_sigs; i++) {
        const fl_sig_t *s = &m->sig[i];
        uint64_t raw = (word >> s->start) & s->mask;
        long long v = (long long)raw;
        if (s->is_signed && s->length < 64u && (raw >> (s->length - 1u)) != 0u) {
            v = (long long)raw - (long long)((uint64_t)1 << s->length);
        }
        PyObject *x = !s->scaled    ? PyLong_FromLongLong(v)
                      : s->integral ? PyLong_FromLongLong(v * s->iscale + s->ioffset)
                                    : PyFloat_FromDouble((double)v * s->scale + s->offset);
        if (x == NULL || PyDict_SetItem(d, s->name, x) < 0) {
            Py_XDECREF(x);
            Py_DECREF(d);
            return NULL;
        }
        Py_DECREF(x);
    }
    return d;
}

/* One frame's line of bus.asc, as AscLog._lines writes it: the count of characters. */
size_t fl_asc_line(char *buf, size_t cap, double ts, const upr_sim_frame_t *f, const char *dir)
{
    static const char digits[] = "0123456789ABCDEF";
    char hex[3 * 8] = "";
    size_t p = 0;
    for (unsigned k = 0; k < f->dlc && k < 8u; k++) {
        if (k != 0u) {
            hex[p++] = ' ';
        }
        hex[p++] = digits[f->data[k] >> 4];
        hex[p++] = digits[f->data[k] & 0x0Fu];
    }
    hex[p] = '\0';
    int n = snprintf(buf, cap, "% 9.6f %d  %-15X %-4s d %x %s\n", ts, 1, (unsigned)f->id, dir, (unsigned)f->dlc, hex);
    return n < 0 ? 0u : (size_t)n < cap ? (size_t)n : cap - 1u;
}

void fl_can_msg_clear(fl_msg_t *m)
{
    Py_CLEAR(m->name);
    for (unsigned k = 0; k < m->n_sigs; k++) {
        Py_CLEAR(m->sig[k].name);
    }
    m->n_sigs = 0;
}
