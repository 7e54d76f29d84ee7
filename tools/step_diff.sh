#!/bin/sh
# The fixed-point step of this tree against the step at REV, output for
# output and state for state (tools/step_diff.c), for a change meant to
# leave every bit as it was.  Usage: tools/step_diff.sh REV [CONTROLLERS]
# Each revision is built with its own headers behind tools/step_diff_shim.c,
# so the two may lay their controller structures out differently.
set -eu
rev=${1:?usage: tools/step_diff.sh REV [CONTROLLERS]}
n=${2:-2000}
cc=${CC:-cc}
out=build/step_diff
rm -rf "$out" && mkdir -p "$out/old/lib/src" "$out/old/lib/include/upright"
# the common and fixed-point units of each revision, as its lib/sources.txt lists them
# (before it had one, upr_q.c and upr_common.c), with the headers they include
units() { awk '$1 == "common" || $1 == "fixed" { sub("^src/", "", $2); sub("[.]c$", "", $2); print $2 }'; }
old_units=$(git show "$rev:lib/sources.txt" 2>/dev/null | units) || true
[ -n "$old_units" ] || old_units="upr_q upr_common"
new_units=$(units < lib/sources.txt)
for f in $(git ls-tree -r --name-only "$rev" lib/src lib/include/upright); do
    case "$f" in *.c|*.h) git show "$rev:$f" > "$out/old/$f" ;; esac
done
flags="-std=c99 -O2 -Wall -Wextra -Werror"
old_objs=""
for u in $old_units; do
    $cc $flags -I"$out/old/lib/include" -c "$out/old/lib/src/$u.c" -o "$out/old_$u.o"
    old_objs="$old_objs $out/old_$u.o"
done
new_objs=""
for u in $new_units; do
    $cc $flags -Ilib/include -c "lib/src/$u.c" -o "$out/new_$u.o"
    new_objs="$new_objs $out/new_$u.o"
done
if ! $cc $flags -I"$out/old/lib/include" -Itools -c tools/step_diff_shim.c -o "$out/old_shim.o" 2> "$out/shim.err"; then
    echo "step-diff: the state at $rev does not have the fields this tree's has (tools/step_diff_shim.c):" >&2
    cat "$out/shim.err" >&2
    exit 2
fi
$cc $flags -Ilib/include -Itools -c tools/step_diff_shim.c -o "$out/new_shim.o"
# the other revision's symbols get the prefix "old_", except what it takes from the C library
ld -r -o "$out/old_all.o" $old_objs "$out/old_shim.o"
nm -u "$out/old_all.o" | awk '{ print "old_" $NF " " $NF }' > "$out/keep.txt"
objcopy --prefix-symbols=old_ --redefine-syms="$out/keep.txt" "$out/old_all.o" "$out/old_all_p.o"
$cc $flags -Ilib/include -Itools -o "$out/step_diff" tools/step_diff.c "$out/old_all_p.o" "$out/new_shim.o" $new_objs
"$out/step_diff" "$n"
