#!/usr/bin/env bash
# dhgen's generated inverse kinematics against ik-geo and EAIK, on the same
# arms, in one run.
#
#   bash benches/peers/ik/run.sh    # ~6 min from a clean checkout, ~3 min once built
#
# 1. .venv with EAIK's wheel, numpy and cmake (pip; nlopt, under ik-geo,
#    needs cmake to build);
# 2. export: every arm's product of exponentials (read from dhgen's
#    generated fk and jacobian at q = 0), 64 targets, dhgen's solutions;
# 3. cargo bench (benches/ik_geo.rs): ik-geo's solver chosen per arm and
#    compared with dhgen on 40 targets (build/ik_geo_agreement.json), then
#    dhgen and ik-geo timed by criterion, one target of 64 per call;
# 4. eaik_bench.py: EAIK's answers compared with dhgen's, then timed;
# 5. compare.py: the table, benches/results/ik_peers.md (benches/report.py
#    render puts it into BENCHMARKS.md).
# Not part of CI (it downloads ~60 MB of wheels and builds nlopt).
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
REPO="$(cd "$HERE/../../.." && pwd)"
B="$HERE/build"
mkdir -p "$B"
export CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-$REPO/target}"

if [ ! -x "$HERE/.venv/bin/python" ] || ! cmp -s "$HERE/requirements.txt" "$HERE/.venv/requirements.txt"; then
  echo "== venv: EAIK, numpy, cmake"
  python3 -m venv "$HERE/.venv"
  "$HERE/.venv/bin/pip" install -q -r "$HERE/requirements.txt"
  cp "$HERE/requirements.txt" "$HERE/.venv/requirements.txt"
fi
export PATH="$HERE/.venv/bin:$PATH"
# nlopt 0.7's CMakeLists asks for a CMake older than 3.5, which CMake 4 refuses.
export CMAKE_POLICY_VERSION_MINIMUM=3.5

cd "$HERE"
echo "== arms and dhgen's solutions"
cargo run -q --release --bin export "$B/arms.json"

echo "== ik-geo against dhgen (check, then criterion; load average before: $(cut -d' ' -f1-3 /proc/loadavg))"
cargo bench -q --bench ik_geo -- --warm-up-time 0.5 --measurement-time 2 > "$B/cargo_bench.log" 2>&1 \
  || { tail -40 "$B/cargo_bench.log" >&2; exit 1; }
grep '^{' "$B/cargo_bench.log"

echo "== EAIK against dhgen (check, then timing)"
"$HERE/.venv/bin/python" "$HERE/eaik_bench.py" "$B/arms.json" "$B/eaik.json" > "$B/eaik.log"
cat "$B/eaik.log" | cut -c1-160

echo "== table (load average after: $(cut -d' ' -f1-3 /proc/loadavg))"
python3 "$HERE/compare.py" --criterion "$CARGO_TARGET_DIR/criterion" --ik-geo "$B/ik_geo_agreement.json" \
  --eaik "$B/eaik.json" --out "$REPO/benches/results/ik_peers.md"
cat "$REPO/benches/results/ik_peers.md"
