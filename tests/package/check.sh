#!/usr/bin/env bash
# The package as a user installs it: build the wheel (pip builds the C library
# into it), install it into a fresh venv (dependencies pinned by
# requirements.lock), and from an empty directory outside the checkout list
# the shipped scenarios and run one in-process. The binding must load the
# library inside the package, not the checkout's.
# usage: tests/package/check.sh BUILD_DIR
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
out=$(mkdir -p "$1" && cd "$1" && pwd)/package
rm -rf "$out"
mkdir -p "$out"
"$root/.venv/bin/python" -m pip wheel -q --no-deps --no-build-isolation -w "$out/wheel" "$root"
whl=$(ls "$out"/wheel/upright-*.whl)
echo "package: built $(basename "$whl")"
python3 -m venv "$out/venv"
"$out/venv/bin/python" -m pip install -q -c "$root/requirements.lock" "$whl"
run=$(mktemp -d /tmp/upright-package.XXXXXX)
trap 'rm -rf "$run"' EXIT
cd "$run"
lib=$("$out/venv/bin/python" -c "import upright_lib; print(upright_lib.lib_path())")
case "$lib" in
  "$out"/venv/*) echo "package: the binding loads $lib" ;;
  *) echo "package: the binding loads $lib, not the installed library"; exit 1 ;;
esac
shipped=$("$out/venv/bin/upright" scenarios)
grep -q "^paper_slope" <<<"$shipped" || { echo "package: paper_slope is not shipped"; exit 1; }
"$out/venv/bin/upright" run --config paper_slope --out run --set 'dut.kind="inproc"' --set scenario.duration_s=3 \
  --no-progress >/dev/null
"$out/venv/bin/python" - <<'PY'
import json, sys
s = json.load(open("run/summary.json"))
if s["outcome"] != "completed" or s["ticks"] != 3000:
    sys.exit(f"package: the run did not complete: {s['outcome']}, {s['ticks']} ticks")
print(f"package: upright run paper_slope from {__import__('os').getcwd()}: {s['ticks']} ticks, completed")
PY
