#!/usr/bin/env python3
"""Compares the stages of sulcus runs with the real surfaces of the same age.

    compare.py MORPH OUT_DIR RUN_DIR [--name N] [--surfaces S1,S2,...]
               TARGET [TARGET ...]

MORPH is the sulcus-morph executable, RUN_DIR a sulcus output folder of a
staged run: stage 1's final surface is RUN_DIR/surface-final.ply, stage k's
RUN_DIR/stage-k/surface-final.ply (doc/architecture.md, "Stages"); TARGET k
is the real surface to compare stage k with. With --surfaces, surface k is
S_k inside RUN_DIR instead (a continuous run compared at its output
steps: "surface-00001.ply,surface-final.ply"), and the rows and pictures
are numbered by k. For each stage it writes a row
of OUT_DIR/comparison.csv (appended; the run is named by its folder, or
by N):
GI, the SI histogram peaks and class fractions of the simulated and the
real surface, and their similarity on disk maps (s_p1, s_p2, s_inf, r and
the distribution distance) with the spin-test null (z and p of s_p1 and
s_p2), plus two pictures coloured by shape index to put side by side,
OUT_DIR/RUN-stage-k-si.png and OUT_DIR/TARGET-si.png."""
import csv
import json
import os
import subprocess
import sys

# Spin-test rotations: with N of them the smallest p-value is 1/(N + 1).
NULL_SAMPLES = "200"
CLASSES = ["sulcal_pit", "sulcal_saddle", "saddle", "gyral_saddle", "gyral_node"]


def morph(exe, *arguments, exit_on_failure=True):
    """The JSON sulcus-morph prints for the arguments (exit on failure, or
    None if not exit_on_failure)."""
    run = subprocess.run([exe, *arguments, "--json"], capture_output=True,
                         text=True)
    if run.returncode != 0:
        if not exit_on_failure:
            return None
        sys.exit("compare.py: sulcus-morph %s failed: %s"
                 % (" ".join(arguments), run.stderr.strip()))
    return json.loads(run.stdout)


def similarity(exe, surface, target):
    """sulcus-morph similarity with its default disk map, and where that map
    folds triangles over, with the harmonic and then the Tutte map (a
    bijection onto the disk by construction); returns the result and the
    map used."""
    for choice in [[], ["--map", "harmonic"]]:
        s = morph(exe, "similarity", surface, target, "--repair",
                  "--null-samples", NULL_SAMPLES, *choice,
                  exit_on_failure=False)
        if s is not None:
            return s, choice[1] if choice else "default"
    return morph(exe, "similarity", surface, target, "--repair",
                 "--null-samples", NULL_SAMPLES, "--map", "tutte"), "tutte"


def picture(exe, surface, png):
    run = subprocess.run([exe, "curvature", surface, "--repair", "--png", png,
                          "--view", "z"], capture_output=True, text=True)
    if run.returncode != 0:
        sys.exit("compare.py: no picture of %s: %s" % (surface,
                                                       run.stderr.strip()))


def surface_columns(prefix, stats):
    peaks = stats["si_peaks"] + [None, None]
    row = {prefix + "gi": stats["gyrification_index"],
           prefix + "si_peak_1": peaks[0], prefix + "si_peak_2": peaks[1]}
    for c in CLASSES:
        row[prefix + c] = stats["si_fractions"][c]
    return row


def main():
    if len(sys.argv) < 5:
        sys.exit(__doc__)
    exe, out, run_dir, targets = sys.argv[1], sys.argv[2], sys.argv[3], \
        sys.argv[4:]
    chosen = None
    name = os.path.basename(os.path.normpath(run_dir))
    while len(targets) > 1 and targets[0] in ("--surfaces", "--name"):
        if targets[0] == "--name":
            name = targets[1]
        else:
            chosen = targets[1].split(",")
        targets = targets[2:]
    if chosen and len(chosen) != len(targets):
        sys.exit("compare.py: %d surfaces for %d targets"
                 % (len(chosen), len(targets)))
    os.makedirs(out, exist_ok=True)
    rows = []
    for k, target in enumerate(targets, start=1):
        if chosen:
            surface = os.path.join(run_dir, chosen[k - 1])
        else:
            folder = run_dir if k == 1 else os.path.join(run_dir,
                                                         "stage-%d" % k)
            surface = os.path.join(folder, "surface-final.ply")
        if not os.path.exists(surface):
            sys.exit("compare.py: %s: no such surface (stage %d of %s)"
                     % (surface, k, run_dir))
        # Named inside the run folder, so that the table names no machine.
        row = {"run": name, "stage": k,
               "surface": os.path.relpath(surface, run_dir),
               "target": os.path.basename(target)}
        row.update(surface_columns("sim_", morph(exe, "stats", surface,
                                                 "--repair")))
        row.update(surface_columns("real_", morph(exe, "stats", target,
                                                  "--repair")))
        s, row["disk_map"] = similarity(exe, surface, target)
        for key in ["s_p1", "s_p2", "s_pinf", "r", "distribution_distance"]:
            row[key] = s[key]
        for key in ["s_p1", "s_p2"]:
            row[key + "_null_z"] = s["spin_test"][key]["z"]
            row[key + "_null_p"] = s["spin_test"][key]["p_value"]
        picture(exe, surface, os.path.join(out, "%s-stage-%d-si.png"
                                           % (name, k)))
        stem = os.path.splitext(os.path.basename(target))[0]
        picture(exe, target, os.path.join(out, stem + "-si.png"))
        rows.append(row)
    table = os.path.join(out, "comparison.csv")
    new = not os.path.exists(table)
    with open(table, "a", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        if new:
            writer.writeheader()
        writer.writerows(rows)
    for row in rows:
        print("%s stage %d vs %s: GI %.3f (real %.3f), s_p1 %.3f (null z "
              "%.2f), s_p2 %.3f (null z %.2f)"
              % (row["run"], row["stage"], row["target"], row["sim_gi"],
                 row["real_gi"], row["s_p1"], row["s_p1_null_z"], row["s_p2"],
                 row["s_p2_null_z"]))


main()
