"""Serving a class: review mode (`make app`) frees the kernels of pages that are gone.

Voilà starts one kernel per page load. With ``voila.json`` (read by Voilà from the repository
root, where ``make app`` runs it) a tab that is closed asks the server to shut its kernel down,
and the kernel of a page that vanished without saying so (crashed tab, sleeping laptop) is
culled once it has been idle and unconnected for ``cull_idle_timeout``; the kernel of an open
page is never culled. The server is started by ``benchmarks/serve.py`` exactly as ``make app``
starts it (``tools/review_server.py``), with a short cull timeout given on the command line.

It is safe on a shared network: it answers only to its own names (a DNS-rebinding page's
``Host`` is refused), refuses requests sent by another site's page (no kernel started, none
shut down), exports each page's workbooks into a folder of its own, shows no folder of the
server, and with the room's login on refuses whoever lacks the token; each is tested with
plain HTTP requests or Chromium against a server on 127.0.0.1.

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
    assert command[1] == "tools/review_server.py" and "--port=9999" in command
    assert "--Voila.ip=127.0.0.1" in command and "--room" not in command
    assert not any("cull" in arg or "config_file" in arg for arg in command)
    # make app ROOM=1 adds the room option, nothing else
    recipe = (ROOT / "Makefile").read_text().split("\napp:", 1)[1].split("\n")[1]
    assert recipe.endswith(" $(if $(ROOM),--room)"), recipe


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


# --- a review server safe on a shared network (issue 18, item 3) -----------------------------
# Plain HTTP requests to the server `make app` starts (on 127.0.0.1): a request with another
# site's Host (DNS rebinding), or sent by another site's page (cross-site), is refused before
# any handler runs, so it lists nothing and starts no kernel.

FOREIGN_HOSTS = ["evil.example", "evil.example:{port}", "127.0.0.1.evil.example:{port}",
                 "localhost.evil.example"]
CROSS_SITE = [{"Sec-Fetch-Site": "cross-site"}, {"Sec-Fetch-Site": "same-site"},
              {"Origin": "http://evil.example"}, {"Origin": "null"},
              {"Referer": "http://evil.example/page.html"},
              {"Referer": "http://127.0.0.1:1/elsewhere"}]


def _request(server, path, headers=None, method="GET", body=None, port=None):
    """(status, headers {lower-case name: value}, body text) of one plain HTTP request."""
    import http.client
    conn = http.client.HTTPConnection("127.0.0.1", port or server.port, timeout=120)
    try:
        conn.request(method, path, body=body, headers=dict(headers or {}))
        response = conn.getresponse()
        return (response.status, {k.lower(): v for k, v in response.getheaders()},
                response.read().decode("utf-8", "replace"))
    finally:
        conn.close()


def _shut_down(server, kernels, port=None, headers=None):
    """Ask the server to shut ``kernels`` down, as a closing page does."""
    for kernel in kernels:
        _request(server, f"/voila/api/shutdown/{kernel}", method="POST", body=b"",
                 port=port, headers=headers)


def _no_server_paths(text, server):
    for path in (str(ROOT), str(server.tmp), "/tmp/", "/work/", str(Path.home())):
        assert path not in text, f"{path!r} shown to a visitor"


@pytest.mark.external
def test_a_foreign_host_is_refused_and_starts_no_kernel(server):
    """DNS rebinding: a page of evil.example that resolves to the server reaches it with
    `Host: evil.example`; it gets no listing, no notebook and starts no kernel."""
    started = len(_started(server))
    for host in FOREIGN_HOSTS:
        host = host.format(port=server.port)
        for path in ["/", "/voila/tree", "/voila/api/contents/", "/voila/render/07_sizing.ipynb",
                     "/api/kernels/00000000-0000-0000-0000-000000000000"]:
            status, _, body = _request(server, path, {"Host": host})
            assert status in (400, 403), (host, path, status)
            assert "07_sizing" not in body
            _no_server_paths(body, server)
        status, _, _ = _request(server, "/voila/api/shutdown/x", {"Host": host}, method="POST",
                                body=b"")
        assert status in (400, 403), (host, status)
    assert len(_started(server)) == started, "a request with a foreign Host started a kernel"
    assert "Refused" in server.log()
    # the names of the machine itself are served
    for host in [f"127.0.0.1:{server.port}", f"localhost:{server.port}", "localhost"]:
        status, _, body = _request(server, "/voila/api/contents/", {"Host": host})
        assert status == 200 and "07_sizing" in body, host


@pytest.mark.external
def test_a_cross_site_request_starts_no_kernel(server):
    """A page of another site that links, frames or fetches a notebook (GETs that start a
    kernel each) is refused; the refusal offers a same-site link to open the notebook."""
    started = len(_started(server))
    path = "/voila/render/07_sizing.ipynb"
    for headers in CROSS_SITE:
        status, got, body = _request(server, path, headers)
        assert status == 403, (headers, status)
        assert "frame-ancestors 'none'" in got.get("content-security-policy", "")
        assert f'href="{path}"' in body, body          # one click on the server's own page
        _no_server_paths(body, server)
    assert len(_started(server)) == started, "a cross-site request started a kernel"
    # the page's own requests, and a typed or bookmarked address, start one
    same = {"Sec-Fetch-Site": "same-origin", "Referer": f"http://127.0.0.1:{server.port}/"}
    for headers in [same, {"Sec-Fetch-Site": "none"}]:
        status, _, body = _request(server, "/voila/render/00_start.ipynb", headers)
        assert status == 200, (headers, status)
    new = _started(server)[started:]
    assert len(new) == 2
    _shut_down(server, new)
    assert server.wait_kernels(0, 60) == 0


@pytest.mark.external
def test_a_cross_site_page_in_chromium_starts_no_kernel(server, browser):
    """In Chromium, a page of another site (attacker.test) that frames, embeds and fetches a
    notebook starts no kernel; a visitor who follows its link gets the refusal page, and
    its link opens the notebook."""
    url = server.url("00_start")
    started = len(_started(server))
    page = browser.new_page()
    try:
        page.route("http://attacker.test/**", lambda route: route.fulfill(
            content_type="text/html", body=f"""<!DOCTYPE html><title>attacker</title>
            <iframe src="{url}"></iframe><img src="{url}?img"><a id="go" href="{url}">go</a>
            <script>fetch("{url}?fetch", {{mode: "no-cors"}}).catch(() => 0);
            fetch("{url}?cors").catch(() => 0);</script>"""))
        page.goto("http://attacker.test/", timeout=60_000)
        page.wait_for_timeout(4000)
        assert len(_started(server)) == started, "the attacker's page started a kernel"
        page.click("#go")
        page.wait_for_selector("a.ls-open", timeout=60_000)
        assert len(_started(server)) == started
        page.click("a.ls-open")                                   # same-origin now
        page.wait_for_selector(serve.READY["00_start"], timeout=120_000)
        assert len(_started(server)) == started + 1
        page.goto("about:blank")                                  # closes like a tab
    finally:
        page.close()
    assert server.wait_kernels(0, 60) == 0


@pytest.mark.external
def test_nothing_the_server_shows_names_its_folders(server, browser):
    """Error pages, refusals, the listing and the notebooks in the browser show no path of
    the server's file system."""
    for path in ["/", "/voila/tree", "/voila/tree/nothing", "/voila/render/nothing.ipynb",
                 "/voila/render/..%2f..%2fMakefile", "/voila/files/Makefile",
                 "/voila/static/nothing.js", "/voila/api/contents/"]:
        status, _, body = _request(server, path)
        _no_server_paths(body, server)
    page = browser.new_page()
    try:
        for nb in ["00_start", "07_sizing"]:
            page.goto(server.url(nb), timeout=120_000)
            page.wait_for_selector(serve.READY.get(nb, serve.READY_DEFAULT), timeout=120_000)
            _no_server_paths(page.content(), server)
    finally:
        page.goto("about:blank")
        page.close()
    assert server.wait_kernels(0, 60) == 0


def _export(page, name):
    row = page.locator(".ls-export").first
    box = row.locator("input[type=text]").first
    box.fill(name)
    box.press("Enter")
    row.get_by_role("button", name="Export to Excel (.xlsx)").click()
    status = row.locator(".ls-export-status")
    status.locator(".ls-ok, .ls-error").wait_for(timeout=60_000)
    status = status.inner_text()
    assert "wrote" in status, status
    link = row.locator(".ls-link-xlsx a.ls-download")
    link.wait_for(timeout=60_000)
    with page.expect_download(timeout=60_000) as info:
        link.click()
    return status, Path(info.value.path()).read_bytes()


@pytest.mark.external
def test_two_visitors_export_under_one_name_and_each_gets_their_own_book(server, browser):
    """Two pages export 07's workbook under the same name, one after changing the case: each
    succeeds (no 'already exists'), each link holds that page's own book, out/ gets nothing,
    and neither status names a folder of the server."""
    import io
    from openpyxl import load_workbook
    from leadscrew.cases import load_case
    name = f"shared-{__import__('os').getpid()}"
    shared = ROOT / "out" / f"{name}.xlsx"
    pages = [browser.new_page(viewport={"width": 1366, "height": 768}) for _ in range(2)]
    try:
        for page in pages:
            page.goto(server.url("07_sizing"), timeout=120_000)
            page.wait_for_selector(serve.READY_DEFAULT, timeout=120_000)
        choice = pages[1].locator(".widget-dropdown select").first
        options = choice.locator("option").all_inner_texts()
        choice.select_option(label=next(o for o in options if "teaching.toml" in o))
        pages[1].wait_for_timeout(3000)
        got = [_export(page, name) for page in pages]
        for status, _ in got:
            assert f"wrote {name}.xlsx" in status and "already exists" not in status, status
            _no_server_paths(status, server)
        assert got[0][1] != got[1][1], "both pages got the same workbook"
        for (_, data), case in zip(got, ["thk_transfer.toml", "teaching.toml"]):
            book = load_workbook(io.BytesIO(data))
            texts = {str(c.value) for sheet in book for row in sheet.iter_rows() for c in row
                     if c.value is not None}
            assert load_case(ROOT / "data" / "cases" / case).name in texts, case
        assert not shared.exists(), "the review server wrote into the shared out/"
    finally:
        shared.unlink(missing_ok=True)
        for page in pages:
            page.goto("about:blank")
            page.close()
    assert server.wait_kernels(0, 60) == 0
    # the pages' folders went with their kernels
    base = Path(re.search(r"folder per page under (\S+)", server.log()).group(1))
    assert base.is_dir() and list(base.iterdir()) == []


def test_review_mode_exports_into_a_folder_of_the_page_and_make_lab_into_out(
        tmp_path, monkeypatch):
    """The kernels of the review server (LEADSCREW_REVIEW set) export into a folder of their
    own under the server's folder, and say so without naming it; elsewhere (make lab) the
    export goes to out/."""
    from leadscrew.cases import load_case
    from leadscrew.views import downloads
    case = load_case(ROOT / "data" / "cases" / "thk_transfer.toml")
    ax = case.axis()
    spec = lambda: ({"main": (ax.axis, ax.profile, ax.screw, ax.installation,  # noqa: E731
                              ax.motor, ax.requirements)}, {"name": case.name}, None)
    monkeypatch.delenv(downloads.REVIEW_ENV, raising=False)
    monkeypatch.setattr(downloads, "_PAGE_FOLDER", [])
    assert downloads.ExportControl(spec, "b").folder.value == ROOT / "out"
    monkeypatch.setenv(downloads.REVIEW_ENV, str(tmp_path))
    control = downloads.ExportControl(spec, "book")
    folder = control.folder.value
    assert folder.parent == tmp_path and folder.name.startswith("page-")
    assert control.private
    written = control.export()
    assert written == folder / "book.xlsx" and written.is_file()
    assert not (ROOT / "out" / "book.xlsx").exists() or \
        (ROOT / "out" / "book.xlsx").read_bytes() != written.read_bytes()
    assert "for this page only" in control.status.value
    _no_server_paths(control.status.value, type("S", (), {"tmp": tmp_path})())
    assert downloads.ExportControl(spec, "c").folder.value == folder    # one per kernel


# --- a login for serving a room ---------------------------------------------------------------
TOKEN = "room-test-token"


@pytest.fixture(scope="module")
def login_server(tmp_path_factory):
    """The review server with the room's login on (a token), still on 127.0.0.1."""
    needs_program("chromium")
    srv = serve.Server([f"--token={TOKEN}", "--ReviewServer.hosts=review.test"],
                       tmp=tmp_path_factory.mktemp("login"))
    yield srv
    srv.stop()


@pytest.mark.external
def test_with_the_login_on_a_request_without_it_is_refused(login_server):
    srv = login_server
    for host in [f"127.0.0.1:{srv.port}", "review.test"]:
        for path in ["/", "/voila/tree", "/voila/render/07_sizing.ipynb", "/voila/api/contents/"]:
            status, got, body = _request(srv, path, {"Host": host})
            assert status in (302, 401, 403), (path, status)
            assert "07_sizing" not in body
            if status == 302:
                assert "/login" in got["location"]
    assert _started(srv) == []
    # the token opens the listing and a notebook; the login page takes it as a password
    status, _, body = _request(srv, f"/voila/api/contents/?token={TOKEN}")
    assert status == 200 and "07_sizing" in body
    status, _, body = _request(srv, f"/voila/render/00_start.ipynb?token={TOKEN}",
                               {"Host": "review.test"})
    assert status == 200
    assert len(_started(srv)) == 1
    _shut_down(srv, _started(srv), headers={"Authorization": f"token {TOKEN}"})
    assert srv.wait_kernels(0, 60) == 0
    # the login page takes the token as its password and the browser keeps a cookie;
    # another site's page cannot log in
    import urllib.parse
    form = urllib.parse.urlencode({"password": TOKEN}).encode()
    own = {"Content-Type": "application/x-www-form-urlencoded",
           "Origin": f"http://127.0.0.1:{srv.port}"}
    status, got, _ = _request(srv, "/login", own, method="POST", body=form)
    assert status == 302 and "set-cookie" in got, status
    cookie = got["set-cookie"].split(";", 1)[0]
    status, _, body = _request(srv, "/voila/api/contents/", {"Cookie": cookie})
    assert status == 200 and "07_sizing" in body
    status, got, _ = _request(srv, "/login", {**own, "Origin": "http://evil.example"},
                              method="POST", body=form)
    assert status == 403 and "set-cookie" not in got
    # a foreign Host stays refused, token or not
    status, _, _ = _request(srv, f"/voila/tree?token={TOKEN}", {"Host": "evil.example"})
    assert status == 403


_OPTIONS = """
import json, os, sys
sys.path.insert(0, "tools")
from review_server import ReviewServer
for args, token in json.loads(sys.argv[1]):
    os.environ.pop("JUPYTER_TOKEN", None)
    if token:
        os.environ["JUPYTER_TOKEN"] = token
    app = ReviewServer()
    app.initialize(args + ["--no-browser", "notebooks/"])
    app.init_settings()
    print(json.dumps({"ip": app.ip, "token": app.identity_provider.token,
                      "hosts": sorted(app.allowed_hosts())}))
"""


def _options(*runs):
    """What the review server would run with, for each (arguments, JUPYTER_TOKEN) of ``runs``
    (initialized in a child process, not started)."""
    import subprocess
    import sys
    out = subprocess.run([sys.executable, "-c", _OPTIONS, json.dumps(runs)], cwd=ROOT,
                         check=True, capture_output=True, text=True, timeout=120).stdout
    return [json.loads(line) for line in out.strip().splitlines()[-len(runs):]]


def test_make_app_answers_to_this_machine_only_and_room_turns_the_login_on():
    """`make app` listens on 127.0.0.1 with no login and answers to the loopback names only;
    `make app ROOM=1` (--room) listens on every address, answers to the machine's names and
    addresses besides, and turns the login on: JUPYTER_TOKEN's token, or a new one."""
    import socket
    plain, more, room, word = _options(
        (["--Voila.ip=127.0.0.1"], None),
        (["--Voila.ip=127.0.0.1", "--hosts=Review.Lab,10.1.2.3"], None),
        (["--Voila.ip=127.0.0.1", "--room"], None),
        (["--room"], "word-of-the-day"))
    assert plain["ip"] == "127.0.0.1" and plain["token"] == ""
    assert set(plain["hosts"]) == {"localhost", "127.0.0.1", "::1"}
    assert {"review.lab", "10.1.2.3"} <= set(more["hosts"]) and more["token"] == ""
    assert room["ip"] == "0.0.0.0" and len(room["token"]) >= 32
    assert socket.gethostname().lower() in room["hosts"]
    assert not {"evil.example", ""} & set(room["hosts"])
    assert word["token"] == "word-of-the-day"


@pytest.mark.external
def test_the_refusal_links_only_to_this_server(server):
    """The refusal's link is a path of this server, whatever the request's target."""
    for target in ["//evil.example/x", "/\\evil.example/x", "/voila/render/a.ipynb?'\"><b>"]:
        status, _, body = _request(server, target, {"Sec-Fetch-Site": "cross-site"})
        assert status == 403
        href = re.search(r'class="ls-open" href="([^"]*)"', body).group(1)
        assert href.startswith("/") and not href.startswith(("//", "/\\")), href
        assert "<b>" not in body
