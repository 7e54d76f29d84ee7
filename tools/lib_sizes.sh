#!/usr/bin/env bash
# Flash (text + data) and RAM of each cross-built library variant. The
# library has no static data (bss and data are 0): its RAM is the
# caller-owned controller struct, measured with sizeof on the target.
set -euo pipefail
b=$1
ssize() { printf "%d" "0x$(arm-none-eabi-nm -S "$1" | awk -v s="$2" '$4==s{print $2}')"; }
printf "%-34s %9s %11s %12s\n" "variant" "flash_B" "static_B" "state_B"
a="$b/m0plus/libupright_q.a"
arm-none-eabi-size -t "$a" | awk -v n="cortex-m0plus fixed (libupright_q.a)" -v st="$(ssize "$b/m0plus/state_sizes.o" upr_size_controller_q)" \
  'END{printf "%-34s %9d %11d %12d\n", n, $1+$2, $2+$3, st}'
a="$b/m4/libupright.a"
for v in "upr_f32.o:f32:upr_size_controller_f32" "upr_q.o upr_q_init.o upr_q_arith.o:fixed:upr_size_controller_q"; do
  IFS=: read -r objs name sym <<<"$v"
  files=(); for o in $objs; do files+=("$b/m4/lib/$o"); done
  arm-none-eabi-size "${files[@]}" "$b/m4/lib/upr_common.o" | awk -v n="cortex-m4f $name (${objs%% *} + common)" -v st="$(ssize "$b/m4/state_sizes.o" "$sym")" \
    'NR>1{t+=$1+$2; r+=$2+$3} END{printf "%-34s %9d %11d %12d\n", n, t, r, st}'
done
