#!/bin/bash
# Benchmark of the main job: `viscodea paper`, N times (default 5) into a
# temporary directory. Prints each run's own timing line (wall and
# processor time of the 7 cases, of the what-it-would-take runs, and of
# drawing + writing the files) and the whole command's wall and user time.
# Usage: bench/bench_paper.sh [BUILD_DIR] [N]
set -euo pipefail
build=${1:-build}
n=${2:-5}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "viscodea paper, $n runs, $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg)"
for i in $(seq "$n"); do
  start=$(date +%s.%N)
  line=$("$build/viscodea" paper -d "$out")
  end=$(date +%s.%N)
  echo "$line" | sed 's/; see .*//'
  awk -v a="$start" -v b="$end" 'BEGIN { printf "  whole command: %.3f s wall\n", b - a }'
done
