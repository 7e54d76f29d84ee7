#!/usr/bin/env bash
# Fail if an ARM object references a float or double helper (__aeabi_f*,
# __aeabi_d*, __aeabi_[fdu]*2*, soft-float libgcc names) or contains a VFP
# instruction. Used on the Cortex-M0+ (fixed-point only) objects.
set -euo pipefail
status=0
for o in "$@"; do
  syms=$(arm-none-eabi-nm -u "$o" | awk '{print $2}')
  bad=$(grep -E '^__aeabi_(f|d|[iul]*2[fd]|[fd]2)|^__(add|sub|mul|div|neg|cmp|eq|ne|lt|le|gt|ge|unord|fix|float|extend|trunc)[sdt]f' <<<"$syms" || true)
  if [ -n "$bad" ]; then
    echo "check_nofloat: $o references float helpers: $(echo $bad)"; status=1
  fi
  vfp=$(arm-none-eabi-objdump -d "$o" | grep -E '\bv(add|sub|mul|div|mov|ldr|str|cvt|cmp|sqrt|neg|abs|fma|push|pop)\.?' || true)
  if [ -n "$vfp" ]; then
    echo "check_nofloat: $o contains VFP instructions:"; echo "$vfp" | head -5; status=1
  fi
  echo "check_nofloat: $o: $(wc -w <<<"$syms") undefined symbols, none float"
done
exit $status
