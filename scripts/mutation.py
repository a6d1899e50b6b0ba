#!/usr/bin/python3
"""Mutation testing of cairn's headers: does the test suite notice a small change to the code?

For every header named on the command line this script generates single-point mutants with regular-expression
rules in the spirit of universalmutator's C++ rules (Groce et al., "An extensible, regular-expression-based tool
for multi-language mutant generation", ICSE 2018), builds the tests that cover the header (found in
scripts/mutation_targets.txt) against each mutant, runs them with a time limit and reports the kill rate and the
surviving mutants. Python 3 standard library only.

Operators (applied to code only: comments, string and character literals, preprocessor lines and static_assert
declarations are left alone; mutants whose text is identical are tried once):
  ror   relational operator replacement: < <= > >= each to its boundary twin, its negation and its mirror
        (< to <=, >=, >), == <-> !=
  aor   arithmetic: + <-> -, * <-> /, and the compound forms += -= *= /=
  lcr   logical connector: && <-> ||
  inc   ++ <-> --
  crp   constants: 0 -> 1, 1 -> 0 and 2, other integers n -> n + 1 and n - 1, floating literals x -> 0 or 1
        (0.0 -> 1.0, 1.0 -> 0.0 and 2.0)
  bool  true <-> false
  sdl   deletion of a simple statement (an assignment, an increment or a call alone on its line)
  neg   negation of the condition of an if or a while: if (c) -> if (!(c))
  minmax std::min <-> std::max

Each mutant is built and run in a build directory of its own (default build/mutation, Debug, ccache when
present). By default the mutant is written into the header in place and the header is restored afterwards -
always: on success, on failure, on Ctrl-C or SIGTERM (a copy is kept in the build directory and put back on the
next start if a run was killed without a chance to clean up). With --overlay the header itself is never touched:
the mutant goes to an overlay include directory searched before include/ (only for map rows that list sources).

Outcomes: killed (a test failed or the time limit was hit), survived (the tests passed), not compiled (the mutant
does not build: reported separately, not counted as killed). Score = killed / (killed + survived).

Usage: scripts/mutation.sh [options] include/cairn/core/random.hpp include/cairn/roc/*.hpp
       scripts/mutation.py --list FILE   (print the mutants without building anything)
"""

import argparse
import bisect
import datetime
import fnmatch
import hashlib
import json
import os
import re
import shlex
import shutil
import signal
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


# --------------------------------------------------------------------------------------------------------------
# Masking: the positions that are code (not comments, literals, preprocessor lines or static_asserts).


def mask_code(text):
    """Returns `text` with every character that is not code replaced by a space (newlines kept)."""
    out = list(text)
    i, n = 0, len(text)

    def blank(a, b):
        for k in range(a, b):
            if out[k] != "\n":
                out[k] = " "

    line_start = True
    while i < n:
        c = text[i]
        if line_start and c in " \t":
            i += 1
            continue
        if line_start and c == "#":  # preprocessor line, with continuations
            j = i
            while j < n:
                e = text.find("\n", j)
                if e < 0:
                    e = n
                if e > 0 and text[e - 1] == "\\":
                    j = e + 1
                    continue
                break
            blank(i, e)
            i = e
            continue
        line_start = False
        if text.startswith("//", i):
            e = text.find("\n", i)
            e = n if e < 0 else e
            blank(i, e)
            i = e
            continue
        if text.startswith("/*", i):
            e = text.find("*/", i + 2)
            e = n if e < 0 else e + 2
            blank(i, e)
            i = e
            continue
        m = re.match(r'(?:u8|u|U|L)?R"([^(\s]*)\(', text[i:i + 40])
        if m and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            end = text.find(")" + m.group(1) + '"', i + m.end())
            e = n if end < 0 else end + len(m.group(1)) + 2
            blank(i, e)
            i = e
            continue
        if c == '"' or (c == "'" and not (i > 0 and text[i - 1].isalnum() and i + 1 < n and text[i + 1].isalnum())):
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            blank(i, min(j + 1, n))
            i = j + 1
            continue
        if c == "\n":
            line_start = True
        i += 1
    masked = "".join(out)
    # static_assert(...); declarations
    for m in re.finditer(r"\bstatic_assert\s*\(", masked):
        close = matching_paren(masked, m.end() - 1)
        if close is not None:
            blank(m.start(), close + 1)
    return "".join(out)


def matching_paren(text, open_index):
    depth = 0
    for k in range(open_index, len(text)):
        if text[k] == "(":
            depth += 1
        elif text[k] == ")":
            depth -= 1
            if depth == 0:
                return k
    return None


# --------------------------------------------------------------------------------------------------------------
# Mutant generation.

RELATIONAL = {
    "<": ["<=", ">=", ">"],
    "<=": ["<", ">", ">="],
    ">": [">=", "<=", "<"],
    ">=": [">", "<", "<="],
    "==": ["!="],
    "!=": ["=="],
}
ARITHMETIC = {"+": ["-"], "-": ["+"], "*": ["/"], "/": ["*"], "+=": ["-="], "-=": ["+="], "*=": ["/="], "/=": ["*="]}


def simple_replacements(masked):
    """(start, end, replacement, operator) for the token-level operators."""
    found = []
    # Binary operators are written with a space on each side (clang-format); template brackets, pointers,
    # references and unary signs are not.
    for m in re.finditer(r"(?<= )(<=|>=|==|!=|<|>)(?= )", masked):
        for r in RELATIONAL[m.group(1)]:
            found.append((m.start(), m.end(), r, "ror"))
    for m in re.finditer(r"(?<= )(\+=|-=|\*=|/=|\+|-|\*|/)(?= )", masked):
        for r in ARITHMETIC[m.group(1)]:
            found.append((m.start(), m.end(), r, "aor"))
    for m in re.finditer(r"(?<= )(&&|\|\|)(?= )", masked):
        found.append((m.start(), m.end(), "||" if m.group(1) == "&&" else "&&", "lcr"))
    for m in re.finditer(r"\+\+|--", masked):
        found.append((m.start(), m.end(), "--" if m.group(0) == "++" else "++", "inc"))
    for m in re.finditer(r"\b(true|false)\b", masked):
        found.append((m.start(), m.end(), "false" if m.group(1) == "true" else "true", "bool"))
    for m in re.finditer(r"\bstd::(min|max)\b", masked):
        found.append((m.start(), m.end(), "std::max" if m.group(1) == "min" else "std::min", "minmax"))
    # Numeric literals not part of an identifier.
    number = re.compile(
        r"(?<![\w.'])(0[xX][0-9a-fA-F']+|(?:\d[\d']*\.\d*|\.\d+|\d[\d']*)(?:[eE][-+]?\d+)?)([uUlLfF]*)(?![\w.'])")
    for m in number.finditer(masked):
        digits, suffix = m.group(1), m.group(2)
        start, end = m.start(1), m.end(1)
        if digits.lower().startswith("0x"):
            if "p" in digits.lower():
                continue
            value = int(digits.replace("'", ""), 16)
            found.append((start, end, hex(value + 1), "crp"))
            continue
        if any(ch in digits for ch in ".eE"):
            value = float(digits.replace("'", ""))
            if value == 0.0:
                choices = ["1.0"]
            elif value == 1.0:
                choices = ["0.0", "2.0"]
            else:
                choices = ["0.0", "1.0"]
            for r in choices:
                found.append((start, end, r, "crp"))
            continue
        value = int(digits.replace("'", ""))
        if value == 0:
            choices = [1]
        elif value == 1:
            choices = [0, 2]
        else:
            choices = [value + 1, value - 1]
        for r in choices:
            found.append((start, end, str(r), "crp"))
    return found


STATEMENT_FORMS = [
    re.compile(r"(?:\+\+|--)[\w.\[\]>-]+;"),  # ++x;
    re.compile(r"[\w.\[\]()>*-]+?(?:\+\+|--);"),  # x++;
    re.compile(r"\*?[\w.:\[\]>()-]+\s*(?:[-+*/%|&^]|<<|>>)?=\s*[^=].*;"),  # x = …;  x[i] += …;
    re.compile(r"(?!return\b|throw\b|delete\b)[\w.:>-]+(?:<[\w:, ]*>)?\(.*\);"),  # f(…);  a.b(…);
]


def statement_deletions(masked):
    """Deletes a simple statement alone on its line (the previous code line ended a statement or a block)."""
    found = []
    offset = 0
    previous = ";"
    for line in masked.split("\n"):
        s = line.strip()
        if s:
            if previous[-1] in ";{}" and any(f.fullmatch(s) for f in STATEMENT_FORMS) and balanced(s):
                start = offset + line.index(s)
                found.append((start, start + len(s), "", "sdl"))
            previous = s
        offset += len(line) + 1
    return found


def balanced(s):
    depth = 0
    for ch in s:
        depth += {"(": 1, ")": -1}.get(ch, 0)
        if depth < 0:
            return False
    return depth == 0


def condition_negations(masked):
    found = []
    for m in re.finditer(r"\b(if|while)\s*\(", masked):
        open_index = m.end() - 1
        close = matching_paren(masked, open_index)
        if close is None:
            continue
        found.append((open_index, close + 1, None, "neg"))
    return found


def generate(path):
    text = open(path, encoding="utf-8").read()
    masked = mask_code(text)
    edits = simple_replacements(masked) + statement_deletions(masked) + condition_negations(masked)
    line_starts = [0] + [i + 1 for i, ch in enumerate(text) if ch == "\n"]
    mutants = []
    seen = {hashlib.sha1(text.encode()).hexdigest()}
    for start, end, replacement, operator in sorted(edits, key=lambda e: (e[0], e[1], e[3], str(e[2]))):
        if replacement is None:  # negation: keep the inner text as written
            replacement = "(!" + text[start:end] + ")"
        mutated = text[:start] + replacement + text[end:]
        digest = hashlib.sha1(mutated.encode()).hexdigest()
        if digest in seen:
            continue
        seen.add(digest)
        line = bisect.bisect_right(line_starts, start)
        line_end = mutated.find("\n", line_starts[line - 1])
        mutants.append({
            "id": len(mutants) + 1,
            "operator": operator,
            "line": line,
            "original": text[line_starts[line - 1]:text.find("\n", start) if text.find("\n", start) >= 0 else None],
            "mutated": mutated[line_starts[line - 1]:line_end if line_end >= 0 else None],
            "text": mutated,
        })
    return text, mutants


# --------------------------------------------------------------------------------------------------------------
# The map: header glob -> how to test it.


def read_map(path):
    rows = []
    for raw in open(path, encoding="utf-8"):
        line = raw.split("#", 1)[0].strip() if not raw.lstrip().startswith("#") else ""
        if not line:
            continue
        fields = [f.strip() for f in line.split("|")]
        while len(fields) < 5:
            fields.append("")
        glob, targets, ctest, sources, catch_filter = fields[:5]
        rows.append({"glob": glob, "targets": targets.split(), "ctest": ctest, "sources": sources.split(),
                     "filter": catch_filter})
    return rows


def find_row(rows, header):
    for row in rows:
        if fnmatch.fnmatch(header, row["glob"]):
            return row
    return None


# --------------------------------------------------------------------------------------------------------------
# Building and running.


class Runner:
    def __init__(self, args):
        self.args = args
        self.build = os.path.join(ROOT, args.build_dir)
        self.launcher = shutil.which("ccache")
        self.overlay = os.path.join(self.build, "overlay")
        self.commands = None
        self.live = set()  # child processes running now: stopped on an interruption, whichever thread started them

    def start(self, argv, **kwargs):
        p = subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, **kwargs)
        self.live.add(p)
        return p

    def finish(self, p, timeout=None):
        try:
            return p.wait(timeout=timeout)
        finally:
            if p.poll() is None:
                p.kill()
                p.wait()
            self.live.discard(p)

    def stop_all(self):
        for p in list(self.live):
            if p.poll() is None:
                p.kill()

    def log(self, *parts):
        print(*parts, flush=True)

    def configure(self):
        if not os.path.exists(os.path.join(self.build, "CMakeCache.txt")):
            cmd = ["cmake", "-S", ROOT, "-B", self.build, "-DCMAKE_BUILD_TYPE=Debug", "-DCAIRN_BUILD_TESTS=ON",
                   "-DCAIRN_BUILD_EXAMPLES=OFF", "-DCAIRN_BUILD_BENCHMARKS=OFF", "-DCMAKE_EXPORT_COMPILE_COMMANDS=ON"]
            if self.launcher:
                cmd.append("-DCMAKE_CXX_COMPILER_LAUNCHER=" + self.launcher)
            subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
        subprocess.run(["cmake", "--build", self.build, "--target", "cairn_test_support", "-j", str(self.args.jobs)],
                       check=True, stdout=subprocess.DEVNULL)
        with open(os.path.join(self.build, "compile_commands.json"), encoding="utf-8") as f:
            self.commands = {os.path.realpath(e["file"]): e for e in json.load(f)}

    def precompiled_header(self, argv, cwd):
        """A precompiled header of Catch2 and Eigen for these flags (built once): a mutant then costs little more
        than the compilation of the header under test and the tests themselves."""
        flags = [a for i, a in enumerate(argv[1:], 1)
                 if a not in ("-c", "-o") and argv[i - 1] not in ("-c", "-o") and not a.startswith("-I" + self.overlay)]
        key = hashlib.sha1("\0".join(flags).encode()).hexdigest()[:16]
        directory = os.path.join(self.build, "pch", key)
        header = os.path.join(directory, "cairn_mutation_pch.hpp")
        if not os.path.exists(header + ".gch"):
            os.makedirs(directory, exist_ok=True)
            with open(header, "w", encoding="utf-8") as f:
                f.write('#include "support/catch.hpp"\n#include <Eigen/Dense>\n')
            r = subprocess.run([argv[0]] + flags + ["-x", "c++-header", header, "-o", header + ".gch"], cwd=cwd,
                               stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
            if r.returncode != 0:
                self.log("mutation: no precompiled header (%s); compiling without" % r.stderr.decode()[:200])
                with open(header, "w", encoding="utf-8") as f:
                    f.write("")
        return header

    # Rows with sources: compile only those test files, link them with the test main, run the executable.
    def build_sources(self, row, tag, overlay):
        out_dir = os.path.join(self.build, "mutants", tag)
        os.makedirs(out_dir, exist_ok=True)
        procs, objects = [], []
        try:
            for source in row["sources"]:
                entry = self.commands.get(os.path.realpath(os.path.join(ROOT, source)))
                if entry is None:
                    raise SystemExit("mutation: %s is in no test target of %s" % (source, self.build))
                argv = shlex.split(entry["command"])
                if os.path.basename(argv[0]) == "ccache":
                    argv = argv[1:]
                obj = os.path.join(out_dir, os.path.basename(source) + ".o")
                argv[argv.index("-o") + 1] = obj
                if overlay:
                    include = "-I" + os.path.join(ROOT, "include")
                    argv.insert(argv.index(include), "-I" + overlay)
                if not self.args.debug_info:  # -O0 without -g: the same code, compiled faster
                    argv = [a for a in argv if a not in ("-g", "-g3", "-ggdb")]
                if not self.args.no_pch:
                    argv[1:1] = ["-include", self.precompiled_header(argv, entry["directory"]), "-Winvalid-pch"]
                objects.append(obj)
                procs.append(self.start(argv, cwd=entry["directory"]))
                while sum(p.poll() is None for p in procs) >= self.args.jobs:
                    time.sleep(0.05)
            ok = True
            for p in procs:
                ok = self.finish(p) == 0 and ok
        finally:  # interrupted: stop the compilers too (they would write into the next run's objects)
            for p in procs:
                if p.poll() is None:
                    self.finish(p, 0)
        if not ok:
            return None
        exe = os.path.join(out_dir, "tests")
        target_dir = os.path.join(self.build, "tests")
        support = os.path.join(target_dir, "libcairn_test_support.a")
        cxx = shlex.split(next(iter(self.commands.values()))["command"])[0]
        link = [cxx] + objects + ["-o", exe, support, "-pthread"]
        return exe if self.finish(self.start(link)) == 0 else None

    def run_sources(self, exe, row, timeout):
        # --abort: the first failing assertion ends the run (a mutant is killed, and need not run to its end).
        argv = [exe, "--order", "lex", "--abort"] + ([row["filter"]] if row["filter"] else [])
        try:
            return "survived" if self.finish(self.start(argv, cwd=self.build), timeout) == 0 else "killed"
        except subprocess.TimeoutExpired:
            return "timeout"

    # Rows without sources: the CMake test targets and ctest.
    def build_targets(self, row):
        r = subprocess.run(["cmake", "--build", self.build, "--target"] + row["targets"] + ["-j", str(self.args.jobs)],
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        return r.returncode == 0

    def run_ctest(self, row, timeout):
        try:
            r = subprocess.run(["ctest", "--test-dir", self.build, "-R", row["ctest"], "--timeout", str(int(timeout)),
                                "--stop-on-failure"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                               timeout=timeout * 2 + 30)
            return "survived" if r.returncode == 0 else "killed"
        except subprocess.TimeoutExpired:
            return "timeout"

    def build_and_run(self, row, timeout, tag, overlay=None):
        if row["sources"]:
            exe = self.build_sources(row, tag, overlay)
            return "not compiled" if exe is None else self.run_sources(exe, row, timeout)
        if not self.build_targets(row):
            return "not compiled"
        return self.run_ctest(row, timeout)


class Restorer:
    """Puts a mutated header back, whatever happens (signals become exceptions; a copy survives a SIGKILL)."""

    def __init__(self, build):
        self.directory = build
        self.pending = os.path.join(build, "mutation-pending-%d.json" % os.getpid())
        self.path = None
        self.text = None

    def recover(self):
        """Restores the headers of runs that died without restoring them (their process no longer exists)."""
        if not os.path.isdir(self.directory):
            return
        for name in sorted(os.listdir(self.directory)):
            m = re.fullmatch(r"mutation-pending-(\d+)\.json", name)
            if not m or process_alive(int(m.group(1))):
                continue
            saved_path = os.path.join(self.directory, name)
            with open(saved_path, encoding="utf-8") as f:
                saved = json.load(f)
            with open(saved["path"], "w", encoding="utf-8") as f:
                f.write(saved["text"])
            os.remove(saved_path)
            print("mutation: restored %s from an interrupted run" % saved["path"], flush=True)

    def write(self, path, original, mutated):
        os.makedirs(os.path.dirname(self.pending), exist_ok=True)
        with open(self.pending, "w", encoding="utf-8") as f:
            json.dump({"path": path, "text": original}, f)
        self.path, self.text = path, original
        with open(path, "w", encoding="utf-8") as f:
            f.write(mutated)

    def restore(self):
        if self.path is not None:
            with open(self.path, "w", encoding="utf-8") as f:
                f.write(self.text)
            self.path = None
            if os.path.exists(self.pending):
                os.remove(self.pending)


def process_alive(pid):
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def describe(m):
    """The mutated line, or for a deleted statement the line that was deleted."""
    if m["operator"] == "sdl":
        return "deleted: " + m["original"].strip()
    return m["mutated"].strip()


def print_table(summary):
    print("| header | mutants | not compiled | killed (of which time-outs) | survived | score |")
    print("|---|---|---|---|---|---|")
    for rel, total, counts, score, _ in summary:
        print("| %s | %d | %d | %d (%d) | %d | %.1f %% |" % (rel, total, counts["not compiled"],
                                                          counts["killed"] + counts["timeout"], counts["timeout"],
                                                          counts["survived"], score))


def report(files):
    merged = {}
    for name in files:
        with open(name, encoding="utf-8") as f:
            for r in json.load(f):
                merged[(r["file"], r["line"], r["operator"], r["mutated"])] = r
    summary = []
    for rel in sorted({k[0] for k in merged}):
        rs = [r for k, r in sorted(merged.items(), key=lambda kv: kv[0][1]) if k[0] == rel]
        counts = {"killed": 0, "timeout": 0, "survived": 0, "not compiled": 0}
        for r in rs:
            counts[r["outcome"]] += 1
        killed = counts["killed"] + counts["timeout"]
        tried = killed + counts["survived"]
        survivors = [{"line": r["line"], "operator": r["operator"], "mutated": r["mutated"], "original": r["original"]}
                     for r in rs if r["outcome"] == "survived"]
        summary.append((rel, len(rs), counts, 100.0 * killed / tried if tried else float("nan"), survivors))
    print_table(summary)
    for rel, _, _, _, survivors in summary:
        for m in survivors:
            print("survived: %s:%d [%s] %s" % (rel, m["line"], m["operator"], describe(m)))
    return 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("files", nargs="*", help="headers to mutate (paths from the repository root)")
    parser.add_argument("--report", nargs="+", metavar="JSON", default=None,
                        help="print the table of earlier runs' --json files (a later file's outcome for the same "
                             "mutant replaces an earlier one: a run resumed with --lines) and exit")
    parser.add_argument("--map", default=os.path.join(ROOT, "scripts", "mutation_targets.txt"))
    parser.add_argument("--build-dir", default=os.path.join("build", "mutation"))
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--timeout", type=float, default=60.0, help="seconds per test run (at least 10x the baseline)")
    parser.add_argument("--overlay", action="store_true",
                        help="never write into include/: mutants go to an overlay include directory")
    parser.add_argument("--workers", type=int, default=1,
                        help="mutants built and run at the same time (only with --overlay)")
    parser.add_argument("--no-pch", action="store_true", help="do not precompile Catch2 and Eigen")
    parser.add_argument("--debug-info", action="store_true", help="keep -g when compiling mutants (slower)")
    parser.add_argument("--list", action="store_true", help="print the mutants and exit")
    parser.add_argument("--operators", default="", help="comma-separated subset of the operators")
    parser.add_argument("--lines", default="", help="only mutants on lines A-B")
    parser.add_argument("--json", default="", help="write every mutant's outcome to this file")
    args = parser.parse_args()

    if args.report:
        return report(args.report)
    if not args.files:
        parser.error("name at least one header")
    rows = read_map(args.map)
    runner = Runner(args)
    restorer = Restorer(runner.build)
    restorer.recover()

    def on_signal(signum, frame):
        raise KeyboardInterrupt("signal %d" % signum)

    for s in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
        signal.signal(s, on_signal)

    plan = []
    for file in args.files:
        rel = os.path.relpath(os.path.abspath(file), ROOT)
        text, mutants = generate(os.path.join(ROOT, rel))
        if args.operators:
            wanted = set(args.operators.split(","))
            mutants = [m for m in mutants if m["operator"] in wanted]
        if args.lines:
            a, b = (int(x) for x in args.lines.split("-"))
            mutants = [m for m in mutants if a <= m["line"] <= b]
        row = find_row(rows, rel)
        if row is None and not args.list:
            raise SystemExit("mutation: no row of %s matches %s" % (args.map, rel))
        plan.append((rel, text, mutants, row))

    if args.list:
        for rel, _, mutants, _ in plan:
            for m in mutants:
                print("%s:%d [%s] %s" % (rel, m["line"], m["operator"], describe(m)))
            print("%s: %d mutants" % (rel, len(mutants)))
        return 0

    if args.overlay and any(not row["sources"] for _, _, _, row in plan):
        raise SystemExit("mutation: --overlay needs map rows that list test sources")
    runner.configure()
    summary = []
    all_results = []
    try:
        for rel, text, mutants, row in plan:
            path = os.path.join(ROOT, rel)
            tag = re.sub(r"[^\w]+", "_", rel)
            # Baseline: the unmutated header must build and pass; its run time sets the time limit.
            start = time.time()
            outcome = runner.build_and_run(row, args.timeout * 5, tag)
            if outcome != "survived":
                raise SystemExit("mutation: the tests of %s do not pass unmutated (%s)" % (rel, outcome))
            if row["sources"]:  # time the tests alone: the limit is 10x that, at least --timeout
                exe = runner.build_sources(row, tag, None)
                t0 = time.time()
                runner.run_sources(exe, row, args.timeout * 5)
            else:
                t0 = time.time()
                runner.run_ctest(row, args.timeout * 5)
            timeout = max(args.timeout, 10 * (time.time() - t0))
            runner.log("%s: %d mutants; tests %s; baseline %.0f s; limit %.0f s per run" % (
                rel, len(mutants), " ".join(row["sources"]) or row["ctest"], time.time() - start, timeout))
            counts = {"killed": 0, "timeout": 0, "survived": 0, "not compiled": 0}
            survivors = []
            results = []

            def attempt(m, worker):
                begun = time.time()
                if args.overlay:
                    # An overlay per header and worker: runs on other headers may share the build directory.
                    overlay = os.path.join(runner.overlay, "%s_w%d" % (tag, worker))
                    target = os.path.join(overlay, os.path.relpath(path, os.path.join(ROOT, "include")))
                    os.makedirs(os.path.dirname(target), exist_ok=True)
                    with open(target, "w", encoding="utf-8") as f:
                        f.write(m["text"])
                    try:
                        outcome = runner.build_and_run(row, timeout, "%s_w%d" % (tag, worker), overlay)
                    finally:
                        os.remove(target)
                else:
                    restorer.write(path, text, m["text"])
                    try:
                        outcome = runner.build_and_run(row, timeout, tag)
                    finally:
                        restorer.restore()
                return outcome, time.time() - begun

            def record(m, outcome, seconds):
                counts[outcome] += 1
                if outcome == "survived":
                    survivors.append(m)
                results.append({"file": rel, "line": m["line"], "operator": m["operator"], "outcome": outcome,
                                "mutated": m["mutated"].strip(), "original": m["original"].strip()})
                all_results.append(results[-1])
                runner.log("  %4d/%d %-12s %s:%d [%s] %s  (%.0f s)" % (
                    len(results), len(mutants), outcome, rel, m["line"], m["operator"], describe(m), seconds))
                if args.json:
                    with open(args.json, "w", encoding="utf-8") as f:
                        json.dump(all_results, f, indent=1)

            workers = max(1, args.workers) if args.overlay else 1
            if workers == 1:
                for m in mutants:
                    record(m, *attempt(m, 0))
            else:
                import concurrent.futures
                import queue
                free = queue.Queue()
                for w in range(workers):
                    free.put(w)

                def job(m):
                    w = free.get()
                    try:
                        return attempt(m, w)
                    finally:
                        free.put(w)

                with concurrent.futures.ThreadPoolExecutor(workers) as pool:
                    futures = [pool.submit(job, m) for m in mutants]
                    try:
                        for m, fut in zip(mutants, futures):
                            record(m, *fut.result())
                    except BaseException:  # before the pool waits for its running jobs: stop them
                        for fut in futures:
                            fut.cancel()
                        runner.stop_all()
                        raise
            killed = counts["killed"] + counts["timeout"]
            tried = killed + counts["survived"]
            score = 100.0 * killed / tried if tried else float("nan")
            summary.append((rel, len(mutants), counts, score, survivors))
    except KeyboardInterrupt as e:
        runner.stop_all()
        runner.log("mutation: interrupted (%s); the header is restored" % (e,))
        return 130
    finally:
        restorer.restore()

    print()
    print("Mutation score, %s, %s" % (datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
                                      os.uname().nodename))
    print_table(summary)
    for rel, _, _, _, survivors in summary:
        for m in survivors:
            print("survived: %s:%d [%s] %s" % (rel, m["line"], m["operator"], describe(m)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
