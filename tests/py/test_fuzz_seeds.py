"""The fuzz seed corpus in the repository is what tools/fuzz_seeds.py writes
(regenerate with `python tools/fuzz_seeds.py` after a protocol change)."""

from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def test_committed_seeds_match_the_generator(tool):
    mod = tool("fuzz_seeds")
    want = mod.seeds()
    corpus = ROOT / "firmware" / "fuzz" / "corpus"
    have = {(p.parent.name, p.name): p.read_bytes() for p in corpus.glob("*/seed_*")}
    assert set(have) == set(want)
    stale = [k for k in want if have[k] != want[k]]
    assert not stale, f"regenerate with tools/fuzz_seeds.py: {stale}"
