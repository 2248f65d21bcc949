#!/usr/bin/env python3
"""The quasi-static-limit table of docs/rest.md from a results root: one row per find_phic
artifact (a compression's static phi_c), with its relaxation (method, rule, tolerances,
t_relax_min), mu and seed, phi_c and Z0, G_static at the claims' offsets from phi_c, the tau
relaxed per step just below phi_c, and the compress stage's own wall seconds and host.

    scripts/rest-table.py results/rest-convergence [--means]

Reads the store with h5dump (Debian's hdf5-tools); the Python standard library only.
--means prints one row per (method and rule, mu) instead: the sample mean and spread.
"""
import json
import re
import statistics
import subprocess
import sys
from pathlib import Path

OFFSETS = [0.0, 1e-4, 2e-4, 5e-4, 1e-3, 1e-2]  # the claims' states: phi_c + these


def attribute(path, name):
    out = subprocess.run(["h5dump", "-a", name, str(path)], capture_output=True, text=True).stdout
    m = re.search(r"\(0\): (.*)", out, re.S)
    if not m:
        return None
    return re.sub(r"\s*\}(\s*\})*\s*$", "", m.group(1).strip())


def key_params(path):
    text = attribute(path, "/key_text") or ""
    m = re.search(r"params (\{.*?\})\n", text.replace('\\"', '"'))
    return json.loads(m.group(1)) if m else {}


def inputs(path):
    out = subprocess.run(["h5dump", "-a", "/input_keys", str(path)], capture_output=True,
                         text=True).stdout
    return re.findall(r'"([0-9a-f]{64})"', out)


def column(path, dataset):
    out = subprocess.run(["h5dump", "-y", "-d", dataset, str(path)], capture_output=True,
                         text=True).stdout
    body = out.split("DATA {", 1)[1].split("}", 1)[0]
    return [float(v) for v in body.replace("\n", " ").split(",") if v.strip()]


def scalar(path, name):
    values = column(path, f"/fit/scalars/{name}/value")
    return values[0] if values else float("nan")


def rows(root):
    store = Path(root) / "store"
    for f in sorted((store / "find_phic").glob("*.h5")):
        keys = inputs(f)
        compress = store / "compress" / f"{keys[0]}.h5"
        linear = store / "linear" / f"{keys[1]}.h5"
        cp = key_params(compress)
        relax = cp.get("relax", {})
        generate = store / "generate" / f"{inputs(compress)[0]}.h5"
        seed = key_params(generate).get("generate", {}).get("seed", "?")
        method = relax.get("method", "dynamics")
        rule = relax.get("rule", "cold")
        if rule == "cold":
            label = f"cold {relax.get('t_relax_min', float('nan')):g}"
        else:
            label = f"{'fire' if method == 'fire' else 'rest'} {relax['force_tol']:g}/{relax['P_floor']:g}"
        phi_c, z0 = scalar(f, "phi_c"), scalar(f, "Z0")
        phis, gs = column(linear, "/linear/states/phi"), column(linear, "/linear/states/G")
        g_at = []
        for d in OFFSETS:
            near = [g for p, g in zip(phis, gs) if abs(p - (phi_c + d)) < 5e-5]
            g_at.append(near[0] if near else float("nan"))
        cphi = column(compress, "/states/index/phi")
        ctime = column(compress, "/states/index/relax_time")
        below = [t for p, t in zip(cphi, ctime) if phi_c - 0.005 - 1e-9 <= p < phi_c - 1e-9]
        tau = statistics.mean(below) if below else float("nan")
        wall = float(attribute(compress, "/wall_seconds") or "nan")
        yield {"rule": label, "mu": cp["compress"]["mu"], "seed": seed, "phi_c": phi_c,
               "Z0": z0, "G": g_at, "tau": tau, "wall": wall}


def main():
    if len(sys.argv) < 2 or sys.argv[1] in ("-h", "--help"):
        print(__doc__)
        return 0 if len(sys.argv) >= 2 else 2
    table = sorted(rows(sys.argv[1]), key=lambda r: (r["rule"], r["mu"], str(r["seed"])))
    if "--means" in sys.argv:
        print("rule\tmu\tsamples\tphi_c\tphi_c_spread\tZ0\tZ0_spread\ttau_per_step_below_phi_c")
        groups = {}
        for r in table:
            groups.setdefault((r["rule"], r["mu"]), []).append(r)
        for (rule, mu), rs in sorted(groups.items()):
            pc, z = [r["phi_c"] for r in rs], [r["Z0"] for r in rs]
            sd = (lambda v: statistics.stdev(v) if len(v) > 1 else float("nan"))
            print(f"{rule}\t{mu:g}\t{len(rs)}\t{statistics.mean(pc):.4f}\t{sd(pc):.4f}\t"
                  f"{statistics.mean(z):.3f}\t{sd(z):.3f}\t"
                  f"{statistics.mean(r['tau'] for r in rs):.0f}")
        return 0
    print("rule\tmu\tseed\tphi_c\tZ0\t" + "\t".join(f"G(phi_c+{d:g})" for d in OFFSETS) +
          "\ttau_per_step_below_phi_c\tcompress_wall_s")
    for r in table:
        print(f"{r['rule']}\t{r['mu']:g}\t{r['seed']}\t{r['phi_c']:.4f}\t{r['Z0']:.3f}\t" +
              "\t".join(f"{g:.4g}" for g in r["G"]) + f"\t{r['tau']:.0f}\t{r['wall']:.0f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
