"""Render built pages in headless Chromium with every remote host unreachable.

MathJax must typeset the chapter's math from the book's own files. Skipped, with the reason,
where Chromium is not installed (`apt-get install chromium`; `.ci/run` installs it).
"""

from __future__ import annotations

import functools
import http.server
import re
import shutil
import subprocess
import threading

import pytest

pytestmark = [pytest.mark.browser, pytest.mark.book]

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")


class QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, format, *args):  # noqa: A002 - the base class's signature
        pass


@pytest.fixture(scope="module")
def served(book):
    handler = functools.partial(QuietHandler, directory=str(book.html))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{server.server_address[1]}"
    server.shutdown()
    server.server_close()


def render(url: str, tmp_path) -> str:
    """Return the DOM of ``url`` after its scripts ran, with no host but 127.0.0.1 reachable."""
    cmd = [CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
           "--disable-component-update", "--disable-sync", "--no-first-run", "--disable-quic",
           f"--user-data-dir={tmp_path / 'profile'}",
           "--host-resolver-rules=MAP * ~NOTFOUND, EXCLUDE 127.0.0.1",
           "--virtual-time-budget=20000", "--dump-dom", url]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr[-2000:]
    return proc.stdout


@pytest.mark.skipif(CHROMIUM is None, reason="Chromium is not installed")
def test_mathjax_typesets_the_chapter_offline(served, tmp_path):
    dom = render(f"{served}/chapters/01_plane.html", tmp_path)
    rendered = len(re.findall(r"<mjx-container", dom))
    source = dom.count('class="math notranslate nohighlight"')
    assert source > 10
    assert rendered >= source, f"{rendered} of {source} math elements typeset"
    assert "<mjx-merror" not in dom, "MathJax reported an error"
