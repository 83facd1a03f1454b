#!/bin/bash
# The real-time examples run as a user runs them:
#   realtime_examples.sh loop     REALTIME_DROP CLI CASE   100 Hz and 1 kHz runs,
#                                                          state against the CLI's run
#   realtime_examples.sh sigint   REALTIME_DROP            Ctrl-C stops it cleanly
#   realtime_examples.sh loopback REALTIME_DROP RECEIVER PORT   UDP pair on loopback
set -u
mode=$1
drop=$2
fail() { echo "FAIL: $*"; exit 1; }
case "$mode" in
  loop)
    cli=$3 case_file=$4
    out=$("$drop" --rate 100 --duration 3) || fail "100 Hz run exited $?"
    echo "$out"
    grep -q "^frames 300 at 100 Hz" <<<"$out" || fail "100 Hz: not 300 frames"
    grep -q "^step-time histogram" <<<"$out" || fail "no histogram"
    grep -q "^deadline misses [0-9]*" <<<"$out" || fail "no deadline-miss count"
    # The state at t = 3 s against the CLI's run of the same case (still air:
    # the wind input is zero, so the two must agree to the printed digits).
    z_rt=$(awk '$1 == "t" && $2 == "3.00" { print $5 }' <<<"$out")
    csv=$(mktemp)
    "$cli" run "$case_file" -o "$csv" > /dev/null || fail "CLI run failed"
    z_cli=$(awk -F, '$1 + 0 == 3 { printf "%.2f", $4 }' "$csv")
    rm -f "$csv"
    echo "z1 at 3 s: realtime $z_rt m, CLI $z_cli m"
    [ -n "$z_rt" ] && [ "$z_rt" = "$z_cli" ] || fail "z1 differs from the CLI's"
    out=$("$drop" --rate 1000 --duration 1 --quiet) || fail "1 kHz run exited $?"
    echo "$out"
    grep -q "^frames 1000 at 1000 Hz" <<<"$out" || fail "1 kHz: not 1000 frames"
    ;;
  sigint)
    out=$(timeout --preserve-status -s INT 1 "$drop" --duration 30 --quiet)
    rc=$?
    echo "$out"
    [ $rc -eq 0 ] || fail "exit status $rc after SIGINT (expected 0)"
    grep -q "stopped by signal" <<<"$out" || fail "no report of the signal"
    grep -q "^step-time histogram" <<<"$out" || fail "no report after SIGINT"
    ;;
  loopback)
    receiver=$3 port=$4
    log=$(mktemp)
    "$receiver" --port "$port" --count 50 --every 25 --timeout 5 > "$log" &
    pid=$!
    sleep 0.5
    "$drop" --duration 1 --send "127.0.0.1:$port" --quiet || fail "sender exited $?"
    wait $pid
    rc=$?
    cat "$log"
    [ $rc -eq 0 ] || fail "receiver exited $rc"
    grep -q "^received 50 frames, 0 missing in sequence, 0 out of order, 0 rejected" "$log" ||
      fail "receiver did not get 50 frames in order"
    # The frames decode to the drop: frame #25 is at t = 0.26 s, 30 deg pitch at the start.
    grep -q "^#0 t   0.010 s .* euler   30.0" "$log" || fail "frame #0 does not decode"
    grep -q "^#25 t   0.260 s" "$log" || fail "frame #25 is not at 0.26 s"
    rm -f "$log"
    ;;
  *)
    fail "unknown mode $mode"
    ;;
esac
echo "PASS"
