#!/usr/bin/env python3
"""Lists the C++ functions longer than a limit (default 100 lines) below the given folders.

A function counts from the first line of its declaration (template line included) to its
closing brace. A long function is allowed when the comment block just above it contains
`long-function:` followed by a reason (why it is better read in one piece). Exit code 1 when a
function is over the limit without such a reason, 0 otherwise; `--list` prints every function
with its length, longest first.

The scan is textual: comments, string and character literals (raw strings included) and
preprocessor lines are blanked; a brace at namespace, class or struct level opens a function
body when the text before it ends like a declarator (`)` then qualifiers, a trailing return type
or a constructor's initialiser list). Lambdas and local classes count as part of the function
they stand in.

Usage: scripts/long_functions.py [--limit N] [--list] DIR_OR_FILE...
"""
import argparse
import os
import re
import sys

MARKER = "long-function:"
EXTENSIONS = (".cpp", ".hpp", ".h", ".cc")


def blank(text):
    """The text with comments, literals and preprocessor lines replaced by spaces (newlines kept)."""
    out = []
    i, n = 0, len(text)
    line_start = True
    while i < n:
        c = text[i]
        if line_start and c == "#":  # preprocessor line (with its continuations)
            while i < n and text[i] != "\n":
                if text[i] == "\\" and i + 1 < n and text[i + 1] == "\n":
                    out.append(" \n")
                    i += 2
                    continue
                out.append(" ")
                i += 1
            continue
        if c == "\n":
            out.append("\n")
            line_start = True
            i += 1
            continue
        if c in " \t":
            out.append(c)
            i += 1
            continue
        line_start = False
        if text.startswith("//", i):
            while i < n and text[i] != "\n":
                out.append(" ")
                i += 1
            continue
        if text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
            continue
        m = re.match(r'(?:u8|u|U|L)?R"([^()\\ ]{0,16})\(', text[i:i + 24])
        if m and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            end = text.find(")" + m.group(1) + '"', i + m.end())
            end = n if end < 0 else end + len(m.group(1)) + 2
            out.append('"' + re.sub(r"[^\n]", " ", text[i + 1:end - 1]) + '"')
            i = end
            continue
        if c in "\"'":
            if c == "'" and i > 0 and text[i - 1].isalnum():  # digit separator 1'000
                out.append(" ")
                i += 1
                continue
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            j = min(j + 1, n)
            out.append(c + re.sub(r"[^\n]", " ", text[i + 1:j - 1]) + c)
            i = j
            continue
        out.append(c)
        i += 1
    return "".join(out)


CONTAINER = re.compile(r'\b(namespace|class|struct|union)\b|\bextern\s+"\s*"\s*$')
ENUM = re.compile(r"\benum\b")
QUALIFIERS = r"(?:\s|const|volatile|noexcept(?:\s*\([^()]*\))?|override|final|mutable|&|&&|requires\b.*)*"
DECLARATOR = re.compile(r"\)" + QUALIFIERS + r"(?:->[^;{}()]*)?\s*$", re.S)
INIT_LIST = re.compile(r"\)" + QUALIFIERS + r":(?!:)", re.S)


def is_function_head(head):
    if "(" not in head:
        return False
    if DECLARATOR.search(head):
        return "=" not in head.split("(")[0] or "operator" in head
    # constructor with an initialiser list: `X::X(...) : a_(1), b_{2}`
    return bool(INIT_LIST.search(head)) and head.rstrip().endswith((")", "}"))


def function_name(head):
    h = re.sub(r"\s+", " ", head)
    h = re.sub(r"^\s*template\s*<.*?>\s*", "", h)
    m = re.search(r"(operator\s*[^\s(]+|~?[A-Za-z_][\w:~]*)\s*\(", h)
    return m.group(1) if m else h.strip()[:40]


def first_code_line(raw_lines, blank_text, start_offset):
    """1-based line of the first non-blank character at or after start_offset."""
    m = re.compile(r"\S").search(blank_text, start_offset)
    pos = m.start() if m else start_offset
    return blank_text.count("\n", 0, pos) + 1


def reason_above(raw_lines, line):
    """The `long-function:` reason in the comment block right above 1-based `line`, or None."""
    k = line - 2
    block = []
    while k >= 0:
        s = raw_lines[k].strip()
        if s.startswith(("//", "/*", "*")) or s.endswith("*/"):
            block.append(s)
            k -= 1
            continue
        break
    lines = [re.sub(r"^(/\*+|/{2,}!?|\*+)\s?", "", s) for s in reversed(block)]
    text = " ".join(re.sub(r"\s*\*/$", "", s).strip() for s in lines)
    i = text.find(MARKER)
    if i < 0:
        return None
    reason = re.sub(r"\s+", " ", text[i + len(MARKER):]).strip()
    return reason or None


def functions(path):
    """(name, first line, last line, reason) for every function body in the file."""
    with open(path, encoding="utf-8", errors="replace") as f:
        raw = f.read()
    text = blank(raw)
    raw_lines = raw.split("\n")
    found = []
    stack = []  # "container" or "other" for the open braces at container level
    head_start = 0  # where the text of the current declaration begins
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if c in ";":
            head_start = i + 1
        elif c == "}":
            if stack:
                stack.pop()
            head_start = i + 1
        elif c == "{":
            head = text[head_start:i]
            if ENUM.search(head):
                kind = "other"
            elif CONTAINER.search(head) and not is_function_head(head):
                kind = "container"
            elif is_function_head(head):
                kind = "function"
            elif re.search(r"[\w>\]]\s*$", head) and not head.strip().endswith(")"):
                kind = "init"  # brace initialiser inside a declaration or an initialiser list
            else:
                kind = "other"
            if kind in ("function", "other", "init"):
                depth, j = 1, i + 1
                while j < n and depth:
                    if text[j] == "{":
                        depth += 1
                    elif text[j] == "}":
                        depth -= 1
                    j += 1
                if kind == "init":
                    i = j  # stays part of the declaration's text
                    continue
                if kind == "function":
                    first = first_code_line(raw_lines, text, head_start)
                    last = text.count("\n", 0, j - 1) + 1
                    found.append((function_name(head), first, last, reason_above(raw_lines, first)))
                i = j
                head_start = j
                continue
            stack.append(kind)
            head_start = i + 1
        elif c == ":" and text.startswith(("public:", "private:", "protected:"), max(0, i - 9)):
            head_start = i + 1
        i += 1
    return found


def sources(paths):
    for p in paths:
        if os.path.isfile(p):
            yield p
            continue
        for root, dirs, files in os.walk(p):
            dirs.sort()
            for name in sorted(files):
                if name.endswith(EXTENSIONS):
                    yield os.path.join(root, name)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("paths", nargs="+")
    ap.add_argument("--limit", type=int, default=100)
    ap.add_argument("--list", action="store_true", help="print every function, longest first")
    args = ap.parse_args()
    rows = []
    for path in sources(args.paths):
        for name, first, last, reason in functions(path):
            rows.append((last - first + 1, path, first, name, reason))
    rows.sort(key=lambda r: (-r[0], r[1], r[2]))
    bad = [r for r in rows if r[0] > args.limit and not r[4]]
    allowed = [r for r in rows if r[0] > args.limit and r[4]]
    if args.list:
        for length, path, first, name, reason in rows:
            print(f"{length:5d} {path}:{first} {name}" + (f"  [{MARKER} {reason}]" if reason else ""))
    for length, path, first, name, reason in allowed:
        print(f"allowed: {path}:{first} {name}: {length} lines ({MARKER} {reason})")
    for length, path, first, name, _ in bad:
        print(f"{path}:{first}: {name} is {length} lines (over {args.limit}, and no `{MARKER} reason` "
              f"in the comment above it)")
    print(f"{len(rows)} functions read, {len(bad)} over {args.limit} lines without a reason, "
          f"{len(allowed)} with one")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
