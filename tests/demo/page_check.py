#!/usr/bin/python3
"""The demo's index.html as a reader sees it, in a real headless Chromium at 1280 px: the page
opens with the summary (the first heading after the title is "Summary", with a row per case
saying whether it was reproduced), shows no raw Markdown (no table row as text, no image or
emphasis syntax, no <pre>), and nothing is wider than the page (the document's scroll width is
the window's). Writes a screenshot beside the page (page_check.png) for a person to look at.
usage: page_check.py INDEX_HTML [CASE ...]"""
import os
import re
import shutil
import subprocess
import sys
import tempfile

WIDTH = 1280


def chromium():
    for name in ("chromium", "chromium-browser"):
        path = shutil.which(name)
        if path:
            return path
    sys.exit("page_check: chromium not found (scripts/setup installs Debian's chromium)")


def run(args, profile):
    # The flags this closed network needs (no background connections), a fresh profile each time.
    base = [chromium(), "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
            "--no-first-run", "--disable-background-networking", "--disable-component-update",
            "--disable-sync", f"--user-data-dir={profile}", f"--window-size={WIDTH},1000",
            "--hide-scrollbars", "--virtual-time-budget=3000"]
    return subprocess.run(base + args, capture_output=True, text=True, timeout=120)


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    page, cases = os.path.abspath(sys.argv[1]), sys.argv[2:]
    folder = os.path.dirname(page)
    errors = []
    with tempfile.TemporaryDirectory() as tmp:
        # A copy of the page that writes what a reader's browser measured into the DOM.
        probe = os.path.join(folder, ".page_check.html")
        html = open(page, encoding="utf-8").read()
        html += ("<script>document.body.setAttribute('data-scroll-width',"
                 "document.documentElement.scrollWidth);"
                 "document.body.setAttribute('data-text', document.body.innerText);</script>\n")
        open(probe, "w", encoding="utf-8").write(html)
        try:
            dom = run(["--dump-dom", "file://" + probe], os.path.join(tmp, "p1"))
            shot = run([f"--screenshot={os.path.join(folder, 'page_check.png')}", "file://" + page],
                       os.path.join(tmp, "p2"))
        finally:
            os.remove(probe)
    if dom.returncode != 0 or "data-scroll-width" not in dom.stdout:
        sys.exit(f"page_check: chromium did not render the page (exit {dom.returncode}): "
                 f"{dom.stderr[-2000:]}")
    width = int(re.search(r'data-scroll-width="(\d+)"', dom.stdout).group(1))
    text = re.search(r'data-text="([^"]*)"', dom.stdout, re.S).group(1)
    print(f"page_check: scroll width {width} px at a {WIDTH} px window; screenshot "
          f"{'written' if shot.returncode == 0 else 'failed'}")
    if width > WIDTH:
        errors.append(f"the page is {width} px wide in a {WIDTH} px window (something is too wide)")
    if "<pre" in dom.stdout:
        errors.append("a <pre> block (raw text) is on the page")
    for line in text.splitlines():
        if re.match(r"\s*\|.*\|\s*$", line) or "![" in line or "**" in line or re.match(r"\s*#+ ", line):
            errors.append(f"raw Markdown on the page: {line.strip()[:120]}")
            break
    # The summary comes first, a row per case.
    headings = re.findall(r"<h([12])[^>]*>(.*?)</h\1>", dom.stdout, re.S)
    if len(headings) < 2 or headings[1][1].strip() != "Summary":
        errors.append(f"the page does not open with the summary: headings {headings[:3]}")
    summary = dom.stdout.split("id=\"summary\"", 1)[-1].split("</table>", 1)[0]
    for case in cases:
        row = re.search(rf"<tr><td><a href=\"#{re.escape(case)}\">{re.escape(case)}</a></td><td>(.*?)</td>",
                        summary, re.S)
        if not row:
            errors.append(f"no summary row for {case}")
        elif not re.search(r">(yes|no)<", row.group(1)):
            errors.append(f"the summary row of {case} does not say whether it was reproduced")
        else:
            print(f"page_check: summary row {case}: {re.sub('<[^>]+>', '', row.group(1))}")
    if shot.returncode != 0:
        errors.append(f"no screenshot: {shot.stderr[-500:]}")
    if errors:
        print("FAIL: " + "\n  ".join(errors), file=sys.stderr)
        return 1
    print("page_check: ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
