"""Generated configurations against the scenario loader (hypothesis): whatever
comes in, the loader either returns a scenario it has validated or raises
ScenarioError naming a dotted key that exists; never another exception, and
never a scenario with a non-finite number in it."""

import dataclasses
import math

from hypothesis import given, settings
from hypothesis import strategies as st

from upright.hil import scenario as scn

SECTIONS = {
    name: scn.Scenario.__dataclass_fields__[name].default_factory()
    for name in ("robot", "controller", "environment", "scenario", "dut", "rig", "transport")
}


def _leaves(obj, prefix=""):
    for f in dataclasses.fields(obj):
        v = getattr(obj, f.name)
        if dataclasses.is_dataclass(v):
            yield from _leaves(v, f"{prefix}{f.name}.")
        else:
            yield f"{prefix}{f.name}", v


KEYS = [f"{sec}.{k}" for sec, obj in SECTIONS.items() for k, _ in _leaves(obj)]
nasty = st.sampled_from([math.inf, -math.inf, math.nan, 0.0, -1.0, -1e-9, 1e300, 1e-300, 3601.0])
values = st.one_of(
    nasty,
    nasty,
    st.floats(allow_nan=True, allow_infinity=True),
    st.integers(-(10**12), 10**12),
    st.booleans(),
    st.text(max_size=8),
    st.lists(st.floats(allow_nan=True, allow_infinity=True), max_size=5),
    st.lists(st.lists(st.floats(allow_nan=True, allow_infinity=True, width=32), min_size=2, max_size=2), max_size=4),
)
# mostly real keys, sometimes a typo
keys = st.one_of(st.sampled_from(KEYS), st.sampled_from(KEYS).map(lambda k: k + "x"))


def _finite_everywhere(obj) -> bool:
    if dataclasses.is_dataclass(obj):
        return all(_finite_everywhere(getattr(obj, f.name)) for f in dataclasses.fields(obj))
    if isinstance(obj, float):
        return math.isfinite(obj)
    if isinstance(obj, (list, tuple)):
        return all(_finite_everywhere(x) for x in obj)
    return True


@settings(max_examples=2000, deadline=None, derandomize=True)
@given(st.dictionaries(keys, values, min_size=1, max_size=3))
def test_loader_names_the_key_or_accepts_a_valid_scenario(overrides):
    data: dict = {}
    for dotted, v in overrides.items():
        d = data
        *head, last = dotted.split(".")
        for h in head:
            d = d.setdefault(h, {})
        d[last] = v
    try:
        sc = scn.from_dict(data)
    except scn.ScenarioError as e:
        top = e.key.split(".")[0].split("[")[0]
        assert top in SECTIONS or top in data, e.key
        return
    assert _finite_everywhere(sc)
    assert 0 < sc.scenario.duration_s <= scn.MAX_DURATION_S
    assert 0 < sc.scenario.tolerance_rad <= 0.5


FLOAT_KEYS = [k for k in KEYS if isinstance(dict(_leaves(SECTIONS[k.split(".")[0]]))[k.split(".", 1)[1]], float)]


def test_every_number_key_refuses_inf_and_nan():
    """Exhaustively: each float key of every section, set to inf, -inf or nan,
    is refused, and the error names that key."""
    assert len(FLOAT_KEYS) > 40
    for key in FLOAT_KEYS:
        for bad in (math.inf, -math.inf, math.nan):
            sec, rest = key.split(".", 1)
            d = data = {}
            *head, last = key.split(".")
            for h in head:
                d = d.setdefault(h, {})
            d[last] = bad
            try:
                scn.from_dict(data)
            except scn.ScenarioError as e:
                assert e.key == key, (key, bad, e.key)
            else:
                raise AssertionError(f"{key} = {bad} was accepted")
