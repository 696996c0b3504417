#!/usr/bin/env python3
"""The block of docs/biaxial.md between `<!-- biaxial --help -->` and `<!-- /biaxial --help -->` is what
`biaxial --help` prints. usage: check_help.py BIAXIAL DOC [--write] (--write puts the program's text in)."""
import re
import subprocess
import sys

exe, doc = sys.argv[1:3]
text = subprocess.run([exe, "--help"], check=True, capture_output=True, text=True).stdout
page = open(doc, encoding="utf-8").read()
pattern = re.compile(r"(<!-- biaxial --help -->\n```\n)(.*?)(```\n<!-- /biaxial --help -->)", re.S)
match = pattern.search(page)
if not match:
    sys.exit(f"check_help.py: {doc} has no block between <!-- biaxial --help --> and <!-- /biaxial --help -->")
if "--write" in sys.argv[3:]:
    open(doc, "w", encoding="utf-8").write(page[:match.start(2)] + text + page[match.end(2):])
elif match.group(2) != text:
    sys.exit(f"{doc}: the --help block differs from `biaxial --help`; rerun with --write:\n" + text)
