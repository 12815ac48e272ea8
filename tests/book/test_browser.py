"""Every page of the built book, as a reader sees it in Debian's Chromium, offline.

Playwright drives ``/usr/bin/chromium`` (never a downloaded browser) with a fresh profile per
visit; every request that is not to the local test server is blocked and recorded. Each toc page
is opened in the light theme (a first visit: nothing stored, the system prefers light), in the
dark theme (the state the theme's switch stores: localStorage ``mode``/``theme`` = ``dark``) and
at a phone's width (390 px). A screenshot of each visit's first screen is saved under the tests'
output folder, with ``page-weights.txt`` (bytes each page loads) and ``screenshots.json`` (which
file is which visit); ``ROTORS_SCREENSHOTS=<folder>`` saves full-page screenshots there instead,
for reading the pages (a long page's full screenshot takes 3-6 s, as long as loading it).

Each page's checks are one class (``TestPage...``, made below from ``PageChecks``), so that
pytest-xdist's ``--dist loadscope`` hands whole pages to the workers: each worker has one
Chromium, and loads each of its pages once per theme and width, every check of that visit
reading the one load.

Without Chromium these tests are skipped with the command that enables them; with
``ROTORS_REQUIRE_BROWSER=1`` (set by ``.ci/run``) a missing browser is a failure.
"""

from __future__ import annotations

import functools
import http.server
import json
import os
import re
import shutil
import threading
from dataclasses import dataclass, field
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote, urlsplit

import pytest

from ..conftest import ROOT, toc_files

pytestmark = [pytest.mark.browser, pytest.mark.book]

CHROMIUM = os.environ.get("ROTORS_CHROMIUM") or shutil.which("chromium") or shutil.which(
    "chromium-browser")
REQUIRED = os.environ.get("ROTORS_REQUIRE_BROWSER") == "1"
ENABLE = "install Debian's Chromium to run them: apt-get install chromium fonts-noto-cjk"
ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
        "--disable-component-update", "--disable-sync", "--no-first-run", "--disable-quic",
        # belt and braces: even a request the route handler never sees cannot resolve a host
        "--host-resolver-rules=MAP * ~NOTFOUND, EXCLUDE 127.0.0.1"]
PAGES = toc_files()
MODES = ["light", "dark"]
PHONE = 390
MAX_PAGE_BYTES = 5 * 2**20  # design.md: no page over 5 MB with its figures and animations,
MAX_SCENE_PAGE_BYTES = 8 * 2**20  # or 8 MB where it shows a 3D scene (plotly.js counted once)
FULL_PAGE = bool(os.environ.get("ROTORS_SCREENSHOTS"))


def require_browser():
    """Skip (or, in CI, fail) with the reason when Chromium or Playwright is missing."""
    problem = None
    if CHROMIUM is None or not Path(CHROMIUM).exists():
        problem = "Chromium is not installed"
    else:
        try:
            import playwright.sync_api  # noqa: F401
        except ImportError:
            problem = "the playwright package is missing (make venv installs requirements.txt)"
    if problem and REQUIRED:
        pytest.fail(f"{problem}, and ROTORS_REQUIRE_BROWSER=1 requires the browser tests")
    if problem:
        pytest.skip(f"{problem}: the browser tests are skipped; {ENABLE}")


class QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, format, *args):  # noqa: A002 - the base class's signature
        pass


class Anchors(HTMLParser):
    """The ids (and old-style ``<a name>``) a page defines: the fragments a link may target."""

    def __init__(self) -> None:
        super().__init__()
        self.ids: set[str] = set()

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if a.get("id"):
            self.ids.add(a["id"])
        if tag == "a" and a.get("name"):
            self.ids.add(a["name"])


# Non-blank lines of the code cells a reader sees (a folded cell shows none).
CODE_LINES = r"""() => [...(document.querySelector('article.bd-article') || document.body)
    .querySelectorAll('div.cell_input pre')]
    .filter(el => el.getBoundingClientRect().height > 0)
    .map(el => el.innerText.split('\n').filter(l => l.trim()).length)
    .reduce((sum, n) => sum + n, 0)"""

# Runs in the page once it has loaded: waits for MathJax and the images, then measures.
PROBE = r"""
async (phone) => {
  const within = (ms, promise) => Promise.race([promise, new Promise(r => setTimeout(r, ms))]);
  if (window.MathJax && MathJax.startup && MathJax.startup.promise) {
    await within(30000, MathJax.startup.promise);
  }
  const images = [...document.images];
  images.forEach(img => { if (img.loading === 'lazy') img.loading = 'eager'; });
  await within(20000, Promise.all(images.map(img => img.complete ? null :
      new Promise(r => { img.addEventListener('load', r); img.addEventListener('error', r); }))));
  const article = document.querySelector('article.bd-article') || document.body;
  const text = el => (el.textContent || '').trim().replace(/\s+/g, ' ').slice(0, 80);
  const where = el => {
    const sec = el.closest('section[id]');
    const fig = el.closest('figure[id]');
    return `${el.tagName.toLowerCase()}.${[...el.classList].join('.')}` +
      (fig ? ` in #${fig.id}` : sec ? ` in #${sec.id}` : '') + ` "${text(el).slice(0, 50)}"`;
  };

  // math: every source element typeset, no MathJax error, no TeX left in the prose
  const sources = [...document.querySelectorAll('span.math, div.math')]
      .filter(el => !el.closest('mjx-container'));
  const untypeset = sources.filter(el => !el.querySelector('mjx-container')).map(where);
  const containers = document.querySelectorAll('mjx-container').length;
  const merrors = [...document.querySelectorAll('mjx-merror, [data-mjx-error]')].map(where);
  const raw = [];
  const walker = document.createTreeWalker(article, NodeFilter.SHOW_TEXT, {
    acceptNode: n => n.parentElement.closest(
        'pre, code, script, style, textarea, mjx-container, .highlight, .anim-controls')
        ? NodeFilter.FILTER_REJECT : NodeFilter.FILTER_ACCEPT });
  for (let n = walker.nextNode(); n; n = walker.nextNode()) {
    const m = n.nodeValue.match(/\\\(|\\\)|\\\[|\\\]|\$\$|\\begin\{|\\frac|\\mathbf|\$[^$\s][^$]*\$/);
    if (m) raw.push(`${where(n.parentElement)}: ${m[0]}`);
  }

  // images and animations
  const broken = images.filter(img => !(img.complete && img.naturalWidth > 0))
      .map(img => img.getAttribute('src').slice(0, 120));
  const animations = [...document.querySelectorAll('.rotors-player')].map((div, n) => {
    const img = div.querySelector('img');
    const player = div.rotorsPlayer;
    const frames = player && player.frames ? [...player.frames] : [];
    const slider = div.querySelector('input.anim-slider[type=range]');
    return {
      id: n, loaded: !!img && img.complete && img.naturalWidth > 0, slider: !!slider,
      slider_width: slider ? Math.round(slider.getBoundingClientRect().width) : 0,
      image_width: img ? Math.round(img.getBoundingClientRect().width) : 0,
      buttons: [...div.querySelectorAll('.anim-controls button')].map(b => b.getAttribute('aria-label')),
      frames: frames.length,
      frames_loaded: frames.filter(f => f.complete && f.naturalWidth > 0).length,
    };
  });
  // 3D scenes: drawn by plotly.js into a canvas
  const scenes = [...document.querySelectorAll('.rotors-scene')].map(div => ({
    id: div.id, drawn: div.dataset.ready === '1' && !!div.querySelector('canvas'),
  }));
  // displays (desktop): the typeset formula fits the width of its box
  const wide_displays = phone ? [] : [...article.querySelectorAll('mjx-container[display="true"]')]
      .filter(el => el.getBoundingClientRect().width > 0)
      .map(el => [el, el.querySelector('mjx-math')])
      .filter(([el, m]) => m && m.getBoundingClientRect().width > el.parentElement.clientWidth + 1)
      .map(([el, m]) => `${where(el)}: ${Math.round(m.getBoundingClientRect().width)} px in a ` +
           `${el.parentElement.clientWidth} px box`);

  // boxes
  const boxes = sel => [...article.querySelectorAll(sel)];
  const visible = el => el.getBoundingClientRect().height > 10;
  const count = sel => ({ all: boxes(sel).length, visible: boxes(sel).filter(visible).length });
  const counts = {
    theorem: count('div.proof.theorem'), proof_boxes: count('div.proof'),
    exercise: count('div.exercise'), solution: count('div.solution'),
    figure: count('figure'),
    figure_with_caption: count('figure:has(figcaption)'),
  };

  // links: every href, resolved by the browser
  const links = [...document.querySelectorAll('a[href]')].map(a => a.href);

  // scripts: external ones by src, inline ones in <head> by text
  const scripts = [...document.querySelectorAll('script')];
  const srcs = scripts.filter(s => s.src).map(s => s.src.split('?')[0]);
  const inline = [...document.head.querySelectorAll('script:not([src])')]
      .map(s => s.textContent.trim()).filter(t => t);

  // width: the document, and every element that sticks out of the viewport without being
  // inside a scrolling box that fits; figures, tables and displays whose content is wider than
  // their box and neither scrolls nor fits
  const vw = document.documentElement.clientWidth;
  const overflow = [];
  if (phone) {
    const fits = r => r.left >= -1 && r.right <= vw + 1;
    // overflow does not apply to inline boxes: an inline span.math with overflow-x: auto
    // does not scroll, it widens the page
    const scrolls = el => ['auto', 'scroll'].includes(getComputedStyle(el).overflowX) &&
        getComputedStyle(el).display !== 'inline';
    const reported = new Set();
    for (const el of article.querySelectorAll('*')) {
      const r = el.getBoundingClientRect();
      if (r.width === 0 || fits(r)) continue;
      let a = el.parentElement, inScroller = false;
      while (a && a !== document.documentElement) {
        if (reported.has(a)) { inScroller = true; break; }
        if (scrolls(a) && fits(a.getBoundingClientRect())) { inScroller = true; break; }
        a = a.parentElement;
      }
      if (!inScroller) {
        reported.add(el);
        overflow.push(`${where(el)} spans ${Math.round(r.left)}..${Math.round(r.right)} px`);
      }
    }
    const boxesToMeasure = 'figure, table, div.math, mjx-container[display="true"], ' +
        'div.cell_output, div.output, pre, div.animation';
    for (const el of article.querySelectorAll(boxesToMeasure)) {
      if (el.scrollWidth > el.clientWidth + 1 && !scrolls(el) &&
          !(el.parentElement && scrolls(el.parentElement) &&
            el.parentElement.scrollWidth > el.parentElement.clientWidth)) {
        const ox = getComputedStyle(el).overflowX;
        overflow.push(`${where(el)}: content ${el.scrollWidth} px in a ${el.clientWidth} px ` +
            `box (overflow-x: ${ox})`);
      }
    }
  }
  // tables: on a phone each fits the column (none hides columns behind a sideways scroll)
  // a table or a display wider than its column scrolls inside its box, and shows it: the box
  // fades at the edge where more lies (rotors-scroll.js marks it)
  const cued = el => { const box = el.closest('.pst-scrollable-table-container, mjx-container');
      return box && box.classList.contains('rotors-more-right'); };
  const wide_tables = !phone ? [] : [...article.querySelectorAll('table')]
      .filter(t => t.scrollWidth > t.parentElement.clientWidth + 1 && !cued(t))
      .map(t => `${where(t)}: ${t.scrollWidth} px in a ${t.parentElement.clientWidth} px column`);
  const typeset = el => { const m = el.querySelector('mjx-math');
      return m ? m.getBoundingClientRect().width : 0; };
  const uncued_displays = !phone ? [] : [...article.querySelectorAll('mjx-container')]
      .filter(el => /auto|scroll/.test(getComputedStyle(el).overflowX))
      .filter(el => typeset(el) - el.clientWidth > 6 && !cued(el))
      .map(el => `${where(el)}: ${Math.round(typeset(el))} px in a ${el.clientWidth} px box`);
  // search: one field or button on screen (the sidebar's, or the article header's on a phone)
  const shown = el => { const r = el.getBoundingClientRect();
      return r.width > 0 && r.height > 0 && getComputedStyle(el).visibility !== 'hidden'; };
  const search_buttons = [...document.querySelectorAll('.search-button__button')].filter(shown)
      .length;
  // pictures (desktop): every image, animation, 3D scene and rendered table that is drawn,
  // as [top, bottom] in page pixels, in reading order; the article's own extent
  const y0 = window.scrollY;
  const pictures = phone ? [] : [...article.querySelectorAll(
        'img, .rotors-player, .rotors-scene, table')]
      .filter(el => !el.parentElement.closest('.rotors-player, .rotors-scene'))
      .map(el => [el.getBoundingClientRect(), el.closest('section[id]')])
      .filter(([r]) => r.height > 40)
      .map(([r, sec]) => [r.top + y0, r.bottom + y0, sec ? sec.id : ''])
      .sort((a, b) => a[0] - b[0]);
  const ar = article.getBoundingClientRect();
  const extent = [ar.top + y0, ar.bottom + y0];
  const code_lines = (""" + CODE_LINES + r""")();
  return {
    pictures, extent, code_lines,
    wide_tables, uncued_displays, search_buttons, scenes, wide_displays,
    theme: document.documentElement.dataset.theme, mode: document.documentElement.dataset.mode,
    title: document.title, sources: sources.length, containers, untypeset, merrors, raw,
    images: images.length, broken, animations, counts, links, srcs, inline,
    viewport: vw, scroll_width: document.documentElement.scrollWidth, overflow,
    height: document.documentElement.scrollHeight,
  };
}
"""


@dataclass
class Visit:
    page: str
    mode: str
    width: int
    report: dict
    screenshot: Path
    console_errors: list[str] = field(default_factory=list)
    page_errors: list[str] = field(default_factory=list)
    blocked: list[str] = field(default_factory=list)
    failed: list[str] = field(default_factory=list)
    loaded: list[str] = field(default_factory=list)
    solution: dict = field(default_factory=dict)
    figure_text: list = field(default_factory=list)  # phone visit: FIGURE_TEXT's findings
    figure_slabs: dict = field(default_factory=dict)  # dark visit: figure_slabs(page)
    caption_weights: list = field(default_factory=list)  # light desktop visit


def open_solution(page) -> dict:
    """Click the page's first solution open: whether it was hidden before, and how tall after."""
    solution = page.locator("div.solution").first
    body = solution.locator("section").first
    found = {"hidden_before": not body.is_visible(), "opened": False, "height": 0.0}
    solution.locator("button.toggle-button").click()
    try:
        body.wait_for(state="visible", timeout=5000)
        found["opened"] = True
    except Exception as error:  # playwright's TimeoutError: reported by the test
        found["error"] = str(error)[:300]
    found["height"] = solution.evaluate("el => el.getBoundingClientRect().height")
    return found


class Site:
    """The built book served on 127.0.0.1, and one Chromium that visits its pages."""

    def __init__(self, html: Path, shots: Path) -> None:
        from playwright.sync_api import sync_playwright

        self.html = html
        self.shots = shots
        handler = functools.partial(QuietHandler, directory=str(html))
        self.server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
        threading.Thread(target=self.server.serve_forever, daemon=True).start()
        self.base = f"http://127.0.0.1:{self.server.server_address[1]}/"
        self.playwright = sync_playwright().start()
        self.browser = self.playwright.chromium.launch(executable_path=CHROMIUM, args=ARGS)
        self.visits: dict[tuple[str, str, int], Visit] = {}
        self.anchors: dict[Path, set[str]] = {}

    def close(self) -> None:
        self.browser.close()
        self.playwright.stop()
        self.server.shutdown()
        self.server.server_close()

    def context(self, mode: str, width: int):
        """A fresh profile; every request off the local server is blocked and recorded."""
        context = self.browser.new_context(
            viewport={"width": width, "height": 900 if width > PHONE else 844},
            color_scheme="light", device_scale_factor=1, service_workers="block")
        if mode == "dark":  # what the theme's switch stores when the reader picks dark
            context.add_init_script(
                "localStorage.setItem('mode', 'dark'); localStorage.setItem('theme', 'dark');")
        context.blocked = []

        def route(r):
            if r.request.url.startswith(self.base):
                r.continue_()
            else:
                context.blocked.append(r.request.url)
                r.abort("blockedbyclient")

        context.route("**/*", route)
        return context

    def open(self, context, url: str, record: Visit | None = None):
        page = context.new_page()
        if record is not None:
            page.on("console", lambda m: m.type == "error" and record.console_errors.append(
                f"{m.text} ({m.location.get('url', '')}:{m.location.get('lineNumber', '')})"))
            page.on("pageerror", lambda e: record.page_errors.append(str(e)))
            page.on("requestfailed", lambda r: record.failed.append(f"{r.url} {r.failure}"))
            page.on("requestfinished", lambda r: record.loaded.append(r.url))
            page.on("websocket", lambda w: record.blocked.append(w.url))
        page.goto(url, wait_until="load", timeout=60000)
        return page

    def visit(self, name: str, mode: str = "light", width: int = 1280) -> Visit:
        key = (name, mode, width)
        if key not in self.visits:
            context = self.context(mode, width)
            shot = self.shots / f"{name.replace('/', '-')}-{mode}-{width}.png"
            record = Visit(name, mode, width, {}, shot)
            page = self.open(context, self.base + name + ".html", record)
            record.report = page.evaluate(PROBE, width <= PHONE)
            # a long page on a loaded machine takes longer than playwright's 30 s default
            page.screenshot(path=str(shot), full_page=FULL_PAGE, timeout=120000)
            # the figure checks read the same load (FigureChecks), so no page is loaded again
            if name in FIGURE_PAGES and mode == "dark":
                record.figure_slabs = figure_slabs(page)
            elif name in FIGURE_PAGES and width <= PHONE:
                record.figure_text = page.evaluate(FIGURE_TEXT, FIGURE_IMAGES)
            elif name in FIGURE_PAGES:
                record.caption_weights = page.evaluate(CAPTION_WEIGHTS)
            if mode == "light" and width > PHONE and page.locator("div.solution").count():
                record.solution = open_solution(page)
            record.blocked += context.blocked
            context.close()
            self.visits[key] = record
        return self.visits[key]

    def visible_code_lines(self, name: str) -> int:
        """The non-blank lines of code a reader sees on page ``name`` at 1280 px: the probe's
        count, on a load without MathJax and plotly.js (which change no code cell's fold), so
        that counting the ten chapters on one worker costs a few seconds, not ten full loads."""
        if (name, "light", 1280) in self.visits:
            return self.visits[name, "light", 1280].report["code_lines"]
        context = self.context("light", 1280)
        context.route(re.compile(r".*(mathjax|plotly)", re.I), lambda r: r.abort())
        try:
            page = self.open(context, self.base + name + ".html")
            return page.evaluate(CODE_LINES)
        finally:
            context.close()

    def file_of(self, url: str) -> Path | None:
        """The file under the book for a URL of the local server (None for another origin)."""
        if not url.startswith(self.base):
            return None
        path = unquote(urlsplit(url).path)[1:] or "index.html"
        target = self.html / path
        return target / "index.html" if target.is_dir() else target

    def ids(self, file: Path) -> set[str]:
        if file not in self.anchors:
            parser = Anchors()
            parser.feed(file.read_text(encoding="utf-8"))
            self.anchors[file] = parser.ids
        return self.anchors[file]


def shared_folder(tmp_path_factory) -> Path:
    """The screenshots' folder, one for the run: ``$ROTORS_SCREENSHOTS``, or beside the xdist
    workers' own temporary folders (one folder however many workers took pages)."""
    if os.environ.get("ROTORS_SCREENSHOTS"):
        return Path(os.environ["ROTORS_SCREENSHOTS"])
    root = tmp_path_factory.getbasetemp()
    if os.environ.get("PYTEST_XDIST_WORKER"):
        root = root.parent
    return root / "screenshots"


def merge_into(path: Path, entries: dict[str, object]) -> dict[str, object]:
    """``entries`` added to the JSON object in ``path`` (under a lock: several workers write)."""
    import fcntl

    with open(path.with_suffix(".lock"), "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        merged = json.loads(path.read_text(encoding="utf-8")) if path.is_file() else {}
        merged.update(entries)
        path.write_text(json.dumps(merged, indent=1, sort_keys=True), encoding="utf-8")
    return merged


@pytest.fixture(scope="module")
def site(request, tmp_path_factory):
    require_browser()
    book = request.getfixturevalue("book")
    assert book.returncode == 0, book.log[-3000:]
    shots = shared_folder(tmp_path_factory)
    shots.mkdir(parents=True, exist_ok=True)
    s = Site(book.html, shots)
    yield s
    weights = merge_into(shots / "page-weights.json", {
        name: [size, top] for name, size, top in page_weights(s)})
    (shots / "page-weights.txt").write_text("".join(
        f"{size / 2**20:7.2f} MB  {name}: " + ", ".join(f"{f} {b / 2**10:.0f} kB" for b, f in top)
        + "\n" for name, (size, top) in sorted(weights.items(), key=lambda w: -w[1][0])),
        encoding="utf-8")
    merge_into(shots / "screenshots.json", {
        f"{v.page} {v.mode} {v.width}": str(v.screenshot) for v in s.visits.values()})
    print(f"\nscreenshots and page weights in {shots}")
    s.close()


def page_weights(site: Site) -> list[tuple[str, int, list[tuple[int, str]]]]:
    """Bytes each page loads (HTML, scripts, styles, fonts, images), largest first, with its
    largest files."""
    weights = []
    for (name, mode, width), visit in site.visits.items():
        if mode != "light" or width <= PHONE:
            continue
        files = {site.file_of(url) for url in visit.loaded} - {None}
        sizes = sorted(((f.stat().st_size, str(f.relative_to(site.html))) for f in files
                        if f.is_file()), reverse=True)
        weights.append((name, sum(size for size, _ in sizes), sizes[:6]))
    return sorted(weights, key=lambda w: -w[1])


def source_of(name: str) -> str:
    path = ROOT / f"{name}.md"
    return path.read_text(encoding="utf-8") if path.is_file() else ""


def directives(source: str, *names: str) -> int:
    """How many of the named MyST directives (backtick or colon fences) the source opens."""
    pattern = r"^\s*(`{3,}|:{3,})\{(" + "|".join(re.escape(n) for n in names) + r")\}"
    return len(re.findall(pattern, source, flags=re.M))


PROOF_KINDS = ("theorem", "proof", "lemma", "corollary", "proposition", "definition", "axiom",
               "remark", "conjecture", "criterion", "example", "property", "observation",
               "algorithm", "assumption", "notation")


class PageChecks:
    """Every check of one page (``name``, the class's parameter), on its three visits."""

    @pytest.mark.parametrize("mode", MODES)
    def test_page_is_clean(self, site, name, mode):
        """No console error, no uncaught exception, no failed or off-machine request; its
        screenshot saved; in the light theme, the page light (what it loads within budget)."""
        visit = site.visit(name, mode)
        assert visit.console_errors == []
        assert visit.page_errors == []
        assert visit.blocked == [], "requests that would leave the machine"
        assert visit.failed == []
        expected = ("light", "auto") if mode == "light" else ("dark", "dark")
        assert (visit.report["theme"], visit.report["mode"]) == expected
        assert visit.screenshot.stat().st_size > 10_000
        if mode == "light":
            ((_, size, top),) = [w for w in page_weights(site) if w[0] == name]
            scene = any(f.endswith("plotly-3d.min.js") for _, f in top)
            assert size <= (MAX_SCENE_PAGE_BYTES if scene else MAX_PAGE_BYTES), (size, top)


    @pytest.mark.parametrize("mode", MODES)
    def test_every_formula_is_typeset(self, site, name, mode):
        report = site.visit(name, mode).report
        assert report["untypeset"] == []
        assert report["containers"] >= report["sources"]
        assert report["merrors"] == [], "MathJax reported errors"
        assert report["raw"] == [], "TeX left untypeset in the text"
        if name.startswith("chapters/") and directives(source_of(name), "prf:theorem"):
            assert report["sources"] > 10


    @pytest.mark.parametrize("mode", MODES)
    def test_every_image_and_animation_loads(self, site, name, mode):
        report = site.visit(name, mode).report
        assert report["broken"] == [], "images that did not load"
        for animation in report["animations"]:
            assert animation["loaded"], animation
            assert animation["slider"], f"animation {animation['id']} has no frame slider"
            assert animation["buttons"] == ["Previous frame", "Play", "Next frame"], animation
            assert abs(animation["slider_width"] - animation["image_width"]) < 0.2 * animation[
                "image_width"], "the slider is about as wide as the image"
            assert animation["frames"] > 1
            assert animation["frames_loaded"] == animation["frames"]


    def test_every_scene_is_drawn(self, site, name):
        report = site.visit(name).report
        assert all(scene["drawn"] for scene in report["scenes"]), report["scenes"]
        if re.search(r"\bscenes\.\w+\(", source_of(name)):  # a cell calls a scene function
            assert report["scenes"], "the chapter calls a scene, and none is on the page"


    def test_no_display_is_wider_than_its_box_at_1280_px(self, site, name):
        assert site.visit(name).report["wide_displays"] == []


    def test_theorem_proof_exercise_and_figure_boxes_are_drawn(self, site, name):
        """Each box the source opens is on the page, drawn (not collapsed to nothing)."""
        source = source_of(name)
        counts = site.visit(name).report["counts"]
        expected = {
            "theorem": directives(source, "prf:theorem"),
            "proof_boxes": directives(source, *(f"prf:{kind}" for kind in PROOF_KINDS)),
            "exercise": directives(source, "exercise", "exercise-start"),
            "solution": directives(source, "solution", "solution-start"),
            "figure": len(re.findall(r"^\s*:?name:\s*fig-", source, flags=re.M)),
        }
        for kind, number in expected.items():
            assert counts[kind] == {"all": number, "visible": number}, kind
        assert counts["figure_with_caption"]["all"] == expected["figure"], "a figure lacks a caption"


    def test_links_resolve(self, site, name):
        """Every link to a page of the book reaches a file, and every #fragment exists there."""
        missing = []
        for url in site.visit(name).report["links"]:
            file = site.file_of(url)
            if file is None:
                continue
            if not file.is_file():
                missing.append(f"{url}: no such file")
                continue
            fragment = unquote(urlsplit(url).fragment)
            if fragment and file.suffix == ".html" and fragment not in site.ids(file):
                missing.append(f"{url}: no #{fragment} on {file.relative_to(site.html)}")
        assert missing == []


    def test_scripts_are_loaded_once(self, site, name):
        report = site.visit(name).report
        twice = sorted({s for s in report["srcs"] if report["srcs"].count(s) > 1})
        assert twice == []
        inline = [t[:80] for t in report["inline"] if report["inline"].count(t) > 1]
        assert inline == []
        assert sum("togglebutton" in s for s in report["srcs"]) == 1


    def test_nothing_is_wider_than_a_phone(self, site, name):
        visit = site.visit(name, "light", PHONE)
        report = visit.report
        assert visit.console_errors == [] and visit.page_errors == [] and visit.blocked == []
        assert report["scroll_width"] <= report["viewport"], "the page scrolls sideways"
        assert report["overflow"] == []
        assert report["wide_tables"] == [], "tables whose last columns scroll out of sight unseen"
        assert report["uncued_displays"] == [], "formulas that scroll with no sign that they do"
        assert report["search_buttons"] == 1
        assert visit.screenshot.stat().st_size > 10_000


    def test_a_wide_page_shows_one_search_field(self, site, name):
        """pydata-sphinx-theme adds a header bar with a search field of its own unless
        `navbar_persistent` is set: the sidebar already has one."""
        assert site.visit(name).report["search_buttons"] == 1


class SolutionChecks:
    """The check of a page that has solutions."""

    def test_a_solution_opens_on_click(self, site, name):
        """Clicked on the light 1280 px visit, once its checks and screenshot are taken."""
        solution = site.visit(name).solution
        assert solution, "the page has no solution box"
        assert solution["hidden_before"], "the solution is shown before the reader asks"
        assert solution["opened"], solution
        assert solution["height"] > 60


def page_class(name: str) -> type:
    """The checks of page ``name`` as a class of their own (one xdist scope: one worker)."""
    solutions = directives(source_of(name), "solution", "solution-start")
    bases = ((PageChecks,) + ((SolutionChecks,) if solutions else ())
             + ((FigureChecks,) if name in FIGURE_PAGES else ())
             + ((PictureChecks,) if name in PICTURE_PAGES else ()))
    cls = type("TestPage_" + re.sub(r"\W", "_", name), bases, {"__doc__": f"The page {name}."})
    return pytest.mark.parametrize("name", [name])(cls)


def title_of(site: Site, name: str) -> str:
    """The page's title as the browser shows it (``document.title``), read from its HTML: the
    search test does not load every chapter again on the worker that runs it."""
    import html

    found = re.search(r"<title>(.*?)</title>", (site.html / f"{name}.html").read_text(
        encoding="utf-8"), flags=re.S)
    return " ".join(html.unescape(found.group(1)).split())


def test_search_finds_a_word_from_a_chapter(site):
    """Sphinx's search runs in the page, from searchindex.js: it must find each chapter."""
    chapters = [p for p in PAGES if p.startswith("chapters/")]
    queries = [("Rodrigues", None)] + [(title_of(site, p).split(" — ")[0], p) for p in chapters]
    context = site.context("light", 1280)
    try:
        for query, chapter in queries:
            record = Visit("search", "light", 1280, {}, Path())
            page = site.open(context, f"{site.base}search.html?q={query}", record)
            page.wait_for_selector("#search-results ul.search li a", timeout=30000)
            found = page.eval_on_selector_all("#search-results ul.search li a",
                                              "links => links.map(a => a.href)")
            pages = {urlsplit(u).path.lstrip("/").removesuffix(".html") for u in found}
            assert record.console_errors == [] and record.page_errors == []
            if chapter is None:
                assert pages & set(chapters), f"{query!r} found only {sorted(pages)}"
            else:
                assert chapter in pages, f"{query!r} did not find {chapter}: {sorted(pages)}"
            page.close()
        assert context.blocked == []
    finally:
        context.close()


def test_the_theme_switch_turns_the_page_dark(site):
    context = site.context("light", 1280)
    try:
        record = Visit(PAGES[0], "light", 1280, {}, Path())
        page = site.open(context, site.base + PAGES[0] + ".html", record)
        assert page.evaluate("document.documentElement.dataset.theme") == "light"
        page.locator("button.theme-switch-button").first.click()  # auto -> dark
        assert page.evaluate("document.documentElement.dataset.theme") == "dark"
        assert page.evaluate("localStorage.getItem('mode')") == "dark"
        assert record.console_errors == [] and record.page_errors == []
    finally:
        context.close()


# --- static figures: legible on a phone, no light slab in the dark theme, captions' weight -------
# A static figure is an SVG drawn by rotors.book.plotting: an output image of a cell, or the
# landing page's picture; the animations' frames (inside .rotors-player) are measured elsewhere.
FIGURE_IMAGES = "div.cell_output img, figure img"
SMALLEST_FIGURE_TEXT_PX = 9.0

# For each static figure on the page: its rendered width and the smallest text in it. matplotlib
# writes each text as glyph paths in a group scaled by fontsize/100 (``scale(s -s)``, in the
# SVG's points); the rendered size is that, times the image's rendered width over its width in
# points (sub- and superscripts inside a formula are scaled within their text and not counted).
FIGURE_TEXT = r"""
async (selector) => {
  const images = [...document.querySelectorAll(selector)]
      .filter(img => !img.closest('.rotors-player') && /\.svg(\?|$)/.test(img.currentSrc || img.src));
  const found = [];
  for (const img of images) {
    img.loading = 'eager';
    if (!img.complete) await new Promise(r => { img.onload = r; img.onerror = r; });
    const svg = await (await fetch(img.currentSrc || img.src)).text();
    const width = parseFloat((svg.match(/<svg[^>]*\swidth="([\d.]+)pt"/) || [])[1]);
    const scales = [...svg.matchAll(/scale\(([\d.]+) -([\d.]+)\)/g)].map(m => parseFloat(m[1]));
    const rendered = img.getBoundingClientRect().width;
    const fig = img.closest('figure[id]');
    found.push({ src: (img.getAttribute('src') || '').split('/').pop(), figure: fig ? fig.id : '',
                 rendered: Math.round(rendered), width_pt: width,
                 smallest_px: scales.length ? Math.min(...scales) * 100 * rendered / width : null });
  }
  return found;
}
"""


def figure_pages() -> list[str]:
    """The pages that show a static figure: a cell that calls plotting, or a figure directive."""
    return [p for p in PAGES if re.search(r"\bplotting\.\w+\(|^```\{figure\}", source_of(p),
                                          flags=re.M)]


FIGURE_PAGES = figure_pages()


class FigureChecks:
    """The checks of a page that shows a static figure, each on one of the page's visits."""

    def test_figure_text_is_at_least_9_px_on_a_phone(self, site, name):
        """At 390 px every static figure is drawn at the column's width or less, and its
        smallest text, as rendered, is at least 9 CSS px high."""
        figures = site.visit(name, "light", PHONE).figure_text
        assert figures, "the page shows no static figure"
        small = [f for f in figures if f["smallest_px"] is not None
                 and f["smallest_px"] < SMALLEST_FIGURE_TEXT_PX - 0.05]
        assert small == [], f"text below {SMALLEST_FIGURE_TEXT_PX} px on a phone"

    def test_no_figure_sits_on_a_light_slab_in_the_dark_theme(self, site, name):
        """In the dark theme each static figure, as the page draws it (its pixels sampled from
        a screenshot of the image), is mostly dark: a light panel behind it, or a light face in
        it, would make most of its pixels light."""
        visit = site.visit(name, "dark")
        assert visit.report["theme"] == "dark"
        found = visit.figure_slabs
        assert found["seen"] > 0
        assert found["backgrounds"] <= {"rgba(0, 0, 0, 0)", "transparent"}, found["backgrounds"]
        assert found["slabs"] == [], "figures whose pixels are mostly light in the dark theme"

    def test_captions_and_their_math_share_one_weight(self, site, name):
        """A caption's words are set in the body text's weight, as its inline math is."""
        weights = site.visit(name).caption_weights
        assert weights, "no captions"
        assert all(words == math == "400" for words, math in weights), weights


def light_fraction(png: bytes) -> float:
    """The share of a screenshot's pixels that are light (relative luminance above 0.6)."""
    import io

    import numpy as np
    from PIL import Image

    rgb = np.asarray(Image.open(io.BytesIO(png)).convert("RGB"), dtype=float) / 255.0
    linear = np.where(rgb <= 0.04045, rgb / 12.92, ((rgb + 0.055) / 1.055) ** 2.4)
    return float(((linear @ [0.2126, 0.7152, 0.0722]) > 0.6).mean())


def figure_slabs(page) -> dict:
    """On a page in the dark theme: how many static figures were seen, the background colours
    behind them, and those (file, light share) whose pixels are mostly light."""
    slabs, seen, backgrounds = [], 0, set()
    for image in page.locator(FIGURE_IMAGES).all():
        if image.evaluate("img => !!img.closest('.rotors-player')"):
            continue
        image.scroll_into_view_if_needed()
        image.evaluate("img => img.complete || new Promise(r => { img.onload = r; })")
        share = light_fraction(image.screenshot())
        seen += 1
        if share > 0.08:
            slabs.append((image.get_attribute("src")[-40:], round(share, 3)))
        backgrounds.add(image.evaluate("img => getComputedStyle(img).backgroundColor"))
    return {"seen": seen, "slabs": slabs, "backgrounds": backgrounds}


CAPTION_WEIGHTS = """() => [...document.querySelectorAll('figcaption')].map(c => {
    const math = c.querySelector('mjx-container');
    return [getComputedStyle(c.querySelector('p') || c).fontWeight,
            math ? getComputedStyle(math).fontWeight : '400'];
})"""


SCREEN = 900  # a desktop screen, the height of the 1280 x 900 viewport
CHAPTERS = [p for p in PAGES if re.match(r"chapters/\d\d_", p)]
# writing.md: a picture within the first three screens, and within every four after that, in
# every chapter. The appendices are looked things up in, not read through: the glossary, the API
# reference and the bibliography are lists, and the conventions appendix opens on its table
# and then runs one library a section (14.9 screens without a picture on 23 Dec; issue 21).
PICTURE_PAGES = CHAPTERS
MAX_VISIBLE_CODE_LINES = 945  # issue 21: half of the 1,890 visible before the checks folded


def picture_stretches(report: dict) -> tuple[float, list[tuple[float, str]]]:
    """Where the first picture starts (in screens from the top of the page), and each stretch of
    the article without a picture (in screens) with the section that ends it."""
    top, bottom = report["extent"]
    pictures = report["pictures"]
    first = pictures[0][0] / SCREEN if pictures else float("inf")
    stretches, reached = [], top
    for start, end, section in pictures:
        stretches.append(((start - reached) / SCREEN, section))
        reached = max(reached, end)
    stretches.append(((bottom - reached) / SCREEN, "the end of the page"))
    return first, stretches


class PictureChecks:
    """The check of a chapter: pictures at a reading pace."""

    def test_a_picture_every_four_screens(self, site, name):
        """At 1280 x 900: the first figure, animation, scene or table within three screens,
        and no stretch of more than four screens without one."""
        first, stretches = picture_stretches(site.visit(name).report)
        assert first <= 3.0, f"the first picture starts {first:.1f} screens down"
        long = [f"{length:.1f} screens before {section}" for length, section in stretches
                if length > 4.0]
        assert long == []


def test_visible_code_is_at_most_half_of_what_it_was(site):
    """Non-blank lines of code a reader sees in the ten chapters at 1280 px (folded cells
    count nothing)."""
    lines = {name: site.visible_code_lines(name) for name in CHAPTERS}
    print("\nvisible code lines:", lines, "total", sum(lines.values()))
    assert len(lines) == 10
    assert sum(lines.values()) <= MAX_VISIBLE_CODE_LINES, lines


# one class per page, each a scope of its own for pytest-xdist (see the module docstring)
for _name in PAGES:
    _cls = page_class(_name)
    globals()[_cls.__name__] = _cls
del _name, _cls
