#!/usr/bin/env bash
# make demo: the paper's slope experiment end to end. The SIL firmware runs as
# a process on a link that needs no privileges (MAVLink over a pty the harness
# creates), or on SocketCAN when vcan0 exists; the simulated rig tilts to
# 0.3 rad and back; the summary and the path of fig5.png are printed.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${OUT:-out/demo}
args=(--set 'dut.kind="sil"')
if ip link show vcan0 >/dev/null 2>&1; then
  echo "demo: vcan0 exists: SIL firmware over SocketCAN"
  args+=(--set 'transport.kind="socketcan"' --set 'transport.channel="vcan0"')
else
  echo "demo: no vcan0: SIL firmware over MAVLink on a pty"
fi
exec .venv/bin/python -m upright run --config paper_slope --out "$out" "${args[@]}"
