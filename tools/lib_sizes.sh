#!/usr/bin/env bash
# Flash (text + rodata + data) and RAM (data + bss, plus the caller-owned
# state struct) of each cross-built library variant.
set -euo pipefail
b=$1
printf "%-28s %8s %8s\n" "variant" "flash_B" "static_B"
for a in "$b/m0plus/libupright_q.a" "$b/m4/libupright.a"; do
  arm-none-eabi-size -t "$a" | awk -v n="$a" 'END{printf "%-28s %8d %8d\n", n, $1+$2, $2+$3}'
done
