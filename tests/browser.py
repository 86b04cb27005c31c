"""Test helper: render an HTML replay in headless Chromium and look at the picture.

Reused by every test that checks a meshcat replay in a real browser.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import tempfile
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")


def require_chromium() -> str:
    """The Chromium binary; skip on a developer machine without it, fail in CI."""
    if CHROMIUM is None:
        if os.environ.get("CI"):
            pytest.fail("chromium is not installed; .ci/run installs Debian's chromium")
        pytest.skip("chromium not installed (apt-get install chromium)")
    return CHROMIUM


def screenshot(html: Path, *, width: int = 800, height: int = 600, attempts: int = 2) -> np.ndarray:
    """RGB screenshot (height x width x 3, uint8) of a local HTML file.

    Chromium's ``--timeout`` (real time) is used, not ``--virtual-time-budget``: with an
    animated meshcat replay the virtual-time run hung about one time in six here, the real-time
    one never did. A hung browser is killed after 60 s and tried again once.
    """
    binary = require_chromium()
    for attempt in range(attempts):
        with tempfile.TemporaryDirectory() as profile:
            png = Path(profile) / "shot.png"
            try:
                subprocess.run(
                    [binary, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                     "--no-first-run", "--disable-background-networking",
                     "--disable-component-update", "--disable-sync", f"--user-data-dir={profile}",
                     "--use-gl=swiftshader", "--enable-unsafe-swiftshader",
                     f"--window-size={width},{height}", "--timeout=6000", f"--screenshot={png}",
                     Path(html).resolve().as_uri()],
                    check=True, capture_output=True, timeout=60,
                )  # fmt: skip
            except subprocess.TimeoutExpired:
                if attempt + 1 == attempts:
                    raise
                continue
            return np.asarray(Image.open(png).convert("RGB"))
    raise AssertionError("unreachable")


def cassie_pixel_fraction(image: np.ndarray) -> float:
    """Fraction of pixels in Cassie's orange (the model's material, rgba 0.9 0.5 0.1)."""
    r, g, b = (image[..., i].astype(int) for i in range(3))
    orange = (r > 140) & (r - b > 90) & (g > 0.35 * r) & (g < 0.8 * r)
    return float(orange.mean())
