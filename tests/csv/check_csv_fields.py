"""Reads CSV files as any CSV reader would (Python's csv module, RFC 4180) and
fails unless each has a header, at least one row, and as many fields in every
row as in the header: check_csv_fields.py FILE..."""
import csv
import sys

failed = 0
for path in sys.argv[1:]:
    with open(path, newline="") as f:
        rows = list(csv.reader(f, strict=True))
    problems = []
    if len(rows) < 2:
        problems.append(f"expected a header and at least one row, got {len(rows)} lines")
    else:
        width = len(rows[0])
        for number, row in enumerate(rows[1:], start=2):
            if len(row) != width:
                problems.append(f"line {number} has {len(row)} fields, the header {width}: {rows[0]}")
                break
    for p in problems:
        print(f"{path}: {p}")
    failed += bool(problems)
    if not problems:
        print(f"{path}: {len(rows) - 1} rows of {len(rows[0])} fields")
sys.exit(1 if failed else 0)
