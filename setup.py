"""The Python package's build steps that pyproject.toml cannot state:

- the C library, compiled into the package as upright/lib/_libupright*.so (a
  shared library that the ctypes binding loads; a setuptools extension only
  so that pip builds it: it has no Python module init);
- the firmware's app as a host library (the sim port, firmware/ports/sim/),
  compiled into the package as upright/hil/_fwsim*.so (fixed point) and
  _fwsim_f32*.so (float): the default in-process placement
  (upright/hil/dut/fwsim.py), from the same sources as every other port, with
  the protocol codecs generated for it (tools/gen_proto.py); and the
  harness's side of its one-pass tick, upright/hil/_fastlink (a CPython
  extension, upright/hil/native/fastlink.c);
- the wire schemas and the parameter table copied into upright/hil/_schema, and the
  dialect's pymavlink module generated there (tools/gen_proto.py), so that an
  installed package runs outside the checkout.
"""

import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_py import build_py

ROOT = Path(__file__).resolve().parent
SCHEMA = ("firmware/proto/upright.dbc", "firmware/proto/upright.xml", "firmware/app/upr_params.def")


class BuildPyWithSchema(build_py):
    def run(self):
        super().run()
        dst = Path(self.build_lib) / "upright" / "hil" / "_schema"
        dst.mkdir(parents=True, exist_ok=True)
        for rel in SCHEMA:
            shutil.copy(ROOT / rel, dst / Path(rel).name)
        with tempfile.TemporaryDirectory() as gen:
            subprocess.run([sys.executable, str(ROOT / "tools" / "gen_proto.py"), gen], check=True)
            shutil.copy(Path(gen) / "py" / "upright_mav.py", dst / "upright_mav.py")


def lib_sources() -> list[str]:
    """Every source of the library, from its one list (lib/sources.txt)."""
    lines = (ROOT / "lib" / "sources.txt").read_text().splitlines()
    return [f"lib/{ln.split()[1]}" for ln in lines if ln.strip() and not ln.startswith("#")]


lib = Extension(
    "upright.lib._libupright",
    sources=[*lib_sources(), "lib/python/upr_abi.c"],
    include_dirs=["lib/include"],
    extra_compile_args=["-std=c99", "-O2"],
    libraries=["m"],
)


def generated() -> Path:
    """The protocol codecs the firmware compiles (tools/gen_proto.py), made
    once into build/setup-gen (relative, as setuptools wants its sources)."""
    gen = Path("build") / "setup-gen"
    if not (ROOT / gen / "can" / "upright.c").exists():
        subprocess.run([sys.executable, str(ROOT / "tools" / "gen_proto.py"), str(ROOT / gen)], check=True)
    return gen


def fw_sim(name: str, defines: list[tuple[str, str | None]]) -> Extension:
    """The firmware's app with the sim port's in-memory HAL, as a shared library."""
    gen = generated()
    app = sorted(str(p.relative_to(ROOT)) for p in (ROOT / "firmware" / "app").glob("*.c"))
    return Extension(
        name,
        sources=["firmware/ports/sim/sim.c", *app, *lib_sources(), str(gen / "can" / "upright.c")],
        include_dirs=[
            "lib/include",
            "firmware/app",
            "firmware/hal",
            "firmware/ports/sim",
            str(gen / "can"),
            str(gen / "proto"),
            str(gen / "mavlink"),
        ],
        define_macros=defines,
        extra_compile_args=["-std=c99", "-O2", "-Wno-address-of-packed-member"],
        libraries=["m"],
    )


# The harness's side of the in-process firmware's one-pass tick, in C (a CPython extension).
fastlink = Extension(
    "upright.hil._fastlink",
    sources=sorted(str(p.relative_to(ROOT)) for p in (ROOT / "upright" / "hil" / "native").glob("*.c")),
    include_dirs=["firmware/ports/sim"],
    define_macros=[("_POSIX_C_SOURCE", "200809L")],
    extra_compile_args=["-std=c99", "-O2"],
    libraries=["m"],
)


setup(
    ext_modules=[
        lib,
        fw_sim("upright.hil._fwsim", []),
        fw_sim("upright.hil._fwsim_f32", [("UPR_APP_F32", None)]),
        fastlink,
    ],
    cmdclass={"build_py": BuildPyWithSchema},
)
