#!/usr/bin/env bash
# valgrind memcheck over the viscodea CLI: the shipped examples with every
# output, each class of failure (bad configuration, --set, unreadable
# input, output that is the input, instability, step limit), and every
# kind of figure. Every case must
# end with its documented exit status, no memcheck error and no definite or
# indirect leak (memcheck's exit status 99 marks either).
#   scripts/valgrind.sh BUILD_DIR      (make valgrind)
set -uo pipefail
build=${1:?usage: scripts/valgrind.sh BUILD_DIR}
repo=$(cd "$(dirname "$0")/.." && pwd)
bin="$build/viscodea"
ex="$repo/examples"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
VG=(valgrind --quiet --error-exitcode=99 --leak-check=full --show-leak-kinds=definite,indirect
    --errors-for-leak-kinds=definite,indirect --track-origins=yes)
fails=0
passes=0

# check EXPECTED_STATUS NAME ARGS...
check() {
  local want=$1 name=$2
  shift 2
  "${VG[@]}" --log-file="$tmp/$name.vg" "$bin" "$@" >"$tmp/$name.out" 2>"$tmp/$name.err"
  local got=$?
  if [ "$got" -eq "$want" ] && [ ! -s "$tmp/$name.vg" ]; then
    passes=$((passes + 1))
    echo "ok   $name (exit $got)"
  else
    fails=$((fails + 1))
    echo "FAIL $name: exit $got, expected $want"
    cat "$tmp/$name.vg" "$tmp/$name.err"
  fi
}

printf '[elastomer]\nthicknes = 1e-3\n' >"$tmp/bad-key.ini"
printf '[elastomer]\nthickness = 1e-3\n[voltage\n' >"$tmp/bad-syntax.ini"
cp "$ex/paper-hydrogel.ini" "$tmp/in.ini"
# a configuration in a subfolder with a csv trace beside it (the library's
# INI and CSV readers, paths relative to the file), and without its trace
mkdir -p "$tmp/sub" "$tmp/sub2"
sed -e '/^\[voltage\]/,$d' "$ex/paper-hydrogel.ini" >"$tmp/sub/trace.ini"
printf '[voltage]\nwaveform = csv\nfile = trace.csv\nperiod = 10\n' >>"$tmp/sub/trace.ini"
printf '\xef\xbb\xbftime (ms),voltage_kV\r\n0,0\r\n5000,2\r\n10000,0\r\n' >"$tmp/sub/trace.csv"
cp "$tmp/sub/trace.ini" "$tmp/sub2/trace.ini"
printf 'time_s,areal_strain\n8,0.1\n16,0.3\n24,0.2\n' >"$tmp/data.csv"

for f in "$ex"/*.ini; do
  n=$(basename "$f" .ini)
  check 0 "$n" run "$f"
  check 0 "$n-json-outputs" run "$f" --json -o "$tmp/$n-history.csv" --cycles-csv "$tmp/$n-cycles.csv"
done
check 0 help --help
check 0 version --version
check 0 help-run help run
check 1 no-args
check 1 unknown-command frobnicate
check 1 bad-key run "$tmp/bad-key.ini"
check 1 bad-syntax run "$tmp/bad-syntax.ini"
check 1 bad-set run "$ex/paper-hydrogel.ini" --set voltage.peak=abc
check 1 missing-key run "$ex/paper-hydrogel.ini" --set branch.extra.mu=1e3
check 1 output-is-input run "$tmp/in.ini" -o "$tmp/in.ini"
check 2 missing-file run "$tmp/does-not-exist.ini"
check 2 directory run "$tmp"
check 3 instability run "$ex/paper-hydrogel.ini" --set elastomer.prestretch=2 --set voltage.peak=7000 \
  --set voltage.ramp=10 --set voltage.cycles=1 --json -o "$tmp/inst.csv"
check 0 csv-trace run "$tmp/sub/trace.ini" --json
check 2 missing-trace run "$tmp/sub2/trace.ini"
check 1 fit-config-in-run run "$ex/fit/joint.ini"
check 4 fit-one-iteration fit "$ex/paper-carbon-grease.ini" "$tmp/data.csv" --free equilibrium.mu --max-iter 1 \
  --set voltage.cycles=1 --json
check 2 fit-missing-data fit "$ex/paper-carbon-grease.ini" "$tmp/absent.csv" --free equilibrium.mu
check 4 step-limit run "$ex/paper-hydrogel.ini" --set solver.max_steps=100 -o "$tmp/never.csv"
# fit: a rank-deficient fit (only eps / H0^2 matters), -o refused.
head -n 35 "$ex/fit/grease.csv" >"$tmp/grease-2-cycles.csv" # the first 64 s
check 5 fit-not-identified fit "$ex/paper-carbon-grease.ini" "$tmp/grease-2-cycles.csv" \
  --free elastomer.permittivity,elastomer.thickness --set voltage.cycles=2 -o "$tmp/fitted.ini" \
  --residuals "$tmp/res.csv" --json
# every spring law, both geometries, and a key of another law
laws="$repo/tests/fuzz/seeds/run"
check 0 spring-laws run "$laws/spring-laws.ini" --json
check 0 spring-laws-circular run "$laws/spring-laws-circular.ini" --json
check 0 spring-laws-stability stability "$laws/spring-laws.ini"
check 1 key-of-another-law run "$laws/spring-laws.ini" --set equilibrium.jlim=110
# finite-linear branches: the circular model under BDF, a circuit, a refused key
check 0 finite-linear-circular run "$laws/finite-linear-circular.ini" --json --profiles "$tmp/fl-profiles.csv"
check 0 finite-linear-resistor run "$laws/finite-linear-resistor.ini" --json -o "$tmp/fl-history.csv"
check 0 finite-linear-stability stability "$laws/finite-linear.ini"
check 1 finite-linear-bad-key run "$laws/finite-linear.ini" --set branch.b1.jlim=50
# finite-linear branches with inertia: homogeneous (history), circular, the response
check 0 finite-linear-inertia run "$laws/inertia-finite-linear.ini" --json -o "$tmp/fl-inertia-history.csv"
check 0 finite-linear-inertia-circular run "$laws/inertia-finite-linear-circular.ini" --json
check 0 finite-linear-response response "$laws/inertia-finite-linear.ini" --frequencies 0.01,3000 --json
# the frequency response: with inertia on two threads (below f0/1000, through
# and above the resonance), without, an orbit at an instability, bad usage
check 0 response response "$ex/loudspeaker-hydrogel.ini" --frequencies 1e-3,100,1000 -j 2 --json \
  -o "$tmp/response.csv"
check 0 response-no-inertia response "$ex/paper-carbon-grease.ini" --set voltage.waveform=sine \
  --set voltage.frequency=1 --frequencies 1e-3:1e-1:3 --log
check 3 response-instability response "$ex/loudspeaker-hydrogel.ini" --set equilibrium.model=neo-hookean \
  --set branch.beta.model=neo-hookean --set electrode.thickness=0 --set voltage.offset=4000 \
  --set voltage.amplitude=1500 --frequencies 10 --json
check 1 response-not-a-sine response "$ex/paper-hydrogel.ini" --frequencies 1
check 1 response-bad-frequencies response "$ex/loudspeaker-hydrogel.ini" --frequencies 1:0:3

# The figures: fontconfig, pango, glib and cairo, under PLplot's cairo
# drivers, keep process-wide caches that memcheck reports as lost; the
# suppressions (scripts/valgrind-plot.supp) cover allocations made inside
# those libraries only, so a leak of viscodea's (or PLplot's) still fails.
VG+=(--suppressions="$repo/scripts/valgrind-plot.supp")
check 0 plot-run run "$ex/paper-hydrogel.ini" --set voltage.cycles=3 --plot "$tmp/run.png" --data "$tmp/data.csv"
check 0 plot-run-resistance run "$ex/paper-hydrogel.ini" --set voltage.cycles=2 \
  --set geometry.electrode_radius=0.02 --set circuit.resistance=2e9 --plot "$tmp/run-r.svg"
check 3 plot-instability run "$ex/paper-carbon-grease.ini" --set elastomer.prestretch=2 --set voltage.peak=7000 \
  --set voltage.ramp=10 --set voltage.cycles=1 --plot "$tmp/inst.pdf"
check 0 plot-circular run "$ex/paper-carbon-grease.ini" --set geometry.shape=circular \
  --set geometry.electrode_radius=0.01 --set geometry.ring_radius=0.03 --set geometry.elements=16 \
  --set voltage.cycles=2 --profiles "$tmp/prof.csv" --plot "$tmp/circ.png"
check 0 plot-stability stability "$ex/paper-carbon-grease.ini" --set elastomer.prestretch=1.2 --plot "$tmp/stab.png"
check 0 plot-sweep-lines sweep "$ex/paper-carbon-grease.ini" --vary voltage.peak=3000,6000 \
  --vary elastomer.prestretch=0.5,2,3 --set voltage.cycles=2 -j 1 -o "$tmp/s.csv" --plot "$tmp/s.png"
check 0 plot-sweep-heat sweep "$ex/paper-hydrogel.ini" --vary voltage.peak=2000:4000:9 \
  --vary voltage.ramp=200:1000:9 --set voltage.cycles=1 -j 1 --plot "$tmp/h.svg" --plot-y first_max_strain
check 1 plot-sweep-bad-column sweep "$ex/paper-hydrogel.ini" --vary voltage.ramp=250,500 --plot "$tmp/x.png" \
  --plot-y nothing
check 5 plot-fit-not-identified fit "$ex/paper-carbon-grease.ini" "$tmp/grease-2-cycles.csv" \
  --free elastomer.permittivity,elastomer.thickness --set voltage.cycles=2 --plot "$tmp/fit.png"
check 0 plot-response response "$ex/loudspeaker-hydrogel.ini" --frequencies 1e-2:1e3:4 --log --plot "$tmp/resp.png"

echo "$passes passed, $fails failed"
[ "$fails" -eq 0 ]
