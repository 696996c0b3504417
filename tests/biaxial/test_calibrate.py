#!/usr/bin/env python3
"""examples/studies/calibrate.py's step (next_count) on peaks with a known answer: a sample whose peak
is exactly c sqrt(N) is found in one step from any start; with a seed noise of +-5 % on each point the fit to
all points lands within 3 % of the answer's N, where a secant through the last two points is thrown off;
the step never goes below 50 disks; a count is the answer only when the fit's next one is within 1 % of it
and its mean peak within 5 % of the target. Exit 1 with the reasons."""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "examples", "studies"))
from calibrate import next_count, settled  # noqa: E402


def main():
    problems = []
    c, target = 0.12, 6.7
    answer = (target / c) ** 2  # 3117.4 disks
    for start in (1000, 3000, 6000):
        n = next_count([(start, c * math.sqrt(start))], target)
        if abs(n - answer) > 1:
            problems.append(f"from {start} disks: {n}, not {answer:.0f}")
    noisy = [(3000, 1.05 * c * math.sqrt(3000)), (3300, 0.95 * c * math.sqrt(3300))]  # the peak falls with N
    n = next_count(noisy, target)
    if abs(n / answer - 1) > 0.03:
        problems.append(f"noisy points: {n}, not within 3 % of {answer:.0f}")
    if next_count([(100, 100.0)], target) != 50:
        problems.append("a step below 50 disks")
    for n, following, mean, expected in ((3243, 3221, 6.84, True), (3000, 3168, 6.52, False),
                                         (3243, 3243, 7.10, False), (3243, 3270, 6.70, True)):
        if settled(n, following, mean, target, 0.05, 0.01) != expected:
            problems.append(f"settled({n}, {following}, {mean}) is not {expected}")
    return problems


if __name__ == "__main__":
    found = main()
    for p in found:
        print("test_calibrate:", p, file=sys.stderr)
    sys.exit(1 if found else 0)
