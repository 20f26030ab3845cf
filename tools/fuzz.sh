#!/bin/sh
# Builds the BVH reader fuzz target with clang (libFuzzer + ASan + UBSan) and runs it.
# Usage: tools/fuzz.sh [BUILD_DIR] [SECONDS] [extra libFuzzer flags...]
# Defaults: ../build-fuzz beside the repository, 600 seconds. The seed corpus is made at run time from
# ../shared/data/bvh (each real file cut to its hierarchy and first frame rows); it is never committed.
# Crashes are written to BUILD_DIR/artifacts/; turn each into a test in tests/io/BvhErrorTest.cpp.
set -eu
src=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$src/../build-fuzz}
seconds=${2:-600}
[ $# -ge 2 ] && shift 2 || shift $#
data=$src/../shared/data/bvh
mkdir -p "$build/corpus" "$build/artifacts"
build=$(cd "$build" && pwd)

clang++ -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all \
  -DGLM_FORCE_XYZW_ONLY -I"$src" \
  "$src/tests/fuzz/BvhReaderFuzz.cpp" "$src/io/BvhReader.cpp" "$src/io/BvhWriter.cpp" "$src/io/AtomicFile.cpp" \
  "$src/core/Skeleton.cpp" "$src/core/Rotation.cpp" \
  -o "$build/bvh_reader_fuzz"

# Seeds: every real capture cut after its first 3 frame rows (whole files are too big to mutate well).
for f in "$data"/*.bvh; do
  name=$(basename "$f" .bvh)
  awk 'BEGIN{n=-1} {print} /^[Ff]rame [Tt]ime/{n=0; next} n>=0{n++; if(n>=3) exit}' "$f" > "$build/corpus/$name.bvh"
done

cd "$build"
exec ./bvh_reader_fuzz -max_len=65536 -timeout=10 -rss_limit_mb=2048 -max_total_time="$seconds" \
  -dict="$src/tests/fuzz/bvh.dict" -artifact_prefix="$build/artifacts/" -print_final_stats=1 "$@" corpus
