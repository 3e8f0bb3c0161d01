#!/usr/bin/python3
"""The README's table of case keys is the key table's (io/case_keys.cpp): ctest docs_case_keys.

The table between the markers
    <!-- BEGIN case keys ... -->
    <!-- END case keys -->
in README.md must be exactly what `wetdem --print-keys markdown` prints.

  tests/docs/readme_case_keys.py --wetdem build/wetdem --check   # exit 1 and a diff when they differ
  tests/docs/readme_case_keys.py --wetdem build/wetdem --write   # rewrite the README's table
"""
import argparse
import difflib
import os
import subprocess
import sys

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BEGIN = "<!-- BEGIN case keys"
END = "<!-- END case keys -->"


def generated_table(wetdem):
    result = subprocess.run([wetdem, "--print-keys", "markdown"], capture_output=True, text=True)
    if result.returncode != 0 or not result.stdout.startswith("| key |"):
        sys.exit(f"readme_case_keys: {wetdem} --print-keys markdown failed ({result.returncode}):\n"
                 f"{result.stdout[-2000:]}{result.stderr[-2000:]}")
    return result.stdout


def split_readme(text, path):
    """(before the table, the table, from the END marker on); the BEGIN marker line stays in `before`."""
    begin = text.find(BEGIN)
    end = text.find(END)
    if begin < 0 or end < begin:
        sys.exit(f"readme_case_keys: {path} has no '{BEGIN} ... -->' ... '{END}' markers in that order")
    table_start = text.index("\n", begin) + 1
    return text[:table_start], text[table_start:end], text[end:]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--wetdem", required=True, help="the wetdem executable")
    parser.add_argument("--readme", default=os.path.join(REPO, "README.md"))
    mode = parser.add_mutually_exclusive_group(required=True)
    mode.add_argument("--check", action="store_true", help="fail when the README's table differs")
    mode.add_argument("--write", action="store_true", help="rewrite the README's table")
    args = parser.parse_args()

    with open(args.readme, encoding="utf-8") as f:
        text = f.read()
    before, table, after = split_readme(text, args.readme)
    wanted = generated_table(args.wetdem)
    if args.write:
        if table != wanted:
            with open(args.readme, "w", encoding="utf-8") as f:
                f.write(before + wanted + after)
        print(f"readme_case_keys: {args.readme} {'rewritten' if table != wanted else 'already up to date'}")
        return 0
    if table == wanted:
        print("readme_case_keys: OK: the README's key table is the key table's")
        return 0
    sys.stdout.writelines(difflib.unified_diff(table.splitlines(True), wanted.splitlines(True),
                                               "README.md (case keys)", "wetdem --print-keys markdown"))
    print("readme_case_keys: the README's key table differs from the key table; rewrite it with\n"
          f"  tests/docs/readme_case_keys.py --wetdem {args.wetdem} --write")
    return 1


if __name__ == "__main__":
    sys.exit(main())
