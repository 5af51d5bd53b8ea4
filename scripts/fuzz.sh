#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan) and runs one or all of them.
#   scripts/fuzz.sh [TARGET|all] [SECONDS=600]
# Targets: fuzz_rsgeo fuzz_scenario fuzz_parameters fuzz_state_file fuzz_profile fuzz_model_file.
# Seed corpora come from the real files in data/, models/, examples/, tests/ and ../shared/reference;
# the corpus grows in build-fuzz/corpus/TARGET, findings land in build-fuzz/findings/TARGET
# (crash-*, leak-*, timeout-*). Copy each finding, once fixed, into tests/fuzz_regressions/<parser>/
# (replayed by test_fuzz_regressions).
# Needs the Debian packages clang and libclang-rt-14-dev (installed by this script if missing).
set -euo pipefail
cd "$(dirname "$0")/.."
target=${1:-all}
seconds=${2:-600}
for p in clang libclang-rt-14-dev; do
  dpkg -s "$p" >/dev/null 2>&1 || { apt-get update -qq && apt-get install -y -qq "$p" >/dev/null; }
done
cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Debug -DBOGIE_FUZZ=ON \
  -DBOGIE_BUILD_TESTS=OFF -DBOGIE_BUILD_BENCHMARKS=OFF >/dev/null
targets="fuzz_rsgeo fuzz_scenario fuzz_parameters fuzz_state_file fuzz_profile fuzz_model_file"
[ "$target" = all ] || targets=$target
cmake --build build-fuzz -j2 --target $targets
seed() {  # TARGET DIR: copy the real files of this parser's kind as seeds
  local t=$1 d=$2
  mkdir -p "$d"
  case $t in
    fuzz_rsgeo) cp data/tables/*.dat tests/bad_inputs/files/rsgeo-*.dat "$d"/ ;;
    fuzz_scenario) cp examples/scenarios/*.yaml tests/data/scenarios/*.yaml tests/bad_inputs/files/scenario-*.yaml "$d"/ ;;
    fuzz_parameters) cp data/parameters/*.yaml tests/bad_inputs/files/params-*.yaml "$d"/ ;;
    fuzz_state_file) cp tests/data/*.csv tests/bad_inputs/files/state-*.csv "$d"/ ;;
    fuzz_model_file) cp models/*.urdf tests/multibody/data/*.urdf "$d"/ 2>/dev/null || cp models/*.urdf "$d"/ ;;
    fuzz_profile)
      i=0
      for f in tests/data/profiles/*.prw tests/data/profiles/*.prr tests/data/profiles/*.ban \
               tests/data/en15302/RUIC519*.dat tests/data/en15302/SUIC519*.dat tests/bad_inputs/files/profile-*.txt; do
        case $f in *.txt) b=0;; *.prw) b=1;; *.prr) b=2;; *.ban) b=3;; *RUIC*) b=4;; *) b=5;; esac
        { printf "\\x$(printf %02x $b)"; cat "$f"; } > "$d/seed$i"; i=$((i+1))
      done ;;
  esac
}
for t in $targets; do
  corpus=build-fuzz/corpus/$t
  findings=build-fuzz/findings/$t
  mkdir -p "$findings"
  [ -d "$corpus" ] || seed "$t" "$corpus"
  echo "fuzz.sh: $t for $seconds s (corpus $corpus, findings $findings)"
  ./build-fuzz/fuzz/$t "$corpus" -max_total_time="$seconds" -max_len=65536 -timeout=30 \
    -rss_limit_mb=2048 -artifact_prefix="$findings/" -print_final_stats=1 2>&1 |
    tee "build-fuzz/$t.log" | grep -E "^#[0-9]+ +(DONE|pulse)|stat::|ERROR|SUMMARY" || true
done
