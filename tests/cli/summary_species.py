#!/usr/bin/python3
"""summary.json records the species and the viscous bridge force (issue #16).

Runs tests/cli/drum_species_wet.toml (wet log-normal "glass", dry 1 mm "steel") with the viscous
force on for 100 steps on 2 ranks, and requires in its summary.json:
  - species = 2 and, per species k, species_<k>_name, _particles (equal to the beads of that
    species in final.csv, adding up to `particles`), _mean_radius, the material (_density,
    _youngs_modulus, _poisson_ratio, _restitution, _friction, _rolling_friction),
    _contact_angle_deg, _initial_film_fraction and _bridges, as the case file gives them;
  - liquid_viscosity and viscous_min_separation as set;
  - the fields summary.json had before (a few the validation report reads) unchanged.
Then a one-species run (tests/cli/drum_tiny.toml) must give species = 1 and no species_<k>_ keys.

  summary_species.py --mpiexec MPIEXEC --wetdem WETDEM --source SRC_DIR --out DIR
"""
import argparse
import csv
import json
import os
import shutil
import subprocess
import sys

failures = []


def check(cond, what):
    if not cond:
        failures.append(what)


def run(args, cmd):
    result = subprocess.run(cmd, capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit(f"summary_species.py: FAIL: {' '.join(cmd)} exited {result.returncode}:\n"
                 f"{result.stdout[-2000:]}{result.stderr[-2000:]}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--mpiexec", required=True)
    ap.add_argument("--wetdem", required=True)
    ap.add_argument("--source", required=True)
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    shutil.rmtree(args.out, ignore_errors=True)
    species_out, one_out = os.path.join(args.out, "species"), os.path.join(args.out, "one")

    run(args, [args.mpiexec, "-n", "2", "--oversubscribe", args.wetdem,
               os.path.join(args.source, "tests/cli/drum_species_wet.toml"), "--out", species_out,
               "--end-time", "2.5e-4", "--set", "output.snapshot_interval=0",
               "--set", "liquid.viscosity=0.01", "--set", "liquid.viscous_min_separation=1e-6",
               "--set", "species.steel.contact_angle=35"])
    with open(os.path.join(species_out, "summary.json")) as f:
        s = json.load(f)
    with open(os.path.join(species_out, "final.csv")) as f:
        rows = list(csv.DictReader(f))
    in_csv = [sum(1 for r in rows if int(r["species"]) == k) for k in range(2)]
    check(min(in_csv) > 0, f"final.csv has beads of each species (got {in_csv})")

    check(s.get("species") == 2, f"species = {s.get('species')!r}, expected 2")
    # the case file's values (tests/cli/drum_species_wet.toml; steel's contact angle set above)
    expected = [
        {"name": "glass", "density": 2500.0, "youngs_modulus": 63e6, "poisson_ratio": 0.21, "restitution": 0.9,
         "friction": 0.3, "rolling_friction": 0.01, "contact_angle_deg": 20.0, "initial_film_fraction": 0.05,
         "bridges": True},
        {"name": "steel", "density": 7800.0, "youngs_modulus": 200e6, "poisson_ratio": 0.3, "restitution": 0.8,
         "friction": 0.2, "rolling_friction": 0.01, "contact_angle_deg": 35.0, "initial_film_fraction": 0.0,
         "bridges": False, "mean_radius": 1e-3},
    ]
    for k, want in enumerate(expected):
        for leaf, value in want.items():
            key = f"species_{k}_{leaf}"
            got = s.get(key)
            # numbers may read back as int (JSON writes 2500.0 as 2500); names and switches keep their type
            same_kind = isinstance(got, (int, float)) and not isinstance(got, bool) if isinstance(value, float) \
                else type(got) is type(value)
            check(key in s and got == value and same_kind, f"{key} = {got!r}, expected {value!r}")
        key = f"species_{k}_particles"
        check(s.get(key) == in_csv[k], f"{key} = {s.get(key)!r}, final.csv has {in_csv[k]} beads of species {k}")
    check(1e-3 < s.get("species_0_mean_radius", 0.0) < 1.5e-3,
          f"species_0_mean_radius = {s.get('species_0_mean_radius')!r}, the log-normal law lies in (1, 1.5) mm")
    check(s.get("species_0_particles", 0) + s.get("species_1_particles", 0) == s.get("particles"),
          "the species' particles add up to particles")
    check("species_0_stiffness" not in s, "species_0_stiffness is written by a Hertz-Mindlin run")
    check(s.get("liquid_viscosity") == 0.01, f"liquid_viscosity = {s.get('liquid_viscosity')!r}, expected 0.01")
    check(s.get("viscous_min_separation") == 1e-6,
          f"viscous_min_separation = {s.get('viscous_min_separation')!r}, expected 1e-06")
    # fields that were there before keep their names and meaning
    check(s.get("contact_angle_deg") == 20.0, "contact_angle_deg (the [liquid] value) changed")
    check(s.get("particles") == len(rows), f"particles = {s.get('particles')!r}, final.csv has {len(rows)} rows")
    for key in ("liquid", "liquid_relative_drift", "bridges", "angle_of_repose_deg", "rpm", "froude", "bond",
                "beta", "distribution_coefficient", "git_commit", "steps"):
        check(key in s, f"summary.json lost {key}")
    check(s.get("steps") == 100, f"steps = {s.get('steps')!r}, expected 100")

    run(args, [args.mpiexec, "-n", "1", args.wetdem, os.path.join(args.source, "tests/cli/drum_tiny.toml"),
               "--out", one_out, "--end-time", "2.5e-5", "--set", "output.snapshot_interval=0"])
    with open(os.path.join(one_out, "summary.json")) as f:
        one = json.load(f)
    check(one.get("species") == 1, f"one species: species = {one.get('species')!r}, expected 1")
    extra = [k for k in one if k.startswith("species_")]
    check(not extra, f"one species: no species_<k>_ keys expected (got {extra[:3]})")
    check(one.get("liquid_viscosity") == 0.0, f"one species: liquid_viscosity = {one.get('liquid_viscosity')!r}")

    for f in failures:
        print(f"summary_species.py: FAIL: {f}")
    if failures:
        return 1
    print(f"summary_species.py: OK: {s['species_0_particles']} glass and {s['species_1_particles']} steel beads, "
          f"liquid_viscosity {s['liquid_viscosity']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
