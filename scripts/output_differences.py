#!/usr/bin/python3
"""The largest numeric differences between two output folders of scripts/fingerprint_outputs.sh.

When a change to a solver is meant to move results only by rounding, byte-identical fingerprints
cannot show it; this reads every CSV and JSON file present in both folders and prints, per file, the
largest difference of any number, absolute and relative, and where it is: in a CSV relative to the
largest magnitude of its column (a channel that crosses zero is not judged by its values next to
zero), in a JSON relative to the value itself. The CSV files print 10 significant digits, so a change
of the last bits shows there only as a last-digit flip (up to 5e-10 of the value): CSV differences are
held to --csv-limit, JSON ones (printed in full) to --limit. Files, rows, columns or keys present on one side only
are listed as such: those are real differences, not rounding.

  scripts/output_differences.py BEFORE_DIR AFTER_DIR [--limit 1e-12] [--csv-limit 1e-9]

Exit 1 when a relative difference exceeds its limit, or anything differs in shape.
"""
import argparse
import csv
import json
import math
import os
import sys

MASKED_KEYS = {"wall_time_s", "csv", "csv_hash", "json", "file", "path", "record", "folder"}


def numbers(text):
    try:
        return float(text)
    except ValueError:
        return None


def compare_csv(path_a, path_b, report):
    with open(path_a, newline="") as fa, open(path_b, newline="") as fb:
        rows_a = list(csv.reader(fa))
        rows_b = list(csv.reader(fb))
    if len(rows_a) != len(rows_b) or (rows_a and rows_a[0] != rows_b[0]):
        report.shape(f"{len(rows_a)} vs {len(rows_b)} rows, or other columns")
        return
    header = rows_a[0] if rows_a else []
    # Each column's largest magnitude: a difference is measured against the column's scale, so a
    # channel that crosses zero is not judged by its values next to zero.
    scale = [0.0] * len(header)
    for row in rows_a[1:] + rows_b[1:]:
        for j, cell in enumerate(row[:len(header)]):
            value = numbers(cell)
            if value is not None and math.isfinite(value):
                scale[j] = max(scale[j], abs(value))
    # The energy residual is a sum of the energy terms that cancels to rounding: its scale is theirs.
    energies = [scale[j] for j, name in enumerate(header) if name.startswith("energy_")]
    for j, name in enumerate(header):
        if name == "energy_residual" and energies:
            scale[j] = max(energies)
    for i, (row_a, row_b) in enumerate(zip(rows_a[1:], rows_b[1:]), start=2):
        if len(row_a) != len(row_b):
            report.shape(f"line {i}: {len(row_a)} vs {len(row_b)} cells")
            return
        if len(row_a) > len(header):
            report.shape(f"line {i}: {len(row_a)} cells under {len(header)} columns")
            return
        for j, (cell_a, cell_b) in enumerate(zip(row_a, row_b)):
            if cell_a == cell_b or header[j] in MASKED_KEYS:
                continue
            a, b = numbers(cell_a), numbers(cell_b)
            if a is None or b is None:
                report.shape(f"line {i}, column {header[j]}: '{cell_a}' vs '{cell_b}'")
                continue
            report.number(abs(a - b), scale[j], f"line {i}, column {header[j]}")


def compare_json(a, b, where, report):
    if isinstance(a, dict) and isinstance(b, dict):
        if list(a.keys()) != list(b.keys()):
            report.shape(f"{where}: keys {sorted(set(a) ^ set(b))} on one side only, or in another order")
        for key in a:
            if key in b and key not in MASKED_KEYS:
                compare_json(a[key], b[key], f"{where}.{key}", report)
    elif isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            report.shape(f"{where}: {len(a)} vs {len(b)} entries")
        for k, (x, y) in enumerate(zip(a, b)):
            compare_json(x, y, f"{where}[{k}]", report)
    elif isinstance(a, bool) or isinstance(b, bool) or isinstance(a, str) or isinstance(b, str) or a is None:
        if a != b:
            report.shape(f"{where}: {a!r} vs {b!r}")
    elif isinstance(a, (int, float)) and isinstance(b, (int, float)):
        if a != b:
            report.number(abs(a - b), abs(a), where)
    elif a != b:
        report.shape(f"{where}: {a!r} vs {b!r}")


class Report:
    def __init__(self):
        self.worst_abs = 0.0
        self.worst_rel = 0.0
        self.where = ""
        self.shapes = []
        self.differing = 0

    def number(self, difference, scale, where):
        self.differing += 1
        relative = difference / scale if scale > 0 else math.inf
        self.worst_abs = max(self.worst_abs, difference)
        if relative > self.worst_rel:
            self.worst_rel = relative
            self.where = where

    def shape(self, what):
        self.shapes.append(what)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("before")
    parser.add_argument("after")
    parser.add_argument("--limit", type=float, default=1e-12, help="largest relative difference allowed in JSON")
    parser.add_argument("--csv-limit", type=float, default=1e-9,
                        help="largest relative difference allowed in CSV (10 significant digits)")
    args = parser.parse_args()
    failed = False
    worst = {"csv": 0.0, "json": 0.0}
    for folder, _, files in sorted(os.walk(args.before)):
        for name in sorted(files):
            path_a = os.path.join(folder, name)
            relative_path = os.path.relpath(path_a, args.before)
            path_b = os.path.join(args.after, relative_path)
            if not os.path.exists(path_b):
                print(f"{relative_path}: only in {args.before}")
                failed = True
                continue
            report = Report()
            if name.endswith(".csv"):
                compare_csv(path_a, path_b, report)
            elif name.endswith(".json"):
                with open(path_a) as fa, open(path_b) as fb:
                    compare_json(json.load(fa), json.load(fb), "", report)
            else:
                with open(path_a, "rb") as fa, open(path_b, "rb") as fb:
                    if fa.read() != fb.read():
                        report.shape("text differs")
            if report.differing == 0 and not report.shapes:
                continue
            print(f"{relative_path}: {report.differing} numbers differ, largest {report.worst_abs:.3g} absolute, "
                  f"{report.worst_rel:.3g} relative ({report.where})")
            for what in report.shapes[:5]:
                print(f"    not rounding: {what}")
            limit = args.csv_limit if name.endswith(".csv") else args.limit
            kind = "csv" if name.endswith(".csv") else "json"
            worst[kind] = max(worst[kind], report.worst_rel)
            failed = failed or report.worst_rel > limit or bool(report.shapes)
    print(f"largest relative difference: JSON {worst['json']:.3g} (limit {args.limit:g}), "
          f"CSV {worst['csv']:.3g} (limit {args.csv_limit:g})")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
