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
(`sulcus: error: FILE: cannot open the parameter file`), an unknown
command-line option, two parameter files, or none.
"""
open(os.path.join(top, "doc", "bad_input.md"), "w").write(text)
print(f"{len(rows)} cases")
