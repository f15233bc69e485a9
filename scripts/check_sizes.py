#!/usr/bin/env python3
"""Checks the size rules of docs/architecture.md: no function in src/ over 100 lines, no file over
800 lines (src/pddl/parser.cpp excepted: one grammar in small functions).

usage: scripts/check_sizes.py [SRC_DIR]   (exit 1 and a list when a rule is broken)

A function is a brace block opened at namespace depth by a line that looks like a definition
(a name followed by parentheses, not a class, struct, enum, namespace or lambda assignment);
its length counts from its first line to its closing brace."""
import pathlib
import re
import sys

MAX_FUNCTION = 100
MAX_FILE = 800
FILE_EXCEPTIONS = {"pddl/parser.cpp"}
NOT_FUNCTION = re.compile(r"^\s*(namespace|class|struct|enum|union|extern)\b|=\s*(\[|\{)|^\s*(if|for|while|switch)\b")


def strip(line):
    line = re.sub(r'"(\\.|[^"\\])*"', '""', line)
    line = re.sub(r"'(\\.|[^'\\])*'", "''", line)
    return line.split("//")[0]


def functions(path):
    lines = path.read_text(encoding="utf-8").splitlines()
    depth = 0  # braces that are not function bodies (namespaces, classes)
    stack = []  # per open brace: (is_function, start line)
    head = ""
    start = 0
    for i, raw in enumerate(lines, 1):
        line = strip(raw)
        if not head.strip():
            start = i
        head += " " + line
        for ch in line:
            if ch == "{":
                inside = any(f for f, _ in stack)
                is_fn = not inside and "(" in head and not NOT_FUNCTION.search(head.strip())
                stack.append((is_fn, start))
                head = ""
            elif ch == "}":
                if stack:
                    is_fn, s = stack.pop()
                    if is_fn:
                        yield s, i
                head = ""
            elif ch == ";" and not any(f for f, _ in stack):
                head = ""
        if stack and any(f for f, _ in stack):
            head = ""


def main():
    src = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).parent.parent / "src")
    problems = []
    for path in sorted(list(src.rglob("*.cpp")) + list(src.rglob("*.hpp"))):
        rel = path.relative_to(src).as_posix()
        count = len(path.read_text(encoding="utf-8").splitlines())
        if count > MAX_FILE and rel not in FILE_EXCEPTIONS:
            problems.append(f"src/{rel}: {count} lines (at most {MAX_FILE})")
        for s, e in functions(path):
            if e - s + 1 > MAX_FUNCTION:
                problems.append(f"src/{rel}:{s}: a function of {e - s + 1} lines (at most {MAX_FUNCTION})")
    for p in problems:
        print(p)
    if problems:
        return 1
    print(f"sizes ok: every function of {src} within {MAX_FUNCTION} lines, every file within {MAX_FILE}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
