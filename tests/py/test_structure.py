"""The structure stays one-way and the project stands alone:
- the library includes nothing but the C standard headers and its own;
- the rig (upright.rig) imports nothing from the harness (upright.hil);
- no import cycle anywhere in the package, read from the code's imports;
- the package installs one top-level name, `upright`;
- no file points outside the repository."""

import ast
import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
STD_C = {"stdint.h", "stdbool.h", "stddef.h", "string.h", "math.h"}  # math.h: the offline analysis helpers only


def test_the_library_includes_only_the_standard_and_itself():
    src = ROOT / "lib" / "src"
    files = list(src.glob("*.c")) + list(src.glob("*.h")) + list((ROOT / "lib" / "include").rglob("*.h"))
    for f in files:
        for inc in re.findall(r'^\s*#\s*include\s*[<"]([^>"]+)[>"]', f.read_text(), re.M):
            # its public headers, or a unit's private one beside the sources (upr_q_internal.h)
            own = (
                inc.startswith("upright/")
                or (ROOT / "lib" / "include" / "upright" / inc).exists()
                or (f.parent == src and (src / inc).exists())
            )
            assert inc in STD_C or own, f"{f.relative_to(ROOT)} includes {inc}"
            if inc == "math.h":
                analysis = [
                    ln.split()[1]
                    for ln in (ROOT / "lib" / "sources.txt").read_text().splitlines()
                    if ln.split() and ln.split()[0] == "analysis"
                ]
                assert f"src/{f.name}" in analysis, f"{f.name}: libm belongs to the offline helpers only"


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


def module_name(path: Path) -> str:
    rel = path.relative_to(ROOT).with_suffix("")
    parts = rel.parts[:-1] if rel.name == "__init__" else rel.parts
    return ".".join(parts)


def import_graph(top: Path) -> dict[str, set[str]]:
    """module -> the modules of the same tree it imports, at any depth of the
    code (a function's import closes a cycle as surely as the file's head
    does). `from pkg import name` is an edge to pkg.name where that is a
    module, else to pkg."""
    files = {module_name(f): f for f in top.rglob("*.py")}
    graph: dict[str, set[str]] = {}
    for mod, f in files.items():
        package = mod.split(".") if f.name == "__init__.py" else mod.split(".")[:-1]
        edges = set()
        for node in ast.walk(ast.parse(f.read_text())):
            if isinstance(node, ast.Import):
                targets = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom):
                base = ".".join(package[: len(package) - (node.level - 1)]) if node.level else ""
                m = ".".join(x for x in (base, node.module or "") if x)
                targets = [f"{m}.{a.name}" if f"{m}.{a.name}" in files else m for a in node.names]
            else:
                continue
            edges.update(x for x in targets if x in files and x != mod)
        graph[mod] = edges
    return graph


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on: set[str] = set()
    out: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in sorted(graph.get(v, ())):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def test_no_import_cycle_in_the_package():
    found = cycles(import_graph(ROOT / "upright"))
    assert not found, f"import cycles: {found}"


def test_the_cycle_check_finds_a_cycle(tmp_path, monkeypatch):
    """Negative control: the check above, on a copy of the package with the
    cycle this layout removed put back (the in-process DUT importing the
    placements' registry, which imports it), must find it."""
    import shutil

    copy = tmp_path / "upright"
    shutil.copytree(ROOT / "upright", copy, ignore=shutil.ignore_patterns("__pycache__", "*.so", "_schema"))
    monkeypatch.setattr(sys.modules[__name__], "ROOT", tmp_path)
    assert not cycles(import_graph(copy))
    reg = copy / "hil" / "dut" / "__init__.py"
    reg.write_text(reg.read_text() + "\nfrom .inproc import InprocDut  # noqa\n")
    inproc = copy / "hil" / "dut" / "inproc.py"
    inproc.write_text(inproc.read_text() + "\nfrom . import make_dut  # noqa\n")
    assert cycles(import_graph(copy)) == [["upright.hil.dut", "upright.hil.dut.inproc"]]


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


def test_the_library_sources_are_listed_once():
    """lib/sources.txt is the one list of the library's sources: every
    lib/src/*.c is in it once, and the builds that read it (the Makefile
    and its mk/*.mk, lib/CMakeLists.txt, setup.py) name no source of their own."""
    listed = [
        ln.split()[1]
        for ln in (ROOT / "lib" / "sources.txt").read_text().splitlines()
        if ln.strip() and not ln.startswith("#")
    ]
    assert sorted(listed) == sorted(f"src/{p.name}" for p in (ROOT / "lib" / "src").glob("*.c"))
    builds = ["Makefile", *sorted(str(p.relative_to(ROOT)) for p in (ROOT / "mk").glob("*.mk"))]
    for build in [*builds, "lib/CMakeLists.txt", "setup.py"]:
        text = (ROOT / build).read_text()
        named = [s for s in listed if Path(s).name in text]
        assert not named, f"{build} names {named}: read lib/sources.txt instead"


def _section_rule() -> tuple[dict[str, set[str]], dict[str, set[str]], set[str]]:
    """From the classes themselves: each scenario section's fields, what
    each part of the resolved plan offers, and the Scenario's own methods
    that the plan does not offer (what a module must not call on a
    scenario)."""
    import dataclasses
    import typing

    from upright.hil.scenario import Plan, Scenario

    hints = typing.get_type_hints(Scenario)
    sections = {
        f.name: {g.name for g in dataclasses.fields(hints[f.name])}
        for f in dataclasses.fields(Scenario)
        if isinstance(hints[f.name], type) and dataclasses.is_dataclass(hints[f.name])
    }
    plan_hints = typing.get_type_hints(Plan)
    offered = {
        f.name: set(dir(plan_hints[f.name])) | {g.name for g in dataclasses.fields(plan_hints[f.name])}
        for f in dataclasses.fields(Plan)
        if isinstance(plan_hints[f.name], type) and dataclasses.is_dataclass(plan_hints[f.name])
    }
    own = {n for n, v in vars(Scenario).items() if callable(v) and not n.startswith("_")} - set(dir(Plan))
    return sections, offered, own


def section_reads(path: Path) -> list[str]:
    """Every read of a scenario's section in one module: name.section.field
    where the plan's part of that name has no such field (the name not
    itself a part's, as rig = plan.rig is), and the
    Scenario's own derivations called (name.rig_config(), ...). A read of the
    plan (plan.controller.kp) passes: its parts offer what they hold."""
    sections, offered, own = _section_rule()
    out = []
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Attribute) and isinstance(node.value, ast.Attribute):
            inner = node.value
            if isinstance(inner.value, ast.Name) and inner.attr in sections and node.attr in sections[inner.attr]:
                # a name like a plan's part (rig = plan.rig) holds that part: rig.robot.motor is the plan's
                if node.attr not in offered.get(inner.attr, set()) and inner.value.id not in offered:
                    out.append(f"{path.name}:{node.lineno}: {inner.value.id}.{inner.attr}.{node.attr}")
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute) and node.func.attr in own:
            if isinstance(node.func.value, ast.Name) and node.func.value.id != "self":
                out.append(f"{path.name}:{node.lineno}: {node.func.value.id}.{node.func.attr}()")
    return out


def test_only_the_scenario_package_reads_the_sections():
    """scenario.resolve() turns a Scenario into one plan; every other module
    of the harness reads the plan (upright/hil/scenario/plan.py)."""
    bad = []
    for f in sorted((ROOT / "upright" / "hil").rglob("*.py")):
        if "scenario" not in f.relative_to(ROOT / "upright" / "hil").parts[:1]:
            bad += section_reads(f)
    assert not bad, "sections read outside upright/hil/scenario (read the Plan):\n" + "\n".join(bad)


def test_the_section_check_finds_a_read(tmp_path):
    """Negative control: reads of a scenario's sections the plan does not
    offer, and a derivation called on the scenario, are each found; the
    same module reading the plan passes."""
    bad = tmp_path / "bad.py"
    bad.write_text(
        "def f(sc):\n    return sc.transport.kind, sc.scenario.duration_s, sc.robot.motor, sc.rig_config()\n"
    )
    assert [x.split(": ")[1] for x in section_reads(bad)] == [
        "sc.transport.kind",
        "sc.scenario.duration_s",
        "sc.robot.motor",
        "sc.rig_config()",
    ]
    good = tmp_path / "good.py"
    good.write_text(
        "def f(plan):\n    return plan.link.kind, plan.run.duration_s, plan.rig.robot.motor, plan.rig.config\n"
    )
    assert section_reads(good) == []
