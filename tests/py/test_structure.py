"""The structure stays one-way and the project stands alone:
- the library includes nothing but the C standard headers and its own;
- rig_sim imports nothing from hil (the rig knows no harness);
- no file points outside the repository."""

import ast
import re
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
STD_C = {"stdint.h", "stdbool.h", "stddef.h", "string.h", "math.h"}  # math.h: the offline analysis helpers only


def test_the_library_includes_only_the_standard_and_itself():
    for f in list((ROOT / "lib" / "src").glob("*.c")) + list((ROOT / "lib" / "include").rglob("*.h")):
        for inc in re.findall(r'^\s*#\s*include\s*[<"]([^>"]+)[>"]', f.read_text(), re.M):
            own = inc.startswith("upright/") or (ROOT / "lib" / "include" / "upright" / inc).exists()
            assert inc in STD_C or own, f"{f.relative_to(ROOT)} includes {inc}"
            if inc == "math.h":
                assert f.name == "upr_analysis.c", f"{f.name}: libm belongs to the offline helpers only"


def test_rig_sim_imports_nothing_from_hil():
    for f in (ROOT / "rig_sim").glob("*.py"):
        tree = ast.parse(f.read_text())
        for node in ast.walk(tree):
            names = (
                [a.name for a in node.names]
                if isinstance(node, ast.Import)
                else [node.module or ""]
                if isinstance(node, ast.ImportFrom)
                else []
            )
            for n in names:
                assert not n.split(".")[0] == "hil", f"{f.name} imports {n}"


def test_no_file_points_outside_the_repository():
    files = subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True, check=True).stdout.split()
    bad = []
    for name in files:
        p = ROOT / name
        if p.suffix in (".png", ".gif") or not p.is_file():
            continue
        try:
            text = p.read_text()
        except UnicodeDecodeError:
            continue
        if p.name == "test_structure.py":
            continue
        for pat in ("../shared", "DEVELOPERS.md", "paper.md"):
            if pat in text:
                bad.append(f"{name}: {pat}")
    assert not bad, bad


def test_every_python_package_is_in_the_distribution():
    """pyproject.toml lists the packages the wheel carries by name: a new
    subpackage left out installs a harness that cannot import itself
    (tests/package/check.sh found hil.transports missing once)."""
    import tomllib

    listed = set(tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]["packages"])
    found = {
        ".".join(p.parent.relative_to(ROOT).parts)
        for top in ("hil", "rig_sim")
        for p in (ROOT / top).rglob("__init__.py")
    }
    assert found <= listed, sorted(found - listed)
