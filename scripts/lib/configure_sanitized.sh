# Sourced by scripts/test_sanitizers.sh and scripts/fuzz.sh: configures the
# one instrumented tree they share, build-asan (clang; every hbird library
# with ASan + UBSan, any undefined behaviour fatal, and libFuzzer's coverage
# hooks, which cost the tests little). Sharing it means CI compiles hbird
# twice (Release and this), not three times.
#
# -O1 and line tables only (-g1): much faster to build than -O2 -g, and
# enough for the sanitizers' stack traces.
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DHBIRD_FUZZ=ON -DHBIRD_BUILD_BENCHMARKS=OFF -DHBIRD_BUILD_PYTHON=OFF \
  >/dev/null
