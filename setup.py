"""The Python package's build steps that pyproject.toml cannot state:

- the C library, compiled into the package as upright/lib/_libupright*.so (a
  shared library that the ctypes binding loads; a setuptools extension only
  so that pip builds it: it has no Python module init);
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

setup(ext_modules=[lib], cmdclass={"build_py": BuildPyWithSchema})
