#!/usr/bin/env python3
"""Rewrite doc/bad_input.md from tests/bad_input/bad_*.prm and their frozen
outputs."""
import glob
import os

top = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
rows = []
for prm in sorted(glob.glob(os.path.join(top, "tests", "bad_input", "bad_*.prm"))):
    lines = open(prm).read().splitlines()
    comment = " ".join(l[1:].strip() for l in lines
                       if l.startswith("#") and not l.startswith("# test:"))
    what = comment.replace("Bad input: ", "").replace("Bad command line: ", "")
    what = what.split(". sulcus")[0]
    what = what.split(". ")[0].rstrip(".")
    body = "<br>".join("`" + l.strip() + "`" for l in lines
                       if l.strip() and not l.startswith("#"))
    # Command-line cases: the options are the bad input.
    options = [l.split("=", 1)[1].strip() for l in lines
               if l.startswith("# test: options")]
    if options:
        body = "command line: `" + options[0] + "`<br>" + body
    out = open(prm[:-4] + ".output").read().splitlines()
    error = next(l for l in out if l.startswith("sulcus: error"))
    code = out[0].replace("exit code ", "")
    rows.append(f"| {what} | {body} | `{error}` | {code} |")

text = """# Bad input

Every malformed parameter file gives one line on standard error,
`sulcus: error: FILE:LINE: what is wrong`, and exit code 2; nothing is
computed. Each row is a test in `tests/bad_input/` (`bad_*.prm`, the expected output
in `bad_*.output`); the messages are copied from those outputs by
`doc/make_bad_input_table.py`. Line numbers count the comment lines at the
top of each test file.

Checks happen in two layers: `ParameterReader` reads the file line by line
against the declared parameters (syntax, unknown names, the pattern of each
value, entries set twice, unbalanced subsections), then each class's
`parse_parameters` checks meaning (expressions that do not parse or leave
their range, impossible combinations) and names the entry, which the
reader turns into the line where it was set.

| what is wrong | file body | what sulcus prints | exit |
|---|---|---|---|
""" + "\n".join(rows) + """

Other input errors, not in the table: a missing parameter file
(`sulcus: error: FILE: cannot open the parameter file`) or none given.
The command-line rows run the parameter file shown with those options.
Malformed mesh and surface files are the refusals of `tests/mesh/` and
`tests/morph/` (doc/meshes.md, doc/morphometry.md).

## Fuzzing the readers (`benchmarks/fuzz`)

`sulcus-fuzz` (`benchmarks/fuzz/fuzz_readers.cc`) makes mutants of valid
inputs (`benchmarks/fuzz/seeds.txt`: one to four of bit flips, byte
replacements, deleted, duplicated and truncated ranges, numbers replaced
by extreme ones such as 4294967296, 1e308, 1e-320, nan, binary words
overwritten by 0xffffffff or 0x80000000, lines swapped) and feeds each to
its reader's whole path: the surface readers with the closed-surface
checks, the volume readers with the orientation check and the split into
hexahedra, the per-vertex data and landmark readers, and the parameter
reader with the set-up of the first stage (what `sulcus --validate`
parses). Each mutant must either be read into a consistent result (finite
coordinates, indices in range) or be refused with one InputError line
naming the file; anything else (another exception, a sanitizer report, a
hang of more than 20 s) is a finding. `benchmarks/fuzz/run.sh` runs it
in a build of its own with AddressSanitizer and
UndefinedBehaviorSanitizer; `tests/fuzz/readers` runs 40 mutants per seed
in the ordinary build.

Findings before the fixes (early runs of the driver without sanitizers,
300 and 3000 mutants per seed):

| reader | input | what happened | fix |
|---|---|---|---|
| parameters | `set Viscosity = 1e-320` | accepted by `Patterns::Double`, then an internal error (exit 1) when read | `ParameterReader` refuses a number out of the double range, alone or in a list (`bad_input/bad_double_range`) |
| parameters | `set Semi-axes = 1, 1e-320` | the same, in a list entry (3 mutants of 3000) | the same |
| VTU | a line break inside the `compressor` attribute | the error line quoting it was two lines | control characters in any InputError are escaped (`\\n`, `\\xHH`) |
| binary STL | a header beginning with "solid" and a size that does not match the facet count | refused, but only with "no vertices" | the message names both readings of the file |

With those fixed, `benchmarks/fuzz/run.sh 10000` (10,000 mutants per
seed, 300,000 inputs in all, `benchmarks/fuzz/results.csv`; the row of
`ball_bin4.msh`, a real Gmsh 4.1 binary file added afterwards, from a
separate run of the same build): no finding, no sanitizer report, no
hang. 4–52 % of the mutants are still valid input (most for the
per-vertex data and landmark files, whose values any number may replace);
a mutant takes 0.1–0.75 ms under the sanitizers (the parameter files
19–42 ms, most of it declaring and parsing every parameter), the slowest
157 ms.
"""
open(os.path.join(top, "doc", "bad_input.md"), "w").write(text)
print(f"{len(rows)} cases")
