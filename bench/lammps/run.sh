#!/usr/bin/env bash
# microcontact and LAMMPS side by side on one 2D packing, one core each (docs/performance.md,
# "Side by side with LAMMPS"): agreement of forces and torques, then time per contact per step.
#   bench/lammps/run.sh            (RUNS=5 STEPS=1000 OUT_DIR=out/lammps BUILD_DIR=/tmp/build-lammps-side-by-side)
# Installs Debian's lammps package when run as root and lmp is missing. Writes OUT_DIR/summary.md.
set -euo pipefail

repo=$(cd "$(dirname "$0")/../.." && pwd)
here="$repo/bench/lammps"
runs=${RUNS:-5}
steps=${STEPS:-1000}
out=${OUT_DIR:-$repo/out/lammps}
build=${BUILD_DIR:-/tmp/build-lammps-side-by-side}
export OMP_NUM_THREADS=1

if ! command -v lmp >/dev/null; then
  if [ "$(id -u)" = 0 ]; then
    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq lammps
  else
    echo "run.sh: lmp not found; install Debian's lammps package (apt-get install lammps)" >&2
    exit 1
  fi
fi
lmp -h 2>/dev/null | grep GRANULAR >/dev/null || { echo "run.sh: this lmp lacks the GRANULAR package" >&2; exit 1; }

cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" --target lammps_packing lammps_pair_bench -j2 >/dev/null
mkdir -p "$out"

echo "== packing"
"$build/lammps_packing" generate "$out" | tee "$out/packing.txt"

lammps() {  # lammps STEPS NAME: the deck on the packing, log and dump under OUT_DIR
  lmp -in "$here/in.side_by_side.lmp" -var dir "$out" -var steps "$1" -var dump "$out/$2.dump" \
      -log "$out/$2.log" -screen none
}

echo "== agreement (static: run 0; motion: run $steps of the prescribed velocities and spins)"
lammps 0 static
"$build/lammps_packing" compare "$out/packing.data" 0 "$out/static.dump" | tee "$out/agreement.txt"

echo "== timing: $runs interleaved runs of each code, $steps steps each"
for k in $(seq 1 "$runs"); do
  lammps "$steps" "motion-$k"
  "$build/lammps_pair_bench" "$out/packing.data" --steps="$steps" --benchmark_format=json \
      --benchmark_out="$out/microcontact-$k.json" --benchmark_out_format=json >/dev/null 2>&1
  echo "run $k done"
done
for k in $(seq 2 "$runs"); do
  cmp -s "$out/motion-1.dump" "$out/motion-$k.dump" || { echo "run.sh: LAMMPS runs differ" >&2; exit 1; }
done
"$build/lammps_packing" compare "$out/packing.data" "$steps" "$out/motion-1.dump" | tee -a "$out/agreement.txt"

python3 - "$out" "$runs" "$steps" <<'EOF' | tee "$out/summary.md"
import json, re, statistics, sys
out, runs, steps = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
def lammps(k):
    log = open(f"{out}/motion-{k}.log").read()
    pair = re.search(r"^Pair\s*\|\s*(\S+)\s*\|\s*(\S+)\s*\|\s*(\S+)\s*\|\s*(\S+)\s*\|\s*(\S+)\s*\|", log, re.M)
    loop = re.search(r"^Loop time of (\S+) on 1 procs for (\d+) steps with (\d+) atoms", log, re.M)
    use = re.search(r"^(\S+)% CPU use with 1 MPI tasks x 1 OpenMP threads", log, re.M)
    contacts = [int(m.group(1)) / 2 for m in re.finditer(r"^\s+\d+\s+\d+\s+(\d+)\s*$", log, re.M)]
    wall, cpu_share = float(pair.group(2)), float(pair.group(5)) / 100
    return dict(pair_wall=wall, pair_cpu=wall * cpu_share, loop_cpu=float(loop.group(1)) * float(use.group(1)) / 100,
                atoms=int(loop.group(3)), contacts=sum(contacts) / len(contacts))
def ours(k):
    runs = {b["run_name"]: b for b in json.load(open(f"{out}/microcontact-{k}.json"))["benchmarks"]}
    return dict(contact=runs["forces/iterations:%d" % steps]["contact_time"],
                particle=runs["step/iterations:%d" % steps]["particle_time"],
                contacts=runs["forces/iterations:%d" % steps]["contacts"])
L = [lammps(k) for k in range(1, runs + 1)]
O = [ours(k) for k in range(1, runs + 1)]
n = L[0]["atoms"]
med = statistics.median
l_contact = [x["pair_cpu"] / steps / O[0]["contacts"] * 1e9 for x in L]
l_contact_wall = [x["pair_wall"] / steps / O[0]["contacts"] * 1e9 for x in L]
l_particle = [x["loop_cpu"] / steps / n * 1e9 for x in L]
o_contact = [x["contact"] * 1e9 for x in O]
o_particle = [x["particle"] * 1e9 for x in O]
fmt = lambda v: " ".join("%.1f" % x for x in v)
print(f"Contacts per step: microcontact {O[0]['contacts']:.0f} (mean over the run), "
      f"LAMMPS compute contact/atom {med([x['contacts'] for x in L]):.0f} (mean of first and last step); "
      f"{n} disks, {steps} steps, {runs} runs of each code, interleaved.\n")
print("| per step, one core, CPU time | LAMMPS (pair granular) | microcontact | LAMMPS / microcontact |")
print("|---|---|---|---|")
print(f"| pair computation, ns per contact (median) | {med(l_contact):.1f} | {med(o_contact):.1f} | "
      f"{med(l_contact) / med(o_contact):.2f} |")
print(f"| whole step, ns per disk (median) | {med(l_particle):.1f} | {med(o_particle):.1f} | "
      f"{med(l_particle) / med(o_particle):.2f} |")
ratios = [a / b for a, b in zip(l_contact, o_contact)]
print(f"\nPer-round ratio (LAMMPS / microcontact, pair per contact): {fmt(ratios)}; median {med(ratios):.2f}.")
print(f"All runs, ns per contact: LAMMPS {fmt(l_contact)}; microcontact {fmt(o_contact)}.")
print(f"LAMMPS Pair wall time, ns per contact: {fmt(l_contact_wall)} (the machine is shared).")
print(f"Target (>= 3x faster per contact): {'met' if med(l_contact) / med(o_contact) >= 3 else 'NOT met'}.")
print("\n| agreement | kinematics (ours) | contacts | sliding | at rolling limit | force max | force rms "
      "| torque max | torque rms |")
print("|---|---|---|---|---|---|---|---|---|")
for line in open(f"{out}/agreement.txt"):
    w = line.split()
    v = dict(zip(w[0::2], w[1::2]))
    case = "static (run 0)" if v["steps"] == "0" else f"after {v['steps']} steps of motion"
    torque = ("0 (both 0)", "0 (both 0)") if v["torque_mean"] == "0" else (v["torque_max_rel"], v["torque_rms_rel"])
    print(f"| {case} | {'library (objective)' if v['kinematics'] == 'library' else 'slip velocity with arms r (as LAMMPS)'} | {v['contacts']} | {v['sliding']} "
          f"| {v['rolling_at_limit']} | {v['force_max_rel']} | {v['force_rms_rel']} | {torque[0]} | {torque[1]} |")
print("\nDifferences: max and rms over disks of |ours - LAMMPS| / mean over disks of |LAMMPS|.")
EOF
