"""Print the single-page HTML book to one PDF with Debian's Chromium (``make pdf``).

``jupyter-book build --builder singlehtml`` writes the whole book as one page; this script opens
it in headless Chromium (through the pinned playwright package, ``executable_path`` pointing at
``/usr/bin/chromium``: never a downloaded browser), with every request off the machine blocked,
waits until MathJax has typeset every formula and every image has loaded, opens the solutions
(the same ``beforeprint`` event the browser's own print sends them) and prints A4 pages with page
numbers. Figures stay vector graphics (SVG) and animations print their first frame; theorem,
proof and exercise boxes look as on screen. Why not LaTeX: the chapters' figures are SVG (which
LaTeX cannot include without a converter), and the boxes of sphinx-proof and sphinx-exercise are
styled for HTML, so the browser renders the book exactly as the reader sees it.

A title page (the book's title and its contents, from ``_config.yml`` and ``_toc.yml``) and the
part titles are added to the page before printing; ``_static/rotors-print.css`` starts each
chapter on a new page, keeps boxes whole and leaves out the on-screen controls.

Usage: ``python _ext/book_pdf.py SINGLEHTML_FOLDER OUTPUT.pdf [BOOK_FOLDER]`` (the folder with
``_config.yml`` and ``_toc.yml``; the current one by default).
"""

from __future__ import annotations

import functools
import http.server
import os
import re
import shutil
import sys
import threading
from pathlib import Path

ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
        "--disable-component-update", "--disable-sync", "--no-first-run", "--disable-quic",
        "--host-resolver-rules=MAP * ~NOTFOUND, EXCLUDE 127.0.0.1"]

READY = r"""
async () => {
  const within = (ms, promise) => Promise.race([promise, new Promise(r => setTimeout(r, ms))]);
  if (window.MathJax && MathJax.startup && MathJax.startup.promise) {
    await within(120000, MathJax.startup.promise);
  }
  const images = [...document.images];
  images.forEach(img => { if (img.loading === 'lazy') img.loading = 'eager'; });
  await within(60000, Promise.all(images.map(img => img.complete ? null :
      new Promise(r => { img.addEventListener('load', r); img.addEventListener('error', r); }))));
  window.dispatchEvent(new Event('beforeprint'));  // sphinx-togglebutton opens the solutions
  document.querySelectorAll('details').forEach(d => { d.open = true; });
  return {
    math: document.querySelectorAll('span.math, div.math').length,
    typeset: document.querySelectorAll('mjx-container').length,
    errors: document.querySelectorAll('mjx-merror').length,
    broken: images.filter(img => !(img.complete && img.naturalWidth > 0)).length,
  };
}
"""

TITLE_PAGE = r"""
([title, author, parts]) => {
  const el = (tag, cls, text) => {
    const e = document.createElement(tag);
    if (cls) e.className = cls;
    if (text) e.textContent = text;
    // the theme's print style hides an article's first h1 (it prints its own page header)
    if (tag === 'h1') e.style.display = 'block';
    return e;
  };
  const article = document.querySelector('article.bd-article');
  const cover = el('div', 'rotors-title-page');
  cover.style.cssText = 'break-after: page; padding-top: 30vh;';
  cover.append(el('h1', 'rotors-title', title), el('p', 'rotors-author', author));
  const contents = el('ol', 'rotors-contents');
  contents.style.cssText = 'list-style: none; padding-left: 0; margin-top: 3em;';
  const missing = [];
  for (const [caption, files] of parts) {
    if (caption) contents.append(el('li', 'rotors-contents-part', caption));
    let first = true;
    for (const file of files) {
      const anchor = document.getElementById('document-' + file);
      const heading = anchor && anchor.nextElementSibling &&
          anchor.nextElementSibling.querySelector('h1, h2');
      if (!heading) { missing.push(file); continue; }
      const name = heading.cloneNode(true);
      name.querySelectorAll('a.headerlink').forEach(a => a.remove());
      contents.append(el('li', 'rotors-contents-chapter', name.textContent.trim()));
      if (first && caption) {
        anchor.parentElement.insertBefore(el('h1', 'rotors-part', caption), anchor);
      }
      first = false;
    }
  }
  cover.append(contents);
  const print = document.getElementById('jb-print-docs-body');  // the theme's per-page header
  if (print) print.remove();
  article.prepend(cover);
  return missing;
}
"""

FOOTER = ('<div style="width: 100%; font-size: 8px; text-align: center; color: #555;">'
          '<span class="pageNumber"></span> / <span class="totalPages"></span></div>')


class QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, format, *args):  # noqa: A002 - the base class's signature
        pass


def chromium() -> str:
    path = os.environ.get("ROTORS_CHROMIUM") or shutil.which("chromium") or shutil.which(
        "chromium-browser")
    if not path:
        raise SystemExit("make pdf needs Chromium: apt-get install chromium fonts-noto-cjk")
    return path


def start_page(folder: Path) -> str:
    """The single page: Jupyter Book's ``index.html`` only redirects to the root document."""
    index = (folder / "index.html").read_text(encoding="utf-8")
    match = re.search(r'http-equiv="Refresh" content="0; url=([^"]+)"', index, flags=re.I)
    return match.group(1) if match else "index.html"


def book_outline(book: Path) -> list:
    """[title, author, [[part caption, [file, ...]], ...]] from _config.yml and _toc.yml."""
    import yaml

    config = yaml.safe_load((book / "_config.yml").read_text(encoding="utf-8"))
    toc = yaml.safe_load((book / "_toc.yml").read_text(encoding="utf-8"))
    parts = [[part.get("caption", ""), [c["file"] for c in part.get("chapters", [])]]
             for part in toc.get("parts", [])]
    if toc.get("chapters"):
        parts.append(["", [c["file"] for c in toc["chapters"]]])
    return [config.get("title", ""), config.get("author", ""), parts]


def print_book(folder: Path, output: Path, book: Path = Path(".")) -> dict:
    """Print the page of ``folder`` (a singlehtml build) to ``output``; return what was checked."""
    from playwright.sync_api import sync_playwright

    handler = functools.partial(QuietHandler, directory=str(folder))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    base = f"http://127.0.0.1:{server.server_address[1]}/"
    blocked: list[str] = []
    errors: list[str] = []
    try:
        with sync_playwright() as p:
            browser = p.chromium.launch(executable_path=chromium(), args=ARGS)
            context = browser.new_context(color_scheme="light")
            context.add_init_script(  # print in the light theme whatever the system prefers
                "localStorage.setItem('mode', 'light'); localStorage.setItem('theme', 'light');")

            def route(r):
                if r.request.url.startswith(base):
                    r.continue_()
                else:
                    blocked.append(r.request.url)
                    r.abort("blockedbyclient")

            context.route("**/*", route)
            page = context.new_page()
            page.on("pageerror", lambda e: errors.append(str(e)))
            page.goto(base + start_page(folder), wait_until="load", timeout=180000)
            state = page.evaluate(READY)
            state["missing"] = page.evaluate(TITLE_PAGE, book_outline(book))
            output.parent.mkdir(parents=True, exist_ok=True)
            page.pdf(path=str(output), format="A4", print_background=True,
                     margin={"top": "16mm", "bottom": "18mm", "left": "14mm", "right": "14mm"},
                     display_header_footer=True, header_template="<span></span>",
                     footer_template=FOOTER)
            browser.close()
    finally:
        server.shutdown()
        server.server_close()
    state.update(blocked=blocked, errors=errors)
    problems = []
    if state["typeset"] < state["math"] or state["errors"]:
        problems.append(f"MathJax typeset {state['typeset']} of {state['math']} formulas, "
                        f"{state['errors']} errors")
    if state["broken"]:
        problems.append(f"{state['broken']} images did not load")
    if state["missing"]:
        problems.append(f"chapters not found in the single page: {state['missing']}")
    if blocked:
        problems.append(f"blocked requests off the machine: {blocked[:5]}")
    if errors:
        problems.append(f"page errors: {errors[:5]}")
    if problems:
        raise SystemExit("the PDF would be wrong: " + "; ".join(problems))
    return state


def main(argv: list[str]) -> int:
    if len(argv) not in (2, 3):
        print("usage: book_pdf.py SINGLEHTML_FOLDER OUTPUT.pdf [BOOK_FOLDER]", file=sys.stderr)
        return 2
    state = print_book(Path(argv[0]), Path(argv[1]), Path(argv[2] if len(argv) == 3 else "."))
    size = Path(argv[1]).stat().st_size / 2**20
    print(f"{argv[1]}: {size:.1f} MB, {state['typeset']} formulas typeset")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
