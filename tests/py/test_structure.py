"""The structure stays one-way and the project stands alone:
- the library includes nothing but the C standard headers and its own;
- the rig (upright.rig) imports nothing from the harness (upright.hil);
- the package installs one top-level name, `upright`;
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


def imports_of(path: Path) -> set[str]:
    """The absolute names of the modules a Python file imports, relative
    imports resolved against the file's own package."""
    rel = path.relative_to(ROOT).with_suffix("")
    package = list(rel.parts[:-1]) if rel.name != "__init__" else list(rel.parts[:-1])
    out: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            out.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package[: len(package) - (node.level - 1)]
                mod = ".".join(base + ([node.module] if node.module else []))
            else:
                mod = node.module or ""
            out.add(mod)
            out.update(f"{mod}.{a.name}" for a in node.names)  # `from pkg import module`
    return out


def test_the_rig_imports_nothing_from_the_harness():
    for f in (ROOT / "upright" / "rig").rglob("*.py"):
        bad = sorted(n for n in imports_of(f) if n == "upright.hil" or n.startswith("upright.hil."))
        assert not bad, f"{f.relative_to(ROOT)} imports {bad}"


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


def test_one_top_level_name():
    """The distribution installs `upright` and nothing else at the top level
    (a generic `hil` beside another package of that name would overwrite it):
    every Python package of the repository's is under upright/, and the
    build finds exactly those."""
    import tomllib

    find = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]["packages"]["find"]
    assert find["include"] == ["upright", "upright.*"], find
    tops = {
        p.relative_to(ROOT).parts[0]
        for p in ROOT.rglob("__init__.py")
        if not any(
            part in (".venv", "build", "out", "tests") or part.startswith(".") for part in p.relative_to(ROOT).parts
        )
    }
    assert tops == {"upright"}, tops
