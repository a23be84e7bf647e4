"""Benchmark: memory of review mode (`make app`) over 30 page loads, and kernel culling.

    .venv/bin/python benchmarks/serve.py                  # 30 loads, pages closed like a tab
    .venv/bin/python benchmarks/serve.py --close lost     # pages vanish: only culling frees them
    .venv/bin/python benchmarks/serve.py --loads 8 --close lost -- \\
        --MappingKernelManager.cull_idle_timeout=20 --MappingKernelManager.cull_interval=5

Starts the review server (``tools/review_server.py``: Voilà with a Host allow-list, no
request of another site, a folder per page for the exports) with the command of the Makefile's
``app`` target (read from the Makefile, so the two cannot drift; only the port changes; Voilà
reads ``voila.json`` from the repository root as under ``make app``) and throw-away JUPYTER_*, IPYTHONDIR and MPLCONFIGDIR folders. Headless
Chromium then opens the notebooks one after the other, each until its results table (or its
text, for ``00_start``) shows, and closes it:

* ``--close tab`` (default) leaves the page as a browser tab does when it is closed: the unload
  handlers run and Voilà's page asks the server to shut its kernel down.
* ``--close lost`` drops the page without unload handlers (a crashed tab, a laptop that went to
  sleep, a dropped network): its kernel stays until the server culls it.

Memory is the resident set (RSS) of the Voilà server and of every kernel process it started,
read with psutil (a dependency of ipykernel); PSS, which counts shared libraries once, is shown
beside it because that is what adds up on a machine. After the loads the script waits for the
culler (the timeout and interval the server logs) and measures again. It fails if the total RSS
reaches BUDGET_MB.
"""

import argparse
import os
import re
import shlex
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import psutil

ROOT = Path(__file__).resolve().parents[1]
BUDGET_MB = 2048
#: what a page is waiting for: the results table of a calculator, or the text of a lesson
#: without widgets
READY = {"00_start": ".jp-OutputArea-output"}
READY_DEFAULT = ".ls-results table"
#: what the benchmark and tests/test_serving.py allow for one open page (kernel RSS, measured
#: 70-145 MB on 2026-12; see README "Serving a class") and for the server itself (about 100 MB)
PAGE_MB = 200
SERVER_MB = 300


def _screenshot():
    import importlib.util
    spec = importlib.util.spec_from_file_location("screenshot", ROOT / "tools" / "screenshot.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _without_make_calls(text):
    """``text`` without its make expressions (``$(if $(ROOM),--room)``: what make app adds
    only when asked)."""
    out, depth, i = [], 0, 0
    while i < len(text):
        if text.startswith("$(", i):
            depth, i = depth + 1, i + 2
        elif depth and text[i] == "(":
            depth, i = depth + 1, i + 1
        elif depth and text[i] == ")":
            depth, i = depth - 1, i + 1
        else:
            if not depth:
                out.append(text[i])
            i += 1
    return "".join(out)


def app_command(port, bindir=None):
    """The Makefile's ``app`` recipe as an argument list, on ``port`` instead of 8866 (make
    expressions, such as the room option, left out)."""
    bindir = Path(bindir or Path(sys.executable).parent)
    lines = (ROOT / "Makefile").read_text().splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith("app:"))
    recipe = next(line for line in lines[start + 1:] if line.startswith("\t"))
    args = shlex.split(_without_make_calls(recipe.strip().replace("$(BIN)", str(bindir))))
    if not any(a.startswith("--port=") for a in args):
        raise RuntimeError(f"no --port= in the Makefile's app recipe: {recipe!r}")
    return [f"--port={port}" if a.startswith("--port=") else a for a in args]


def notebooks():
    return sorted(p.stem for p in (ROOT / "notebooks").glob("[0-9]*.ipynb"))


class Server:
    """Voilà as ``make app`` starts it, on a free port, with throw-away configuration."""

    def __init__(self, extra=(), tmp=None):
        shot = _screenshot()
        self.port = shot.free_port()
        self._own_tmp = tmp is None
        self.tmp = Path(tmp or tempfile.mkdtemp(prefix="serve-"))
        self.tmp.mkdir(parents=True, exist_ok=True)
        env = dict(os.environ)
        for var, sub in [("JUPYTER_CONFIG_DIR", "cfg"), ("JUPYTER_DATA_DIR", "data"),
                         ("JUPYTER_RUNTIME_DIR", "run"), ("IPYTHONDIR", "ipython"),
                         ("MPLCONFIGDIR", "mpl")]:
            env[var] = str(self.tmp / sub)
        self.command = app_command(self.port) + list(extra)
        self.log_path = self.tmp / "voila.log"
        self._log = open(self.log_path, "w")
        self.proc = subprocess.Popen(self.command, cwd=ROOT, env=env, stdout=self._log,
                                     stderr=subprocess.STDOUT)
        try:
            shot._wait(self.port, self.proc, seconds=120)
        except RuntimeError:
            log = self.log()
            self.stop()
            raise RuntimeError("voila did not start:\n" + log)
        self.process = psutil.Process(self.proc.pid)

    def url(self, nb):
        return f"http://127.0.0.1:{self.port}/voila/render/{nb}.ipynb"

    def log(self):
        self._log.flush()
        return self.log_path.read_text(errors="replace")

    def kernels(self):
        """The kernel processes the server has running."""
        try:
            children = self.process.children(recursive=True)
        except psutil.NoSuchProcess:
            return []
        found = []
        for child in children:
            try:
                if any("ipykernel" in part for part in child.cmdline()):
                    found.append(child)
            except psutil.Error:
                pass
        return found

    def memory(self):
        """{"server": (rss, pss), "kernels": [(pid, rss, pss), ...]} in MB."""
        def mb(proc):
            info = proc.memory_full_info()
            return info.rss / 2**20, getattr(info, "pss", info.rss) / 2**20
        kernels = []
        for k in self.kernels():
            try:
                kernels.append((k.pid, *mb(k)))
            except psutil.Error:      # culled while we looked
                pass
        return {"server": mb(self.process), "kernels": kernels}

    def totals(self):
        m = self.memory()
        return (m["server"][0] + sum(k[1] for k in m["kernels"]),
                m["server"][1] + sum(k[2] for k in m["kernels"]), len(m["kernels"]))

    def cull_settings(self, seconds=120):
        """(idle timeout, interval) in seconds, as the server logs them at its first kernel."""
        deadline = time.time() + seconds
        while time.time() < deadline:
            found = re.search(r"Culling kernels with idle durations > (\d+) seconds at (\d+) "
                              r"second intervals", self.log())
            if found:
                return int(found.group(1)), int(found.group(2))
            time.sleep(0.5)
        return None

    def wait_kernels(self, at_most, seconds):
        """Poll until no more than ``at_most`` kernels run; the count reached."""
        deadline = time.time() + seconds
        while True:
            count = len(self.kernels())
            if count <= at_most or time.time() > deadline:
                return count
            time.sleep(1)

    def stop(self):
        if self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(30)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait(10)
        self._log.close()
        if self._own_tmp:
            shutil.rmtree(self.tmp, ignore_errors=True)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.stop()


def launch(playwright):
    return playwright.chromium.launch(executable_path=shutil.which("chromium") or
                                      "/usr/bin/chromium", args=_screenshot().ARGS)


def load(browser, server, nb, close="tab", timeout=120):
    """Open ``nb`` in a new page until it is ready, measure its kernel, close the page.

    Returns (seconds to ready, kernel RSS MB, kernel PSS MB) of the kernel the page started.
    """
    before = {k.pid for k in server.kernels()}
    page = browser.new_page(viewport={"width": 1366, "height": 768})
    try:
        t0 = time.perf_counter()
        page.goto(server.url(nb), timeout=timeout * 1000)
        page.wait_for_selector(READY.get(nb, READY_DEFAULT), timeout=timeout * 1000)
        seconds = time.perf_counter() - t0
        new = [k for k in server.memory()["kernels"] if k[0] not in before]
        rss, pss = (new[0][1], new[0][2]) if new else (float("nan"), float("nan"))
        if close == "tab":          # unload handlers run, as when a tab is closed
            page.goto("about:blank", timeout=timeout * 1000)
    finally:
        page.close()                # Playwright's close skips unload handlers
    return seconds, rss, pss


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--loads", type=int, default=30)
    parser.add_argument("--close", choices=["tab", "lost"], default="tab")
    parser.add_argument("extra", nargs="*", help="more Voilà flags (after --)")
    args = parser.parse_args(sys.argv[1:] if argv is None else argv)
    if not shutil.which("chromium") and not Path("/usr/bin/chromium").exists():
        print("   skipped: chromium is not installed (apt-get install -y chromium)")
        return
    from playwright.sync_api import sync_playwright

    names = notebooks()
    rows = {nb: [] for nb in names}
    with Server(args.extra) as server, sync_playwright() as p:
        shown = " ".join(server.command).replace(str(Path(sys.executable).parent) + "/", "")
        print(f"   {shown}   (run in the repository root, so voila.json applies)")
        idle = server.totals()
        browser = launch(p)
        peak = idle
        try:
            for i in range(args.loads):
                nb = names[i % len(names)]
                rows[nb].append(load(browser, server, nb, args.close))
                now = server.totals()
                peak = max(peak, now)
            after_loads = server.totals()
        finally:
            browser.close()
        ended = time.time()
        cull = server.cull_settings(seconds=5)
        if cull:
            remaining = max(0, ended + sum(cull) + 30 - time.time())
            server.wait_kernels(0, remaining)
        after_cull = server.totals()
        culled = server.log().count("Culling '")

    print(f"   {args.loads} page loads, pages closed as: {args.close}; cull timeout/interval "
          f"{cull[0] if cull else '-'} s / {cull[1] if cull else '-'} s")
    print(f"   {'notebook':<20}{'loads':>6}{'ready s':>9}{'kernel RSS MB':>15}{'PSS MB':>8}")
    for nb, got in rows.items():
        if got:
            print(f"   {nb:<20}{len(got):>6}{statistics.median(g[0] for g in got):>9.1f}"
                  f"{statistics.median(g[1] for g in got):>15.0f}"
                  f"{statistics.median(g[2] for g in got):>8.0f}")
    everything = [g for got in rows.values() for g in got]
    per_page = statistics.mean(g[1] for g in everything)
    print(f"   {'memory per open page (mean kernel)':<35}{per_page:>11.0f} MB RSS"
          f"{statistics.mean(g[2] for g in everything):>6.0f} MB PSS")
    print(f"   {'':<22}{'total RSS MB':>13}{'total PSS MB':>14}{'live kernels':>14}")
    for label, (rss, pss, n) in [("server idle", idle), ("peak during loads", peak),
                                 (f"after {args.loads} loads", after_loads),
                                 ("after culling", after_cull)]:
        print(f"   {label:<22}{rss:>13.0f}{pss:>14.0f}{n:>14}")
    print(f"   kernels culled by the server: {culled}")
    worst = max(peak[0], after_loads[0]) if args.close == "tab" else after_cull[0]
    print(f"   ratio to the {BUDGET_MB} MB budget: {worst / BUDGET_MB:.2f}"
          f" ({'peak' if args.close == 'tab' else 'after culling'})")
    if worst >= BUDGET_MB:
        raise AssertionError(f"total RSS {worst:.0f} MB is over the {BUDGET_MB} MB budget")


if __name__ == "__main__":
    main()
