#!/usr/bin/env bash
# Run the test tiers as `make test-<tier>`, in lanes side by side: each
# argument after the first is a lane, a space-separated list of tiers run one
# after another; the lanes run at once. A tier named in SKIP (the first
# argument) is listed as skipped. Each tier's output goes to
# build/tiers/<tier>.log and is printed whole when the tier ends, so that
# lanes do not interleave; one summary line per tier; the run fails if any
# tier failed. The wall time of each tier and of the whole run (from
# UPRIGHT_TEST_START, when make test began, setup included) goes to
# build/test_times.json (tools/gen_docs.py --tier-times renders it into
# docs/testing.md).
#   usage: tools/run_tiers.sh "SKIP" "LANE" ["LANE" ...]
set -u
skip=" $1 "
shift
cd "$(dirname "$0")/.."
out=build/tiers
mkdir -p "$out"
rm -f "$out"/*.log "$out"/*.result
start_all=${UPRIGHT_TEST_START:-$(date +%s)}
lock="$out/.print.lock"
: >"$lock"

run_lane() {
  local t s rc took
  for t in $1; do
    if [[ "$skip" == *" $t "* ]]; then
      echo "skipped 0" >"$out/$t.result"
      continue
    fi
    echo "== tier $t: started"
    s=$(date +%s)
    make --no-print-directory "test-$t" >"$out/$t.log" 2>&1
    rc=$?
    took=$(($(date +%s) - s))
    {
      flock 9
      cat "$out/$t.log"
      if [ $rc -eq 0 ]; then echo "== tier $t: ok ($took s)"; else echo "== tier $t: FAILED ($took s)"; fi
    } 9>"$lock"
    if [ $rc -eq 0 ]; then echo "passed $took" >"$out/$t.result"; else echo "failed $took" >"$out/$t.result"; fi
  done
}

pids=()
order=()
for lane in "$@"; do
  order+=($lane)
  run_lane "$lane" &
  pids+=($!)
done
for p in "${pids[@]}"; do wait "$p"; done

declare -a passed=() failed=() skipped=()
json_tiers=""
for t in "${order[@]}"; do
  read -r status took <"$out/$t.result" 2>/dev/null || { status=failed took=0; }
  case $status in
    passed) passed+=("$t") ;;
    skipped) skipped+=("$t") ;;
    *) failed+=("$t") ;;
  esac
  [ "$status" = skipped ] || json_tiers+="${json_tiers:+, }\"$t\": $took"
done
total=$(($(date +%s) - start_all))
cpu=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -n 1)
cat >build/test_times.json <<EOF
{"machine": "$cpu, $(nproc) cores", "lanes": $#, "skipped": "${skipped[*]:-}", "failed": "${failed[*]:-}", "tiers": {$json_tiers}, "total_s": $total}
EOF
echo
echo "================ test summary ($total s from the start of make test, setup included)"
echo "tiers passed : ${passed[*]:-none}"
echo "tiers failed : ${failed[*]:-none}"
echo "tiers skipped: ${skipped[*]:-none}${skipped[*]:+ (opted out with SKIP)}"
echo "tiers: ${#passed[@]} passed, ${#failed[@]} failed, ${#skipped[@]} skipped"
[ ${#failed[@]} -eq 0 ]
