#!/usr/bin/env bash
# The vcan tier: the HIL scenarios over SocketCAN with the project's own SIL
# firmware and harness. Directly when the host kernel has vcan; otherwise
# inside a guest kernel (Debian's linux-image-amd64, which has vcan) booted by
# virtme-ng under qemu-system-x86_64 with software emulation (a nested KVM
# guest hangs at boot here), sharing this filesystem. Lockstep only: real time
# means nothing under emulation.
set -uo pipefail
cd "$(dirname "$0")/.."
tests=(tests/hil/test_scenarios.py)
if ip link show vcan0 >/dev/null 2>&1 || { [ "$(id -u)" = 0 ] && modprobe vcan 2>/dev/null && ip link add dev vcan0 type vcan 2>/dev/null && ip link set up vcan0; }; then
  echo "vcan: host kernel has vcan0: running on the host"
  UPRIGHT_HIL=sil-socketcan .venv/bin/python -m pytest -q -p no:cacheprovider "${tests[@]}"
  exit $?
fi
kernel=$(ls -1 /boot/vmlinuz-* 2>/dev/null | sort -V | tail -n 1)
if [ -z "$kernel" ]; then
  echo "vcan: the host kernel has no CAN and no guest kernel is installed (Debian package linux-image-amd64)"; exit 1
fi
echo "vcan: the host kernel has no CAN (AF_CAN unsupported): booting $kernel under virtme-ng (TCG) for the vcan tier"
out=$(mktemp -d /tmp/upright-vcan.XXXXXX)
export PATH="$PWD/.venv/bin:$PATH"
timeout "${VCAN_TIMEOUT_S:-1800}" vng --run "$kernel" --disable-kvm --cpus 2 --memory 2G --rwdir="$out" \
  --exec "tools/vcan_guest.sh $out ${tests[*]}" > "$out/console.log" 2>&1
vng_rc=$?
sed -n '/vcan_guest:/,$p' "$out/console.log" | grep -v "DeprecationWarning\|frozen importlib\|^$" | tail -n 40
rc=$(cat "$out/rc" 2>/dev/null || echo missing)
if [ "$rc" != 0 ]; then
  echo "vcan: guest tests failed (rc=$rc, vng rc=$vng_rc); console log: $out/console.log"
  [ "$rc" = missing ] && tail -n 30 "$out/console.log"
  exit 1
fi
rm -rf "$out"
echo "vcan: guest tests passed"
