#!/bin/sh
# The FMU as an importer receives it: chutedyn.fmu unpacked (cmake -E tar,
# the zip reader CMake ships), modelDescription.xml well-formed (xmllint)
# with a unit on every Real, the shared object exporting the fmi2 functions
# and nothing else, and the importer (tests/fmu/fmu_importer.c) against the
# CLI's CSV of the same case.
#   fmu_check.sh FMU IMPORTER CLI CASE SCRATCH CMAKE SCALAR
fmu=$1 importer=$2 cli=$3 case_file=$4 scratch=$5 cmake=$6 scalar=$7
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$scratch" && mkdir -p "$scratch/fmu" || fail "no scratch folder $scratch"
(cd "$scratch/fmu" && "$cmake" -E tar xf "$fmu") || fail "cannot unpack $fmu"
for f in modelDescription.xml binaries/linux64/chutedyn.so resources/default-case.json \
         resources/aeroconical.csv; do
  [ -f "$scratch/fmu/$f" ] || fail "chutedyn.fmu has no $f"
done
xml=$scratch/fmu/modelDescription.xml
xmllint --noout "$xml" || fail "modelDescription.xml is not well-formed"
[ "$(xmllint --xpath 'count(//ScalarVariable/Real[not(@unit)])' "$xml")" = 0 ] ||
  fail "a Real without a unit"
[ "$(xmllint --xpath 'count(//ScalarVariable[@name="theta"]/Real[@unit="rad" and @displayUnit="deg"])' "$xml")" = 1 ] ||
  fail "theta is not in rad shown in deg"
[ "$(xmllint --xpath 'count(//ScalarVariable[@name="q"]/Real[@unit="rad/s" and @displayUnit="deg/s"])' "$xml")" = 1 ] ||
  fail "q is not in rad/s shown in deg/s"
[ "$(xmllint --xpath 'string(//CoSimulation/@canGetAndSetFMUstate)' "$xml")" = true ] &&
  [ "$(xmllint --xpath 'string(//CoSimulation/@canSerializeFMUstate)' "$xml")" = true ] ||
  fail "the FMU state capabilities"
# Value references are unique.
dup=$(xmllint --xpath '//ScalarVariable/@valueReference' "$xml" | tr ' ' '\n' | grep . | sort |
      uniq -d)
[ -z "$dup" ] || fail "value references used twice: $dup"
others=$(nm -D --defined-only "$scratch/fmu/binaries/linux64/chutedyn.so" |
         awk '{print $3}' | grep -v '^fmi2' | grep -v '^$')
[ -z "$others" ] || fail "the shared object exports more than the fmi2 functions: $others"
"$cli" run "$case_file" -o "$scratch/cli.csv" > "$scratch/cli.log" 2>&1 ||
  { cat "$scratch/cli.log"; fail "the CLI's run"; }
# The case's controls.schedule, as the importer's inputs.
schedule="0:0,0,0 5:1,0,0 15:0,-1,0 25:0,0,0.5 27:0,0,-0.5 29:0,0,0"
# shellcheck disable=SC2086
"$importer" "$scratch/fmu" "$case_file" "$scratch/cli.csv" "scalar:$scalar" $schedule || fail "the importer"
# The wind inputs add to the case's wind in Earth axes: the still-air case
# with inputs (3, -2, 0.5) m/s flies as the CLI flies the case with that
# steady wind.
cp "$(dirname "$case_file")/aeroconical.csv" "$scratch/" || fail "the table"
sed 's/"type": "still"/"type": "steady", "velocity": [3.0, -2.0, 0.5]/' "$case_file" \
  > "$scratch/windy.json"
grep -q '"velocity": \[3.0, -2.0, 0.5\]' "$scratch/windy.json" || fail "the windy case"
"$cli" run "$scratch/windy.json" -o "$scratch/windy.csv" > "$scratch/cli.log" 2>&1 ||
  { cat "$scratch/cli.log"; fail "the CLI's windy run"; }
# shellcheck disable=SC2086
"$importer" "$scratch/fmu" "$case_file" "$scratch/windy.csv" "scalar:$scalar" wind:3,-2,0.5 \
  $schedule
