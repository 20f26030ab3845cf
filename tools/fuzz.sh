#!/bin/sh
# Builds a fuzz target with clang (libFuzzer + ASan + UBSan) and runs it.
# Usage: [FUZZ_TARGET=bvh|cset|norms|mapping] tools/fuzz.sh [BUILD_DIR] [SECONDS] [extra libFuzzer flags...]
# Defaults: the BVH reader, ../build-fuzz beside the repository, 600 seconds.
# - bvh: the seed corpus is made at run time from ../shared/data/bvh (each real file cut to its hierarchy
#   and first frame rows); it is never committed. Crashes: turn each into a test in tests/io/BvhErrorTest.cpp.
# - cset, norms, mapping: the .cset, norm-set and joint-mapping readers, from the seeds in
#   tests/fuzz/corpus/<target>/ (made by Kinema; the normal build runs them as the tests fuzz.*Seeds).
#   Crashes: add the input to that folder (it then runs in every build) and a test to tests/io/JsonErrorsTest.cpp.
# Crashes are written to BUILD_DIR/artifacts/.
set -eu
src=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$src/../build-fuzz}
seconds=${2:-600}
[ $# -ge 2 ] && shift 2 || shift $#
target=${FUZZ_TARGET:-bvh}
data=$src/../shared/data/bvh
mkdir -p "$build/artifacts"
build=$(cd "$build" && pwd)
flags="-std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -DGLM_FORCE_XYZW_ONLY -I$src"

case $target in
bvh)
  mkdir -p "$build/corpus"
  clang++ $flags \
    "$src/tests/fuzz/BvhReaderFuzz.cpp" "$src/io/BvhReader.cpp" "$src/io/BvhWriter.cpp" "$src/io/AtomicFile.cpp" \
    "$src/core/Skeleton.cpp" "$src/core/Rotation.cpp" "$src/core/Escape.cpp" \
    -o "$build/bvh_reader_fuzz"
  # Seeds: every real capture cut after its first 3 frame rows (whole files are too big to mutate well).
  for f in "$data"/*.bvh; do
    name=$(basename "$f" .bvh)
    awk 'BEGIN{n=-1} {print} /^[Ff]rame [Tt]ime/{n=0; next} n>=0{n++; if(n>=3) exit}' "$f" > "$build/corpus/$name.bvh"
  done
  cd "$build"
  exec ./bvh_reader_fuzz -max_len=65536 -timeout=10 -rss_limit_mb=2048 -max_total_time="$seconds" \
    -dict="$src/tests/fuzz/bvh.dict" -artifact_prefix="$build/artifacts/" -print_final_stats=1 "$@" corpus ;;
cset) main=CurveSetFuzz ;;
norms) main=NormSetFuzz ;;
mapping) main=JointMappingFuzz ;;
*) echo "fuzz.sh: unknown FUZZ_TARGET '$target' (bvh, cset, norms or mapping)" >&2; exit 2 ;;
esac

# The JSON readers need most of core: compile it once into objects beside the targets.
mkdir -p "$build/obj" "$build/corpus-$target"
objects=
for f in "$src"/core/*.cpp "$src"/io/JsonText.cpp "$src"/io/AtomicFile.cpp "$src"/io/CurveSetFile.cpp \
         "$src"/io/NormSetFile.cpp "$src"/io/GaitBandFile.cpp "$src"/io/JointMappingFile.cpp \
         "$src"/io/ResourcePaths.cpp "$src"/io/BvhReader.cpp "$src"/io/BvhWriter.cpp; do
  o=$build/obj/$(basename "$(dirname "$f")")_$(basename "$f" .cpp).o
  # ResourcePaths.cpp takes its folders from the build (io/CMakeLists.txt): here the source tree's resources/.
  [ "$o" -nt "$f" ] || clang++ $(echo "$flags" | sed 's/-fsanitize=fuzzer,/-fsanitize=fuzzer-no-link,/') \
    -DKINEMA_BUILD_DIR="\"$build\"" -DKINEMA_SOURCE_RESOURCE_DIR="\"$src/resources\"" \
    -DKINEMA_INSTALLED_RESOURCE_DIR="\"../share/kinema\"" -c "$f" -o "$o"
  objects="$objects $o"
done
clang++ $flags "$src/tests/fuzz/$main.cpp" $objects -o "$build/${target}_fuzz"
cp -n "$src/tests/fuzz/corpus/$target"/* "$build/corpus-$target/" 2>/dev/null || true
cd "$build"
exec "./${target}_fuzz" -max_len=65536 -timeout=10 -rss_limit_mb=2048 -max_total_time="$seconds" \
  -artifact_prefix="$build/artifacts/$target-" -print_final_stats=1 "$@" "corpus-$target"
