#!/usr/bin/env bash
# The package as a user installs it, with pip's default build isolation (the
# build requirements in pyproject.toml must name what the build imports):
#   1. `pip install .` into a fresh venv (dependencies pinned by requirements.lock);
#   2. the wheel `pip wheel` builds, installed in its place;
# and after each, from an empty directory outside the checkout: only `upright`
# at the top level, the binding loads the library inside the package (not the
# checkout's), so do the in-process firmware and its tick, the shipped
# scenarios are listed, `python -m upright` answers and `upright run --config
# paper_slope` runs in-process, on the firmware the package carries.
# usage: tests/package/check.sh BUILD_DIR
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
out=$(mkdir -p "$1" && cd "$1" && pwd)/package
rm -rf "$out"
mkdir -p "$out"
# the isolated build environments take the pinned versions too
export PIP_CONSTRAINT="$root/requirements.lock" PIP_DISABLE_PIP_VERSION_CHECK=1
python3 -m venv "$out/venv"
py="$out/venv/bin/python"
run=$(mktemp -d /tmp/upright-package.XXXXXX)
trap 'rm -rf "$run"' EXIT

check() { # $1: how it was installed
  (
    cd "$run" && rm -rf run
    tops=$("$py" - <<'PY'
from importlib.metadata import distribution
tops = set()
for f in distribution("upright").files or []:
    part = f.parts[0]
    if part != ".." and not part.endswith(".dist-info"):
        tops.add(part)
print(" ".join(sorted(tops)))
PY
)
    [ "$tops" = upright ] || { echo "package ($1): installs at the top level: $tops (only upright may be)"; exit 1; }
    lib=$("$py" -c "from upright import lib; print(lib.lib_path())")
    case "$lib" in
      "$out"/venv/*) ;;
      *) echo "package ($1): the binding loads $lib, not the installed library"; exit 1 ;;
    esac
    fw=$("$py" -c "from upright.hil.dut import fwsim; print(fwsim.library_path('fixed'), fwsim.library_path('float'))")
    for f in $fw; do
      case "$f" in
        "$out"/venv/*) [ -f "$f" ] || { echo "package ($1): no in-process firmware at $f"; exit 1; } ;;
        *) echo "package ($1): the in-process firmware loads $f, not the installed one"; exit 1 ;;
      esac
    done
    fl=$("$py" -c "from upright.hil.dut import fwsim; print(fwsim.fastlink().__file__)")
    case "$fl" in
      "$out"/venv/*) ;;
      *) echo "package ($1): the in-process tick loads $fl, not the installed one"; exit 1 ;;
    esac
    shipped=$("$out/venv/bin/upright" scenarios)
    grep -q "^paper_slope" <<<"$shipped" || { echo "package ($1): paper_slope is not shipped"; exit 1; }
    "$py" -m upright --help >/dev/null || { echo "package ($1): python -m upright fails"; exit 1; }
    "$out/venv/bin/upright" run --config paper_slope --out run --set 'dut.kind="inproc"' --set scenario.duration_s=3 \
      --no-progress >/dev/null
    "$py" - "$1" <<'PY'
import json, os, sys
s = json.load(open("run/summary.json"))
if s["outcome"] != "completed" or s["ticks"] != 3000 or s["placement"] != "firmware-inproc":
    sys.exit(f"package ({sys.argv[1]}): the run did not complete on the firmware: {s['outcome']}, {s['ticks']} ticks, "
             f"{s['placement']}")
print(f"package ({sys.argv[1]}): only upright at the top level; upright run paper_slope from {os.getcwd()}: "
      f"{s['ticks']} ticks, completed")
PY
  )
}

"$py" -m pip install -q "$root"
check "pip install ."
"$py" -m pip wheel -q --no-deps -w "$out/wheel" "$root"
whl=$(ls "$out"/wheel/upright-*.whl)
"$py" -m pip uninstall -q -y upright
"$py" -m pip install -q --no-deps "$whl"
check "pip install $(basename "$whl")"
