#!/usr/bin/env bash
# Per-contact update cost (docs/performance.md, "Per-contact update cost"): builds microcontact_bench
# in Release, runs every composition with repetitions, and prints the markdown table of medians with
# the ratios of the targets, all from the one run.
#   bench/run_contact_bench.sh [BUILD_DIR] [extra Google Benchmark options]
# Environment: BENCH_CPU (the core to pin to with taskset, default 1; empty: no pinning),
# BENCH_REPETITIONS (default 20), BENCH_MIN_TIME (seconds per repetition, default 0.05): many short
# repetitions give steadier medians than a few long ones on a busy machine. BENCH_CSV=FILE prints the
# table of an earlier run's CSV output instead of running (BUILD_DIR then only names the compiler).
# What did not run (say, under --benchmark_filter) is n/a in the tables. BENCH_OUT=DIR also writes the
# tables to DIR/contact_bench.md and the targets' rows to DIR/contact_bench.targets.md, the parts of
# docs/performance.md that bench/performance_page.py puts in (bench/regenerate.sh).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-${TMPDIR:-/tmp}/microcontact-bench}
shift $(($# > 0 ? 1 : 0))
cpu=${BENCH_CPU-1}
repetitions=${BENCH_REPETITIONS:-20}
min_time=${BENCH_MIN_TIME:-0.05}

csv="$build/bench/contact_bench.csv"
if [[ -z ${BENCH_CSV:-} ]]; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DMICROCONTACT_BUILD_TESTS=OFF -DMICROCONTACT_BUILD_EXAMPLES=OFF >/dev/null
  cmake --build "$build" --target microcontact_bench -j 2 >/dev/null
  pin=()
  if [[ -n $cpu ]] && command -v taskset >/dev/null && taskset -c "$cpu" true 2>/dev/null; then
    pin=(taskset -c "$cpu")
  fi
  command=("${pin[@]}" "$build/bench/microcontact_bench" --benchmark_repetitions="$repetitions"
    --benchmark_report_aggregates_only=true --benchmark_enable_random_interleaving=true
    --benchmark_min_time="$min_time" --benchmark_out="$csv" --benchmark_out_format=csv "$@")
  echo "running: ${command[*]}" >&2
  "${command[@]}" >&2
else
  csv=$BENCH_CSV  # print the table of an earlier run
fi

report() {
echo '```'
echo "machine: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores; $(grep -m1 '^Load Average' "$csv")"
echo "compiler: $(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$build/CMakeCache.txt") ($("$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$build/CMakeCache.txt")" --version | head -n 1)), -O3 -DNDEBUG (CMAKE_BUILD_TYPE=Release), no -march"
echo "medians of $repetitions repetitions, ns per contact update; ratio = time / the floor, same scalar and batch:"
echo "BM_handwritten/minimal (2D), BM_handwritten/spatial_bonded (3D; its _notwist twin for the rows without twisting)"
echo '```'
echo
awk -F, -v targets="${BENCH_OUT:+$BENCH_OUT/contact_bench.targets.md}" '
  function unquote(s) { gsub(/"/, "", s); return s }
  # What did not run (a --benchmark_filter, a failed benchmark) is n/a, never a number or a "yes".
  function ns_of(k) { return (k in ns) ? sprintf("%.2f", ns[k]) : "n/a" }
  function ratio(a, b) { return (a in ns) && (b in ns) && ns[b] > 0 ? sprintf("%.3f", ns[a] / ns[b]) : "n/a" }
  function met(v, limit) { return v == "n/a" ? "n/a" : (v + 0 <= limit ? "yes" : "no") }
  function of(k, name) { return (k in ns) ? sprintf("%.3f", name == "bonded" ? bonded[k] : sliding[k]) : "n/a" }
  # The floor of a composition: the 3D bonded one (without twisting for the _notwist rows) or the 2D minimal one.
  function floor_of(c) { return c ~ /spatial_bonded_notwist$/ ? "hw:spatial_bonded_notwist" : c ~ /spatial/ ? "hw:spatial_bonded" : "hw:minimal" }
  # The rows of the compositions in `list` that ran, under `title` (none if none ran).
  function table(title, list,    n, order, s, k, c, f, p, label, any) {
    n = split(list, order, " ")
    for (k = 1; k <= n; ++k) if ((order[k] "/double/100000") in ns || (order[k] "/float/100000") in ns) any = 1
    if (!any) return
    if (title != "") print "\n" title "\n"
    print "| benchmark | parts | scalar | state bytes | 1e5 shuffled | ratio | 1e5 grouped | ratio | 1e4 shuffled | ratio | bonded | sliding |"
    print "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
    for (s = 1; s <= 2; ++s) for (k = 1; k <= n; ++k) {
      c = order[k]; f = floor_of(c) "/" scalars[s] "/"; p = c "/" scalars[s] "/"
      if (!((p "100000") in ns)) continue
      label = (c ~ /^hw:/) ? "BM_handwritten/" substr(c, 4) : "BM_contact/" c
      printf "| `%s/%s` | %s | %s | %d | %s | %s | %s | %s | %s | %s | %s | %s |\n", label, scalars[s], parts[c],
             scalars[s], bytes[p "100000"], ns_of(p "100000"), ratio(p "100000", f "100000"), ns_of(p "g100000"),
             ratio(p "g100000", f "g100000"), ns_of(p "10000"), ratio(p "10000", f "10000"), of(p "100000", "bonded"),
             of(p "100000", "sliding")
    }
  }
  NR == 1 || !header_seen {
    if ($1 == "name") { for (i = 1; i <= NF; ++i) col[unquote($i)] = i; header_seen = 1 }
    next
  }
  {
    name = unquote($1)
    if (name !~ /_median$/) next
    sub(/_median$/, "", name)
    k = split(name, part, "/")  # BM_x / composition / scalar [/ grouped] / contacts
    key = (part[1] == "BM_handwritten" ? "hw:" : "") part[2] "/" part[3] "/" (k == 5 ? "g" : "") part[k]
    ns[key] = $col["per_contact"] * 1e9
    bytes[key] = $col["state_bytes"]
    bonded[key] = $col["bonded"]
    sliding[key] = $col["sliding"]
  }
  END {
    if (length(ns) == 0) { print "no medians in the output: run with at least 2 repetitions" > "/dev/stderr"; exit 1 }
    split("double float", scalars, " ")
    parts["hw:minimal"] = "minimal law written by hand (the floor)"
    parts["minimal"] = "LinearNormal + CoulombTangential"
    parts["plastic_rolling"] = "minimal + PlasticRolling"
    parts["bonded_rolling"] = "minimal + SimplifiedRolling (bonded)"
    parts["full_noledger"] = "BondedNormal + BondedTangential + SimplifiedRolling"
    parts["full"] = "full_noledger + EnergyLedger"
    parts["nonlinear"] = "BondedNormal + BondedTangential + NonlinearRolling + EnergyLedger"
    parts["full_damped"] = "full + ViscousDamping"
    parts["softening"] = "SofteningNormal + SofteningTangential + SimplifiedRolling + EnergyLedger"
    parts["softening_rolling"] = "SofteningNormal + SofteningTangential + SofteningRolling + EnergyLedger"
    parts["hw:spatial_bonded"] = "bonded 3D law written by hand (the floor)"
    parts["hw:spatial_bonded_notwist"] = "the same floor without twisting"
    parts["spatial_bonded_noledger"] = "spatial::BondedContact: BondedNormal + BondedTangential + SimplifiedRolling + BondedTwisting"
    parts["spatial_bonded"] = "spatial_bonded_noledger + EnergyLedger"
    parts["spatial_bonded_notwist"] = "spatial_bonded_noledger with NoTwisting"
    parts["spatial_rolling_friction"] = "RollingFrictionContact: LinearNormal + CoulombTangential + PlasticRolling + PlasticTwisting"
    parts["spatial_frictional"] = "FrictionalContact: LinearNormal + CoulombTangential"
    table("", "hw:minimal minimal plastic_rolling bonded_rolling full_noledger full nonlinear full_damped softening softening_rolling")
    table("3D laws on spheres (`microcontact::spatial`), on the 3D batch:", "hw:spatial_bonded hw:spatial_bonded_notwist spatial_bonded_noledger spatial_bonded spatial_bonded_notwist spatial_rolling_friction spatial_frictional")
    print ""
    print "| target (1e5 contacts) | shuffled | met | grouped by bond | met |"
    print "|---|---:|---|---:|---|"
    a = ns_of("full/double/100000"); b = ns_of("full/double/g100000")
    printf "| `full`, double: <= 4 ns per contact | %s | %s | %s | %s |\n", a (a == "n/a" ? "" : " ns"), met(a, 4),
           b (b == "n/a" ? "" : " ns"), met(b, 4)
    for (s = 1; s <= 2; ++s) {
      a = ratio("full/" scalars[s] "/100000", "full_noledger/" scalars[s] "/100000")
      b = ratio("full/" scalars[s] "/g100000", "full_noledger/" scalars[s] "/g100000")
      printf "| ledger, %s: `full` / `full_noledger` <= 1.15 | %s | %s | %s | %s |\n", scalars[s], a, met(a, 1.15), b,
             met(b, 1.15)
    }
    for (s = 1; s <= 2; ++s) {
      a = ratio("minimal/" scalars[s] "/100000", "hw:minimal/" scalars[s] "/100000")
      b = ratio("minimal/" scalars[s] "/g100000", "hw:minimal/" scalars[s] "/g100000")
      printf "| %s: `minimal` / `BM_handwritten/minimal` <= 1.05 | %s | %s | %s | %s |\n", scalars[s], a, met(a, 1.05), b,
             met(b, 1.05)
    }
    a = ratio("full/double/100000", "hw:minimal/double/100000"); b = ratio("full/double/10000", "hw:minimal/double/10000")
    printf "| `full` / `BM_handwritten/minimal`, double: <= 2.5 (1e5), <= 1.5 (1e4, shuffled) | %s | %s | %s (1e4) | %s |\n",
           a, met(a, 2.5), b, met(b, 1.5)
    split("spatial_bonded spatial_bonded_noledger", bonded3d, " ")
    for (k = 1; k <= 2; ++k) {
      a = ratio(bonded3d[k] "/double/100000", "hw:spatial_bonded/double/100000")
      b = ratio(bonded3d[k] "/double/g100000", "hw:spatial_bonded/double/g100000")
      printf "| 3D, double: `%s` / `BM_handwritten/spatial_bonded` <= 2.5 | %s | %s | %s | %s |\n", bonded3d[k], a,
             met(a, 2.5), b, met(b, 2.5)
    }
    a = ratio("spatial_bonded_notwist/double/100000", "hw:spatial_bonded_notwist/double/100000")
    b = ratio("spatial_bonded_notwist/double/g100000", "hw:spatial_bonded_notwist/double/g100000")
    printf "| 3D, double, twisting left out: `spatial_bonded_notwist` / `BM_handwritten/spatial_bonded_notwist` | %s | reported | %s | reported |\n",
           a, b
    if (targets == "") exit
    section = "[per-contact cost](#per-contact-update-cost)"
    a = ns_of("full/double/100000"); g = ns_of("full/double/g100000")
    printf "| `BM_contact/full/double`, 1e5 shuffled contacts: <= 4 ns per contact | %s ns (%s ns grouped by bond) | %s | %s |\n",
           a, g, met(a, 4), section > targets
    a = ratio("full/double/100000", "full_noledger/double/100000"); b = ratio("full/float/100000", "full_noledger/float/100000")
    printf "| the ledger: `full` / `full_noledger` <= 1.15 (1e5 shuffled) | %s double, %s float | %s | %s |\n", a, b,
           (met(a, 1.15) == "yes" && met(b, 1.15) == "yes") ? "yes" : "no", section > targets
    a = ratio("minimal/double/100000", "hw:minimal/double/100000"); b = ratio("minimal/float/100000", "hw:minimal/float/100000")
    printf "| `BM_contact/minimal` within 5 %% of `BM_handwritten/minimal` (1e5 shuffled) | %s double, %s float | %s | %s |\n",
           a, b, (met(a, 1.05) == "yes" && met(b, 1.05) == "yes") ? "yes" : "no", section > targets
    a = ratio("full/double/100000", "hw:minimal/double/100000"); b = ratio("full/double/10000", "hw:minimal/double/10000")
    printf "| `BM_contact/full` / the floor, double: <= 2.5 on 1e5 shuffled, <= 1.5 on 1e4 | %s, %s | %s | %s |\n", a, b,
           (met(a, 2.5) == "yes" && met(b, 1.5) == "yes") ? "yes" : "no", section > targets
    a = ratio("spatial_bonded/double/100000", "hw:spatial_bonded/double/100000")
    b = ratio("spatial_bonded_noledger/double/100000", "hw:spatial_bonded/double/100000")
    printf "| 3D: `BM_contact/spatial_bonded` / its hand-written floor, double: <= 2.5 on 1e5 shuffled | %s (%s without the ledger) | %s | %s |\n",
           a, b, met(a, 2.5), section > targets
  }' "$csv"
}
if [[ -n ${BENCH_OUT:-} ]]; then
  mkdir -p "$BENCH_OUT"
  report | tee "$BENCH_OUT/contact_bench.md"
else
  report
fi
