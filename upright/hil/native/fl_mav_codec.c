/*
 * MAVLink 2 framing for MavTick (fl_mav.h): packing by a message's struct
 * layout as Python's struct does, pymavlink's trailing-zero truncation and
 * CRC, and taking a whole, unsigned, CRC-good frame back.
 */
#include "fl_mav.h"

#include <string.h>

/* CRC-16/MCRF4XX (X.25), as MAVLink and pymavlink compute it. */
uint16_t fl_crc(const uint8_t *p, size_t n, uint16_t crc)
{
    for (size_t i = 0; i < n; i++) {
        uint8_t t = (uint8_t)(p[i] ^ (uint8_t)(crc & 0xFFu));
        t = (uint8_t)(t ^ (uint8_t)(t << 4));
        crc = (uint16_t)((crc >> 8) ^ ((uint16_t)t << 8) ^ ((uint16_t)t << 3) ^ ((uint16_t)t >> 4));
    }
    return crc;
}

unsigned fl_code_size(char c)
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
int fl_layout(PyObject *spec, fl_layout_t *l, const char *what)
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
int fl_put(uint8_t *p, char code, PyObject *v)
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
size_t fl_frame(const fl_layout_t *l, uint8_t seq, uint8_t sysid, uint8_t compid, PyObject *const *vals, uint8_t *out)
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
    out[5] = sysid;
    out[6] = compid;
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
size_t fl_is_frame(const fl_layout_t *l, const uint8_t *p, size_t n)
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
PyObject *fl_fields(const fl_layout_t *l, const uint8_t *frame)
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

void fl_stamp(uint8_t *p, uint64_t us)
{
    for (unsigned k = 0; k < 8u; k++) {
        p[k] = (uint8_t)(us >> (56u - 8u * k));
    }
}
