#!/usr/bin/env bash
# dhgen against Pinocchio, side by side, on this machine, in one run.
#
#   bash benches/peers/pinocchio/run.sh                  # everything: ~16 min from a clean
#                                                        # checkout, 4-5 min once set up
#   bash benches/peers/pinocchio/run.sh --no-cargo-bench # dhgen's figures from target/criterion as they are
#   bash benches/peers/pinocchio/run.sh --native         # dhgen built for this CPU as well
#                                                        # (RUSTFLAGS="-C target-cpu=native", its own
#                                                        # target/native), like bench_header and
#                                                        # bench_codegen: benches/results/pinocchio_native.md
#
# 1. setup.sh (venv with the Pinocchio 4.1.0 wheel and CppADCodeGen's, the three
#    C++ builds, dhgen-values);
# 2. dhgen-values: dhgen's generated functions at the 50 fixture states of
#    every robot with inertial data (tests/fixtures/<robot>.json);
# 3. export_model.py: the Pinocchio models from our YAML (the DH -> Pinocchio
#    mapping of tests/fixtures/make_fixtures.py) and the state files; checks in
#    Python that Pinocchio still gives the fixtures' numbers and dhgen's;
# 4. the correctness check of both C++ builds (bench_* --check-only): the
#    C++-built models against dhgen's numbers, every robot, to 1e-9;
# 5. code-generated Pinocchio (bench_codegen) on the timed robots (excavator5,
#    ur5, puma560): for each of six algorithms (rnea, crba, aba,
#    computeRNEADerivatives, computeMinverse, computeABADerivatives) Pinocchio's
#    CodeGen class generates C (CppADCodeGen), gcc -O3 -march=native
#    compiles it (the C and the shared libraries in build/codegen/), the
#    program loads it and checks it at the 50 states against dhgen's numbers,
#    to 1e-9; then it times the six functions (about 25 s for the three
#    robots, 15 s of it gcc). Nothing is timed unless all of 4 and this check
#    pass;
# 6. Pinocchio timings (bench_header, bench_lib) on the same robots;
# 7. dhgen timings: cargo bench (kinematics + dynamics, the generated functions
#    only), from the repository root;
# 8. compare.py: one table per robot, ratios dhgen / Pinocchio and dhgen /
#    code-generated Pinocchio, and the code generator's generation and compile
#    times.
# Output files in benches/peers/pinocchio/build/.
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
REPO="$(cd "$HERE/../../.." && pwd)"
CARGO_BENCH=1
NATIVE=0
for a in "$@"; do
  case "$a" in
    --no-cargo-bench) CARGO_BENCH=0 ;;
    --native) NATIVE=1 ;;
    *) echo "usage: run.sh [--no-cargo-bench] [--native]" >&2; exit 2 ;;
  esac
done
START=$(date +%s)
PY="$HERE/.venv/bin/python"
B="$HERE/build"
ROBOTS_TIMED="excavator5,ur5,puma560,iiwa14"

bash "$HERE/setup.sh"

RESULT="$REPO/benches/results/pinocchio.md"
DHGEN_BUILD="dhgen is built for baseline x86-64 (cargo's default)."
if [ "$NATIVE" = 1 ]; then
  # After setup.sh, so that dhgen-values keeps its own build.
  export RUSTFLAGS="-C target-cpu=native" CARGO_TARGET_DIR="$REPO/target/native"
  RESULT="$REPO/benches/results/pinocchio_native.md"
  DHGEN_BUILD='dhgen is built with `RUSTFLAGS="-C target-cpu=native"` (`run.sh --native`), as bench_header and bench_codegen are.'
fi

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

echo "== Pinocchio codegen: generate, compile, check ($ROBOTS_TIMED), then time (load average before: $(cut -d' ' -f1-3 /proc/loadavg))"
"$B/bench_codegen" --data "$B/data" --work "$B/codegen" --gcc "$(command -v gcc)" \
  --check "$ROBOTS_TIMED" --time "$ROBOTS_TIMED" --out "$B/pinocchio_codegen.json"

echo "== Pinocchio timings (load average before: $(cut -d' ' -f1-3 /proc/loadavg))"
for v in header lib; do
  "$B/bench_$v" --data "$B/data" --check "$ROBOTS_TIMED" --time "$ROBOTS_TIMED" --out "$B/pinocchio_$v.json"
done

SINCE=""
DHGEN_FIGURES="dhgen's figures are the criterion medians found in target/criterion (\`--no-cargo-bench\`: not measured by this run)."
if [ "$CARGO_BENCH" = 1 ]; then
  DHGEN_FIGURES="dhgen's figures are criterion medians from the same run."
  echo "== dhgen timings (criterion; a few minutes; load average before: $(cut -d' ' -f1-3 /proc/loadavg))"
  FILTER='^(excavator5|ur5|puma560|iiwa14)/(fk|jacobian|inverse_dynamics|gravity_torques|mass_matrix|coriolis_matrix|forward_dynamics|regressor|inverse_dynamics_derivatives|mass_matrix_inverse|forward_dynamics_derivatives)/(generated|nominal)$'
  (cd "$REPO" && cargo bench -p dhgen-benches --bench kinematics --bench dynamics -- \
      --warm-up-time 0.5 --measurement-time 1.5 "$FILTER") > "$B/cargo_bench.log" 2>&1 \
    || { tail -40 "$B/cargo_bench.log" >&2; exit 1; }
  echo "   criterion output: $B/cargo_bench.log (load average after: $(cut -d' ' -f1-3 /proc/loadavg))"
  SINCE="--since $START"
fi

echo
echo "== dhgen / Pinocchio (medians, ns; $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'))"
python3 "$HERE/compare.py" --criterion "${CARGO_TARGET_DIR:-$REPO/target}/criterion" \
  --pinocchio "$B/pinocchio_header.json" "$B/pinocchio_lib.json" --codegen "$B/pinocchio_codegen.json" \
  $SINCE --markdown "$B/table.md"
# The table for BENCHMARKS.md (benches/report.py render includes it).
{
  echo "dhgen against Pinocchio 4.1 (C++, its pip wheel; \`bench_header\`: every"
  echo "algorithm from the headers at \`-O3 -march=native\`, \`bench_lib\`: the wheel's"
  echo "precompiled library), ratio against the faster build; and against"
  echo "code-generated Pinocchio (\`bench_codegen\`: Pinocchio's CodeGen classes and"
  echo "CppADCodeGen write flat C for each robot, compiled at \`-O3 -march=native\`)"
  echo "on the six functions it generates. Every value is checked against dhgen to"
  echo "1e-9 on 50 fixture states per robot before anything is timed. Measured by"
  echo "\`bash benches/peers/pinocchio/run.sh\` ($(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) cores)"
  echo "on $(date +%F); $DHGEN_FIGURES"
  echo "The \`target\` columns are the speed this project aims for against Pinocchio"
  echo "and against code-generated Pinocchio. $DHGEN_BUILD"
  echo
  cat "$B/table.md"
} > "$RESULT"

