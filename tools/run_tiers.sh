#!/usr/bin/env bash
# Run each test tier as `make test-<tier>`, unless named in SKIP; print one
# summary line per tier and fail if any tier failed. A skipped tier is listed.
set -u
skip=" $1 "; shift
declare -a passed=() failed=() skipped=()
start_all=$(date +%s)
for t in "$@"; do
  if [[ "$skip" == *" $t "* ]]; then
    skipped+=("$t"); echo "== tier $t: SKIPPED (SKIP=\"${skip# }\")"; continue
  fi
  s=$(date +%s)
  if make --no-print-directory "test-$t"; then
    passed+=("$t"); echo "== tier $t: ok ($(( $(date +%s) - s )) s)"
  else
    failed+=("$t"); echo "== tier $t: FAILED ($(( $(date +%s) - s )) s)"
  fi
done
echo
echo "================ test summary ($(( $(date +%s) - start_all )) s)"
echo "tiers passed : ${passed[*]:-none}"
echo "tiers failed : ${failed[*]:-none}"
echo "tiers skipped: ${skipped[*]:-none}${skipped[*]:+ (opted out with SKIP)}"
echo "tiers: ${#passed[@]} passed, ${#failed[@]} failed, ${#skipped[@]} skipped"
[ ${#failed[@]} -eq 0 ]
