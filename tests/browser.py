"""Opening a local HTML page in headless Chromium, as a reader's browser would.

:func:`open_page` loads a copy of the page (next to it, so relative links resolve) with a probe
script added at the top of ``<head>``. The probe records every resource that fails to load and
every uncaught script error; once the page has loaded it writes, into the DOM, each image's
``naturalWidth`` and, for each table, the horizontal overflow of the box around it and whether
the page itself became wider than the window. Chromium's ``--dump-dom`` prints that DOM. Console
messages are read from Chromium's log (``--enable-logging=stderr``): the report has no script
of its own, so any console message is a finding.
"""

from __future__ import annotations

import json
import re
import shutil
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path

__all__ = ["PageReport", "chromium_binary", "open_page"]

_CANDIDATES = ("chromium", "chromium-browser", "google-chrome", "google-chrome-stable")

_PROBE = """<script>
window.__probeErrors = [];
window.addEventListener("error", function (e) {
  var t = e.target;
  window.__probeErrors.push(t && t !== window && (t.src || t.href)
    ? "failed to load " + (t.src || t.href) : "script error: " + e.message);
}, true);
window.addEventListener("load", function () {
  var out = {
    images: Array.prototype.map.call(document.images, function (i) {
      return {src: i.getAttribute("src"), naturalWidth: i.naturalWidth}; }),
    tables: Array.prototype.map.call(document.querySelectorAll("table"), function (t) {
      return {overflowX: getComputedStyle(t.parentElement).overflowX,
              wider: t.scrollWidth > t.parentElement.clientWidth}; }),
    pageScrollWidth: document.documentElement.scrollWidth,
    windowWidth: window.innerWidth,
    errors: window.__probeErrors};
  var pre = document.createElement("pre");
  pre.id = "__probe";
  pre.textContent = JSON.stringify(out);
  document.body.appendChild(pre);
});
</script>"""
_PROBE_OUT = re.compile(r'<pre id="__probe">(.*?)</pre>', re.S)
_CONSOLE = re.compile(r":CONSOLE[:(]\d+\)?\] (.*)")


@dataclass(frozen=True)
class PageReport:
    """What the page showed.

    Attributes
    ----------
    images : list of dict ``src``, ``naturalWidth`` (0: the image did not load)
    tables : list of dict ``overflowX`` (of the table's parent box), ``wider`` (the table is
        wider than that box)
    page_scroll_width, window_width : int [CSS px], the document's and the window's width
    errors : list of str, failed loads, script errors and console messages
    """

    images: list[dict]
    tables: list[dict]
    page_scroll_width: int
    window_width: int
    errors: list[str]


def chromium_binary() -> str | None:
    """The path of a Chromium (or Chrome) executable on PATH, None when there is none."""
    return next((p for p in map(shutil.which, _CANDIDATES) if p), None)


def _unescape(text: str) -> str:
    return (text.replace("&quot;", '"').replace("&lt;", "<").replace("&gt;", ">")
            .replace("&amp;", "&"))


def open_page(page: Path, width: int = 900, timeout_s: float = 120.0) -> PageReport:
    """Load ``page`` (a local HTML file) in headless Chromium ``width`` CSS px wide.

    Raises
    ------
    RuntimeError
        no Chromium, Chromium failed, or the probe did not report (the message holds the end of
        Chromium's log)
    """
    binary = chromium_binary()
    if binary is None:
        raise RuntimeError("no Chromium on PATH")
    page = Path(page).resolve()
    html = page.read_text(encoding="utf-8")
    probed = re.sub(r"<head>", "<head>" + _PROBE, html, count=1)
    if probed == html:
        raise RuntimeError(f"{page}: no <head> to add the probe to")
    copy = page.with_name(f".probe-{page.name}")
    copy.write_text(probed, encoding="utf-8")
    try:
        with tempfile.TemporaryDirectory(prefix="chromium-profile-") as profile:
            proc = subprocess.run(
                [binary, "--headless", "--disable-gpu", "--no-sandbox", "--no-first-run",
                 f"--user-data-dir={profile}", "--enable-logging=stderr", "--v=0",
                 f"--window-size={width},1000", "--virtual-time-budget=15000", "--dump-dom",
                 copy.as_uri()],
                capture_output=True, text=True, timeout=timeout_s, check=False)
    finally:
        copy.unlink(missing_ok=True)
    found = _PROBE_OUT.search(proc.stdout)
    if proc.returncode != 0 or found is None:
        raise RuntimeError(f"chromium exited {proc.returncode} without the probe's report; "
                           f"log tail: {proc.stderr[-2000:]}")
    doc = json.loads(_unescape(found.group(1)))
    console = [m.group(1) for m in map(_CONSOLE.search, proc.stderr.splitlines()) if m]
    return PageReport(doc["images"], doc["tables"], int(doc["pageScrollWidth"]),
                      int(doc["windowWidth"]), list(doc["errors"]) + console)
