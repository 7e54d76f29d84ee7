"""Where the project's non-Python files are, found once.

In a checkout the package sits at the repository's top level, beside lib/ and
firmware/; an installed package (a wheel) carries copies of the schemas in
upright/hil/_schema and the C library in upright/lib (setup.py).
"""

from __future__ import annotations

from pathlib import Path

PACKAGE = Path(__file__).resolve().parent
_TOP = PACKAGE.parent
# The repository this package runs from, or None for an installed package.
CHECKOUT: Path | None = _TOP if (_TOP / "lib" / "CMakeLists.txt").is_file() else None
# The schemas and the dialect module an installed package carries.
SCHEMA_DIR = PACKAGE / "hil" / "_schema"


def in_checkout(*parts: str) -> Path | None:
    """A path inside the checkout, or None outside one."""
    return CHECKOUT.joinpath(*parts) if CHECKOUT is not None else None
