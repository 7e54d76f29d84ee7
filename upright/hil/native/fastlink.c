/*
 * upright.hil._fastlink: the harness's side of one in-process lockstep tick,
 * in C: MavTick over MAVLink (fl_mav.c), CanTick over CAN (fl_can.c).
 *
 * The in-process firmware (firmware/ports/sim/, upright/hil/dut/fwsim.py)
 * answers a tick within a function call, so what is left of a tick's time is
 * the harness's own: packing the tick's frames, logging them, and taking the
 * node's answer back. In Python that was 9 us a tick over MAVLink and 15 us
 * over CAN, of the 20 us a tick has at 50x real time. Each type here does
 * that work in one call, and calls the sim port's own exchange entry point
 * (upr_sim_serial_exchange, upr_sim_can_exchange) by address:
 *
 *   - no frame layout is written here: MavTick packs and takes by the
 *     layouts pymavlink's generated module states (transports/mav_hot.py
 *     hands them over), CanTick by the DBC's signal tables as proto.FastLayout
 *     compiles them from cantools, with E2E on the codec's own state;
 *   - what the Python path hands to pymavlink or decodes with its codec,
 *     this hands back or decodes the same way, so every reply, reject, loss
 *     and status the transports report is the same;
 *   - the bus log's records (tlog, bus.asc) are returned for the transport
 *     to write, in order with its own.
 *
 * tests/py/test_fastlink.py and test_fastlink_can.py hold both to the Python
 * codecs, frame for frame and report for report, damaged frames included;
 * the SIL identity test (tests/hil/test_fwsim.py) runs through them. SIL,
 * PIL and vcan keep the Python codecs.
 *
 * Not thread-safe (a transport's state); each call is bounded: the node's
 * output is read a call's cap at a time until it has no more.
 */
#include "fastlink.h"

#include <string.h>
#include <time.h>

uint64_t fl_now_us(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    return (uint64_t)ts.tv_sec * 1000000u + (uint64_t)ts.tv_nsec / 1000u;
}

double fl_now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

int fl_handle(PyObject *arg, void **out)
{
    void *h = PyLong_AsVoidPtr(arg);
    if (h == NULL && PyErr_Occurred()) {
        return -1;
    }
    *out = h;
    return 0;
}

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
    if (PyType_Ready(&fl_MavTickType) < 0 || PyType_Ready(&fl_CanTickType) < 0) {
        return NULL;
    }
    PyObject *m = PyModule_Create(&fastlink_module);
    if (m == NULL) {
        return NULL;
    }
    Py_INCREF(&fl_MavTickType);
    if (PyModule_AddObject(m, "MavTick", (PyObject *)&fl_MavTickType) < 0) {
        Py_DECREF(&fl_MavTickType);
        Py_DECREF(m);
        return NULL;
    }
    Py_INCREF(&fl_CanTickType);
    if (PyModule_AddObject(m, "CanTick", (PyObject *)&fl_CanTickType) < 0) {
        Py_DECREF(&fl_CanTickType);
        Py_DECREF(m);
        return NULL;
    }
    if (PyModule_AddIntConstant(m, "ABI", 1) < 0) {
        Py_DECREF(m);
        return NULL;
    }
    return m;
}
