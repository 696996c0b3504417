"""The study judged against the paper: a verdict for every number, trend and behaviour the paper states, and the
rate check (docs/reproduction.md says how each is judged)."""
import math
import statistics

from measures import (at_strain, band_ratio, behaviour, cracks, final, modulus, over_seeds, peak, peak_strain,
                      residual)
from runs import RATE_CHECK_CRACKS


def rate_check(base, half, inertial):
    """The default rate against half of it, seed by seed and on the mean over the seeds: the peak, and the crack
    count at RATE_CHECK_CRACKS."""
    count = lambda r: at_strain(r, "microcracks", RATE_CHECK_CRACKS)
    seeds = [{"seed": b["summary"]["parameters"]["seed"], "peak_mpa": [peak(b), peak(h)],
              "peak_change": peak(h) / peak(b) - 1, "cracks": [count(b), count(h)],
              "cracks_change": count(h) / count(b) - 1 if count(b) else float("nan")} for b, h in zip(base, half)]
    mean = lambda f, runs: statistics.fmean(f(r) for r in runs)
    peaks = [mean(peak, base), mean(peak, half)]
    cracks = [mean(count, base), mean(count, half)]
    differences = [count(h) - count(b) for b, h in zip(base, half)]
    out = {"inertial_number": inertial, "half": inertial / 2, "seeds": seeds, "peak_mpa": peaks,
           "peak_change": peaks[1] / peaks[0] - 1, "cracks_at_strain": RATE_CHECK_CRACKS, "cracks": cracks,
           "cracks_change": cracks[1] / cracks[0] - 1,
           "cracks_change_standard_error": statistics.stdev(differences) / math.sqrt(len(differences)) / cracks[0],
           "targets": {"peak_change": 0.02, "cracks_change": 0.05}}
    out["converged"] = abs(out["peak_change"]) < 0.02 and abs(out["cracks_change"]) < 0.05
    return out


def verdict_value(ours, paper):
    return "within 10 %" if abs(ours / paper - 1) <= 0.10 else "wrong"


def verdict_trend(sign_ours, sign_paper):
    return "trend right" if sign_ours == sign_paper else "wrong"


def sign(v, tolerance=0.0):
    return 0 if abs(v) <= tolerance else (1 if v > 0 else -1)


def fmt(m, sd):
    return f"{m:.0f} ± {sd:.0f}" if abs(m) >= 100 else f"{m:.3g} ± {sd:.2g}"


def paper_rows(study):
    """The table's rows: (what the paper states, paper, ours, verdict, cause where wrong)."""
    data, base, linear, eta, mu = study.data, study.base, study.linear, study.eta, study.mu
    m = over_seeds
    rows = []

    def value_row(what, paper, runs, f, unit, cause=""):
        mean, sd = m(runs, f)
        v = verdict_value(mean, paper)
        rows.append((what, f"{paper:g} {unit}", f"{fmt(mean, sd)} {unit}", v, cause if v == "wrong" else ""))

    def trend_row(what, paper_text, paper_sign, low, high, f, tolerance, cause=""):
        (a, sa), (b, sb) = m(low, f), m(high, f)
        change = b / a - 1 if a else float("nan")
        v = verdict_trend(sign(change, tolerance), paper_sign)
        # A change smaller than twice the standard error of the difference of the means is not established.
        noise = 2 * math.sqrt((sa * sa + sb * sb) / len(low))
        spread = ""
        if paper_sign == 0 and abs(b - a) < noise:
            v, spread = "trend right", " (within the seed spread)"
        elif v == "wrong" and abs(b - a) < noise:
            cause = (f"not established: the change, {b - a:+.3g}, is within twice the standard error of the "
                     f"difference over the seeds ({noise:.2g})")
        rows.append((what, paper_text, f"{change * 100:+.1f} %{spread}", v, cause if v == "wrong" else ""))

    n_base = data["base_s1"]["summary"]
    dense = ("the grain scale is calibrated once, at eta 1 and mu 0.3 ([the grain scale](#the-grain-scale)); away "
             "from that point the peak is what the laws give on the same sample, whose bonds have fixed strengths "
             "(seed 1: %d bonds, %.2f contacts a disk)" % (n_base["contacts_bonded_initial"],
                                                           n_base["coordination_number"]))
    value_row("peak deviatoric stress, eta 1, mu 0.3 (Fig. 17)", 6.7, base, peak, "MPa", dense)
    value_row("peak deviatoric stress, eta 1.5 (Fig. 17)", 8.5, eta["1.5"], peak, "MPa", dense)
    value_row("peak deviatoric stress, mu 0.1 (Fig. 18)", 6.2, mu["0.1"], peak, "MPa", dense)
    value_row("peak deviatoric stress, mu 0.5 (Fig. 18)", 6.9, mu["0.5"], peak, "MPa", dense)
    trend_row("peak against eta, 1 to 1.5", "+27 %", 1, base, eta["1.5"], peak, 0.02,
              "the peak is set by the bonds' fixed strengths more than by K_n (seed 1, eta 1.5: %.2f MPa holding "
              "K_s, %.2f MPa holding K_n)" % (peak(data["eta1.5_s1"]), peak(data["eta1.5_holds_kn_s1"])))
    intact = m(base, lambda r: 1 - at_strain(r, "microcracks", peak_strain(r)) /
               r["summary"]["contacts_bonded_initial"])[0]
    trend_row("peak against mu, 0.1 to 0.5", "+11 %", 1, mu["0.1"], mu["0.5"], peak, 0.02,
              "mu acts only where a bond has broken (Eq. 2: a bond holds F_s up to R_tb, whatever mu), and at the "
              "peak %.1f %% of the bonds are intact" % (100 * intact))
    trend_row("sample stiffness against eta, 1 to 1.5 (modulus at 0.5 %)", "rises", 1, base, eta["1.5"], modulus,
              0.02)
    broken = lambda runs: 100 * m(runs, lambda r: cracks("15")(r) / r["summary"]["contacts_bonded_initial"])[0]
    residual_cause = ("the residual is carried by the bonds left: %.0f %% of them are broken at 15 %% strain with "
                      "eta 1, %.0f %% with eta 1.5" % (broken(base), broken(eta["1.5"])))
    trend_row("residual stress against eta, 1 to 1.5", "little change", 0, base, eta["1.5"], residual, 0.10,
              residual_cause)
    z = lambda runs: m(runs, lambda r: r["summary"]["coordination_number"])[0]
    trend_row("initial modulus against mu, 0.1 to 0.5", "not significantly affected", 0, mu["0.1"], mu["0.5"],
              modulus, 0.05, "mu acts in the confinement too and makes another packing: coordination %.2f at mu "
              "0.1, %.2f at mu 0.5, and every contact of it is bonded" % (z(mu["0.1"]), z(mu["0.5"])))
    soft = all(residual(r) < peak(r) for g in (base, linear, *eta.values(), *mu.values()) for r in g)
    rows.append(("every sample softens after its peak (Figs. 17-18)", "yes", "yes" if soft else "no",
                 "trend right" if soft else "wrong", ""))
    trend_row("residual stress, linear to nonlinear (Fig. 12)", "nonlinear above linear", 1, linear, base, residual,
              0.02, "%.0f %% of the bonds are broken at 15 %% strain with the nonlinear model, %.0f %% with the "
              "linear one (R_nb 10 kN)" % (broken(base), broken(linear)))
    def behaviour_row(what, paper_text, runs, f, ok, text, cause=""):
        mean, sd = m(runs, f)
        good = ok(mean)
        rows.append((what, paper_text, text(mean, sd), "trend right" if good else "wrong", "" if good else cause))

    pct = lambda mean, sd: f"{100 * mean:.2f} ± {100 * sd:.2f} %"
    share = lambda mean, sd: f"{mean:.2f} ± {sd:.2f} of the peak"
    snap = ("a snap-through: the strain energy stored in the whole sample at the peak is released at once into "
            "the sliding bands, many times what the bonds that break hold ([below](#why-the-sample-snaps))")
    behaviour_row("strain at the peak", "where R_nb changes dramatically (Eq. 12's poles: 6.2-7.1 %)", base,
                  peak_strain, lambda v: 0.055 <= v <= 0.075, pct,
                  "the peak is set by the sample's stiffness and the bonds' strengths, not by Eq. 12, which is held")
    behaviour_row("residual stress over 12-15 %", "little change: a large share of the peak", base,
                  behaviour("residual_share_12_15"), lambda v: v >= 0.5, share, snap)
    behaviour_row("softening: largest fall within 1 % of strain after the peak", "gradual", base,
                  behaviour("largest_drop_within_1pct"), lambda v: v <= 0.3, share, snap)
    behaviour_row("shear bands at 15 % (Figs. 14-15): cracks in the densest band 4 mean diameters wide, over the "
                  "share if they were spread like the disks", "several bands, one thick", base, band_ratio,
                  lambda v: v >= 2, lambda mean, sd: f"{mean:.1f} ± {sd:.1f} times", "no band")
    before = m(base, lambda r: at_strain(r, "microcracks", 0.8 * peak_strain(r)))[0]
    value_row("microcracks at 4 % (Fig. 16)", 232, base, cracks("04"), "",
              "the peak comes at %.1f %% here; a bonded sample of Table 3's brittle bonds cracks little before it "
              "(%.0f cracks at 0.8 of the peak strain) and then bursts" % (100 * m(base, peak_strain)[0], before))
    printed = data["eq12_printed_s1"]["summary"]["microcracks_at_strain_percent"]
    window = ("most bonds never break: from 4 to 15 %% the count goes from %.0f to %.0f here, of %.0f bonds, and "
              "from 232 to 1940 in the paper; the burst at the peak ends the cracking, the blocks that stay "
              "intact slide ([why the sample snaps](#why-the-sample-snaps); with Eq. 12 as printed, which falls "
              "to 0 at 6.6 %% strain, seed 1 has %d at 9 %% and %d at 15 %%)" %
              (m(base, cracks("04"))[0], m(base, cracks("15"))[0],
               m(base, lambda r: r["summary"]["contacts_bonded_initial"])[0], printed["09"], printed["15"]))
    value_row("microcracks at 9 % (Fig. 16)", 1405, base, cracks("09"), "", window)
    value_row("microcracks at 15 % (Fig. 16)", 1940, base, cracks("15"), "", window)
    c4, c9 = m(base, cracks("04"))[0], m(base, cracks("09"))[0]
    if c4 >= 1:
        growth = c9 / c4 - 1
        rows.append(("microcracks, growth from 4 to 9 %", "+505 %", f"{growth * 100:+.0f} %",
                     verdict_value(growth, 5.05), "" if abs(growth / 5.05 - 1) <= 0.1 else
                     "the count at 4 % is already past the peak's burst" if m(base, peak_strain)[0] < 0.04 else
                     "the peak's burst comes between 4 and 9 %, and then the cracking stops"))
    else:
        rows.append(("microcracks, growth from 4 to 9 %", "+505 %", f"from {c4:.1f} to {c9:.0f}", "wrong",
                     "no crack before the peak at %.1f %%: the burst at the peak makes nearly all of them" %
                     (100 * m(base, peak_strain)[0])))
    eq18 = final("e_bond_eq18")
    most_work = max(d["table"]["e_boundary"][-1] for d in data.values()
                    if "09" in d["summary"]["microcracks_at_strain_percent"])
    beyond = ("the paper's value exceeds the boundary work of every run here (at most %.0f J) and what the platens "
              "can do on this sample (paper.md, section 5)" % most_work)
    damping = m(base, lambda r: r["summary"]["energies_final_j"]["e_damping_local"] / eq18(r))[0]
    folded = ("%.0f %% of Eq. 18's E_b is local damping here, which Eq. 18 folds in; the energy the breaks "
              "release is %.0f J" % (100 * damping, m(base, lambda r: r["summary"]["energies_final_j"]["e_bond"])[0]))
    value_row("bond energy E_b (Eq. 18) at 15 %, eta 1 (Fig. 19)", 4522, base, eq18, "J", beyond)
    value_row("bond energy E_b (Eq. 18) at 15 %, eta 1.5 (Fig. 19)", 6311, eta["1.5"], eq18, "J", beyond)
    value_row("bond energy E_b (Eq. 18) at 15 %, mu 0.1 (Fig. 20)", 2333, mu["0.1"], eq18, "J", folded)
    value_row("bond energy E_b (Eq. 18) at 15 %, mu 0.5 (Fig. 20)", 2839, mu["0.5"], eq18, "J", folded)
    sooner = ("the stiffer sample peaks sooner (at %.1f %% for eta 1.5, %.1f %% for eta 1) and loses its bonds "
              "sooner, so the walls do less work over the test" % (100 * m(eta["1.5"], peak_strain)[0],
                                                                    100 * m(base, peak_strain)[0]))
    trend_row("bond energy against eta, 1 to 1.5", "+40 %", 1, base, eta["1.5"], eq18, 0.02, sooner)
    trend_row("bond energy against mu, 0.1 to 0.5", "+22 %", 1, mu["0.1"], mu["0.5"], eq18, 0.02)
    for column, name in (("e_boundary", "boundary"), ("e_friction", "frictional"), ("e_rolling", "rolling")):
        trend_row(f"{name} energy against eta, 1 to 1.5", "rises", 1, base, eta["1.5"], final(column), 0.02, sooner)
    trend_row("boundary energy against mu, 0.1 to 0.5", "rises", 1, mu["0.1"], mu["0.5"], final("e_boundary"), 0.02)
    trend_row("frictional energy against mu, 0.3 to 0.5", "hardly changes", 0, base, mu["0.5"], final("e_friction"),
              0.10)
    ratio = m(base, lambda r: r["table"]["e_rolling"][-1] / r["table"]["e_friction"][-1])[0]
    rows.append(("rolling energy beside frictional, at 15 %", "low", f"{ratio:.2f} of it",
                 "trend right" if ratio < 0.5 else "wrong", "" if ratio < 0.5 else "rolling slides more here"))
    kin = m(base, lambda r: max(r["table"]["e_kinetic"]) / r["table"]["e_boundary"][-1])[0]
    rows.append(("kinetic energy", "negligible", f"at most {kin:.1e} of E_w", "trend right" if kin < 1e-2 else "wrong",
                 ""))
    return rows
