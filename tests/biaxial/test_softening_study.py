#!/usr/bin/env python3
"""examples/studies/softening.py's measures on runs with a known answer: a run whose cracks all come in its
largest fall has none growing after it; one whose cracks rise linearly from 2 % to 15 % with its largest fall
starting at 5 % has 1 - 4/13 = 0.692 of them after the fall (5 % + 1 % = 6 %); gradual needs a peak more than
1 % of strain before the end, a fall below 0.3 of the peak and more than a quarter of the cracks after it (each
alone is not enough). Exit 1 with the reasons."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "examples", "studies"))
from softening import gradual, growing_share  # noqa: E402


def run(cracks, drop_from):
    """A run with rows every 0.1 % to 15 %, cracks(strain) broken bonds and its largest fall from drop_from."""
    x = [k / 1000 for k in range(151)]
    n = [cracks(e) for e in x]
    return {"summary": {"microcracks_final": n[-1], "behaviour": {"largest_drop_from_strain": drop_from}},
            "table": {"axial_strain": x, "microcracks": n}}


def main():
    problems = []
    burst = run(lambda e: 0.0 if e < 0.05 else 300.0, 0.05)  # every crack between 5 % and 5.1 %
    if abs(growing_share(burst)) > 1e-12:
        problems.append(f"all cracks in the fall: growing {growing_share(burst)}, not 0")
    linear = run(lambda e: max(0.0, 100 * (e - 0.02) / 0.13), 0.05)
    if abs(growing_share(linear) - (1 - 4 / 13)) > 1e-9:
        problems.append(f"linear cracks: growing {growing_share(linear):.6f}, not {1 - 4 / 13:.6f}")
    if growing_share(run(lambda e: 0.0, 0.05)) != 0.0:
        problems.append("no cracks: growing is not 0")
    problems += [f"gradual(peak at {peak} %, fall {drop}, growing {grow}) is not {expected}"
                 for peak, drop, grow, expected in ((5, 0.29, 0.26, True), (5, 0.31, 0.9, False), (5, 0.1, 0.2, False),
                                                    (5, 0.3, 0.5, False), (14.5, 0.0, 1.0, False),
                                                    (13.9, 0.1, 0.5, True))
                 if gradual({"peak_strain": peak, "strain_end": 15, "drop": drop, "growing": grow}) != expected]
    return problems


if __name__ == "__main__":
    problems = main()
    sys.stderr.write("".join(f"test_softening_study: {p}\n" for p in problems))
    sys.exit(1 if problems else 0)
