#!/usr/bin/env bash
# The report generator on smoke-run JSON: it must write the Markdown tables and the plots,
# and refuse an input it cannot use with a one-line message and exit code 1.
#   test_report.sh BIN_DIR REPORT_SCRIPT WORK_DIR      (needs an X display for the charts)
set -euo pipefail
bin="$1"
report="$2"
work="$3"
rm -rf "$work"
mkdir -p "$work/json" "$work/empty"
json=(--benchmark_out_format=json --benchmark_min_time=0.001)
"$bin/BenchClusterSearch" --smoke "${json[@]}" --benchmark_out="$work/json/bench-cluster-search.json" > /dev/null
"$bin/BenchAccuracy" --smoke "${json[@]}" --benchmark_out="$work/json/bench-accuracy.json" > /dev/null
"$bin/BenchProjectors" --benchmark_filter='/10$' "${json[@]}" --benchmark_out="$work/json/bench-projectors.json" > /dev/null
"$bin/BenchRender" --smoke "${json[@]}" --benchmark_out="$work/json/bench-render.json" > /dev/null
"$bin/BenchTemporal" --smoke "${json[@]}" --benchmark_out="$work/json/bench-temporal.json" > /dev/null
"$bin/BenchTimeSteps" --smoke "${json[@]}" --benchmark_out="$work/json/bench-timesteps.json" > /dev/null
"$bin/BenchClusterSearch" --smoke "${json[@]}" --benchmark_filter='^Intensity/' \
  --benchmark_out="$work/json/bench-intensity.json" > /dev/null
"$bin/BenchSetUp" --smoke "${json[@]}" --benchmark_out="$work/json/bench-setup.json" > /dev/null
/usr/bin/python3 "$report" "$work/json" "$work/out" --elapsed 12

fail() { echo "test_report: $*" >&2; exit 1; }
md="$work/out/performance.md"
[ -s "$md" ] || fail "no performance.md"
for heading in "## Targets" "## Per-frame cost of each stage" "### VTK's peers on the same data" \
  "## Accuracy against time: the search" "## Accuracy against time: the up vector" \
  "### The OBB point cap" "## Up-vector constructions per cluster size" \
  "## Rendering on this machine's software renderer" \
  "### The highlight mask against an image-space ground truth" \
  "## Highlights in motion: tracking and temporal coherence" "### What following costs per frame" \
  "### OBB boxes of tracked clusters" "## Time steps against camera moves" \
  "### Eq. (1) on every point: double against the float pass" \
  "## Set-up on a new mesh against its size" "### Memory the filters hold between executions"; do
  grep -qF "$heading" "$md" || fail "performance.md lacks '$heading'"
done
# The goals table: a row per measured goal, its verdict that of the figure in it.
grep -qF "## Issues 14 and 18: the goals, as measured" "$md" || fail "performance.md lacks the goals"
grep -qE "^\| 18\.5 \| the toon frame <= 1\.2× VTK's Phong frame \| " "$md" ||
  fail "no goal row for the toon frame against Phong"
# Each row with one figure: its verdict is the goal's comparison (<= or >= a bound) of it
# (a figure within 1% of its bound may be rounded onto it: not judged).
awk -F'|' '$2 ~ /^ 1[48]/ && $3 ~ /[<>]= [0-9.]+/ && $4 !~ / \/ | of / {
  match($3, /[<>]= [0-9.]+/); bound = substr($3, RSTART + 3, RLENGTH - 3) + 0
  above = substr($3, RSTART, 1) == ">"
  match($4, /(: |worst )[0-9.]+/); figure = substr($4, RSTART, RLENGTH)
  sub(/^(: |worst )/, "", figure); figure += 0
  met = ($5 ~ /\*\*met\*\*/); ok = above ? figure >= bound : figure <= bound
  if (figure - bound < 0.01 * bound && bound - figure < 0.01 * bound) next # rounded to it
  checked++
  if (ok != met) { print "wrong verdict:" $0; bad = 1 } }
  END { if (checked < 5) { print "only " checked " goal rows checked"; bad = 1 }; exit bad }' "$md" ||
  fail "a goal row's verdict contradicts its figure"
grep -qE '^\| 14 \| up-vector turn at 1° per frame: p95 <= 2° \| worst [0-9.]+° ' "$md" ||
  fail "no goal row for the up-vector turn"
# Table rows of the smoke meshes, with numbers in them.
grep -qE '^\| sphere\.1000 \| 901 \| [0-9.]+ \|' "$md" || fail "no stage row for sphere.1000"
grep -qE '^\| Exact \| [0-9.]+ \| 1\.0000 \| 1\.0000 \| 1\.0000 \| 1\.0000 \|' "$md" ||
  fail "no Exact accuracy row with recall and precision 1"
grep -qF "in 0.2 minutes" "$md" || fail "the elapsed time is not reported"
# The time steps' memory floor: a row per smoke mesh, under its own header.
awk '/^\| mesh \| points \| MB read \| floor ms \|/ { table = 1; next }
  table && /^\| elephant\.L0 \| 2,775 \| [0-9.]+ \| [0-9.]+ \| [0-9.]+ \| [0-9.]+ \|$/ { found = 1 }
  table && /^$/ { table = 0 }
  END { exit found ? 0 : 1 }' "$md" || fail "no memory-floor row for elephant.L0"
grep -qE '^\| bunny00\.L0 \| OBB \| [0-9.]+ / [0-9.]+ \|' "$md" || fail "no motion row for bunny00"
grep -qE '^\| elephant\.L0 \| Exact \| 1 \| [0-9,]+ \| [0-9.]+ \| [0-9.]+ \| [0-9.]+ \(' "$md" ||
  fail "no time-step row for elephant"
grep -qE '^\| sphere\.1000 \| [0-9.]+ \| [0-9.]+ \| [0-9.]+ \| [0-9.]+ \|' "$md" ||
  fail "no Eq. (1) pass row for sphere.1000"
for png in bench-accuracy-elephant-L0.png bench-upvector.png bench-mask.png \
  bench-temporal-turn.png; do
  file="$work/out/images/$png"
  [ -s "$file" ] || fail "no $png"
  [ "$(head -c 8 "$file" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] || fail "$png is not a PNG"
  [ "$(stat -c %s "$file")" -gt 10000 ] || fail "$png is suspiciously small (an empty chart?)"
done
# Unusable input: a clear one-line error, exit code 1, no report.
set +e
message=$(/usr/bin/python3 "$report" "$work/empty" "$work/none" 2>&1)
code=$?
set -e
[ "$code" -eq 1 ] || fail "an empty input directory gave exit code $code, not 1"
[ "$(printf '%s\n' "$message" | wc -l)" -eq 1 ] || fail "the error is not one line: $message"
[ ! -e "$work/none/performance.md" ] || fail "a report was written from no input"
echo "test_report: ok"
