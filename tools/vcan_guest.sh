#!/bin/sh
# Runs inside the virtme-ng guest (Debian's kernel, which has vcan): bring up
# vcan0 and vcan1, start the project's SIL firmware on each (on vcan1 in
# sim-clock mode: its time from the harness's SIM_TICK frames, for the timed
# CAN fault scenarios) and a socketcand bridge for each on the virtio-serial
# ports the host reaches over TCP, then wait for the host to finish
# ($1/stop). Status in $1/ready, $1/guest.log.
out=$1
cd "$(dirname "$0")/.." || exit 1
log="$out/guest.log"
{
  modprobe vcan || { echo "vcan_guest: no vcan module"; echo fail > "$out/ready"; exit 1; }
  for i in vcan0 vcan1; do
    ip link add dev $i type vcan && ip link set up $i || { echo "vcan_guest: cannot create $i"; echo fail > "$out/ready"; exit 1; }
  done
  echo "vcan_guest: $(uname -r): vcan0 and vcan1 up"
  port=$(ls /dev/virtio-ports/upr.can 2>/dev/null || true)
  port1=$(ls /dev/virtio-ports/upr.can1 2>/dev/null || true)
  [ -n "$port" ] && [ -n "$port1" ] || { echo "vcan_guest: no virtio ports upr.can, upr.can1"; echo fail > "$out/ready"; exit 1; }
  build/host/upright_fw_host --can vcan0 > "$out/fw.log" 2>&1 &
  fw=$!
  build/host/upright_fw_host --can vcan1 --sim-clock > "$out/fw_sim.log" 2>&1 &
  fw1=$!
  build/host/upr_socketcand --can vcan0 --port "$port" > "$out/bridge.log" 2>&1 &
  br=$!
  build/host/upr_socketcand --can vcan1 --port "$port1" > "$out/bridge_sim.log" 2>&1 &
  br1=$!
  sleep 1
  if kill -0 $fw 2>/dev/null && kill -0 $fw1 2>/dev/null && kill -0 $br 2>/dev/null && kill -0 $br1 2>/dev/null; then
    echo ok > "$out/ready"
  else
    echo fail > "$out/ready"
  fi
  while [ ! -e "$out/stop" ]; do sleep 0.5; done
  kill $br $br1 $fw $fw1 2>/dev/null
  wait
  echo "vcan_guest: done"
} > "$log" 2>&1
