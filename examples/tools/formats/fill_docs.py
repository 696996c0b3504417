#!/usr/bin/env python3
"""Fills the numbers of a document from a run's summary.json, so that no number is typed by hand.

  fill_docs.py [--name NAME] SUMMARY.json DOC.md           rewrites DOC.md in place
  fill_docs.py [--name NAME] --check SUMMARY.json DOC.md   exit 1 if DOC.md differs from what SUMMARY.json gives

A number is a marker pair around its text:

  <!-- summary:KEY -->8.04<!-- /summary -->
  <!-- summary:KEY|SPEC -->2.80<!-- /summary -->

KEY is a summary.json key, dotted for nested ones (energies_final_j.e_boundary,
microcracks_at_strain_percent.04). SPEC is a Python format spec (.3g, .2f, ",d"), optionally after a
factor: x100:.2f writes 100 x the value with two decimals; with no SPEC an integer or a string is
written as it is and another number with .3g. Exponents lose their leading zeros (7.1e-5). With
--name NAME the markers are <!-- NAME:KEY --> ... <!-- /NAME -->, for a document that quotes several
runs (one call per run). An unknown key, a bad SPEC or an unclosed marker is an error naming the
line (exit 2); the document is then left as it was."""
import json
import re
import sys



class FillError(Exception):
    pass


def lookup(summary, key):
    value = summary
    for part in key.split("."):
        if not isinstance(value, dict) or part not in value:
            raise FillError(f"unknown key '{key}'")
        value = value[part]
    if isinstance(value, dict):
        raise FillError(f"key '{key}' is an object, not a value")
    return value


def exponent(text):
    return re.sub(r"e([+-])0*(\d)", r"e\1\2", text)


def render(value, spec):
    if spec is None:
        if isinstance(value, bool) or value is None:
            return json.dumps(value)
        return str(value) if not isinstance(value, float) else exponent(f"{value:.3g}")
    factor = 1.0
    if spec.startswith("x") and ":" in spec:
        head, spec = spec.split(":", 1)
        try:
            factor = float(head[1:])
        except ValueError:
            raise FillError(f"bad factor '{head}'") from None
    if not isinstance(value, (int, float)) or isinstance(value, bool):
        raise FillError(f"a format '{spec}' for the non-number {value!r}")
    try:
        return exponent(format(value * factor if factor != 1.0 else value, spec))
    except ValueError as e:
        raise FillError(f"bad format '{spec}': {e}") from None


def fill(summary, text, doc="DOC", name="summary"):
    """The document with every marker's text replaced; raises FillError naming the line."""
    marker = re.compile(rf"<!-- {name}:([^|>\s]+)(?:\|([^>\s]+))? -->(.*?)<!-- /{name} -->")
    opening = re.compile(rf"<!-- {name}:")
    out = []
    for number, line in enumerate(text.split("\n"), 1):
        if len(opening.findall(line)) != len(marker.findall(line)):
            raise FillError(f"{doc}:{number}: a {name} marker without its <!-- /{name} --> on the same line")

        def replace(m):
            try:
                return f"<!-- {name}:{m.group(1)}{'|' + m.group(2) if m.group(2) else ''} -->" \
                       f"{render(lookup(summary, m.group(1)), m.group(2))}<!-- /{name} -->"
            except FillError as e:
                raise FillError(f"{doc}:{number}: {e}") from None

        out.append(marker.sub(replace, line))
    return "\n".join(out)


def main(argv):
    check = "--check" in argv
    args = [a for a in argv if a != "--check"]
    name = "summary"
    if len(args) >= 2 and args[0] == "--name":
        name, args = args[1], args[2:]
    if len(args) != 2 or not re.fullmatch(r"[a-z0-9_]+", name):
        print(__doc__, file=sys.stderr)
        return 2
    summary_path, doc = args
    try:
        with open(summary_path) as f:
            summary = json.load(f)
        with open(doc) as f:
            text = f.read()
        filled = fill(summary, text, doc, name)
    except (OSError, json.JSONDecodeError, FillError) as e:
        print(f"fill_docs: {e}", file=sys.stderr)
        return 2
    if check:
        if filled != text:
            changed = [n for n, (a, b) in enumerate(zip(text.split("\n"), filled.split("\n")), 1) if a != b]
            print(f"fill_docs: {doc} differs from {summary_path} at line(s) {changed}: "
                  f"run fill_docs.py {summary_path} {doc}", file=sys.stderr)
            return 1
        return 0
    if filled != text:
        with open(doc, "w") as f:
            f.write(filled)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
