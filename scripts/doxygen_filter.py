#!/usr/bin/env python3
"""Doxygen's input filter for JetDDP's headers (docs/api/Doxyfile.in).

Our headers document themselves in plain // comments (the style guide: a header comment with
the maths, dimensions and a usage example, a comment on each public name). This filter shows
those comments to Doxygen as documentation, leaving the files as they are:
  - the header comment (the // block the file starts with) becomes the file's documentation;
  - a // block right above a declaration becomes that declaration's;
  - a trailing // comment after a member (`int knots = 0;  // the horizon`) becomes the
    member's (///<);
and nothing else changes, so line numbers are the file's own. The comments' text is plain text,
not Doxygen markup: its \, @, #, ::, --, ", <, > and & are escaped (a comment's "#include",
"<inertial>" or "--T" stays what it says), and its indented runs (usage examples, formulas)
are shown as code, verbatim.

    doxygen_filter.py FILE   -> the filtered text on stdout
"""
import re
import sys


def plain(text):
    """Comment text as Doxygen shows it verbatim."""
    for char, escaped in (("\\", "\\\\"), ("@", "\\@"), ("#", "\\#"), ("::", "\\::"),
                          ("--", "\\--"), ('"', '\\"'), ("&", "&amp;"), ("<", "&lt;"),
                          (">", "&gt;")):
        text = text.replace(char, escaped)
    return text


TRAILING = re.compile(r"^(\s*[^/\s].*?[;,{])(\s+)//\s?(.*)$")
CLOSING = re.compile(r"^\s*[}\])]+;?\s*//")


def is_code(text):
    """A comment line of a usage example or a formula: indented past the text's one space."""
    return text.startswith("   ") and text.strip() != ""


def comment_lines(texts):
    """The /// lines of one comment block (the texts after //): plain text escaped, the
    indented runs (examples, formulas) as verbatim code, on the same lines as before."""
    out = []
    for i, text in enumerate(texts):
        code = is_code(text)
        before = i > 0 and is_code(texts[i - 1])
        after = i + 1 < len(texts) and is_code(texts[i + 1])
        line = text if code else plain(text)
        if code and not before:
            line = "\\code " + line[1:] if not out else line
            if out:
                out[-1] += " \\code"
        if code and not after:
            line += " \\endcode"
        out.append(line)
    return ["///" + line for line in out]


def filtered(lines):
    out = []
    block, indent = [], ""
    for line in lines + [""]:
        stripped = line.strip()
        if stripped.startswith("//") and not stripped.startswith("///"):
            if not block:
                indent = line[:len(line) - len(line.lstrip())]
            block.append(stripped[2:])
            continue
        if block:
            texts = comment_lines(block)
            if not out and not indent:  # the header comment: the file's documentation
                texts[0] += " \\file"  # at the end: \file's argument would be a file name
            out += [indent + t for t in texts]
            block = []
        if CLOSING.match(line):
            out.append(line)
            continue
        m = TRAILING.match(line)
        if m and not stripped.startswith("#"):
            out.append(m.group(1) + m.group(2) + "///< " + plain(m.group(3)))
        else:
            out.append(line)
    return out[:len(lines)]


if __name__ == "__main__":
    with open(sys.argv[1], encoding="utf-8") as f:
        text = f.read().split("\n")
    sys.stdout.write("\n".join(filtered(text)))
