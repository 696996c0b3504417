#!/usr/bin/env python3
"""Tables of bench/dem2d_profile.sh: dem2d's biaxial run side by side with an earlier commit, and the instructions of
a shearing step under callgrind (by function, and for the contact loop by how often each instruction runs).

usage: dem2d_profile.py RUNS PROFILES OUT_DIR
  RUNS: lines "build|repetition|summary.json"; PROFILES: lines "build|callgrind.out|objdump -d output|summary.json".
Writes OUT_DIR/dem2d_side_by_side.{csv,md} and OUT_DIR/dem2d_instructions.{csv,md}."""
import collections
import json
import os
import re
import statistics
import sys

ENTRY = re.compile(r"^(0x[0-9a-f]+|\+\d+|-\d+|\*)\s+\S+\s+(\d+)")  # "instruction line Ir" (--dump-instr=yes)
NAMED = re.compile(r"^c?fn=\((\d+)\)(?: (.*))?$")


def callgrind(path):
    """{function: (self Ir, inclusive Ir, {address: Ir})} of a callgrind file written with --dump-instr=yes."""
    names, self_cost, inclusive, by_address = {}, collections.Counter(), collections.Counter(), {}
    function, address, call = "", 0, False
    with open(path, encoding="utf-8", errors="replace") as f:
        for line in f:
            line = line.rstrip("\n")
            named = NAMED.match(line)
            if named:
                if named.group(2):
                    names[named.group(1)] = named.group(2)
                if line.startswith("fn="):
                    function = names.get(named.group(1), "")
                    by_address.setdefault(function, collections.Counter())
                continue
            if line.startswith("calls="):
                call = True
                continue
            entry = ENTRY.match(line)
            if not entry:
                continue
            token = entry.group(1)
            if token == "*":
                pass
            elif token[0] in "+-":
                address += int(token)
            else:
                address = int(token, 16)
            cost = int(entry.group(2))
            inclusive[function] += cost
            if call:
                call = False
                continue
            self_cost[function] += cost
            by_address[function][address] += cost
    return {fn: (self_cost[fn], inclusive[fn], by_address.get(fn, {})) for fn in inclusive}


def disassembly(path):
    """{address: instruction text} from objdump -d --no-show-raw-insn."""
    out = {}
    with open(path, encoding="utf-8", errors="replace") as f:
        for line in f:
            m = re.match(r"\s+([0-9a-f]+):\s+(\S+)(.*)$", line)
            if m:
                out[int(m.group(1), 16)] = m.group(2) + m.group(3)
    return out


def shearing(functions, member):
    """The shearing World's member function (the bonded law's World) of a callgrind profile."""
    hits = [fn for fn in functions if fn.startswith("dem2d::World<microcontact::ContactLaw<double, "
                                                    "microcontact::BondedNormal") and fn.endswith("::" + member)]
    return functions[hits[0]] if hits else (0, 0, {})


def main(runs_file, profiles_file, out):
    runs = [line.strip().split("|") for line in open(runs_file, encoding="utf-8") if line.strip()]
    builds = list(dict.fromkeys(r[0] for r in runs))
    table = []
    for build, repetition, summary in runs:
        s = json.load(open(summary, encoding="utf-8"))
        table.append((build, int(repetition), s["ns_per_particle_step"], s["ns_per_particle_step_cpu"],
                      s["particles"], s["steps"]))
    with open(os.path.join(out, "dem2d_side_by_side.csv"), "w", encoding="utf-8") as f:
        f.write("build,repetition,ns_per_particle_step,ns_per_particle_step_cpu,particles,shearing_steps\n")
        for row in table:
            f.write("%s,%d,%.2f,%.2f,%d,%d\n" % row)
    median = {b: statistics.median(r[3] for r in table if r[0] == b) for b in builds}
    rounds = max(r[1] for r in table)
    with open(os.path.join(out, "dem2d_side_by_side.md"), "w", encoding="utf-8") as f:
        f.write("| build | " + " | ".join(f"run {k}" for k in range(1, rounds + 1)) +
                " | median | disks, shearing steps |\n|---|" + "---:|" * (rounds + 1) + "---|\n")
        for b in builds:
            rows = sorted((r for r in table if r[0] == b), key=lambda r: r[1])
            f.write(f"| {b} | " + " | ".join(f"{r[3]:.1f}" for r in rows) + f" | **{median[b]:.1f}** | "
                    f"{rows[0][4]}, {rows[0][5]:,} |\n")
        f.write(f"\nns per particle per step (CPU time of the shearing stage); median ratio {builds[0]} / "
                f"{builds[-1]} = **{median[builds[0]] / median[builds[-1]]:.2f}**.\n")

    rows, classes = [], None
    for build, path, objdump, summary in (line.strip().split("|") for line in open(profiles_file, encoding="utf-8")
                                          if line.strip()):
        functions = callgrind(path)
        disks = json.load(open(summary, encoding="utf-8"))["particles"]
        pair, move = shearing(functions, "pair_forces()"), shearing(functions, "move_particles(double)")
        steps = pair[2][min(pair[2])]  # the function's first instruction runs once a call: once a step
        total = shearing(functions, "step()")[1]
        text = disassembly(objdump)
        counts = collections.Counter()
        marks = collections.defaultdict(set)
        for address, count in pair[2].items():
            counts[count] += 1
            op = text.get(address, "?").split()[0]
            if op in ("sqrtsd", "sqrtpd", "divsd", "divpd"):
                marks[count].add(op)
        entries = max(counts)
        geometry = [c for c in counts if marks[c] & {"sqrtsd", "sqrtpd"}]  # the distance: once a computed contact
        computed = max(geometry) if geometry else 0
        ns = median[build]
        rows.append((build, disks, steps, entries / steps / disks, computed / steps / disks,
                     pair[1] / steps / disks, move[1] / steps / disks, total / steps / disks,
                     pair[1] / max(computed, 1), total / steps / disks / ns))
        if build == builds[-1]:
            classes = sorted(((c / steps, counts[c], c * counts[c] / steps, sorted(marks[c])) for c in counts
                              if c * counts[c] >= 0.005 * pair[0]), reverse=True)
            classes_total = pair[0] / steps
    with open(os.path.join(out, "dem2d_instructions.csv"), "w", encoding="utf-8") as f:
        f.write("build,disks,steps_profiled,list_entries_per_disk,contacts_computed_per_disk,pair_forces_per_disk,"
                "move_particles_per_disk,step_per_disk,pair_forces_per_contact_computed,instructions_per_ns\n")
        for r in rows:
            f.write("%s,%d,%d,%.3f,%.3f,%.1f,%.1f,%.1f,%.1f,%.2f\n" % r)
    with open(os.path.join(out, "dem2d_instructions.md"), "w", encoding="utf-8") as f:
        f.write("| build | disks | steps profiled | list entries a disk | contacts computed a disk | instructions a disk "
                "a step: `pair_forces` | `move_particles` | whole step | `pair_forces` a computed contact | "
                "instructions a ns (at the median above) |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n")
        for r in rows:
            f.write(f"| {r[0]} | {r[1]} | {r[2]:,} | {r[3]:.2f} | {r[4]:.2f} | {r[5]:.0f} | {r[6]:.0f} | {r[7]:.0f} | "
                    f"{r[8]:.0f} | {r[9]:.1f} |\n")
        if classes:
            f.write(f"\n{builds[-1]}'s `pair_forces`, its instructions grouped by how often each runs in a step "
                    f"({classes_total:,.0f} a step; groups under 0.5 % left out):\n\n"
                    "| runs a step | instructions that run so often | instructions a step | share | of which |\n"
                    "|---:|---:|---:|---:|---|\n")
            for per_step, n, executed, mark in classes:
                f.write(f"| {per_step:,.0f} | {n} | {executed:,.0f} | {100 * executed / classes_total:.1f} % | "
                        f"{', '.join(mark)} |\n")


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    main(*sys.argv[1:])
