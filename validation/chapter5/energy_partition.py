#!/usr/bin/env python3
"""The exact energy partition of an oedometer run (issue 5, seed ch. 5) from its history.csv.

Every ledger term is taken relative to the first row of the compression (axial strain > 0),
so the deposit does not enter.  Groups in the seed's terms (sec. 5.3, eq. 5.14):
  input          = boundary work + gravity work          (seed eq. 5.20)
  elastic        = strain energy of contacts and bonds   (seed eq. 5.21, exact Hertz form)
  breakage       = bond breakage + replacement energy    (what breaking took out of the system)
  redistribution = friction + viscous + local damping + kinetic
  model terms    = k_t stiffening + density-scaling kinetic energy (inputs of the scheme)
  Gamma dS       = breakage.surface_energy x crack surface (the seed's breakage energy)
Usage: energy_partition.py RUN_DIR [--dat FILE]   prints a markdown table at the seed's strains
and, with --dat, writes one row per history row (strain %, fractions) for plot_energy.sh.
"""
import csv
import sys

TERMS = ["boundary_work", "gravity_work", "strain_energy", "bond_strain_energy", "friction_dissipated",
         "viscous_dissipated", "local_damping_dissipated", "kinetic_energy", "bond_breakage_energy",
         "replacement_energy", "spring_stiffening_energy", "mass_scaling_energy", "breakage_surface_energy",
         "energy_residual", "surface_created"]


def partition(row, base):
    d = {k: float(row.get(k) or 0.0) - float(base.get(k) or 0.0) for k in TERMS}
    inp = d["boundary_work"] + d["gravity_work"]
    out = {
        "strain": 100.0 * float(row["oedometer.axial_strain"]),
        "stress": float(row["oedometer.axial_stress_top"]) / 1e6,
        "input": inp,
        "elastic": d["strain_energy"] + d["bond_strain_energy"],
        "friction": d["friction_dissipated"],
        "damping": d["viscous_dissipated"] + d["local_damping_dissipated"],
        "kinetic": d["kinetic_energy"],
        "bond_breakage": d["bond_breakage_energy"],
        "replacement": d["replacement_energy"],
        "model": d["spring_stiffening_energy"] + d["mass_scaling_energy"],
        "gamma_ds": d["breakage_surface_energy"],
        "residual": d["energy_residual"],
        "surface": d["surface_created"],
    }
    out["breakage"] = out["bond_breakage"] + out["replacement"]
    out["redistribution"] = out["friction"] + out["damping"] + out["kinetic"]
    return out


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    run = sys.argv[1]
    dat = sys.argv[sys.argv.index("--dat") + 1] if "--dat" in sys.argv else None
    rows = [r for r in csv.DictReader(open(f"{run}/history.csv"))]
    comp = [r for r in rows if float(r["oedometer.axial_strain"]) > 0]
    if not comp:
        sys.exit(f"{run}/history.csv: no compression rows (oedometer.axial_strain > 0)")
    first = rows.index(comp[0])
    base = rows[first - 1] if first > 0 else comp[0]
    parts = [partition(r, base) for r in comp]
    if dat:
        with open(dat, "w") as f:
            f.write("# strain_% stress_MPa elastic friction damping kinetic bond_breakage replacement model "
                    "gamma_dS residual breakage redistribution (fractions of the input)\n")
            for p in parts:
                if p["input"] <= 0:
                    continue
                keys = ["elastic", "friction", "damping", "kinetic", "bond_breakage", "replacement", "model",
                        "gamma_ds", "residual", "breakage", "redistribution"]
                f.write(f"{p['strain']:.4f} {p['stress']:.4f} " + " ".join(f"{p[k] / p['input']:.6g}" for k in keys) + "\n")
    marks = [1.0, 2.0, 4.4, 7.12, 11.28, 15.48]
    print("| strain % | stress MPa | input mJ | elastic | friction | damping | kinetic | bond br. | replacement "
          "| model terms | Gamma dS | residual | redistribution / breakage | redistribution / Gamma dS |")
    print("|" + "---|" * 15)
    for m in marks:
        cand = [p for p in parts if p["strain"] >= m - 1e-9]
        if not cand:
            continue
        p = cand[0]
        W = p["input"]
        if W <= 0:
            continue
        f = lambda k: f"{100 * p[k] / W:.2f} %"
        ratio = p["redistribution"] / p["breakage"] if p["breakage"] > 0 else float("inf")
        ratio_g = p["redistribution"] / p["gamma_ds"] if p["gamma_ds"] > 0 else float("inf")
        print(f"| {p['strain']:.2f} | {p['stress']:.3f} | {1e3 * W:.4g} | {f('elastic')} | {f('friction')} | "
              f"{f('damping')} | {f('kinetic')} | {f('bond_breakage')} | {f('replacement')} | {f('model')} | "
              f"{f('gamma_ds')} | {100 * p['residual'] / W:.3f} % | {ratio:.1f} | {ratio_g:.0f} |")
    last = parts[-1]
    worst = max(abs(p["residual"]) for p in parts) / max(p["input"] for p in parts)
    print(f"\nlargest |residual| over the compression: {100 * worst:.3f} % of the final input; "
          f"crack surface {1e6 * last['surface']:.2f} mm^2")


if __name__ == "__main__":
    main()
