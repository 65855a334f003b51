"""report.html of a small real paper-2 run, opened in headless Chromium (Debian's `chromium`)
over the DevTools protocol on a pipe: every table of report.md is on the page with its
columns, every figure decoded at the PNG's own size, and a screenshot is saved beside it.

Without /usr/bin/chromium the test is skipped, unless LOCOMO_REQUIRE_CHROMIUM=1 (set by
.ci/run, which installs the package) turns that into a failure.
"""

from __future__ import annotations

import base64
import fcntl
import io
import json
import os
import re
import subprocess
import sys
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from PIL import Image

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "viz"))
from small_runs import PAPER2_SHORT, small_run  # noqa: E402

CHROMIUM = Path("/usr/bin/chromium")
FLAGS = ("--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--hide-scrollbars", "--mute-audio", "--remote-debugging-pipe")
TIMEOUT_S = 60
SCREENSHOT_MAX_HEIGHT_PX = 6000
# Runs in the page once it has loaded: waits for every image to decode, then reports.
PAGE_CHECK = """Promise.all([...document.images].map(i => i.decode().catch(() => null)))
.then(() => ({
  tables: [...document.querySelectorAll('table')].map(t => ({
    caption: t.caption ? t.caption.textContent : null,
    columns: [...t.querySelectorAll('thead th')].map(th => th.textContent),
    rows: t.querySelectorAll('tbody tr').length})),
  images: [...document.images].map(i => ({alt: i.alt, width: i.naturalWidth,
                                         height: i.naturalHeight})),
  height: document.documentElement.scrollHeight}))"""


class Browser:
    """Headless Chromium driven over --remote-debugging-pipe (fd 3: commands in, fd 4: replies
    out, NUL-terminated JSON), with a fresh profile directory."""

    def __init__(self, profile: Path):
        to_chrome_r, self._to_chrome = map(_above_4, os.pipe())
        self._from_chrome, from_chrome_w = map(_above_4, os.pipe())

        def wire() -> None:
            os.dup2(to_chrome_r, 3)
            os.dup2(from_chrome_w, 4)

        self.process = subprocess.Popen(
            [str(CHROMIUM), *FLAGS, f"--user-data-dir={profile}", "about:blank"],
            preexec_fn=wire, close_fds=False, stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL)
        os.close(to_chrome_r)
        os.close(from_chrome_w)
        self._buffer = b""
        self._next_id = 0
        self._events: list[dict[str, Any]] = []

    def send(self, method: str, session: str | None = None, **params: Any) -> dict[str, Any]:
        self._next_id += 1
        message: dict[str, Any] = {"id": self._next_id, "method": method, "params": params}
        if session:
            message["sessionId"] = session
        os.write(self._to_chrome, json.dumps(message).encode() + b"\0")
        while True:
            reply = self._read()
            if reply.get("id") == self._next_id:
                assert "error" not in reply, f"{method}: {reply['error']}"
                return reply["result"]
            self._events.append(reply)

    def wait_event(self, method: str) -> dict[str, Any]:
        while True:
            for event in self._events:
                if event.get("method") == method:
                    self._events.remove(event)
                    return event
            self._events.append(self._read())

    def _read(self) -> dict[str, Any]:
        while b"\0" not in self._buffer:
            chunk = os.read(self._from_chrome, 1 << 20)
            assert chunk, "chromium closed the DevTools pipe"
            self._buffer += chunk
        message, self._buffer = self._buffer.split(b"\0", 1)
        return json.loads(message)

    def close(self) -> None:
        try:
            self.send("Browser.close")
        finally:
            self.process.wait(timeout=TIMEOUT_S)
            os.close(self._to_chrome)
            os.close(self._from_chrome)


def _above_4(fd: int) -> int:
    """The fd moved to 5 or above, so dup2 onto 3 and 4 in the child never overwrites a pipe
    end not yet copied (and always copies: dup2(3, 3) would keep close-on-exec set)."""
    moved = fcntl.fcntl(fd, fcntl.F_DUPFD_CLOEXEC, 5)
    os.close(fd)
    return moved


def inspect_page(html: Path, profile: Path, screenshot: Path) -> dict[str, Any]:
    """Load `html`, run PAGE_CHECK, save a full-page PNG screenshot (capped in height)."""
    browser = Browser(profile)
    try:
        target = browser.send("Target.createTarget", url="about:blank")["targetId"]
        session = browser.send("Target.attachToTarget", targetId=target, flatten=True)[
            "sessionId"]
        browser.send("Page.enable", session)
        browser.send("Emulation.setDeviceMetricsOverride", session, width=1200, height=900,
                     deviceScaleFactor=1, mobile=False)
        browser.send("Page.navigate", session, url=html.resolve().as_uri())
        browser.wait_event("Page.loadEventFired")
        result = browser.send("Runtime.evaluate", session, expression=PAGE_CHECK,
                              returnByValue=True, awaitPromise=True)["result"]["value"]
        height = min(result["height"], SCREENSHOT_MAX_HEIGHT_PX)
        shot = browser.send("Page.captureScreenshot", session, format="png",
                            captureBeyondViewport=True,
                            clip={"x": 0, "y": 0, "width": 1200, "height": height, "scale": 1})
        screenshot.write_bytes(base64.b64decode(shot["data"]))
        return result
    finally:
        browser.close()


def markdown_tables(markdown: str) -> list[tuple[str, list[str], int]]:
    """(caption, columns, number of rows) of every table in report.md: a **caption** line, a
    blank line, the header row, the separator, the rows."""
    found = re.findall(r"^\*\*(.+)\*\*\n\n\| (.+) \|\n\|(?:---\|)+\n((?:\|.*\|\n)*)", markdown,
                       re.MULTILINE)
    return [(caption, header.split(" | "), body.count("\n")) for caption, header, body in found]


def markdown_figures(markdown: str) -> dict[str, str]:
    return dict(re.findall(r"^!\[(.+)\]\((.+)\)$", markdown, re.MULTILINE))


@pytest.fixture(scope="module")
def chromium() -> Path:
    if not CHROMIUM.exists():
        if os.environ.get("LOCOMO_REQUIRE_CHROMIUM") == "1":
            pytest.fail(f"{CHROMIUM} missing: apt-get install -y chromium")
        pytest.skip(f"{CHROMIUM} not installed (Debian package chromium)")
    return CHROMIUM


def test_report_page_shows_every_table_and_figure(chromium, tmp_path_factory, tmp_path) -> None:
    run_dir = small_run(tmp_path_factory, "paper2_short", PAPER2_SHORT)
    markdown = (run_dir / "report.md").read_text()
    screenshot = run_dir / "report_screenshot.png"
    page = inspect_page(run_dir / "report.html", tmp_path / "profile", screenshot)
    tables = markdown_tables(markdown)
    assert len(tables) >= 3
    assert [(t["caption"], t["columns"], t["rows"]) for t in page["tables"]] == tables
    assert sum(rows for _, _, rows in tables) >= 8
    figures = markdown_figures(markdown)
    assert len(figures) >= 4
    assert sorted(i["alt"] for i in page["images"]) == sorted(figures)
    for image in page["images"]:
        width, height = Image.open(run_dir / figures[image["alt"]]).size
        assert (image["width"], image["height"]) == (width, height), image["alt"]
    pixels = np.asarray(Image.open(screenshot).convert("L"))
    assert pixels.shape[1] == 1200 and pixels.shape[0] >= 900 and pixels.std() > 10


def test_a_broken_image_is_reported(chromium, tmp_path) -> None:
    """The check can fail: an image that does not decode has natural width 0."""
    png = io.BytesIO()
    Image.new("RGB", (7, 5), "red").save(png, format="png")
    good = base64.b64encode(png.getvalue()).decode()
    page = tmp_path / "page.html"
    page.write_text(f"<html><body><img alt='good' src='data:image/png;base64,{good}'>"
                    "<img alt='bad' src='data:image/png;base64,AAAA'></body></html>")
    result = inspect_page(page, tmp_path / "profile", tmp_path / "shot.png")
    sizes = {i["alt"]: (i["width"], i["height"]) for i in result["images"]}
    assert sizes == {"good": (7, 5), "bad": (0, 0)} and result["tables"] == []
