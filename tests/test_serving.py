"""Serving a class: review mode (`make app`) frees the kernels of pages that are gone.

Voilà starts one kernel per page load. With ``voila.json`` (read by Voilà from the repository
root, where ``make app`` runs it) a tab that is closed asks the server to shut its kernel down,
and the kernel of a page that vanished without saying so (crashed tab, sleeping laptop) is
culled once it has been idle and unconnected for ``cull_idle_timeout``; the kernel of an open
page is never culled. The server is started by ``benchmarks/serve.py`` exactly as ``make app``
starts it, with a short cull timeout given on the command line.

The browser tests need Chromium (``apt-get install -y chromium``); skipped where it is missing,
failed under CI.
"""

import json
import re
from pathlib import Path

import pytest

from conftest import load_script, needs_program

ROOT = Path(__file__).resolve().parents[1]
serve = load_script("benchmarks/serve.py")

CULL, INTERVAL = 15, 2          # seconds; make app uses 300 s and 60 s (voila.json)
N = 6                           # page loads that are dropped without closing
CALCULATORS = [nb for nb in serve.notebooks() if nb != "00_start"]


def test_make_app_culls_only_kernels_without_a_page():
    config = json.loads((ROOT / "voila.json").read_text())
    cull = config["MappingKernelManager"]
    assert cull["cull_idle_timeout"] > 0 and cull["cull_interval"] > 0
    assert cull["cull_connected"] is False and cull["cull_busy"] is False
    # the page's own shutdown request on unload needs this (voila-dashboards/voila#1458)
    assert config["Voila"]["tornado_settings"]["disable_check_xsrf"] is True
    command = serve.app_command(9999)
    assert Path(command[0]).name == "voila" and "--port=9999" in command
    assert not any("cull" in arg or "config_file" in arg for arg in command)


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    needs_program("chromium")
    pytest.importorskip("playwright.sync_api")
    srv = serve.Server([f"--MappingKernelManager.cull_idle_timeout={CULL}",
                        f"--MappingKernelManager.cull_interval={INTERVAL}"],
                       tmp=tmp_path_factory.mktemp("serve"))
    yield srv
    srv.stop()


def _started(server):
    return re.findall(r"Kernel started: ([0-9a-f-]{36})", server.log())


def _culled(server):
    return re.findall(r"Culling '\w+' kernel '[^']*' \(([0-9a-f-]{36})\)", server.log())


@pytest.mark.external
def test_closed_tab_shuts_its_kernel_down(server, browser):
    assert server.wait_kernels(0, 60) == 0
    serve.load(browser, server, "02_speed", close="tab")
    kernel = _started(server)[-1]
    assert server.wait_kernels(0, 60) == 0, "the closed tab's kernel is still running"
    log = server.log()
    assert "'_xsrf' argument missing" not in log
    assert kernel not in _culled(server), "culled, not shut down by the page"


@pytest.mark.external
def test_lost_pages_are_culled_and_memory_stays_bounded(server, browser):
    assert server.wait_kernels(0, 60) == 0
    assert server.cull_settings() == (CULL, INTERVAL)
    # one page stays open the whole time: its kernel must survive the culling
    page = browser.new_page()
    page.goto(server.url("01_thrust"), timeout=120_000)
    page.wait_for_selector(serve.READY_DEFAULT, timeout=120_000)
    kept = _started(server)[-1]
    try:
        sizes, peak = [], server.totals()
        for i in range(N):
            _, rss, _ = serve.load(browser, server, CALCULATORS[(i + 1) % len(CALCULATORS)],
                                   close="lost")
            sizes.append(rss)
            peak = max(peak, server.totals())
            assert len(server.kernels()) >= 2, "a lost page's kernel vanished before culling"
        dropped = _started(server)[-N:]
        assert all(size < serve.PAGE_MB for size in sizes), sizes
        bound = serve.SERVER_MB + (N + 1) * serve.PAGE_MB
        assert peak[0] < bound, f"{peak[0]:.0f} MB with {peak[2]} kernels (bound {bound} MB)"

        left = server.wait_kernels(1, CULL + INTERVAL + 90)
        assert left == 1, f"{left} kernels still running"
        culled = _culled(server)
        assert set(dropped) <= set(culled)
        assert kept not in culled, "the open page's kernel was culled"
        rss, _, kernels = server.totals()
        assert kernels == 1 and rss < serve.SERVER_MB + serve.PAGE_MB, rss
        assert page.locator(serve.READY_DEFAULT).count() == 1
    finally:
        page.close()
