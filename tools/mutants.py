"""The mutation runner of tools/fw_mutants.py and tools/lib_mutants.py: each
mutant is one textual change to a copy of the sources; the copy's cmocka
tests are built and run, and the test named for the mutant must fail. A
mutant that survives means its check is not tested, whatever the test's
name says."""

from __future__ import annotations

import shutil
import subprocess
import tempfile
from collections.abc import Callable, Sequence
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

# (file, text to replace, replacement, the test that must fail, what the mutant breaks)
Mutant = tuple[str, str, str, str, str]


def run(tag: str, mutants: Sequence[Mutant], copy: Sequence[str], build: Callable[[Path, Path], list[str]]) -> int:
    """Copy the `copy` directories, apply one mutant, build the tests with
    build(work, exe) (a compiler command line), run them. 0: every mutant
    killed; 1: some survived; 2: a mutant's text is gone or it does not build."""
    # every site first, so that a file reformatted or moved names each mutant it lost at once
    lost = [
        f"{what} ({rel}: {(ROOT / rel).read_text().count(old) if (ROOT / rel).exists() else 'no such file'} matches)"
        for rel, old, _new, _test, what in mutants
        if not (ROOT / rel).exists() or (ROOT / rel).read_text().count(old) != 1
    ]
    if lost:
        for x in lost:
            print(f"{tag}: the text to mutate is not there once: {x}: update the mutant")
        print(f"{tag}: {len(lost)} of {len(mutants)} mutants lost their site")
        return 2
    survived = []
    with tempfile.TemporaryDirectory(prefix=f"upr-{tag}-") as tmp:
        for k, (rel, old, new, test, what) in enumerate(mutants):
            work = Path(tmp) / str(k)
            for d in copy:
                shutil.copytree(ROOT / d, work / d)
            src = work / rel
            text = src.read_text()
            if text.count(old) != 1:
                print(f"{tag}: {rel}: the text to mutate for '{what}' is not there once: update the mutant")
                return 2
            src.write_text(text.replace(old, new))
            exe = work / "mutant_tests"
            b = subprocess.run(build(work, exe), capture_output=True, text=True)
            if b.returncode != 0:
                print(f"{tag}: the mutant '{what}' does not build:\n{b.stderr[-2000:]}")
                return 2
            r = subprocess.run([str(exe)], capture_output=True, text=True, timeout=300)
            failed = f"[  FAILED  ] {test}" in (r.stdout + r.stderr)
            print(f"{tag}: {what:<48} {'killed by ' + test if failed else 'SURVIVED (' + test + ' passed)'}")
            if not failed:
                survived.append(what)
    if survived:
        print(f"{tag}: {len(survived)} of {len(mutants)} mutants went unnoticed: {survived}")
        return 1
    print(f"{tag}: all {len(mutants)} mutants were caught")
    return 0
