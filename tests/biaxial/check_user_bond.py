#!/usr/bin/env python3
"""The biaxial program built with a user's own bonded part and its parameter (user_bond/user_parts.hpp: user_bond,
tension_share): --help offers the parameter, a run of that bond reads it, and summary.json gives it, under the
run's parameters and its law's. Usage: check_user_bond.py BIAXIAL WORK_DIR"""
import json
import os
import shutil
import subprocess
import sys

exe, work = sys.argv[1:3]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
problems = []
help_text = subprocess.run([exe, "--help"], capture_output=True, text=True, check=True).stdout
line = next((l for l in help_text.splitlines() if l.startswith("  --tension_share ")), "")
if "with --bond user_bond" not in line or "default 1" not in line:
    problems.append(f"--help has no line for --tension_share read by --bond user_bond: '{line}'")
out = os.path.join(work, "run")
done = subprocess.run([exe, "--quick", "--particles", "300", "--strain-end", "0.002", "--bond", "user_bond",
                       "--tension_share", "0.5", "--out", out], capture_output=True, text=True)
if done.returncode != 0:
    problems.append(f"the run failed with status {done.returncode}: {done.stderr.strip()[-400:]}")
else:
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    if s["parameters"].get("tension_share") != 0.5:
        problems.append(f"summary.json parameters.tension_share is {s['parameters'].get('tension_share')}, not 0.5")
    if s["law"].get("law", "").split()[0] != "normal=user_bond" or s["law"].get("tension_share") != 0.5:
        problems.append(f"summary.json's law is not the user's bond with tension_share 0.5: {s['law']}")
refused = subprocess.run([exe, "--tension_share", "0.5", "--out", os.path.join(work, "never")], capture_output=True,
                         text=True)
if refused.returncode != 2 or "(it is read by --bond user_bond)" not in refused.stderr:
    problems.append(f"--tension_share with the paper's bond: status {refused.returncode}, '{refused.stderr.strip()}'")
for p in problems:
    print("check_user_bond:", p, file=sys.stderr)
print("user bond:", "OK" if not problems else f"{len(problems)} problem(s)")
sys.exit(1 if problems else 0)
