"""Open a report page in headless Chromium (Debian's, driven by Playwright) and say what a user
would see, as JSON on stdout: `python tests/browser.py PAGE.html [ACTIONS.json]`.

A process of its own: Playwright's sync API runs an asyncio loop on greenlets, which must not
share a process with XLA (measured: in one pytest process with the whole suite, XLA later
crashed loading a cached executable).

Reported: console errors and warnings, failed requests, each section's presence and text, each
image's load state and whether its pixels are blank, and the animation canvas: blank or not at
each (task, engine), and whether it moves.
"""

from __future__ import annotations

import io
import json
import sys
from pathlib import Path

import numpy as np

CHROMIUM = "/usr/bin/chromium"
ARGS = ["--no-sandbox", "--disable-gpu", "--disable-background-networking", "--disable-component-update",
        "--disable-sync", "--no-first-run"]


def ink(png: bytes) -> float:
    """The fraction of pixels that differ from the most common colour (the background)."""
    import matplotlib.image as mpimg

    img = (mpimg.imread(io.BytesIO(png), format="png")[..., :3].reshape(-1, 3) * 255).astype(int)
    _, counts = np.unique(img, axis=0, return_counts=True)
    return float(1.0 - counts.max() / len(img))


def look(page_path: str) -> dict:
    from playwright.sync_api import sync_playwright

    out = {"problems": []}
    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=CHROMIUM, args=ARGS)
        page = browser.new_page(viewport={"width": 1280, "height": 900})
        page.on("console", lambda m: out["problems"].append(f"console {m.type}: {m.text}")
                if m.type in ("error", "warning") else None)
        page.on("pageerror", lambda e: out["problems"].append(f"page error: {e}"))
        page.on("requestfailed", lambda r: out["problems"].append(f"request failed: {r.url}"))
        page.goto(Path(page_path).resolve().as_uri())
        # (60 s: the suite runs a process per core, and a loaded machine draws slower)
        page.wait_for_function("document.body.dataset.animationReady === '1'", timeout=60000)
        out["sections"] = page.evaluate("Object.fromEntries([...document.querySelectorAll('section')]"
                                        ".map(s => [s.id, s.innerText]))")
        out["missing_notes"] = page.locator("section#status .missing").count()
        images = page.evaluate("[...document.images].map(i => [i.alt, i.complete, i.naturalWidth])")
        out["images"] = [{"alt": a, "loaded": ok and w > 0, "width": w, "ink": ink(page.locator("img").nth(i).screenshot())}
                         for i, (a, ok, w) in enumerate(images)]
        canvas = page.locator("#anim-canvas")
        tasks = page.evaluate("[...document.getElementById('anim-task').options].map(o => o.value)")
        out["canvas"] = {}
        for engine in ("legopt", "MuJoCo"):
            page.select_option("#anim-engine", engine)
            for task in tasks:
                page.select_option("#anim-task", task)
                page.wait_for_timeout(50)
                out["canvas"][f"{task}|{engine}"] = ink(canvas.screenshot())
        if "nominal-trot" in tasks:  # a trot moves: two screenshots 0.4 s apart differ, and the clock runs
            page.select_option("#anim-engine", "legopt")
            page.select_option("#anim-task", "nominal-trot")
            page.wait_for_function("document.getElementById('anim-time').textContent > 't = 1.6'", timeout=60000)
            a, ta = canvas.screenshot(), page.inner_text("#anim-time")
            page.wait_for_timeout(400)
            out["moves"] = canvas.screenshot() != a and page.inner_text("#anim-time") != ta
        out["clips"] = page.evaluate("Object.fromEntries(Object.entries(JSON.parse(document.getElementById("
                                     "'anim-data').textContent)).map(([r, t]) => [r, Object.fromEntries("
                                     "Object.entries(t).map(([k, c]) => [k, Object.keys(c)]))]))")
        browser.close()
    return out


if __name__ == "__main__":
    print(json.dumps(look(sys.argv[1])))
