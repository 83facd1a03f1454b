#!/bin/bash
# Dis.OpenDisDecodesTheDropsEntityStatePdus: realtime_drop --dis sends the
# sounding case's drop as DIS 7 Entity State PDUs over loopback; a Node
# receiver decodes them with npm's open-dis (tests/dis/receive_entity_state.js).
#   dis_open_dis.sh REALTIME_DROP CASE NPM_DIR PORT SCRIPT
set -u
drop=$1 case_file=$2 npm_dir=$3 port=$4 script=$5
fail() { echo "FAIL: $*"; exit 1; }
[ -f "$npm_dir/node_modules/open-dis/dist/dis7.min.js" ] || fail "open-dis is not installed in $npm_dir"
# The release point, from the case (51.2 N, 1.8 W, 720 m).
out=$(mktemp -d)
node "$script" "$npm_dir" "$port" 35 51.2 -1.8 720 7:8:9 3 "DROP 7" 1 > "$out/receiver.log" 2>&1 &
receiver=$!
for _ in $(seq 50); do grep -q listening "$out/receiver.log" && break; sleep 0.1; done
"$drop" --case "$case_file" --rate 100 --duration 2 --dis "127.0.0.1:$port" --dis-id 7:8:9 \
  --dis-exercise 3 --dis-marking "DROP 7" --dis-force 1 --quiet \
  > "$out/drop.log" 2>&1 || { cat "$out/drop.log"; kill $receiver; fail "realtime_drop exited $?"; }
cat "$out/drop.log"
grep -q "^DIS entity state PDUs sent 40, send errors 0" "$out/drop.log" || fail "not 40 PDUs sent"
wait $receiver
rc=$?
cat "$out/receiver.log"
rm -rf "$out"
[ $rc -eq 0 ] || fail "the receiver exited $rc"
# A case without a release point is refused by name.
"$drop" --dis "127.0.0.1:$port" --duration 0.1 --quiet > /dev/null 2> "$npm_dir/../dis-refusal.txt"
[ $? -eq 2 ] && grep -q "no release point" "$npm_dir/../dis-refusal.txt" || fail "--dis without a release point"
# Identities DIS reserves (0: none, 65535: all) and malformed ones are refused.
for bad in 0:1:1 1:1:65535 1:1 1:1:1:1 a:b:c; do
  "$drop" --case "$case_file" --dis "127.0.0.1:$port" --dis-id "$bad" --duration 0.1 --quiet \
    > /dev/null 2> "$npm_dir/../dis-id.txt"
  [ $? -eq 2 ] && grep -q -- "--dis-id: expected SITE:APP:ENTITY" "$npm_dir/../dis-id.txt" ||
    fail "--dis-id $bad was not refused by name"
done
# Markings a receiver could not show whole (12 characters, none, control
# characters, beyond ASCII) are refused, not cut.
for bad in "TWELVE CHARS" "" "$(printf 'A\tB')" "$(printf 'caf\303\251')"; do
  "$drop" --case "$case_file" --dis "127.0.0.1:$port" --dis-marking "$bad" --duration 0.1 --quiet \
    > /dev/null 2> "$npm_dir/../dis-marking.txt"
  [ $? -eq 2 ] && grep -q -- "--dis-marking must be 1 to 11 printable ASCII" "$npm_dir/../dis-marking.txt" ||
    fail "--dis-marking '$bad' was not refused by name"
done
for bad in -1 256 1.5; do
  "$drop" --case "$case_file" --dis "127.0.0.1:$port" --dis-force "$bad" --duration 0.1 --quiet \
    > /dev/null 2> "$npm_dir/../dis-force.txt"
  [ $? -eq 2 ] && grep -q -- "--dis-force must be a whole number 0..255" "$npm_dir/../dis-force.txt" ||
    fail "--dis-force $bad was not refused by name"
done
# The rate: 5 PDUs a second over 2 s are 10; a rate out of range is refused.
"$drop" --case "$case_file" --rate 100 --duration 2 --dis "127.0.0.1:$port" --dis-rate 5 --quiet \
  > "$npm_dir/../dis-rate.txt" 2>&1 || fail "--dis-rate 5"
grep -q "^DIS entity state PDUs sent 10, send errors 0" "$npm_dir/../dis-rate.txt" ||
  fail "--dis-rate 5 over 2 s did not send 10 PDUs: $(cat "$npm_dir/../dis-rate.txt")"
for bad in 0 2000 x; do
  "$drop" --case "$case_file" --dis "127.0.0.1:$port" --dis-rate "$bad" --duration 0.1 --quiet \
    > /dev/null 2> "$npm_dir/../dis-rate.txt"
  [ $? -eq 2 ] && grep -q -- "--dis-rate must be" "$npm_dir/../dis-rate.txt" ||
    fail "--dis-rate $bad was not refused by name"
done
echo "PASS"
