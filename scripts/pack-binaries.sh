#!/usr/bin/env bash
# Copies built programs and the shared libraries they need beyond the C library into one folder,
# so tests and benchmarks can run on a machine that has a GPU driver but none of the build's
# packages:  scripts/pack-binaries.sh DEST build/tests/x/x_tests build/perf/bench_y ...
# Then, there:  LD_LIBRARY_PATH=DEST/lib DEST/x_tests
set -euo pipefail
dest=$1; shift
mkdir -p "$dest/lib"
for bin in "$@"; do
  cp -f "$bin" "$dest/"
  ldd "$bin" | awk '/=> \//{print $3}' | while read -r lib; do
    case "$(basename "$lib")" in
      libc.so*|libm.so*|libpthread.so*|libdl.so*|librt.so*|ld-linux*|libcuda.so*) ;;
      *) cp -fL "$lib" "$dest/lib/" ;;
    esac
  done
done
# Tests locate reference data through the source folder compiled into them; record it.
git rev-parse --show-toplevel > "$dest/source_dir"
du -sh "$dest"
