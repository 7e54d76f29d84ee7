#!/usr/bin/env bash
# The vcan tier: every shipped HIL scenario over SocketCAN vcan0, and the CAN frame faults.
#
# With vcan on the host: the SIL firmware and the harness (python-can
# "socketcan") run here. Without it (this kernel has no CAN): Debian's kernel,
# which has vcan, boots under qemu-system-x86_64 via virtme-ng with software
# emulation (a nested KVM guest hangs at boot here), sharing this filesystem.
# Inside it run only C programs, the project's SIL firmware on vcan0 and a
# socketcand bridge (upright/hil/bridge/upr_socketcand.c) on a virtio-serial port
# that QEMU serves on a local TCP port; the harness stays on the host and
# reaches vcan0 through python-can's "socketcand" interface. (The whole
# Python harness inside the emulated guest ran about 80x slower: a 40 s
# scenario took 8 minutes.) The tier runs lockstep only.
#
# VCAN_RUN="command": instead of the tier's tests, run that command once the
# node is up, with UPRIGHT_SOCKETCAND (the guest's bridge) or
# UPRIGHT_BENCH_VCAN=host (vcan on this host) in its environment: how make
# bench measures the loops over vcan (tools/bench.py's vcan section).
set -uo pipefail
cd "$(dirname "$0")/.."
tests=(tests/hil/test_scenarios.py tests/hil/test_faults.py::test_fault_scenario
  tests/hil/test_faults.py::test_fault_scenario_fails_on_a_node_without_the_check)
# The in-process negative controls of test_scenarios.py take no link: the hil tier runs them.
# VCAN_K="expr": only the tests pytest -k selects (a developer's shortcut; make test runs all)
tests+=(-k "not dead_controller${VCAN_K:+ and ($VCAN_K)}")
rm -f build/vcan/*.json # the figures printed at the end are this run's
if ip link show vcan0 >/dev/null 2>&1 || { [ "$(id -u)" = 0 ] && modprobe vcan 2>/dev/null && ip link add dev vcan0 type vcan 2>/dev/null && ip link set up vcan0; }; then
  echo "vcan: host kernel has vcan0: SIL firmware and harness on the host"
  if [ -n "${VCAN_RUN:-}" ]; then
    UPRIGHT_BENCH_VCAN=host bash -c "$VCAN_RUN"
    exit $?
  fi
  UPRIGHT_HIL=sil-socketcan .venv/bin/python -m pytest -q -p no:cacheprovider "${tests[@]}"
  rc=$?
  [ -f build/vcan/bus_load.json ] && echo "vcan: bus load measured from the log: $(tr -d '\n' < build/vcan/bus_load.json)"
  for f in build/vcan/can_*.json; do
    [ -f "$f" ] && echo "vcan: $(basename "$f" .json): $(cat "$f")"
  done
  exit $rc
fi
kernel=$(ls -1 /boot/vmlinuz-* 2>/dev/null | sort -V | tail -n 1)
if [ -z "$kernel" ]; then
  echo "vcan: the host kernel has no CAN and no guest kernel is installed (Debian package linux-image-amd64)"; exit 1
fi
free_port() { .venv/bin/python -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }
port=$(free_port)
port1=$(free_port)
out=$(mktemp -d /tmp/upright-vcan.XXXXXX)
echo "vcan: the host kernel has no CAN: booting $kernel under virtme-ng (TCG); vcan0 and vcan1 in the guest, bridges on 127.0.0.1:$port and :$port1 (the sim-clock node)"
export PATH="$PWD/.venv/bin:$PATH"
# One vCPU (VCAN_CPUS): the bridge and the firmware then share it, and each tick's wake-ups stay
# on one emulated CPU; with two, the same scenario ran 1.65x slower here (cross-vCPU wake-ups
# under TCG, side by side on this machine: push_recovery's 30 s in 130 s against 79 s).
# setsid: vng, virtme-run and QEMU in a process group of their own, which the
# cleanup ends whole (killing vng alone once left QEMU running for an hour)
setsid vng --run "$kernel" --disable-kvm --cpus "${VCAN_CPUS:-1}" --memory 1G --rwdir="$out" \
  --qemu-opts="-device virtio-serial-pci -chardev socket,id=uprcan,host=127.0.0.1,port=$port,server=on,wait=off,nodelay=on -device virtserialport,chardev=uprcan,name=upr.can -chardev socket,id=uprcan1,host=127.0.0.1,port=$port1,server=on,wait=off,nodelay=on -device virtserialport,chardev=uprcan1,name=upr.can1" \
  --exec "tools/vcan_guest.sh $out" > "$out/console.log" 2>&1 &
vng_pid=$!
cleanup() {
  touch "$out/stop" # the guest's script sees it and powers the guest off
  for _ in $(seq 1 40); do kill -0 "$vng_pid" 2>/dev/null || break; sleep 0.25; done
  kill -TERM -- "-$vng_pid" 2>/dev/null
  sleep 0.5
  kill -KILL -- "-$vng_pid" 2>/dev/null
  wait "$vng_pid" 2>/dev/null
  return 0
}
trap cleanup EXIT
for _ in $(seq 1 600); do
  [ -e "$out/ready" ] && break
  kill -0 "$vng_pid" 2>/dev/null || break
  sleep 0.5
done
if [ "$(cat "$out/ready" 2>/dev/null)" != ok ]; then
  echo "vcan: the guest did not come up"; tail -n 20 "$out/console.log"; cat "$out/guest.log" 2>/dev/null; exit 1
fi
grep "vcan_guest" "$out/guest.log"
if [ -n "${VCAN_RUN:-}" ]; then
  UPRIGHT_SOCKETCAND="127.0.0.1:$port" UPRIGHT_SOCKETCAND_SIM="127.0.0.1:$port1" bash -c "$VCAN_RUN"
  rc=$?
  echo "vcan: firmware in the guest: $(tail -n 1 "$out/fw.log" 2>/dev/null)"
  exit $rc
fi
# The hang guard per test: the guest is a TCG emulation whose speed follows the host's load
# (a 40 s scenario took 174 s at 0.23x real time and over 300 s on a busier host); the
# pyproject's 300 s is the host tiers' guard.
UPRIGHT_HIL=ext-socketcand,ext-socketcand-sim UPRIGHT_SOCKETCAND="127.0.0.1:$port" UPRIGHT_SOCKETCAND_SIM="127.0.0.1:$port1" \
  .venv/bin/python -m pytest -q -p no:cacheprovider -o timeout=900 "${tests[@]}"
rc=$?
echo "vcan: firmware in the guest: $(tail -n 1 "$out/fw.log" 2>/dev/null)"
echo "vcan: firmware in the guest, sim-clock: $(tail -n 1 "$out/fw_sim.log" 2>/dev/null)"
[ -f build/vcan/bus_load.json ] && echo "vcan: bus load measured from the log: $(tr -d '\n' < build/vcan/bus_load.json)"
for f in build/vcan/can_*.json; do
  [ -f "$f" ] && echo "vcan: $(basename "$f" .json): $(cat "$f")"
done
exit $rc
