#!/usr/bin/env python3
"""Dangling links and raw markup, in the documentation and in report.html.

  check_links.py docs ROOT       README.md and docs/*.md under ROOT: every relative link's file
                                 exists and every #anchor names a heading of that file (GitHub's
                                 slug rules) or an explicit id/name.
  check_links.py report DYNLIFT  `DYNLIFT report` into a temporary directory; in report.html every
                                 in-page href="#x" has an element with id (or name) x, every
                                 relative href/src file exists, and no text shows Markdown markup
                                 (*word*, **word**, `word`).
  check_links.py selftest        the falsifiers: a broken file, a broken anchor, a dangling
                                 in-page anchor and a *word* in text must each be found.

Exit status 0 when nothing is found, 1 otherwise. Python's standard library only.
"""

import html.parser
import os
import re
import subprocess
import sys
import tempfile
import unicodedata

# ------------------------------------------------------------------------------------------
# Markdown

FENCE = re.compile(r"^\s*(```|~~~)")
HEADING = re.compile(r"^(#{1,6})\s+(.*?)\s*#*\s*$")
INLINE_LINK = re.compile(r"!?\[(?:[^\[\]]|\[[^\]]*\])*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
REF_LINK = re.compile(r"^\s{0,3}\[[^\]]+\]:\s*<?(\S+?)>?(?:\s+.*)?$")
HTML_ATTR = re.compile(r"<(?:a|img)\b[^>]*?\b(?:href|src)\s*=\s*\"([^\"]+)\"", re.I)
HTML_ID = re.compile(r"<[a-z][^>]*?\b(?:id|name)\s*=\s*\"([^\"]+)\"", re.I)
CODE_SPAN = re.compile(r"(`+)(.+?)\1")


def github_slug(text):
    """GitHub's heading anchor: the rendered text, lower-cased, punctuation but - and _ dropped,
    each space a hyphen."""
    text = CODE_SPAN.sub(lambda m: m.group(2), text)             # `code` keeps its text
    text = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", text)        # [text](url) keeps text
    text = re.sub(r"<[^>]+>", "", text)                           # inline HTML tags
    text = text.strip().lower()
    out = []
    for ch in text:
        cat = unicodedata.category(ch)
        if ch in "-_" or cat[0] in "LN" or cat == "Mn":
            out.append(ch)
        elif ch == " ":
            out.append("-")
    return "".join(out)


def markdown_lines(path):
    """The file's lines outside fenced code blocks, with inline code spans blanked."""
    in_fence = False
    for n, line in enumerate(open(path, encoding="utf-8").read().split("\n"), 1):
        if FENCE.match(line):
            in_fence = not in_fence
            continue
        if not in_fence:
            yield n, line


def markdown_anchors(path):
    anchors, seen = set(), {}
    for _, line in markdown_lines(path):
        m = HEADING.match(line)
        if m:
            slug = github_slug(m.group(2))
            k = seen.get(slug, 0)
            seen[slug] = k + 1
            anchors.add(slug if k == 0 else "%s-%d" % (slug, k))
        for a in HTML_ID.findall(line):
            anchors.add(a)
    return anchors


def markdown_links(path):
    previous_blank = True
    for n, line in markdown_lines(path):
        text = CODE_SPAN.sub(lambda m: " " * len(m.group(0)), line)
        for m in INLINE_LINK.finditer(text):
            yield n, m.group(1)
        m = REF_LINK.match(text)
        if m and previous_blank:  # a reference definition cannot interrupt a paragraph
            yield n, m.group(1)
        previous_blank = not line.strip() or bool(m and previous_blank)
        for target in HTML_ATTR.findall(text):
            yield n, target


def external(target):
    return re.match(r"^[a-z][a-z0-9+.-]*:", target, re.I) is not None


def check_markdown(files, root):
    problems, anchor_cache = [], {}
    for path in files:
        rel = os.path.relpath(path, root)
        for n, target in markdown_links(path):
            if external(target):
                continue
            file_part, _, anchor = target.partition("#")
            dest = os.path.normpath(os.path.join(os.path.dirname(path), file_part)) if file_part else path
            if not os.path.exists(dest):
                problems.append("%s:%d: link %s: no file %s" % (rel, n, target, os.path.relpath(dest, root)))
                continue
            if anchor and dest.endswith(".md"):
                if dest not in anchor_cache:
                    anchor_cache[dest] = markdown_anchors(dest)
                if anchor not in anchor_cache[dest]:
                    problems.append("%s:%d: link %s: %s has no heading with anchor #%s" % (
                        rel, n, target, os.path.relpath(dest, root), anchor))
    return problems


def docs_files(root):
    files = [os.path.join(root, "README.md")]
    docs = os.path.join(root, "docs")
    files += sorted(os.path.join(docs, f) for f in os.listdir(docs) if f.endswith(".md"))
    return [f for f in files if os.path.exists(f)]


# ------------------------------------------------------------------------------------------
# HTML

# Markdown that a formatter left unconverted: *word*, **word**, `word` in visible text.
RAW_MARKUP = re.compile(r"(?<![\w*])(\*\*?)(?=\S)[^*\n]{0,80}?(?<=\S)\1(?![\w*])|(?<!\w)`[^`\n]{1,80}`")
SKIP_TEXT = {"script", "style", "code", "pre", "svg", "textarea"}


class HtmlScan(html.parser.HTMLParser):
    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.ids, self.hrefs, self.srcs, self.raw = set(), [], [], []
        self.stack = []

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        for key in ("id", "name"):
            if a.get(key) and (key == "id" or tag == "a"):
                self.ids.add(a[key])
        if tag == "a" and a.get("href"):
            self.hrefs.append((self.getpos()[0], a["href"]))
        if tag in ("img", "script", "link") and (a.get("src") or a.get("href")):
            self.srcs.append((self.getpos()[0], a.get("src") or a.get("href")))
        if tag not in ("br", "img", "meta", "link", "input", "hr", "wbr", "source", "col", "area"):
            self.stack.append(tag)

    def handle_startendtag(self, tag, attrs):
        self.handle_starttag(tag, attrs)
        if self.stack and self.stack[-1] == tag:
            self.stack.pop()

    def handle_endtag(self, tag):
        if tag in self.stack:
            while self.stack and self.stack.pop() != tag:
                pass

    def handle_data(self, data):
        if any(t in SKIP_TEXT for t in self.stack):
            return
        for m in RAW_MARKUP.finditer(data):
            self.raw.append((self.getpos()[0], m.group(0)))


def check_html(path):
    scan = HtmlScan()
    scan.feed(open(path, encoding="utf-8").read())
    scan.close()
    problems = []
    name = os.path.basename(path)
    for n, href in scan.hrefs:
        if href.startswith("#"):
            if href[1:] and href[1:] not in scan.ids:
                problems.append("%s:%d: in-page link %s: no element has id %s" % (name, n, href, href[1:]))
    for n, ref in scan.hrefs + scan.srcs:
        if href_is_file(ref):
            dest = os.path.join(os.path.dirname(path), ref.split("#")[0])
            if not os.path.exists(dest):
                problems.append("%s:%d: link %s: no file %s" % (name, n, ref, ref.split("#")[0]))
    for n, text in scan.raw:
        problems.append("%s:%d: raw markup in text: %r" % (name, n, text))
    return problems


def href_is_file(ref):
    return not ref.startswith("#") and not external(ref) and ref.split("#")[0] != ""


# ------------------------------------------------------------------------------------------

def report(problems, what):
    for p in problems:
        print("FAIL  " + p)
    print(("ok    " if not problems else "FAIL  ") + "%s: %d problem(s)" % (what, len(problems)))
    return 1 if problems else 0


def selftest():
    """Each falsifier must be found; a clean file must pass."""
    work = tempfile.mkdtemp(prefix="dynlift-links-")
    os.makedirs(os.path.join(work, "docs"))
    with open(os.path.join(work, "README.md"), "w", encoding="utf-8") as f:
        f.write("# Top\n\n## Common flags (every `sub-command`)\n\n## Dup\n\n## Dup\n\n"
                "[ok](docs/a.md#the-a-file) [ok](#common-flags-every-sub-command) [ok](#dup-1)\n"
                "[bad file](docs/none.md) [bad anchor](docs/a.md#nowhere) `[in code](nope.md)`\n"
                "```\n[in a fence](nope2.md)\n```\n"
                "A paragraph ends in\n[S_h, S_b]: not a reference definition.\n\n[ref]: docs/gone.md\n")
    with open(os.path.join(work, "docs", "a.md"), "w", encoding="utf-8") as f:
        f.write("# The a file\n\n[up](../README.md#top)\n")
    found = check_markdown(docs_files(work), work)
    expect = ["link docs/none.md: no file", "link docs/a.md#nowhere: docs/a.md has no heading",
              "link docs/gone.md: no file"]
    failures = 0
    for e in expect:
        ok = any(e in p for p in found)
        print(("ok    " if ok else "FAIL  ") + "falsifier found: " + e)
        failures += not ok
    ok = len(found) == len(expect)
    print(("ok    " if ok else "FAIL  ") + "only the falsifiers are found (%d): %s" % (len(found), found))
    failures += not ok
    page = os.path.join(work, "r.html")
    with open(page, "w", encoding="utf-8") as f:
        f.write('<html><body><h2 id="a">A</h2><a href="#a">ok</a><a href="#gone">bad</a>'
                '<p>the *forward dynamics* run, **bold**, 2 * 3 * 4, v_B . *x, a `code` span</p>'
                '<code>*in code*</code><script>var s = "*in script*";</script></body></html>')
    found = check_html(page)
    expect = ["#gone", "'*forward dynamics*'", "'**bold**'", "'`code`'"]
    for e in expect:
        ok = any(e in p for p in found)
        print(("ok    " if ok else "FAIL  ") + "falsifier found: " + e)
        failures += not ok
    ok = len(found) == len(expect)
    print(("ok    " if ok else "FAIL  ") + "only the falsifiers are found (%d): %s" % (len(found), found))
    failures += not ok
    return 1 if failures else 0


def main(argv):
    if len(argv) == 3 and argv[1] == "docs":
        root = os.path.abspath(argv[2])
        files = docs_files(root)
        return report(check_markdown(files, root), "links in %d Markdown files" % len(files))
    if len(argv) == 3 and argv[1] == "report":
        work = tempfile.mkdtemp(prefix="dynlift-report-links-")
        out = os.path.join(work, "report")
        subprocess.run([argv[2], "report", "--out", out], check=True, capture_output=True, timeout=600)
        return report(check_html(os.path.join(out, "report.html")), "report.html: links and markup")
    if len(argv) == 2 and argv[1] == "selftest":
        return selftest()
    print(__doc__)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv))
