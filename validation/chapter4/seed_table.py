#!/usr/bin/env python3
"""The comparison of an oedometer run with what the seed reports (sec. 4.5.2-4.5.3), as a
markdown table, from the run's history.csv and run.json.

Usage: validation/chapter4/seed_table.py RUN_DIR

Definitions (the seed reads its numbers off figures 4.10-4.15; these make them measurable):
- porosity n = e / (1 + e) from oedometer.void_ratio, at the start of the compression and when
  the top platen first carries 10 kPa (the gap left by the rough top surface closed);
- yield: the first peak of the top-platen stress after which it drops by 5 % or more once
  grains have begun to break (earlier drops are rearrangements of the loose packing);
- grains and bonds broken when the top stress first reaches 2 MPa (the seed's yield, "before
  yielding") and 4 MPa;
- broken grains: original grains replaced, in % of the grains at the start of the compression;
- FR and AR: particles of at least breakage.min_diameter (the seed's XCT resolution).
"""
import csv
import json
import os
import sys


def main(run_dir):
    j = json.load(open(os.path.join(run_dir, "run.json")))
    rows = list(csv.DictReader(open(os.path.join(run_dir, "history.csv"))))
    comp = [r for r in rows if r["oedometer.axial_strain"] and float(r["oedometer.axial_strain"]) > 0]
    f = lambda r, k: float(r[k])
    top = [f(r, "oedometer.axial_stress_top") for r in comp]
    e0 = f(comp[0], "oedometer.void_ratio")
    onset = next((r for r in comp if f(r, "oedometer.axial_stress_top") >= 1e4), comp[0])
    e_on = f(onset, "oedometer.void_ratio")
    bonds0 = f(comp[0], "bonds_broken")
    # first peak followed by a drop of 5 %
    peak_i = None
    running = 0
    for i, s in enumerate(top):
        if s > top[running]:
            running = i
        if f(comp[i], "grains_broken") > 0 and s < 0.95 * top[running]:
            peak_i = running
            break
    res, brk = j.get("results", {}), j.get("breakage", {})
    grains0 = None
    init = os.path.join(run_dir, "psd", "initial.csv")
    if os.path.exists(init):
        grains0 = sum(1 for line in open(init) if line[:1].isdigit())
    pct_broken = 100 * brk.get("original_grains_broken", 0) / grains0 if grains0 else float("nan")

    def fmt(x, d=2):
        return "n/a" if x is None else f"{x:.{d}f}"

    lines = ["| quantity | seed | fragdem |", "|---|---|---|"]
    lines.append(f"| porosity at the start of the compression / at 10 kPa | 44-45 % | {100*e0/(1+e0):.1f} % / {100*e_on/(1+e_on):.1f} % |")
    if peak_i is not None:
        p = comp[peak_i]
        lines.append(f"| yield (first peak, then a 5 % drop with breakage) | about 2 MPa | {top[peak_i]/1e6:.2f} MPa at {100*f(p,'oedometer.axial_strain'):.2f} % strain |")
    else:
        lines.append("| yield (first peak, then a 5 % drop with breakage) | about 2 MPa | none found |")
    for stress, seed in ((2e6, "about 20 / 300 (before yield)"), (4e6, "about 280 / 10,000")):
        at = next((r for r in comp if f(r, "oedometer.axial_stress_top") >= stress), None)
        label = f"| grains / bonds broken when the stress first reaches {stress/1e6:.0f} MPa | {seed} |"
        if at:
            lines.append(f"{label} {f(at,'grains_broken'):.0f} / {f(at,'bonds_broken')-bonds0:.0f} at {100*f(at,'oedometer.axial_strain'):.2f} % strain |")
        else:
            lines.append(f"{label} not reached (max {max(top)/1e6:.2f} MPa) |")
    last = comp[-1]
    lines.append(f"| axial stress at the end (top / bottom platen) | (fig. 4.10) | {f(last,'oedometer.axial_stress_top')/1e6:.2f} / {f(last,'oedometer.axial_stress_bottom')/1e6:.2f} MPa |")
    lines.append(f"| original grains broken at 15.48 % | 35 % (experiment: about 70 %) | {pct_broken:.1f} % ({brk.get('original_grains_broken',0):.0f} of {grains0}) |")
    lines.append(f"| replacements in all (all generations) / bonds broken | - | {brk.get('grains_broken',0):.0f} / {f(last,'bonds_broken')-bonds0:.0f} |")
    fr = res.get("coarse_fr_percent_0.9_1.0")
    ar = None
    if "coarse_ar_percent_1.0_1.5" in res:
        ar = res["coarse_ar_percent_1.0_1.5"] + res["coarse_ar_percent_1.5_2.0"]
    lines.append(f"| particles with FR in 0.9-1.0 (>= 0.2 mm) | 78 % (experiment 81 %) | {fmt(fr,1)} % of {res.get('coarse_shape_particles',0):.0f} |")
    lines.append(f"| particles with AR in 1-2 (>= 0.2 mm) | 80 % (experiment 71 %) | {fmt(ar,1)} % |")
    lines.append(f"| Hardin B_r / Lade B10 / mass lost | - | {fmt(res.get('hardin_breakage'),4)} / {fmt(res.get('lade_b10'),3)} / {100*brk.get('mass_lost_fraction',0):.1f} % |")
    lines.append(f"| fictitious mass (scaled_mass_ratio at the end) | - | {j['final'].get('scaled_mass_ratio', 1):.4f} |")
    lines.append(f"| wall time / steps / particle-steps per s | 12 h per test (sec. 6) | {j['wall_seconds']:.0f} s / {j['steps']} / {j['particle_steps_per_second']/1e6:.2f} M |")
    print("\n".join(lines))


if __name__ == "__main__":
    main(sys.argv[1])
