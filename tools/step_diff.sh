#!/bin/sh
# The fixed-point step of this tree against the step at REV, output for
# output and state for state (tools/step_diff.c), for a change meant to
# leave every bit as it was.  Usage: tools/step_diff.sh REV [CONTROLLERS]
set -eu
rev=${1:?usage: tools/step_diff.sh REV [CONTROLLERS]}
n=${2:-2000}
cc=${CC:-cc}
out=build/step_diff
rm -rf "$out" && mkdir -p "$out/old/lib/src" "$out/old/lib/include/upright"
for f in lib/src/upr_q.c lib/src/upr_common.c lib/include/upright/upr_q.h lib/include/upright/upr_common.h; do
    git show "$rev:$f" > "$out/old/$f"
done
# both steps are called with this tree's structures: their declarations must not differ
strip() { sed -e 's://.*$::' "$1" | tr '\n' ' ' | sed -e 's:/\*[^*]*\*\+\([^/*][^*]*\*\+\)*/::g' -e 's/[[:space:]]\+/ /g'; }
for h in upr_q.h upr_common.h; do
    if [ "$(strip "lib/include/upright/$h")" != "$(strip "$out/old/lib/include/upright/$h")" ]; then
        echo "step-diff: $h declares something other at $rev than here (beyond comments): not comparable" >&2
        exit 2
    fi
done
flags="-std=c99 -O2 -Wall -Wextra -Werror"
for u in upr_q upr_common; do
    $cc $flags -I"$out/old/lib/include" -c "$out/old/lib/src/$u.c" -o "$out/old_$u.o"
    objcopy --prefix-symbols=old_ "$out/old_$u.o" "$out/old_${u}_p.o"
    $cc $flags -Ilib/include -c "lib/src/$u.c" -o "$out/new_$u.o"
done
$cc $flags -Ilib/include -o "$out/step_diff" tools/step_diff.c "$out/old_upr_q_p.o" "$out/old_upr_common_p.o" \
    "$out/new_upr_q.o" "$out/new_upr_common.o"
"$out/step_diff" "$n"
