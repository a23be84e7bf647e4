"""The review server of ``make app``: Voilà with the checks a shared network needs.

    .venv/bin/python tools/review_server.py --no-browser --port=8866 --Voila.ip=127.0.0.1 notebooks/
    .venv/bin/python tools/review_server.py ... notebooks/ --room          # a classroom network
    .venv/bin/python tools/review_server.py ... notebooks/ --hosts=review.lab,10.0.0.5

It is Voilà (every ``voila`` option works, and ``voila.json`` in the folder it is started from
applies), started with three changes:

* **Host allow-list.** Voilà 0.5 sets ``allow_remote_access=True`` itself, so it answers to any
  ``Host``: a page of ``evil.example`` whose name is made to resolve to this machine (DNS
  rebinding) becomes same-origin with it. This server answers only to ``localhost``,
  ``127.0.0.1``, ``::1``, the address it listens on, the names and addresses given with
  ``--hosts`` and, with ``--room`` or when it listens on every address, the machine's own names
  and addresses. Any other ``Host`` gets 403 before a handler runs.
* **No request of another site.** A request that a browser marks as sent by another site's
  page (``Sec-Fetch-Site`` ``cross-site`` or ``same-site``, or an ``Origin`` or ``Referer``
  of another host) gets 403: a link, frame, image or fetch on another site starts no kernel
  (each page load starts one, about 0.1 GB) and cannot shut one down. A visitor who followed
  such a link gets a page with a link to the same notebook, which opens it (one click, now
  from the server's own page). Typed and bookmarked addresses (``Sec-Fetch-Site: none``) and
  clients that send none of these headers are served.
* **A folder per page.** The server points ``LEADSCREW_REVIEW`` at a throw-away folder of its
  own; every kernel it starts inherits it, and the notebooks' *Export to Excel* then writes
  into a fresh folder of that kernel (``leadscrew.views.downloads``), not the shared
  ``out/``: two visitors exporting under one name each get their own book, offered as the
  same download link. The folder goes when the server stops.

``--room`` serves a classroom network: it listens on every address (``0.0.0.0``) and turns
Voilà's login on, with the token from ``JUPYTER_TOKEN`` if set, otherwise a new one printed
with the address at start. A visitor opens the printed address once (or types the token on
the login page); the browser keeps a login cookie. ``--token=WORD`` (Voilà's own option) turns
the login on without ``--room``.

The refusals are logged (``Refused GET /voila/render/...: Host 'evil.example'``), and what a
visitor is shown names no folder of the server.
"""

import html
import ipaddress
import os
import shutil
import socket
import sys
import tempfile
from urllib.parse import urlsplit

import tornado.web
from tornado.routing import Matcher, Rule
from traitlets import Bool, Unicode
from voila.app import Voila

#: the environment variable the kernels read (leadscrew.views.downloads.REVIEW_ENV)
REVIEW_ENV = "LEADSCREW_REVIEW"
#: the names of this machine that are always served
LOCAL = {"localhost", "127.0.0.1", "::1"}
#: what a browser says of a request sent by the server's own pages or typed by the visitor
SAME = {"same-origin", "none"}


def host_name(host):
    """The lower-case name or address of a ``Host`` header, without port or brackets
    ('[::1]:8866' -> '::1', 'Review.Lab.:80' -> 'review.lab')."""
    host = (host or "").strip().lower()
    if host.startswith("["):
        host = host[1:host.index("]")] if "]" in host else host[1:]
    elif host.count(":") == 1:
        host = host.rsplit(":", 1)[0]
    return host.rstrip(".")


def _authority(value, url=True):
    """'host:port' of a URL (or, with ``url`` false, of a Host header), default ports
    dropped, lower case; '' for 'null' or a URL without one."""
    netloc = urlsplit(value or "").netloc if url else (value or "")
    netloc = netloc.lower().rsplit("@", 1)[-1]
    for port in (":80", ":443"):
        if netloc.endswith(port):
            netloc = netloc[:-len(port)]
    return netloc


def machine_names():
    """The names and addresses of this machine (for a room's visitors to type)."""
    names = set()
    try:
        hostname = socket.gethostname()
        names |= {hostname, socket.getfqdn(), hostname + ".local"}
        for info in socket.getaddrinfo(hostname, None):
            names.add(info[4][0])
    except OSError:
        pass
    try:
        import psutil
        for addresses in psutil.net_if_addrs().values():
            names |= {a.address.split("%")[0] for a in addresses
                      if a.family in (socket.AF_INET, socket.AF_INET6)}
    except Exception:               # psutil missing or refusing: the names above remain
        pass
    return {host_name(n) for n in names if n}


def refusal(request, allowed):
    """Why ``request`` (a tornado HTTPServerRequest) must be refused, as ``(kind, reason)``
    with kind 'host' or 'site', or None when it may be served."""
    host = host_name(request.host)
    if host not in allowed:
        return "host", f"Host {request.host!r}"
    site = request.headers.get("Sec-Fetch-Site", "").strip().lower()
    if site and site not in SAME:
        return "site", f"Sec-Fetch-Site {site!r}"
    own = _authority(request.host, url=False)
    for header in ("Origin", "Referer"):
        value = request.headers.get(header)
        if value is not None and _authority(value) != own:
            return "site", f"{header} {value[:200]!r}"
    return None


class _Refused(Matcher):
    """Matches the requests :func:`refusal` refuses (a tornado routing rule ahead of all)."""

    def __init__(self, server):
        self.server = server

    def match(self, request):
        return {} if refusal(request, self.server.allowed_hosts()) else None


PAGE = """<!DOCTYPE html><html><head><meta charset="utf-8"><title>Not served</title></head>
<body style="font:15px sans-serif;max-width:40em;margin:3em auto;color:#222">
<h1 style="font-size:20px">Not served: {what}</h1><p>{why}</p>{link}</body></html>"""


class RefusedHandler(tornado.web.RequestHandler):
    """403 for any method, with a short page that names no folder of the server."""

    def initialize(self, server):
        self.server = server

    def prepare(self):
        kind, reason = refusal(self.request, self.server.allowed_hosts()) or ("site", "")
        self.server.log.warning("Refused %s %s: %s", self.request.method,
                                self.request.path[:200], reason)
        self.set_status(403)
        self.set_header("Content-Type", "text/html; charset=utf-8")
        self.set_header("Cache-Control", "no-store")
        self.set_header("X-Frame-Options", "DENY")
        self.set_header("Content-Security-Policy",
                        "default-src 'none'; style-src 'unsafe-inline'; frame-ancestors 'none'")
        link = ""
        if kind == "host":
            what = "this server does not answer to that name"
            why = ("This review server answers only to the names it was started for. Open "
                   "it with the address its teacher or host gave you.")
        else:
            what = "the request came from another site"
            why = ("A page of another site asked for this page. Pages of the review server "
                   "are opened from the server itself, so that no other site can start or "
                   "stop a notebook here.")
            if self.request.method in ("GET", "HEAD") and not self.request.headers.get(
                    "Upgrade"):
                # a path of this server (never '//other.site/...', which a browser would
                # read as another host)
                uri = html.escape("/" + self.request.uri.lstrip("/\\"), quote=True)
                link = (f'<p><a class="ls-open" href="{uri}">Open the page here</a> (it '
                        "starts the notebook for you).</p>")
        self.finish(PAGE.format(what=what, why=why, link=link))


class ReviewServer(Voila):
    """Voilà with a Host allow-list, no request of another site, a folder per page and the
    room option (see the module's documentation)."""

    description = __doc__.splitlines()[0]
    hosts = Unicode("", help="More names and addresses the server answers to, separated by "
                    "commas (besides localhost, 127.0.0.1, ::1 and the address it listens "
                    "on)").tag(config=True)
    room = Bool(False, help="Serve a classroom network: listen on every address, answer to "
                "the machine's names and addresses, and turn the login (a token) on"
                ).tag(config=True)
    aliases = {**Voila.aliases, "hosts": "ReviewServer.hosts"}
    flags = {**Voila.flags, "room": ({"ReviewServer": {"room": True}},
                                     "Serve a classroom network with a login (a token)")}

    def initialize(self, argv=None):
        super().initialize(argv)
        if self.room:
            self.ip = "0.0.0.0"
            if self.token is None:
                self.auto_token = True        # JUPYTER_TOKEN, or a new one printed at start
        self._allowed = None
        self.review_dir = None

    def allowed_hosts(self):
        """The host names and addresses served (lower case, without ports)."""
        if self._allowed is None:
            allowed = set(LOCAL)
            allowed |= {host_name(h) for h in self.hosts.split(",") if h.strip()}
            everywhere = self.ip in ("", "0.0.0.0", "::")
            if not everywhere:
                allowed.add(host_name(self.ip))
            if self.room or everywhere:
                allowed |= machine_names()
            for name in list(allowed):    # '::1' and '[::1]' alike
                try:
                    allowed.add(str(ipaddress.ip_address(name)))
                except ValueError:
                    pass
            self._allowed = allowed
        return self._allowed

    def start(self):
        self.review_dir = tempfile.mkdtemp(prefix="leadscrew-review-")
        os.environ[REVIEW_ENV] = self.review_dir           # the kernels inherit it
        self.log.info("Exported workbooks go to a folder per page under %s", self.review_dir)
        super().start()

    def listen(self):
        router = self.app.default_router
        router.rules.insert(0, router.process_rule(
            Rule(_Refused(self), RefusedHandler, {"server": self})))
        self.log.info("Served to the hosts: %s", ", ".join(sorted(self.allowed_hosts())))
        super().listen()

    def stop(self):
        try:
            super().stop()
        finally:
            if self.review_dir:
                shutil.rmtree(self.review_dir, ignore_errors=True)


def main(argv=None):
    ReviewServer.launch_instance(argv)


if __name__ == "__main__":
    sys.exit(main())
