#!/bin/sh
# Runs inside the virtme-ng guest (Debian's kernel, which has vcan): bring up
# vcan0, start the project's SIL firmware on it and the socketcand bridge on
# the virtio-serial port the host reaches over TCP, then wait for the host
# to finish ($1/stop). Status in $1/ready, $1/guest.log.
out=$1
cd "$(dirname "$0")/.." || exit 1
log="$out/guest.log"
{
  modprobe vcan && ip link add dev vcan0 type vcan && ip link set up vcan0 || { echo "vcan_guest: cannot create vcan0"; echo fail > "$out/ready"; exit 1; }
  echo "vcan_guest: $(uname -r): vcan0 up"
  port=$(ls /dev/virtio-ports/upr.can 2>/dev/null || true)
  [ -n "$port" ] || { echo "vcan_guest: no virtio port upr.can"; echo fail > "$out/ready"; exit 1; }
  build/host/upright_fw_host --can vcan0 > "$out/fw.log" 2>&1 &
  fw=$!
  build/host/upr_socketcand --can vcan0 --port "$port" > "$out/bridge.log" 2>&1 &
  br=$!
  sleep 1
  if kill -0 $fw 2>/dev/null && kill -0 $br 2>/dev/null; then echo ok > "$out/ready"; else echo fail > "$out/ready"; fi
  while [ ! -e "$out/stop" ]; do sleep 0.5; done
  kill $br $fw 2>/dev/null
  wait
  echo "vcan_guest: done"
} > "$log" 2>&1
