"""The firmware's layers call only downward, read from the code itself.

Each unit of firmware/app is compiled, and its object's symbols say what it
calls (nm: undefined) and what it offers (nm: defined); the preprocessor says
what it includes (cc -M). A unit may call only its own layer and those
below, and include no header of a layer above it. The core (state machine,
parameters, variant adapter) reaches the links only through the tables they
register (upr_link.h), so it names no link's function and includes neither
mavgen's headers nor the CAN codec.

    util   text without printf, the receive checks
    core   the state machine, the commands, the parameter table, the variant adapter
    link   CAN, and MAVLink with its frame scanner
    node   both links on one core
"""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
GEN = ROOT / "build" / "gen"

LAYERS = {
    "upr_fmt": "util",
    "upr_num": "util",
    "upr_e2e": "util",
    "upr_guard": "util",
    "upr_mav_frame": "link",
    "upr_state": "core",
    "upr_command": "core",
    "upr_params": "core",
    "upr_variant": "core",
    "upr_link_can": "link",
    "upr_link_mav": "link",
    "upr_node": "node",
}
ORDER = ["util", "core", "link", "node"]
# headers that belong to a layer: what a unit below it must not include
HEADERS = {
    "upr_link_can.h": "link",
    "upr_link_mav.h": "link",
    "upr_node.h": "node",
}
LINK_ONLY = ("mavlink/", "can/upright.h")  # mavgen's headers and the cantools codec: the links' business


def _flags(app: Path) -> list[str]:
    if not (GEN / "stamp").exists():
        pytest.fail("build/gen is missing: make gen (the py tier builds it first)")
    return [
        "-std=c99",
        "-O1",
        "-ffunction-sections",
        f"-I{ROOT / 'lib' / 'include'}",
        f"-I{app}",
        f"-I{ROOT / 'firmware' / 'hal'}",
        "-isystem",
        str(GEN / "can"),
        "-isystem",
        str(GEN / "proto"),
        "-isystem",
        str(GEN / "mavlink"),
    ]


def _symbols(obj: Path) -> tuple[set[str], set[str]]:
    out = subprocess.run(["nm", str(obj)], capture_output=True, text=True, check=True).stdout
    defined, undefined = set(), set()
    for line in out.splitlines():
        parts = line.split()
        if len(parts) == 2 and parts[0] == "U":
            undefined.add(parts[1])
        elif len(parts) == 3 and parts[1] in "TDRB":
            defined.add(parts[2])
    return defined, undefined


def violations(app: Path, tmp: Path) -> list[str]:
    """Every call and include that goes upward, as 'unit (layer) -> what (layer)'."""
    units = sorted(p.stem for p in app.glob("*.c"))
    unknown = [u for u in units if u not in LAYERS]
    assert not unknown, f"firmware/app units with no layer in {__file__}: {unknown}"
    defs: dict[str, set[str]] = {}
    uses: dict[str, set[str]] = {}
    incs: dict[str, list[str]] = {}
    for u in units:
        obj = tmp / f"{u}.o"
        src = app / f"{u}.c"
        subprocess.run(["cc", *_flags(app), "-c", str(src), "-o", str(obj)], check=True, capture_output=True)
        defs[u], uses[u] = _symbols(obj)
        dep = subprocess.run(["cc", *_flags(app), "-M", str(src)], check=True, capture_output=True, text=True).stdout
        incs[u] = dep.replace("\\\n", " ").split(":", 1)[1].split()
    owner = {sym: u for u, ds in defs.items() for sym in ds}
    bad = []
    for u in units:
        rank = ORDER.index(LAYERS[u])
        for sym in sorted(uses[u]):
            o = owner.get(sym)
            if o is not None and ORDER.index(LAYERS[o]) > rank:
                bad.append(f"{u} ({LAYERS[u]}) calls {sym} of {o} ({LAYERS[o]})")
        for h in incs[u]:
            name = Path(h).name
            if name in HEADERS and ORDER.index(HEADERS[name]) > rank:
                bad.append(f"{u} ({LAYERS[u]}) includes {name} ({HEADERS[name]})")
            if rank < ORDER.index("link") and str(GEN) in str(Path(h).resolve()):
                rel = str(Path(h).resolve().relative_to(GEN))
                if rel.startswith(LINK_ONLY):
                    bad.append(f"{u} ({LAYERS[u]}) includes the generated {rel} (link)")
    return bad


def test_the_firmware_layers_call_only_downward(tmp_path):
    assert violations(ROOT / "firmware" / "app", tmp_path) == []


def test_the_core_header_speaks_no_mavlink(tmp_path):
    """What a port includes to reach the core brings neither mavgen nor the CAN codec."""
    app = ROOT / "firmware" / "app"
    tu = tmp_path / "t.c"
    tu.write_text('#include "upr_app.h"\n')
    dep = subprocess.run(["cc", *_flags(app), "-M", str(tu)], check=True, capture_output=True, text=True).stdout
    gen = [
        str(Path(h).resolve().relative_to(GEN))
        for h in dep.replace("\\\n", " ").split(":", 1)[1].split()
        if str(GEN) in str(Path(h).resolve())
    ]
    assert gen and all(not g.startswith(LINK_ONLY) for g in gen), gen


@pytest.mark.parametrize(
    "unit,add,expect",
    [
        # the knot this layout undid: the state machine calling a link's encoder
        (
            "upr_state.c",
            "\nvoid upr_mutant(upr_app_t *app);\nstruct upr_link_mav_s;\n"
            "void upr_link_mav_rx(void *mav, const unsigned char *d, unsigned long n);\n"
            "void upr_mutant(upr_app_t *app) { (void)app; upr_link_mav_rx(0, 0, 0); }\n",
            "upr_state (core) calls upr_link_mav_rx of upr_link_mav (link)",
        ),
        # the core including a link's header again, and with it mavgen's
        ("upr_params.c", '\n#include "upr_link_mav.h"\n', "upr_params (core) includes upr_link_mav.h (link)"),
        (
            "upr_variant.c",
            '\n#include "upright/mavlink.h"\n',
            "upr_variant (core) includes the generated mavlink/upright/mavlink.h (link)",
        ),
    ],
)
def test_the_layer_check_finds_an_upward_call(tmp_path, unit, add, expect):
    """Negative controls: each knot put back into a copy of the sources is found."""
    app = tmp_path / "app"
    shutil.copytree(ROOT / "firmware" / "app", app)
    (app / unit).write_text((app / unit).read_text() + add)
    objs = tmp_path / "obj"
    objs.mkdir()
    found = violations(app, objs)
    assert expect in found, found
