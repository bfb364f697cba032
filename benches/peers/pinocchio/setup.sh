#!/usr/bin/env bash
# Installs Pinocchio's pip wheel into benches/peers/pinocchio/.venv and builds
# the C++ benchmarks against it, plus dhgen's side of the correctness check.
# Idempotent: a second run only rebuilds what changed. Not part of CI (the
# wheels are ~500 MB installed).
#
#   bash benches/peers/pinocchio/setup.sh
#
# What it does:
#  1. python3 -m venv .venv; pip install -r requirements.txt (pin 4.1.0 =
#     Pinocchio, its cmeel-* dependencies incl. Boost 1.90 and coal, cmeel-eigen
#     3.4.1 for the Eigen headers, cmeel-cppad and cmeel-cppadcodegen for the
#     code generator's headers, numpy, PyYAML; ~107 MB downloaded, ~500 MB
#     installed). Skipped when requirements.txt has not changed since.
#  2. Locates the wheels' C++ prefix (site-packages/cmeel.prefix: include/ with
#     Pinocchio, Eigen, Boost, cppad/ and cppad/cg/, and
#     lib/libpinocchio_default.so; the wheel also ships libpinocchio_parsers,
#     _collision and _visualizers, which this benchmark does not need).
#  3. Builds bench.cpp twice and codegen.cpp once (g++, C++17; Boost MPL needs
#     the limits below; both include model_io.hpp and timing.hpp):
#       build/bench_header  -O3 -march=native, all of Pinocchio instantiated
#                           from the headers (about 3 min of compile time here);
#       build/bench_lib     -O3, PINOCCHIO_ENABLE_TEMPLATE_INSTANTIATION: calls go
#                           to the wheel's libpinocchio_default.so (x86-64
#                           baseline, 16-byte Eigen alignment). No -march=native
#                           there: with AVX-512 Eigen aligns to 64 bytes, the
#                           Model/Data layouts no longer match the library's and
#                           the program dies in free() (about 40 s);
#       build/bench_codegen -O3 -march=native, Pinocchio's code generators
#                           (pinocchio/codegen/cppadcg-algo.hpp) on CppAD's
#                           scalar types, from the headers (about 5 min and
#                           7.6 GB of memory at its peak). The C it generates
#                           is compiled when it runs, by gcc -O3 -march=native.
#  4. Builds dhgen-values (dhgen's numbers at the fixture states), a crate
#     outside the main workspace, with its own target directory under build/.
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
REPO="$(cd "$HERE/../../.." && pwd)"
cd "$HERE"
mkdir -p build

# ------------------------------------------------------------------ 1. venv
PY="$HERE/.venv/bin/python"
if [ ! -x "$PY" ]; then
  echo "== creating $HERE/.venv"
  python3 -m venv "$HERE/.venv"
fi
STAMP="$HERE/.venv/.requirements.sha256"
WANT="$(sha256sum requirements.txt | cut -d' ' -f1)"
if [ ! -f "$STAMP" ] || [ "$(cat "$STAMP")" != "$WANT" ]; then
  echo "== pip install -r requirements.txt (Pinocchio 4.1.0 wheels, ~107 MB download, ~500 MB installed)"
  "$PY" -m pip install --quiet --upgrade pip
  "$PY" -m pip install --quiet -r requirements.txt
  echo "$WANT" > "$STAMP"
fi
"$PY" -c "import pinocchio, sys; assert pinocchio.__version__ == '4.1.0', pinocchio.__version__"

# ------------------------------------------------------------------ 2. prefix
SITE="$("$PY" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')"
PREFIX="$SITE/cmeel.prefix"
INC="$PREFIX/include"
LIB="$PREFIX/lib"
for f in "$INC/pinocchio/algorithm/rnea.hpp" "$INC/eigen3/Eigen/Core" "$INC/boost/version.hpp" "$LIB/libpinocchio_default.so" \
    "$INC/pinocchio/codegen/cppadcg-algo.hpp" "$INC/cppad/cppad.hpp" "$INC/cppad/cg.hpp"; do
  [ -e "$f" ] || { echo "setup.sh: $f not found: is the wheel installed?" >&2; exit 1; }
done

# ------------------------------------------------------------------ 3. C++
COMMON="-std=c++17 -DNDEBUG -DBOOST_MPL_LIMIT_LIST_SIZE=30 -DBOOST_MPL_LIMIT_VECTOR_SIZE=30 -DBOOST_MPL_CFG_NO_PREPROCESSED_HEADERS -DBOOST_FUSION_INVOKE_MAX_ARITY=12"
build_variant() { # name, flags, link[, source]
  local name="$1" flags="$2" link="$3" src="${4:-bench.cpp}" out="build/bench_$1"
  # The sources, the compiler, the flags and the wheels (requirements.txt).
  local sig="g++ $(g++ -dumpfullversion) $flags $link $(cat "$src" model_io.hpp timing.hpp requirements.txt | sha256sum | cut -d' ' -f1) $PREFIX"
  if [ -x "$out" ] && [ -f "$out.sig" ] && [ "$(cat "$out.sig")" = "$sig" ]; then
    return
  fi
  echo "== g++ $flags ... -> $out"
  local t0=$SECONDS
  # -w: GCC 12 warns (-Wstringop-overread, false positives) deep inside Eigen's
  # AVX-512 code; the full log is kept in build/.
  if ! g++ $flags -w -DBENCH_VARIANT="\"$name\"" -DBENCH_FLAGS="\"$flags\"" \
      -I"$INC" -I"$INC/eigen3" "$src" -o "$out" $link > "build/bench_$name.log" 2>&1; then
    cat "build/bench_$name.log" >&2
    exit 1
  fi
  echo "   built in $((SECONDS - t0)) s"
  echo "$sig" > "$out.sig"
}
build_variant header "-O3 -march=native $COMMON" ""
build_variant lib "-O3 $COMMON -DPINOCCHIO_ENABLE_TEMPLATE_INSTANTIATION" "-L$LIB -Wl,-rpath,$LIB -lpinocchio_default"
command -v gcc > /dev/null || { echo "setup.sh: bench_codegen compiles the generated C with gcc: not found" >&2; exit 1; }
build_variant codegen "-O3 -march=native $COMMON" "-ldl" codegen.cpp

# ------------------------------------------------------------------ 4. dhgen side
# Same dependency versions as the main workspace: seed the lock file from it.
[ -f dhgen-values/Cargo.lock ] || cp "$REPO/Cargo.lock" dhgen-values/Cargo.lock
cargo build --quiet --release --manifest-path dhgen-values/Cargo.toml --target-dir build/cargo-target
echo "== setup done: $("$PY" -c 'import pinocchio; print("pinocchio", pinocchio.__version__)'), $(du -sh .venv | cut -f1) in .venv"
