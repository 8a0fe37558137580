"""Screenshots of the built documentation site, as a reader's browser shows it.

Serves ``docs/_build/html`` on 127.0.0.1 and has headless Chromium (Debian's package
``chromium``: ``apt-get install chromium``) render a few pages to PNG files, so that a
person can look at the site as it is: the index, a guide, an API page and a gallery
page by default.  Build the site first (``python3 tools/dev.py docs``)::

    python3 tools/screenshots.py                  # writes out/screenshots/*.png
    python3 tools/screenshots.py --page cli.html  # other pages of the site
"""

from __future__ import annotations

import argparse
import functools
import http.server
import shutil
import subprocess
import sys
import tempfile
import threading
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SITE = ROOT / "docs" / "_build" / "html"
PAGES = (
    "index.html",
    "stability.html",
    "api/gyrocompass.solvers.html",
    "auto_examples/plot_02_exact_solution.html",
)
# Flags for a machine without a network or a screen (the closed network refuses
# Chromium's background connections, many at a time).
FLAGS = (
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--hide-scrollbars",
)


def _serve(directory: Path) -> http.server.ThreadingHTTPServer:
    handler = functools.partial(http.server.SimpleHTTPRequestHandler, directory=str(directory))
    handler.log_message = lambda *args: None  # type: ignore[assignment, method-assign]
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    return server


def screenshot(browser: str, url: str, out: Path, size: str) -> None:
    """Render ``url`` into ``out`` (PNG), after the page's scripts (MathJax) have run."""
    with tempfile.TemporaryDirectory() as profile:
        subprocess.run(
            [
                browser,
                *FLAGS,
                f"--user-data-dir={profile}",
                f"--window-size={size}",
                "--virtual-time-budget=8000",  # let MathJax typeset before the picture
                f"--screenshot={out}",
                url,
            ],
            check=True,
            capture_output=True,
            timeout=120,
        )


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--page", action="append", help="a page of the site (repeatable)")
    parser.add_argument("--out", default=str(ROOT / "out" / "screenshots"))
    parser.add_argument("--size", default="1280,1600", help="window WIDTH,HEIGHT in pixels")
    args = parser.parse_args(argv)
    browser = shutil.which("chromium") or shutil.which("chromium-browser")
    if browser is None:
        sys.exit("tools/screenshots.py: no chromium on PATH (apt-get install chromium)")
    if not (SITE / "index.html").exists():
        sys.exit(f"tools/screenshots.py: no site in {SITE}; build it: python3 tools/dev.py docs")
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    server = _serve(SITE)
    try:
        for page in args.page or PAGES:
            target = out / (page.replace("/", "_").removesuffix(".html") + ".png")
            screenshot(browser, f"http://127.0.0.1:{server.server_port}/{page}", target, args.size)
            print(target)
    finally:
        server.shutdown()
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
