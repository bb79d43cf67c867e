#!/usr/bin/env bash
# Sweep throughput and memory: N copies of the 30-cycle seed case (hydrogel
# preset, 4 kV, 250 V/s, limit cycle on, as `viscodea sweep` runs every
# case), the peak voltage varied by a few volts so that every case costs
# the same. Reports cases per second on 1 and 2 threads, on 2 MPI ranks
# when an MPI build exists, and the peak memory (max RSS) against the number
# of cases.
#
# Usage: bench/bench_sweep.sh [BUILD_DIR [MPI_BUILD_DIR [N]]]
#   defaults: build build-mpi 1000
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build}
MPI_BUILD=${2:-build-mpi}
N=${3:-1000}
BIN=$BUILD/viscodea
CFG=examples/paper-hydrogel.ini
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

rate() { # rate LABEL N COMMAND...: runs it; prints wall time, cases/s, and
  # cases per CPU-second (user + sys of the process and its children: less
  # sensitive than wall time to other load on a shared machine)
  local label=$1 n=$2
  shift 2
  /usr/bin/time -f "%e %U %S" -o "$tmp/time" "$@" >/dev/null 2>"$tmp/err"
  read -r wall user sys <"$tmp/time"
  awk -v l="$label" -v n="$n" -v w="$wall" -v u="$user" -v s="$sys" \
    'BEGIN { printf "%-24s %6d cases %7.2f s wall %7.0f cases/s %7.0f cases/CPU-s\n", l, n, w, n / w, n / (u + s) }'
}
vary=(--vary "voltage.peak=3999:4001:$N")

echo "viscodea sweep, 30-cycle seed case ($CFG), $(nproc) cores, load average $(cut -d" " -f1-3 /proc/loadavg)"
rate "1 thread (-j 1)" "$N" "$BIN" sweep "$CFG" "${vary[@]}" -j 1 -o "$tmp/j1.csv"
rate "2 threads (-j 2)" "$N" "$BIN" sweep "$CFG" "${vary[@]}" -j 2 -o "$tmp/j2.csv"
cmp -s "$tmp/j1.csv" "$tmp/j2.csv" && echo "  (-j 1 and -j 2 outputs identical)"
if [ -x "$MPI_BUILD/viscodea" ]; then
  mpiflags=(--oversubscribe)
  if [ "$(id -u)" = 0 ]; then mpiflags+=(--allow-run-as-root); fi
  rate "MPI 2 ranks x 1 thread" "$N" mpirun "${mpiflags[@]}" -n 2 "$MPI_BUILD/viscodea" sweep "$CFG" "${vary[@]}" \
    -j 1 -o "$tmp/mpi.csv"
  cmp -s "$tmp/j1.csv" "$tmp/mpi.csv" && echo "  (MPI output identical to -j 1)"
else
  echo "MPI: no $MPI_BUILD/viscodea (cmake -S . -B $MPI_BUILD -DVISCODEA_MPI=ON)"
fi

# Peak memory against the number of cases. Rows are held one chunk at a
# time: memory grows by about 0.6 kB a case up to a chunk, then stays flat.
# Shown with chunks of 1000 and 1-cycle cases, so that it takes seconds
# (memory depends on neither).
echo "memory (max RSS, -j 2, --chunk 1000, 1-cycle cases):"
for n in 10 1000 6000; do
  /usr/bin/time -f "%M" -o "$tmp/rss" "$BIN" sweep "$CFG" --set voltage.cycles=1 --chunk 1000 \
    --vary "voltage.peak=3999:4001:$n" -j 2 -o "$tmp/m.csv" 2>/dev/null
  printf "  %6d cases: %7d kB\n" "$n" "$(cat "$tmp/rss")"
done
