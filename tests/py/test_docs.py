"""The documents say what is true now: every figure they quote is rendered
from its results file (tools/gen_docs.py), the README stays a newcomer's
page, and every link in them leads somewhere."""

import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md")), ROOT / "docs" / "reproduction" / "README.md"]


def test_the_committed_figures_are_their_sources():
    r = subprocess.run([sys.executable, "tools/gen_docs.py", "--check"], cwd=ROOT, capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr


@pytest.mark.parametrize(
    "doc, old, new",
    [
        ("README.md", "claims pass on the simulated bench", "claims pass on the simulated bench, all of them"),
        ("README.md", "| 142 | ≤ 150 | yes |", "| 140 | ≤ 150 | yes |"),
        ("docs/performance.md", "M0+) | fixed | 300 |", "M0+) | fixed | 299 |"),
        ("README.md", "| {m0_flash} | 240 |", "| {m0_flash_off} | 240 |"),
        ("README.md", "ready = (upr_controller_init_q(&ctl, &def) == UPR_OK);", "ready = true;"),
        ("docs/reliability.md", "**{env_passed} of {env_runs} passed**", "**{env_runs} of {env_runs} passed**"),
        ("docs/fuzzing.md", "| `fuzz_can` | {can_inputs} | 0 |", "| `fuzz_can` | 10,000,000 | 0 |"),
        (
            "docs/reliability.md",
            "| latency | <= 20 ms after the last good tick | 20.0 ms |",
            "| latency | <= 20 ms after the last good tick | 19.0 ms |",
        ),
    ],
)
def test_a_figure_edited_by_hand_is_caught(doc, old, new, tool):
    """Negative control: the check renders the block from its source, so a
    hand edit inside a generated block (a figure, the example's code) is
    undone, and --check would fail."""
    g = tool("gen_docs")
    text = (ROOT / doc).read_text()
    if "{m0_flash" in old:  # the M0+ archive's size, as bench/results.json has it now
        m0 = json.loads((ROOT / "bench" / "results.json").read_text())["sizes"]["lib"][0]
        old = old.format(m0_flash=m0["flash_bytes"])
        new = new.format(m0_flash_off=m0["flash_bytes"] - 4)
    rel = json.loads((ROOT / "docs" / "reliability" / "results.json").read_text())
    if "{env_" in old:  # the envelope sweep as last recorded: one run fewer passed than recorded
        env = rel["sweeps"]["envelope"]
        old = old.format(env_passed=env["passed"], env_runs=env["runs"])
        new = new.format(env_runs=env["runs"]).replace(f"**{env['runs']} of", f"**{env['passed'] - 1} of", 1)
    if "{can_inputs}" in old:
        old = old.format(can_inputs=f"{rel['fuzz']['fuzz_can']['inputs']:,}")
    assert old in text, f"{doc} no longer has {old!r}: update the control"
    edited = text.replace(old, new, 1)
    assert g.render(edited, {}) != edited
    assert g.render(text, {}) == text


def test_the_readme_is_a_newcomers_page():
    text = (ROOT / "README.md").read_text()
    assert len(text.splitlines()) <= 200
    assert not re.findall(r"20[0-9]{2}-[0-9]{2}|commit [0-9a-f]{7}", text), "no dates or commits in the README"


def test_reference_pages_stay_one_subject_each():
    for p in PAGES[1:]:
        n = len(p.read_text().splitlines())
        assert n <= 300, f"{p.relative_to(ROOT)}: {n} lines; split it by subject"


def test_every_relative_link_resolves():
    bad = []
    for p in PAGES:
        for target in re.findall(r"\]\(([^)#]+)(?:#[^)]*)?\)", p.read_text()):
            if re.match(r"^[a-z]+://", target):
                continue
            if not (p.parent / target).exists():
                bad.append(f"{p.relative_to(ROOT)} -> {target}")
    assert not bad, bad
