#!/usr/bin/env python3
"""Writes the library table of docs/reliability.md from the rows' tests (tests/reliability/*_rows_test.cpp, then any
other tests/**/*_test.cpp with a TEST_CASE named by a row id).

Each row is a Catch2 TEST_CASE whose name starts with its id ("lib.<module>.<entry>.<case>: ...") and which is
preceded by comment lines:
    // input: <the bad input, in words>
    // entry: <the entry point as written in the table>   (optional; default: the id's third part)
    // outcome: <the documented result>                     (optional; default: the message the test asserts)
Without an `outcome:` line the outcome is the first string the test compares with outcome(...) or
invalid_input_message(...): "invalid_input: <message>" becomes `invalid_input`: "<message>".
Usage: scripts/reliability_rows.py [--check]   (--check: fail when docs/reliability.md is not up to date)
"""
import pathlib
import re
import sys

root = pathlib.Path(__file__).resolve().parent.parent
doc = root / "docs" / "reliability.md"
rows = []
# The rows' own files first, then any other test that names a row (a regression test kept beside its component).
row_files = sorted((root / "tests" / "reliability").glob("*_rows_test.cpp"))
row_files += sorted(p for p in (root / "tests").rglob("*_test.cpp")
                    if p not in row_files and "fixtures" not in p.parts and 'TEST_CASE("lib.' in p.read_text())
for path in row_files:
    text = path.read_text()
    for m in re.finditer(r'((?://[^\n]*\n)*)TEST_CASE\("(lib\.[A-Za-z0-9_.-]+): ', text):
        comments, row_id = m.group(1), m.group(2)
        fields = {}
        key = None
        for line in comments.splitlines():  # a field may continue on the next comment lines (clang-format wraps)
            f = re.match(r"// (input|entry|outcome): (.*)", line)
            if f:
                key = f.group(1)
                fields[key] = f.group(2).strip()
            elif key and line.startswith("// ") and not line.startswith("// ----"):
                fields[key] += " " + line[3:].strip()
            else:
                key = None
        body = text[m.end():]
        nxt = body.find("\nTEST_CASE(")
        body = body if nxt < 0 else body[:nxt]
        outcome = fields.get("outcome")
        if outcome is None:
            s = re.search(r'==\s*((?:"(?:[^"\\]|\\.)*"\s*)+)', body)
            if not s:
                sys.exit(f"{path.name}: {row_id}: no `// outcome:` and no asserted message")
            pieces = re.findall(r'"((?:[^"\\]|\\.)*)"', s.group(1))  # adjacent literals, as clang-format splits them
            message = "".join(pieces).replace('\\"', '"').replace("\\\\", "\\")
            kind = "invalid_input"
            for prefix in ("invalid_input", "limit_exceeded"):
                if message.startswith(prefix + ": "):
                    kind, message = prefix, message[len(prefix) + 2:]
            outcome = f'`{kind}`: "{message}"'
        entry = fields.get("entry", "`" + row_id.split(".")[2] + "`")
        if "input" not in fields:
            sys.exit(f"{path.name}: {row_id}: no `// input:` line")
        cell = lambda s: s.replace("|", "\\|")
        rows.append(f"| `{row_id}` | {cell(entry)} | {cell(fields['input'])} | {cell(outcome)} |")

text = doc.read_text()
start = text.index("## The library")
table = text.index("| id |", start)
end = text.index("\n## ", table)
body_start = text.index("|---|", table)
body_start = text.index("\n", body_start) + 1
new = text[:body_start] + "\n".join(rows) + "\n" + text[end:]
if "--check" in sys.argv:
    if new != text:
        sys.exit("docs/reliability.md: the library table is not what scripts/reliability_rows.py writes")
else:
    doc.write_text(new)
    print(f"docs/reliability.md: {len(rows)} library rows")
