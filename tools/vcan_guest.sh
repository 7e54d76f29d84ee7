#!/bin/sh
# Runs inside the virtme-ng guest (Debian's kernel, which has vcan): bring up
# vcan0 and run the SocketCAN HIL tests with the project's own SIL firmware
# and harness from the shared host filesystem. Result code in $1/rc.
out=$1; shift
modprobe vcan || { echo "vcan_guest: modprobe vcan failed"; echo 1 > "$out/rc"; exit 1; }
ip link add dev vcan0 type vcan && ip link set up vcan0 || { echo "vcan_guest: cannot create vcan0"; echo 1 > "$out/rc"; exit 1; }
echo "vcan_guest: $(uname -r), vcan0 up"
cd "$(dirname "$0")/.."
HOME=/tmp UPRIGHT_HIL=sil-socketcan .venv/bin/python -m pytest -q -p no:cacheprovider --basetemp=/tmp/pytest-vcan "$@"
rc=$?
echo $rc > "$out/rc"
exit $rc
