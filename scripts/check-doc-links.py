#!/usr/bin/env python3
"""Fails on dead references in the documentation and in code comments.

Scans docs/**/*.md, the top-level README.md and scenes/**/*.md, and the comments of
the sources under src/, include/, shaders/, apps/, tests/, scripts/, cmake/, tools/ and
.ci/. Reports, one line each as "file:line: problem", and exits 1 when there is any:

  (a) a markdown link [text](target) or image ![alt](target) whose relative target does
      not exist (http(s)://, mailto: and pure #anchors are not checked); for
      "file.md#anchor" the file must exist and have a heading with that anchor;
  (b) a path that names a repository file or folder: it starts with src/ include/
      shaders/ apps/ tests/ scripts/ cmake/ docs/ tools/ scenes/ .ci/, or is a short
      path relative to the page or to shaders/ (lib/bvh.glsl, passes/solve.comp,
      shared/dispatch.h), to docs/ (physics/optics.md) or to src/, and has a file
      extension or ends in '/'. Braces expand (include/huygens/{engine,scene}.hpp), '*'
      globs, SCENE, NAME, SEED and <placeholders> match any name, a trailing ":line" or
      "#section" is allowed, build/... (generated) is not checked;
  (c) any mention of PHYSICS.md, RESAMPLING.md, DESIGN.md or ../shared: those design
      notes live outside the repository, so a user's clone does not have them; what the
      code relies on is stated in docs/. This check reads the whole text of the sources
      (strings too), apart from the test-data uses in ALLOWED_OUTSIDE below;
  (d) a section citation, docs/foo.md "Section title" (also "A", "B" and "A" and "B"
      after one file, and page-relative names such as decisions.md "Scenes" inside
      docs/): the page must exist and have a section of that title, case-insensitive.
      A section is a heading, its title read without a trailing parenthesised note
      ("## Rough glass (`lib/glass.glsl`)" is "Rough glass"), or the bold lead of a
      paragraph or list item ("- **Image size limit**: ...").

Run from anywhere: python3 scripts/check-doc-links.py [--root DIR]. Standard library only.
"""

import argparse
import glob
import itertools
import os
import re
import sys

# Lines that may name ../shared: the test suite reads scenes made outside this repository
# from HUYGENS_SHARED_SCENES_DIR (${PROJECT_SOURCE_DIR}/../shared/scenes) when that folder
# is present and skips those tests otherwise. That is a data location, not a design
# reference, so these lines are allowed: (file, text the line must contain).
ALLOWED_OUTSIDE = [
    # The definition of the data folder.
    ("tests/CMakeLists.txt", "HUYGENS_SHARED_SCENES_DIR="),
    # The skip messages name the folder that is missing.
    ("tests/scene/gltf_loader_test.cpp", "GTEST_SKIP()"),
    ("tests/passes/real_scenes_test.cpp", "GTEST_SKIP()"),
    # This script names them in order to find them.
    ("scripts/check-doc-links.py", ""),
]

MARKDOWN_GLOBS = ["docs/**/*.md", "README.md", "scenes/**/*.md"]
CODE_DIRS = ["src", "include", "shaders", "apps", "tests", "scripts", "cmake", "tools", ".ci"]
C_LIKE = {".cpp", ".hpp", ".h", ".c", ".cc", ".cxx", ".hh", ".glsl", ".comp", ".vert", ".frag"}
HASH_COMMENTS = {".sh", ".py", ".cmake", ".txt"}  # .txt: CMakeLists.txt only (see below)

ROOT_PREFIXES = ("src/", "include/", "shaders/", "apps/", "tests/", "scripts/", "cmake/",
                 "docs/", "tools/", "scenes/", ".ci/")
# Short paths and the folders they may be relative to (besides the citing file's own).
SHORT_PREFIXES = ("lib/", "passes/", "shared/", "physics/", "vk/", "io/", "spectrum/",
                  "metrics/", "support/", "quality/", "references/", "images/", "huygens/")
SHORT_BASES = ("shaders", "docs", "src", "tests", "include", "scenes")
PLACEHOLDERS = re.compile(r"<[^<>/]*>|SCENE|NAME|SEED")
OUTSIDE = re.compile(r"PHYSICS\.md|RESAMPLING\.md|DESIGN\.md|\.\./shared")

PATH_START = re.compile(r"(?<![\w/.$~-])(?:" + "|".join(re.escape(p) for p in ROOT_PREFIXES + SHORT_PREFIXES) + ")")
PATH_CHARS = set("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_./*<>+-")
MD_LINK = re.compile(r"!?\[(?:[^\[\]]|\[[^\[\]]*\])*\]\(\s*<?([^()\s<>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
QUOTED = r"[\"“]([^\"“”\n]{1,120})[\"”]"
CITATION = re.compile(r"(?<![\w/.-])((?:[\w.-]+/)*[\w.-]+\.md)\s+" + QUOTED +
                      r"((?:\s*(?:,|and|or)\s*" + QUOTED + r")*)")
MORE_TITLES = re.compile(QUOTED)


class Text:
    """The scanned text of one file, as blocks of consecutive lines joined by spaces."""

    def __init__(self):
        self.lines = []  # (line number, text)

    def add(self, number, text):
        if text.strip():
            self.lines.append((number, text))

    def blocks(self):
        """(string, [(offset, line number)]) for each run of consecutive lines."""
        for _, run in itertools.groupby(enumerate(self.lines), key=lambda e: e[1][0] - e[0]):
            parts, offsets, pos = [], [], 0
            for _, (number, text) in run:
                offsets.append((pos, number))
                parts.append(text)
                pos += len(text) + 1
            yield " ".join(parts), offsets


def line_at(offsets, pos):
    number = offsets[0][1]
    for start, n in offsets:
        if start > pos:
            break
        number = n
    return number


def c_comments(source):
    """Comment text of C, C++ and GLSL source per line (strings and code blanked)."""
    text = Text()
    i, n, line = 0, len(source), 1
    current = []

    def flush():
        text.add(line, "".join(current))
        current.clear()

    while i < n:
        c = source[i]
        if c == "\n":
            flush()
            line += 1
            i += 1
        elif source.startswith("//", i):
            j = source.find("\n", i)
            j = n if j < 0 else j
            current.append(source[i + 2:j].lstrip("/!"))
            i = j
        elif source.startswith("/*", i):
            i += 2
            while i < n and not source.startswith("*/", i):
                if source[i] == "\n":
                    flush()
                    line += 1
                else:
                    current.append(source[i])
                i += 1
            i += 2
        elif source.startswith('R"', i) and (i == 0 or not (source[i - 1].isalnum() or source[i - 1] == "_")):
            m = re.match(r'R"([^()\\\s]{0,16})\(', source[i:])
            if not m:
                i += 1
                continue
            end = source.find(")" + m.group(1) + '"', i)
            end = n if end < 0 else end + len(m.group(1)) + 2
            line += source.count("\n", i, end)
            i = end
        elif c in "\"'":
            if c == "'" and i > 0 and source[i - 1].isalnum() and source[i + 1:i + 2].isalnum():
                i += 1  # digit separator 1'000
                continue
            i += 1
            while i < n and source[i] != c and source[i] != "\n":
                i += 2 if source[i] == "\\" else 1
            i += 1
        else:
            i += 1
    flush()
    return text


def hash_comments(source):
    """Comment text of shell, Python and CMake source per line."""
    text = Text()
    for number, raw in enumerate(source.split("\n"), 1):
        quote = None
        for k, c in enumerate(raw):
            if quote:
                if c == "\\":
                    continue
                if c == quote:
                    quote = None
            elif c in "\"'":
                quote = c
            elif c == "#" and (k == 0 or raw[k - 1] in " \t;(") and not raw.startswith("#!", k):
                text.add(number, raw[k + 1:])
                break
    return text


def markdown_text(source):
    text, fenced = Text(), []
    inside = False
    for number, raw in enumerate(source.split("\n"), 1):
        if raw.lstrip().startswith("```"):
            inside = not inside
            continue
        text.add(number, raw)
        if inside:
            fenced.append(number)
    return text, set(fenced)


def slug(title):
    return re.sub(r"[^\w\- ]", "", title.strip().lower()).replace(" ", "-")


class Repo:
    def __init__(self, root):
        self.root = root
        self.section_cache = {}

    def exists(self, rel):
        return os.path.exists(os.path.join(self.root, rel))

    def sections(self, rel):
        """Titles (lower case) and anchors of a markdown page."""
        if rel not in self.section_cache:
            titles, anchors, inside = set(), set(), False
            with open(os.path.join(self.root, rel), encoding="utf-8") as f:
                for raw in f:
                    if raw.lstrip().startswith("```"):
                        inside = not inside
                        continue
                    if inside:
                        continue
                    m = re.match(r"#{1,6}\s+(.*?)\s*#*\s*$", raw)
                    if m:
                        title = m.group(1)
                        anchors.add(slug(title))
                        plain = re.sub(r"[`*]", "", title).strip()
                        titles.add(plain.lower())
                        titles.add(re.sub(r"\s*\([^()]*(?:\([^()]*\)[^()]*)*\)$", "", plain).lower())
                        continue
                    m = re.match(r"\s*(?:[-*+]\s+|\d+\.\s+)?\*\*([^*]+)\*\*", raw)
                    if m:
                        titles.add(m.group(1).strip().rstrip(".:").lower())
            self.section_cache[rel] = (titles, anchors)
        return self.section_cache[rel]


def expand_braces(path):
    m = re.search(r"\{([^{}]*)\}", path)
    if not m:
        return [path]
    out = []
    for choice in m.group(1).split(","):
        out.extend(expand_braces(path[:m.start()] + choice + path[m.end():]))
    return out


def path_exists(repo, rel):
    """rel is relative to the repository root; '*' and placeholders glob."""
    pattern = PLACEHOLDERS.sub("*", rel)
    if "*" in pattern:
        return bool(glob.glob(os.path.join(glob.escape(repo.root), pattern)))
    return repo.exists(rel)


def read_path(block, start):
    """The path token that starts at block[start]; commas only inside braces."""
    depth, j = 0, start
    while j < len(block):
        c = block[j]
        if c == "{":
            depth += 1
        elif c == "}":
            if depth == 0:
                break
            depth -= 1
        elif c == ",":
            if depth == 0:
                break
        elif c not in PATH_CHARS:
            break
        j += 1
    token = block[start:j]
    while token and token[-1] in ".-*":
        token = token[:-1]
    if token.count("{") != token.count("}"):
        token = token[:token.find("{")] if "{" in token else token
    if token.endswith(">") and token.count("<") < token.count(">"):
        token = token[:-1]
    return token


def looks_like_file(token):
    for path in expand_braces(token):
        if path.endswith("/"):
            return True
        last = path.rsplit("/", 1)[-1]
        if re.search(r"[^.]\.[A-Za-z0-9_*]+$", last):
            return True
    return False


def check_file(repo, rel, problems):
    full = os.path.join(repo.root, rel)
    try:
        with open(full, encoding="utf-8") as f:
            source = f.read()
    except UnicodeDecodeError:
        return
    ext = os.path.splitext(rel[:-3] if rel.endswith(".in") else rel)[1]  # x.cmake.in: CMake
    is_md = ext == ".md"
    fenced = set()
    if is_md:
        text, fenced = markdown_text(source)
    elif ext in C_LIKE:
        text = c_comments(source)
    elif ext in HASH_COMMENTS or rel.startswith(".ci/"):
        if ext == ".txt" and os.path.basename(rel) != "CMakeLists.txt":
            return
        text = hash_comments(source)
    else:
        return
    here = os.path.dirname(rel)

    def report(number, message):
        problems.add((rel, number, message))

    # (c) design notes outside the repository: the whole file.
    for number, raw in enumerate(source.split("\n"), 1):
        for m in OUTSIDE.finditer(raw):
            if any(rel == f and marker in raw for f, marker in ALLOWED_OUTSIDE):
                continue
            report(number, f"refers to {m.group(0)}, which is outside the repository "
                           "(state it in docs/ and cite the docs page)")

    for block, offsets in text.blocks():
        # (a) markdown links.
        link_targets = []  # spans (b) leaves to (a)
        if is_md:
            for m in MD_LINK.finditer(block):
                link_targets.append(m.span(1))
                number = line_at(offsets, m.start())
                if number in fenced:
                    continue
                target = m.group(1)
                if re.match(r"[a-z][a-z0-9+.-]*:", target) or target.startswith("#"):
                    continue
                target_file, _, anchor = target.partition("#")
                resolved = os.path.normpath(os.path.join(here, target_file))
                if OUTSIDE.search(target):
                    continue  # reported by (c)
                if resolved.startswith("..") or not repo.exists(resolved):
                    report(number, f"link target {target} does not exist")
                elif anchor and resolved.endswith(".md") and anchor not in repo.sections(resolved)[1]:
                    report(number, f"link target {target}: no heading with anchor #{anchor}")

        # (b) paths.
        for m in PATH_START.finditer(block):
            token = read_path(block, m.start())
            if any(a <= m.start() < b for a, b in link_targets):
                continue
            if not looks_like_file(token) or OUTSIDE.search(block[max(0, m.start() - 3):m.start() + 1]):
                continue
            number = line_at(offsets, m.start())
            candidates = expand_braces(token)
            if token.startswith(ROOT_PREFIXES):
                bases = ["", here]
            else:
                bases = [here] + list(SHORT_BASES)
            missing = [c for c in candidates
                       if not any(path_exists(repo, os.path.normpath(os.path.join(b, c)) + ("/" if c.endswith("/") else ""))
                                  for b in bases)]
            if missing:
                report(number, f"{token}: no such file or folder" +
                       (f" ({', '.join(missing)})" if len(candidates) > 1 else ""))

        # (d) section citations.
        for m in CITATION.finditer(block):
            page = m.group(1)
            if OUTSIDE.search(page):
                continue  # reported by (c)
            number = line_at(offsets, m.start())
            titles = [" ".join(t.replace("`", "").split())
                      for t in [m.group(2)] + MORE_TITLES.findall(m.group(3) or "")]
            resolved = None
            for base in ("", here, "docs"):
                candidate = os.path.normpath(os.path.join(base, page))
                if repo.exists(candidate):
                    resolved = candidate
                    break
            if resolved is None:
                if not page.startswith(ROOT_PREFIXES):  # a root path is reported by (b)
                    report(number, f"{page}: no such page")
                continue
            known = repo.sections(resolved)[0]
            for title in titles:
                if title.strip().lower() not in known:
                    report(number, f'{page} has no section "{title}"')


def files_to_scan(root):
    found = set()
    for pattern in MARKDOWN_GLOBS:
        found.update(os.path.relpath(p, root) for p in glob.glob(os.path.join(root, pattern), recursive=True))
    for top in CODE_DIRS:
        for dirpath, dirnames, filenames in os.walk(os.path.join(root, top)):
            dirnames[:] = [d for d in dirnames if d not in ("build", ".git", "__pycache__")]
            for name in filenames:
                found.add(os.path.relpath(os.path.join(dirpath, name), root))
    for name in ("CMakeLists.txt",):
        if os.path.exists(os.path.join(root, name)):
            found.add(name)
    return sorted(p.replace(os.sep, "/") for p in found)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--root", default=os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                        help="repository root (default: the folder above scripts/)")
    args = parser.parse_args()
    repo = Repo(os.path.abspath(args.root))
    problems = set()
    files = files_to_scan(repo.root)
    for rel in files:
        check_file(repo, rel, problems)
    for rel, number, message in sorted(problems):
        print(f"{rel}:{number}: {message}")
    sys.stdout.flush()
    if problems:
        print(f"check-doc-links: {len(problems)} problem(s) in {len(files)} files", file=sys.stderr)
        return 1
    print(f"check-doc-links: {len(files)} files, no problems")
    return 0


if __name__ == "__main__":
    sys.exit(main())
