#!/usr/bin/env bash
# Install what `make test` and `make demo` need, and nothing by hand:
#   - Debian packages, only when missing and only as root (otherwise name them and fail);
#   - Python packages into .venv from the pinned requirements.lock (and requirements-nodeps.lock
#     without their dependencies), then the project itself.
# Idempotent: a second run with everything present does no network I/O.
set -euo pipefail
cd "$(dirname "$0")/.."

DEB_PKGS=(
  build-essential gcc-arm-none-eabi libnewlib-arm-none-eabi libcmocka-dev cppcheck cmake pkg-config
  clang clang-format clang-tidy libclang-rt-14-dev llvm qemu-system-arm qemu-system-x86 linux-image-amd64 kmod busybox-static
  python3-venv
)
# Tiers that are opted out need less; see the Makefile's SKIP variable.
case " ${SKIP:-} " in *" vcan "*) DEB_PKGS=("${DEB_PKGS[@]/linux-image-amd64}");; esac

missing=()
for p in "${DEB_PKGS[@]}"; do
  [ -n "$p" ] || continue
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" = 0 ]; then
    echo "setup: installing Debian packages: ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -q >/dev/null
    apt-get install -y -q --no-install-recommends "${missing[@]}" >/dev/null
  else
    echo "setup: missing Debian packages: ${missing[*]}" >&2
    echo "setup: install them as root: sudo apt-get install ${missing[*]}" >&2
    exit 1
  fi
fi

PY=${PYTHON:-python3}
stamp=.venv/.requirements.stamp
if [ ! -x .venv/bin/python ]; then
  echo "setup: creating .venv"
  "$PY" -m venv .venv
fi
want=$(cat requirements.lock requirements-nodeps.lock pyproject.toml setup.py)  # the package's own build too
if [ ! -f "$stamp" ] || [ "$(cat "$stamp")" != "$want" ]; then
  echo "setup: installing pinned Python packages into .venv"
  .venv/bin/python -m pip install -q --disable-pip-version-check -r requirements.lock
  # packages whose declared dependencies are heavier than what the project uses of them
  .venv/bin/python -m pip install -q --disable-pip-version-check --no-deps -r requirements-nodeps.lock
  .venv/bin/python -m pip install -q --disable-pip-version-check --no-deps --no-build-isolation -e .
  printf '%s' "$want" > "$stamp"
fi
echo "setup: ok"
