"""The fuzz seed corpus in the repository is what tools/fuzz_seeds.py writes
(regenerate with `python tools/fuzz_seeds.py` after a protocol change)."""

import importlib.util
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def test_committed_seeds_match_the_generator():
    spec = importlib.util.spec_from_file_location("fuzz_seeds", ROOT / "tools" / "fuzz_seeds.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    want = mod.seeds()
    corpus = ROOT / "firmware" / "fuzz" / "corpus"
    have = {(p.parent.name, p.name): p.read_bytes() for p in corpus.glob("*/seed_*")}
    assert set(have) == set(want)
    stale = [k for k in want if have[k] != want[k]]
    assert not stale, f"regenerate with tools/fuzz_seeds.py: {stale}"
