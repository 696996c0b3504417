#!/usr/bin/env python3
"""examples/studies/boundary.py's measure of the lateral servo on runs with a known answer: sigma_3 held at the
confining 0.2 MPa but for 0.23 MPa after the peak departs 0.15 of it; a departure before the peak (0.5 MPa at 1 %,
peak at 4 %) is not counted; a run that ends at its peak has no departure. Exit 1 with the reasons."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "examples", "studies"))
from boundary import sigma_3_departure  # noqa: E402


def run(sigma_3, peak=0.04, end=0.15):
    """A run with rows every 0.1 % to `end`, sigma_3(strain) on the side walls and its peak at `peak`."""
    x = [k / 1000 for k in range(int(round(end * 1000)) + 1)]
    return {"summary": {"parameters": {"confining": 0.2}, "axial_strain_at_peak": peak},
            "table": {"axial_strain": x, "sigma_3_mpa": [sigma_3(e) for e in x]}}


def main():
    problems = []
    cases = (("0.23 after the peak", lambda e: 0.23 if e > 0.06 else 0.2, {}, 0.15),
             ("0.5 before the peak only", lambda e: 0.5 if abs(e - 0.01) < 1e-9 else 0.2, {}, 0.0),
             ("0.17 at 10 %", lambda e: 0.17 if abs(e - 0.1) < 1e-9 else 0.2, {}, 0.15),
             ("ends at the peak", lambda e: 0.3, {"end": 0.04}, 0.0))
    for what, sigma_3, kw, expected in cases:
        got = sigma_3_departure(run(sigma_3, **kw))
        if abs(got - expected) > 1e-9:
            problems.append(f"{what}: departure {got:.6f}, not {expected}")
    return problems


if __name__ == "__main__":
    problems = main()
    sys.stderr.write("".join(f"test_boundary_study: {p}\n" for p in problems))
    sys.exit(1 if problems else 0)
