"""The checks a scenario passes before anything runs, each refusal naming its
dotted key (scenario.load and from_dict call validate)."""

from __future__ import annotations

import math

from upright.rig.config import ConfigError

from .sections import DEFECTS, MAX_DURATION_S, Scenario, ScenarioError


def validate(sc: Scenario) -> Scenario:
    try:
        sc.rig_config().validate()
    except ConfigError as e:
        key = e.key
        key = "scenario.plate" + key[len("plate.profile") :] if key.startswith("plate.profile") else key
        key = {
            "plate.length_m": "rig.plate_length_m",
            "plate.blend_s": "rig.plate_blend_s",
            "physics.dt_s": "rig.dt_s",
        }.get(key, key)
        key = "rig." + key.split(".", 1)[1] if key.startswith("physics.") else key
        raise ScenarioError(key, str(e).split(": ", 1)[1]) from None
    r = sc.rig
    if not -r.plate_length_m < r.plate_pivot_x_m <= -max(sc.robot.heel_m, 0.0):
        raise ScenarioError(
            "rig.plate_pivot_x_m", "the foot must stand on the plate: pivot in (-plate_length_m, -heel_m]"
        )
    if not -r.plate_pivot_x_m + sc.robot.toe_m <= r.plate_length_m:
        raise ScenarioError("rig.plate_length_m", "the toe must stand on the plate")
    if not (math.isfinite(r.sensor_delay_s) and 0.0 <= r.sensor_delay_s <= 0.1):
        raise ScenarioError("rig.sensor_delay_s", f"must be in [0, 0.1] s, not {r.sensor_delay_s}")
    if not 1e-4 <= r.dt_s <= 0.01 or abs(r.dt_s * 1e6 - round(r.dt_s * 1e6)) > 1e-6:  # the range first: round(inf)
        raise ScenarioError("rig.dt_s", "must be a whole number of microseconds in [0.1, 10] ms")
    c = sc.controller
    for k in ("kp", "kd", "torque_limit_nm", "rate_cutoff_hz", "theta_limit_rad", "contact_min_n", "watchdog_ms"):
        v = getattr(c, k)
        if not math.isfinite(v) or v < 0 or (v == 0 and k not in ("kp", "kd", "contact_min_n")):
            raise ScenarioError(
                f"controller.{k}", f"must be {'>= 0' if k in ('kp', 'kd', 'contact_min_n') else '> 0'}, not {v}"
            )
    if not math.isfinite(c.kf):
        raise ScenarioError("controller.kf", f"must be a finite number, not {c.kf}")
    for k, v in vars(c.model).items():
        signed = k in ("foot_com_m", "foot_com_height_m")
        if v is None:
            continue
        lo_ok = (v >= 0) if k == "ankle_height_m" else (True if signed else v > 0)
        if not math.isfinite(v) or not lo_ok:
            need = "" if signed else (" >= 0" if k == "ankle_height_m" else " > 0")
            raise ScenarioError(f"controller.model.{k}", f"must be a finite number{need}, not {v}")
    mdl = sc.model()
    if not -mdl["heel_m"] < mdl["foot_com_m"] < mdl["toe_m"]:
        raise ScenarioError("controller.model.foot_com_m", "must lie between -heel_m and toe_m")
    if c.mode not in ("pdf", "force_only"):
        raise ScenarioError("controller.mode", f"must be 'pdf' or 'force_only', not {c.mode!r}")
    if c.mode == "force_only":
        if sc.robot.passive.kind == "none":
            raise ScenarioError(
                "controller.mode", "force_only needs a passive ankle to stand on: set robot.passive.kind"
            )
        if c.kp != 0 or c.kd != 0:
            raise ScenarioError(
                "controller.kp" if c.kp != 0 else "controller.kd",
                "must be 0 in force_only mode (the passive ankle is the PD part)",
            )
    if c.gain_check and sc.robot.passive.kind != "none":
        sc._check_with_passive()
    if c.variant not in ("fixed", "float"):
        raise ScenarioError("controller.variant", f"must be 'fixed' or 'float', not {c.variant!r}")
    if not abs(c.theta_d_rad) < c.theta_limit_rad:
        raise ScenarioError("controller.theta_d_rad", "must lie within +-theta_limit_rad")
    s = sc.scenario
    if not 0 < s.duration_s <= MAX_DURATION_S:
        raise ScenarioError("scenario.duration_s", f"must be in (0, {MAX_DURATION_S:g}] s, not {s.duration_s}")
    if not 0 < s.tolerance_rad <= 0.5:
        raise ScenarioError(
            "scenario.tolerance_rad",
            f"must be in (0, 0.5] rad (a wider band accepts any posture), not {s.tolerance_rad}",
        )
    for i, p in enumerate(sc.environment.pushes):
        if p.t_s + p.duration_s > MAX_DURATION_S:
            raise ScenarioError(f"environment.pushes[{i}]", f"ends after {MAX_DURATION_S:g} s")
    if sc.environment.ramp_s > MAX_DURATION_S:
        raise ScenarioError("environment.ramp_s", f"must be at most {MAX_DURATION_S:g} s")
    if s.expect not in ("stand", "fall", "offset", "fault"):
        raise ScenarioError(
            "scenario.expect",
            f"must be 'stand', 'fall', 'offset' or 'fault' (the node's "
            f"responses to [[faults]] are all it is judged by), not {s.expect!r}",
        )
    if s.loop not in ("lockstep", "realtime"):
        raise ScenarioError("scenario.loop", f"must be 'lockstep' or 'realtime', not {s.loop!r}")
    if not abs(s.theta0_rad) < c.theta_limit_rad:
        raise ScenarioError("scenario.theta0_rad", "must lie within +-controller.theta_limit_rad")
    if sc.dut.kind not in ("inproc", "sil", "pil", "external"):
        raise ScenarioError("dut.kind", f"must be inproc, sil, pil or external, not {sc.dut.kind!r}")
    if not sc.dut.timeout_s > 0:
        raise ScenarioError("dut.timeout_s", "must be > 0")
    if sc.dut.defect not in DEFECTS:
        raise ScenarioError("dut.defect", f"must be one of {', '.join(DEFECTS)}, not {sc.dut.defect!r}")
    if sc.dut.link not in ("mavlink", "can", "direct"):
        raise ScenarioError("dut.link", f"must be 'mavlink', 'can' or 'direct', not {sc.dut.link!r}")
    if sc.dut.link != "mavlink" and sc.dut.kind != "inproc":
        raise ScenarioError("dut.link", "only an in-process DUT takes dut.link; a node's link is transport.kind")
    if sc.dut.defect != "none" and sc.placement() != "library":
        raise ScenarioError(
            "dut.defect",
            'a broken controller is built on the bare library: set dut.kind = "inproc", dut.link = "direct"',
        )
    if not (math.isfinite(sc.dut.defect_at_s) and sc.dut.defect_at_s >= 0):
        raise ScenarioError("dut.defect_at_s", f"must be a finite number >= 0, not {sc.dut.defect_at_s}")
    t = sc.transport
    if not t.kind or not isinstance(t.kind, str):
        raise ScenarioError("transport.kind", "must name a transport")
    if t.log not in ("auto", "asc", "blf", "none"):
        raise ScenarioError("transport.log", f"must be auto, asc, blf or none, not {t.log!r}")
    if t.mav_key and not (len(t.mav_key) == 64 and all(c in "0123456789abcdefABCDEF" for c in t.mav_key)):
        raise ScenarioError("transport.mav_key", "must be 64 hex digits (a 32-byte key), or empty for no signing")
    if not (isinstance(t.spin_us, int) and not isinstance(t.spin_us, bool) and 0 <= t.spin_us <= 1000):
        raise ScenarioError("transport.spin_us", f"must be a whole number of us in 0..1000, not {t.spin_us!r}")
    if t.spin_us and not (sc.dut.kind == "sil" and t.kind == "serial"):
        raise ScenarioError("transport.spin_us", "only a SIL node on a serial link spins; set it to 0")
    if sc.dut.kind == "sil" and t.kind == "serial" and t.device not in ("pty", "socket"):
        raise ScenarioError(
            "transport.device",
            f"a SIL node runs on a link the harness creates: 'pty' or 'socket', not {t.device!r}",
        )
    if sc.dut.kind in ("pil", "external") and abs(sc.rig.dt_s - 0.001) > 1e-12:
        raise ScenarioError(
            "rig.dt_s", f"a {sc.dut.kind} node runs its own 1 ms period; only inproc and sil take another"
        )
    if sc.dut.board not in ("mps2-an386", "netduinoplus2", "microbit"):
        raise ScenarioError("dut.board", f"must be 'mps2-an386', 'netduinoplus2' or 'microbit', not {sc.dut.board!r}")
    if sc.dut.kind == "pil" and t.kind != "serial":
        raise ScenarioError("transport.kind", "the PIL image speaks MAVLink on its UART: use 'serial'")
    if sc.dut.kind == "inproc" and s.loop == "realtime":
        raise ScenarioError("scenario.loop", "an in-process DUT has no link to time: use lockstep")
    if not isinstance(sc.dut.params, dict):
        raise ScenarioError("dut.params", "must be a table of NAME = value")
    if sc.dut.params:
        from .. import params as ptable

        table = {p.name: p for p in ptable.table()}
        for k, v in sc.dut.params.items():
            if k not in table:
                raise ScenarioError(f"dut.params.{k}", "not a node parameter (firmware/app/upr_params.def)")
            if (
                isinstance(v, bool)
                or not isinstance(v, (int, float))
                or not math.isfinite(v)
                or not table[k].min <= v <= table[k].max
            ):
                raise ScenarioError(
                    f"dut.params.{k}", f"must be a number in [{table[k].min:g}, {table[k].max:g}], not {v!r}"
                )
        if sc.placement() == "library":
            raise ScenarioError("dut.params", 'node parameters need the firmware: not dut.link = "direct"')
    if sc.faults and s.expect == "offset":
        raise ScenarioError("scenario.expect", "a fault scenario expects 'stand' (it recovers) or 'fault'")
    if s.expect == "fault" and not sc.faults:
        raise ScenarioError("scenario.expect", "'fault' needs a [[faults]] list")
    return sc
