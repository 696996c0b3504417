#!/usr/bin/env python3
"""Interruptions of `biaxial` (docs/biaxial.md, result set and checkpoints). Usage:

  interruptions.py resume EXE WORK [OPTION...]  SIGTERM, SIGINT and SIGKILL in the shearing, each run
                                      resumed: the same files as a run never stopped, bit for bit (OPTIONs
                                      added to every run, e.g. --side-walls segmented)
  interruptions.py result-set EXE WORK  a second run into a busy folder is refused; a killed run leaves
                                      the earlier set in place; a new run replaces it whole; bad
                                      --out and --resume folders are refused; SIGINT before the shearing

Exit 1 with the reasons."""
import glob
import json
import os
import shutil
import signal
import subprocess
import sys
import time

QUICK = ["--quick", "--strain-end", "0.03"]
# Summary fields that are not physics: they may differ between a resumed run and one never stopped.
NOT_PHYSICS = {"run_id", "resumes", "wall_seconds", "preparation_seconds", "shearing_seconds", "shearing_cpu_seconds",
               "ns_per_particle_step", "ns_per_particle_step_cpu", "peak_rss_mb"}
problems = []


def check(ok, message):
    if not ok:
        problems.append(message)
    return ok


def run(exe, *args):
    p = subprocess.run([exe, *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=300)
    return p.returncode, p.stderr


def start(exe, *args):
    return subprocess.Popen([exe, *args], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)


def wait_for(pattern, proc, seconds=120):
    """The first path matching `pattern`, once it exists (None if `proc` ended first)."""
    end = time.time() + seconds
    while time.time() < end:
        found = glob.glob(pattern)
        if found:
            return found[0]
        if proc.poll() is not None:
            return None
        time.sleep(0.02)
    return None


def partial_of(out):
    return out + ".partial-*"


def files(folder):
    return sorted(os.listdir(folder))


def without_run_id(path):
    with open(path) as f:
        lines = [line for line in f if "run_id" not in line]
    # The manifest's sizes count the run id's digits (the process id) and the checkpoint of each run.
    return [line.split(" ")[-1] for line in lines] if path.endswith("manifest.txt") else lines


def physics(folder):
    with open(os.path.join(folder, "summary.json")) as f:
        s = json.load(f)
    return {k: v for k, v in s.items() if k not in NOT_PHYSICS}


def same_results(a, b, what):
    if not check(files(a) == files(b), f"{what}: files {files(b)}, not {files(a)}"):
        return
    for name in files(a):
        if name != "summary.json":
            check(without_run_id(os.path.join(a, name)) == without_run_id(os.path.join(b, name)),
                  f"{what}: {name} differs from the run never stopped")
    pa, pb = physics(a), physics(b)
    for key in pa:
        check(pa[key] == pb.get(key), f"{what}: summary '{key}' is {pb.get(key)}, not {pa[key]}")


def stamped(folder):
    """Every file of the set carries the summary's run id."""
    with open(os.path.join(folder, "summary.json")) as f:
        run_id = json.load(f)["run_id"]
    for name in files(folder):
        with open(os.path.join(folder, name)) as f:
            check(run_id in f.read(), f"{folder}/{name} does not carry the run id {run_id}")
    return run_id


def interrupted(exe, out, sig):
    """Starts a checkpointing run into `out`, sends `sig` once its first checkpoint exists; returns the
    process's status, stderr and its folder."""
    p = start(exe, *QUICK, "--checkpoint-every", "100", "--out", out)
    checkpoint = wait_for(os.path.join(partial_of(out), "checkpoint.bin"), p)
    if not check(checkpoint is not None, f"{out}: no checkpoint appeared"):
        p.kill()
        p.wait()
        return None, "", None
    p.send_signal(sig)
    _, err = p.communicate(timeout=120)
    return p.returncode, err, os.path.dirname(checkpoint)


def resume(exe, work):
    ref = os.path.join(work, "ref")
    rc, err = run(exe, *QUICK, "--out", ref)
    if not check(rc == 0, f"reference run: status {rc}: {err}"):
        return
    stamped(ref)
    for sig, status in ((signal.SIGTERM, 143), (signal.SIGINT, 130), (signal.SIGKILL, -9)):
        out = os.path.join(work, sig.name)
        rc, err, folder = interrupted(exe, out, sig)
        if folder is None:
            continue
        check(rc == status, f"{sig.name}: status {rc}, not {status}: {err}")
        if sig != signal.SIGKILL:
            check(f"Continue with: biaxial --resume {folder}" in err, f"{sig.name}: no resume command: {err}")
        check(not os.path.exists(out), f"{sig.name}: {out} exists before the run is complete")
        rc, err = run(exe, "--resume", folder)
        if not check(rc == 0, f"{sig.name}: resumed run: status {rc}: {err}"):
            continue
        check(not os.path.exists(folder), f"{sig.name}: {folder} left after the resumed run")
        check("checkpoint.bin" not in files(out), f"{sig.name}: the checkpoint is left in the result set")
        same_results(ref, out, f"{sig.name} then --resume")
        stamped(out)


def result_set(exe, work):
    out = os.path.join(work, "set")
    rc, err = run(exe, "--quick", "--strain-end", "0.05", "--out", out)
    if not check(rc == 0, f"first run: status {rc}: {err}"):
        return
    old = {name: open(os.path.join(out, name), "rb").read() for name in files(out)}
    check("microcracks_04.svg" in old, "the first run has no 4 % picture")

    # A second run into the same folder while the first writes it: refused, named, status 4.
    p = start(exe, "--quick", "--checkpoint-every", "200", "--out", out)  # to 15 %: it is killed long before
    if wait_for(os.path.join(partial_of(out), "checkpoint.bin"), p) is None:
        check(False, "the writing run made no checkpoint")
        p.kill()
        return
    rc, err = run(exe, *QUICK, "--out", out)
    check(rc == 4, f"concurrent run: status {rc}, not 4: {err}")
    check(f"{out} is being written by another run (its folder {out}.partial-" in err and f"-{p.pid} is locked" in err,
          f"concurrent run: message: {err}")

    # Killed: the earlier set stays in place, whole; the killed run's folder is beside it.
    p.kill()
    p.wait()
    check(files(out) == sorted(old), f"after the kill {out} holds {files(out)}")
    for name, content in old.items():
        check(open(os.path.join(out, name), "rb").read() == content, f"after the kill {name} changed")
    killed = glob.glob(partial_of(out))
    check(len(killed) == 1, f"killed run's folder: {killed}")

    # A bad checkpoint to --resume: status 2, the file and the fault named.
    if killed:
        bad = os.path.join(work, "truncated")
        shutil.copytree(killed[0], bad)
        path = os.path.join(bad, "checkpoint.bin")
        size = os.path.getsize(path)
        with open(path, "r+b") as f:
            f.truncate(size // 2)
        rc, err = run(exe, "--resume", bad)
        check(rc == 2 and path in err and "truncated" in err, f"truncated checkpoint: status {rc}: {err}")
    rc, err = run(exe, "--resume", out)
    check(rc == 2 and "holds no checkpoint.bin" in err, f"--resume of a complete set: status {rc}: {err}")
    rc, err = run(exe, "--resume", killed[0] if killed else out, "--seed", "3")
    check(rc == 2 and "--resume takes no other option" in err, f"--resume with --seed: status {rc}: {err}")

    # A new run replaces the earlier set whole: no 4 % picture of the old one is left.
    rc, err = run(exe, "--quick", "--strain-end", "0.02", "--out", out)
    check(rc == 0, f"replacing run: status {rc}: {err}")
    check("an interrupted run's folder is left beside" in err, f"no note of the killed run's folder: {err}")
    check("microcracks_04.svg" not in files(out), f"stale pictures left: {files(out)}")
    check(stamped(out) not in old["summary.json"].decode(), "the set was not replaced")

    # A folder that is not a result set is never replaced.
    mine = os.path.join(work, "mine")
    os.makedirs(mine)
    with open(os.path.join(mine, "notes.txt"), "w") as f:
        f.write("keep me\n")
    rc, err = run(exe, *QUICK, "--out", mine)
    check(rc == 2 and "notes.txt" in err and f"{mine} is kept" in err, f"foreign folder: status {rc}: {err}")
    check(files(mine) == ["notes.txt"], f"foreign folder changed: {files(mine)}")
    rc, err = run(exe, *QUICK, "--out", os.path.join(mine, "notes.txt"))
    check(rc == 2 and "notes.txt is kept, as it is not a folder" in err, f"--out a file: status {rc}: {err}")

    # SIGINT before the shearing: nothing to resume, the set as it was, the run's folder gone.
    before = open(os.path.join(out, "summary.json"), "rb").read()
    p = start(exe, "--out", out)  # 6000 disks: seconds of preparation
    if wait_for(partial_of(out), p) is not None:
        time.sleep(0.3)
        p.send_signal(signal.SIGINT)
    _, err = p.communicate(timeout=120)
    check(p.returncode == 130 and "nothing to resume" in err, f"SIGINT in preparation: status {p.returncode}: {err}")
    check(open(os.path.join(out, "summary.json"), "rb").read() == before, "SIGINT in preparation changed the set")
    check(len(glob.glob(partial_of(out))) == 1, "SIGINT in preparation left its folder")


if __name__ == "__main__":
    if len(sys.argv) < 4 or sys.argv[1] not in ("resume", "result-set") or (sys.argv[1] != "resume" and
                                                                             len(sys.argv) > 4):
        sys.exit(__doc__)
    mode, exe, work = sys.argv[1:4]
    QUICK += sys.argv[4:]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    (resume if mode == "resume" else result_set)(exe, work)
    for p in problems:
        print("FAIL:", p)
    print(f"biaxial interruptions ({mode}):", "OK" if not problems else f"{len(problems)} problem(s)")
    sys.exit(1 if problems else 0)
