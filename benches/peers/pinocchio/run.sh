#!/usr/bin/env bash
# dhgen against Pinocchio, side by side, on this machine, in one run.
#
#   bash benches/peers/pinocchio/run.sh                  # everything: ~10 min from a clean
#                                                        # checkout, 3-4 min once set up
#   bash benches/peers/pinocchio/run.sh --no-cargo-bench # dhgen's figures from target/criterion as they are
#
# 1. setup.sh (venv with the Pinocchio 4.1.0 wheel, C++ builds, dhgen-values);
# 2. dhgen-values: dhgen's generated functions at the 50 fixture states of
#    every robot with inertial data (tests/fixtures/<robot>.json);
# 3. export_model.py: the Pinocchio models from our YAML (the DH -> Pinocchio
#    mapping of tests/fixtures/make_fixtures.py) and the state files; checks in
#    Python that Pinocchio still gives the fixtures' numbers and dhgen's;
# 4. the correctness check of both C++ builds (bench_* --check-only): the
#    C++-built models against dhgen's numbers, every robot, to 1e-9. Nothing is
#    timed unless all of it passes;
# 5. Pinocchio timings (bench_header, bench_lib) on excavator5, ur5, puma560;
# 6. dhgen timings: cargo bench (kinematics + dynamics, the generated functions
#    only), from the repository root;
# 7. compare.py: one table per robot, ratios dhgen / Pinocchio.
# Output files in benches/peers/pinocchio/build/.
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
REPO="$(cd "$HERE/../../.." && pwd)"
CARGO_BENCH=1
for a in "$@"; do
  case "$a" in
    --no-cargo-bench) CARGO_BENCH=0 ;;
    *) echo "usage: run.sh [--no-cargo-bench]" >&2; exit 2 ;;
  esac
done
START=$(date +%s)
PY="$HERE/.venv/bin/python"
B="$HERE/build"
ROBOTS_TIMED="excavator5,ur5,puma560"

bash "$HERE/setup.sh"

echo "== dhgen's numbers at the fixture states"
"$B/cargo-target/release/dhgen-peer-values" "$REPO/tests/fixtures" "$B/dhgen_values.json"

echo "== Pinocchio models from robots/*.yaml, Python-side check"
rm -rf "$B/data"
"$PY" "$HERE/export_model.py" --values "$B/dhgen_values.json" --out "$B/data"
ALL="$(cd "$B/data" && ls *.model | sed 's/\.model$//' | paste -sd, -)"

echo "== correctness check (C++, both builds), before any timing"
for v in header lib; do
  "$B/bench_$v" --data "$B/data" --check "$ALL" --check-only
done

echo "== Pinocchio timings (load average before: $(cut -d' ' -f1-3 /proc/loadavg))"
for v in header lib; do
  "$B/bench_$v" --data "$B/data" --check "$ROBOTS_TIMED" --time "$ROBOTS_TIMED" --out "$B/pinocchio_$v.json"
done

SINCE=""
if [ "$CARGO_BENCH" = 1 ]; then
  echo "== dhgen timings (criterion; a few minutes; load average before: $(cut -d' ' -f1-3 /proc/loadavg))"
  FILTER='^(excavator5|ur5|puma560)/(fk|jacobian|inverse_dynamics|gravity_torques|mass_matrix|coriolis_matrix|forward_dynamics|regressor)/generated$'
  (cd "$REPO" && cargo bench -p dhgen-benches --bench kinematics --bench dynamics -- \
      --warm-up-time 0.5 --measurement-time 1.5 "$FILTER") > "$B/cargo_bench.log" 2>&1 \
    || { tail -40 "$B/cargo_bench.log" >&2; exit 1; }
  echo "   criterion output: $B/cargo_bench.log (load average after: $(cut -d' ' -f1-3 /proc/loadavg))"
  SINCE="--since $START"
fi

echo
echo "== dhgen / Pinocchio (medians, ns; $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'))"
python3 "$HERE/compare.py" --criterion "${CARGO_TARGET_DIR:-$REPO/target}/criterion" \
  --pinocchio "$B/pinocchio_header.json" "$B/pinocchio_lib.json" $SINCE --markdown "$B/table.md"
# The table for BENCHMARKS.md (benches/report.py render includes it).
{
  echo "dhgen against Pinocchio 4.1 (C++, its pip wheel; \`bench_header\`: every"
  echo "algorithm from the headers at \`-O3 -march=native\`, \`bench_lib\`: the wheel's"
  echo "precompiled library), ratio against the faster build. Every value is checked"
  echo "against dhgen to 1e-9 on 50 fixture states per robot before anything is"
  echo "timed. Measured by \`bash benches/peers/pinocchio/run.sh\` ($(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) cores)"
  echo "on $(date +%F); dhgen's figures are criterion medians from the same run."
  echo "The \`target\` column is the speed this project aims for against Pinocchio."
  echo
  cat "$B/table.md"
} > "$REPO/benches/results/pinocchio.md"

