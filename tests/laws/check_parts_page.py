#!/usr/bin/env python3
"""docs/laws/parts.md gives every signature that part_contract.hpp requires, word for word.

usage: check_parts_page.py PART_CONTRACT_HPP PARTS_MD
Each `missing '...'` message of the contract must appear on the page (in backquotes), so that a
change of the contract that the page does not follow fails here."""
import re
import sys

contract, page = (open(path, encoding="utf-8").read() for path in sys.argv[1:3])
# The messages may be split over adjacent string literals: join them first.
joined = re.sub(r'"\s*\n\s*"', "", contract)
required = re.findall(r"missing '([^']+)'", joined)
page = re.sub(r"```.*?```", "", page, flags=re.S)  # fenced blocks: their ``` would pair with the rest
quoted = {q for line in page.splitlines() for q in re.findall(r"`([^`]+)`", line)}
missing = [signature for signature in required if signature not in quoted]
if len(required) < 15:
    sys.exit(f"check_parts_page.py: found only {len(required)} signatures in the contract")
if missing:
    sys.exit("docs/laws/parts.md lacks these signatures of the contract:\n  " + "\n  ".join(missing))
print(f"parts.md gives all {len(required)} signatures of the contract")
