#!/usr/bin/env python3
"""Checks that every relative link and anchor in README.md and docs/ (every .md file, subfolders too) resolves.

    python3 tests/docs/check_links.py ROOT

A link [text](path#anchor) must name a file that exists (relative to the page) and, with an
anchor, a heading of that page as GitHub names it (lower case, punctuation dropped, spaces as
hyphens, repeats numbered -1, -2). Exits 1 listing every broken link, 0 when none is.
"""
import pathlib
import re
import sys

LINK = re.compile(r"\[[^\]]*\]\(([^)\s]+)\)")
FENCE = re.compile(r"^(```|~~~)")


def slugs(page):
    """The anchors GitHub gives the headings of a Markdown page."""
    seen = {}
    out = set()
    fenced = False
    for line in page.read_text(encoding="utf-8").splitlines():
        if FENCE.match(line):
            fenced = not fenced
        if fenced:
            continue
        m = re.match(r"^#{1,6} (.*)$", line)
        if not m:
            continue
        slug = re.sub(r"[^\w\- ]", "", m.group(1).strip().lower()).replace(" ", "-")
        n = seen.get(slug, 0)
        seen[slug] = n + 1
        out.add(slug if n == 0 else f"{slug}-{n}")
    return out


def links(page):
    fenced = False
    for number, line in enumerate(page.read_text(encoding="utf-8").splitlines(), 1):
        if FENCE.match(line):
            fenced = not fenced
        if fenced:
            continue
        line = re.sub(r"`[^`]*`", "", line)  # code spans are not links
        for m in LINK.finditer(line):
            yield number, m.group(1)


def main(root):
    root = pathlib.Path(root)
    pages = [root / "README.md"] + sorted((root / "docs").rglob("*.md"))
    broken = []
    checked = 0
    for page in pages:
        for number, target in links(page):
            if re.match(r"^[a-z]+:", target):  # http:, https:, mailto:
                continue
            path, _, anchor = target.partition("#")
            dest = (page.parent / path).resolve() if path else page
            checked += 1
            where = f"{page.relative_to(root)}:{number}: {target}"
            if not dest.exists():
                broken.append(f"{where}: no file {dest}")
            elif anchor and dest.suffix == ".md" and anchor not in slugs(dest):
                broken.append(f"{where}: no heading #{anchor} in {dest.relative_to(root)}")
    for b in broken:
        print(b)
    print(f"{checked} links in {len(pages)} pages, {len(broken)} broken")
    return 1 if broken else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "."))
