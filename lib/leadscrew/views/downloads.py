"""What a view hands over: safe file names, download links (data URIs, so Voilà needs no file
route) and the row of export buttons (:class:`ExportControl`: the workbook, the case file,
the review report)."""

import base64
import datetime
import html
import os
import re
from pathlib import Path

import ipywidgets as widgets

from ..case_writer import dumps_case
from ..cases import AxisCase, Case
from ..data import data_dir
from ..errors import InputError
from ..excel import export_axes
from .tables import message_html


def slug(text):
    """A file-name-safe version of ``text`` ('THK WTF2040-2' -> 'thk_wtf2040-2')."""
    t = re.sub(r"[^A-Za-z0-9.-]+", "_", str(text).strip()).strip("_.").lower()
    return re.sub(r"_+", "_", t) or "case"


#: characters a written file name may hold (anything else becomes '_')
_UNSAFE = re.compile(r"[^A-Za-z0-9._-]+")
#: names Windows refuses whatever the suffix
_RESERVED = {"CON", "PRN", "AUX", "NUL"} | {f"{d}{i}" for d in ("COM", "LPT") for i in range(10)}


def safe_filename(name, suffix=".xlsx", default="workbook"):
    """A file name that can only land in the folder it is joined to: no folder part, no
    '..', only letters, digits, '.', '_' and '-', at most 120 characters before ``suffix``
    (always the suffix; a typed one is not doubled). ``default`` replaces a name that is
    empty once cleaned. '../../etc/passwd' -> 'etc_passwd.xlsx'."""
    base = str(name or "").strip()
    if base.lower().endswith(suffix.lower()):
        base = base[:-len(suffix)]
    base = _UNSAFE.sub("_", base)                 # slashes, spaces, colons, NULs ...
    base = re.sub(r"\.{2,}", ".", base)           # no '..'
    base = re.sub(r"_{2,}", "_", base).strip("._-")[:120].strip("._-") or default
    if base.split(".")[0].upper() in _RESERVED:
        base = "_" + base
    return base + suffix


def download_link(data, filename, mime, text=None, note=""):
    """HTML of a link that downloads ``data`` (bytes or text) as ``filename`` (an
    ``<a download>`` with a base64 data URI: no server route is needed, Voilà included)."""
    raw = data.encode("utf-8") if isinstance(data, str) else bytes(data)
    href = f"data:{mime};base64," + base64.b64encode(raw).decode("ascii")
    size = f"{len(raw) / 1024:,.0f} kB" if len(raw) >= 1024 else f"{len(raw)} bytes"
    text = text or f"Download {filename}"
    return (f"<a class='ls-download' download='{html.escape(filename, quote=True)}' "
            f"href='{href}' style='display:inline-block;padding:4px 10px;margin:2px 8px 2px 0;"
            "border:1px solid #1565c0;border-radius:3px;background:#e3f2fd;color:#0d47a1;"
            f"font:13px sans-serif;text-decoration:none'>⬇ {html.escape(text)}</a>"
            f"<span class='ls-download-note' style='font:12px sans-serif;color:#555'>"
            f"{html.escape(size)}{'; ' + html.escape(note) if note else ''}</span>")


def link_bytes(link_html):
    """The bytes a :func:`download_link` downloads (for tests and tools)."""
    m = re.search(r"href='data:[^;]+;base64,([^']*)'", link_html)
    return base64.b64decode(m.group(1)) if m else None


XLSX_MIME = "application/vnd.openxmlformats-officedocument.spreadsheetml.sheet"

#: set by the review server (``tools/review_server.py``, what ``make app`` runs) for the
#: kernels it starts: a folder of the server's own. Under it each kernel (each page, each
#: visitor) exports into a fresh folder of its own instead of the shared ``out/``.
REVIEW_ENV = "LEADSCREW_REVIEW"
_PAGE_FOLDER = []


def review_folder():
    """This kernel's own export folder when the review server started it (made on the first
    call, under the server's folder, removed when the kernel exits), else None."""
    base = os.environ.get(REVIEW_ENV)
    if not base:
        return None
    if not _PAGE_FOLDER:
        import atexit
        import shutil
        import tempfile
        folder = tempfile.mkdtemp(prefix="page-", dir=base if os.path.isdir(base) else None)
        atexit.register(shutil.rmtree, folder, True)
        _PAGE_FOLDER.append(Path(folder))
    return _PAGE_FOLDER[0]


class Setting:
    """A value set from Python only (a test, a script): it has no widget, so nothing on the
    page can change it."""

    def __init__(self, value):
        self.value = value

    def __repr__(self):
        return f"Setting({self.value!r})"


class ExportControl:
    """What a view hands over: the Excel workbook, the case file and the review report.

    A row of buttons ('Export to Excel (.xlsx)', 'Case file (.toml)', 'Review report
    (.html)'), the workbook's file name, an 'overwrite' tick box, a notes box for the report,
    a status line and one download link per file.

    ``spec`` is a callable that returns ``(axes, meta, candidates)`` for
    :func:`leadscrew.excel.export_axes` from the view's current inputs; ``case`` one that
    returns the :class:`~leadscrew.cases.Case` of the current inputs; ``report`` one that
    takes the notes typed and returns the review report's HTML text. A workbook is written
    only into ``folder`` (the repository's ``out/``, or under the review server a folder of
    this page's own, :func:`review_folder`; a :class:`Setting` that Python code may point
    elsewhere, and the page cannot: there is no folder box), under the file name
    typed, made safe by :func:`safe_filename`; ``export_axes`` writes a temporary file and
    renames it, so nothing half-written is left. An existing file is replaced only with
    'overwrite' ticked. After each export ``workbook_link`` offers the bytes written as a
    download; the case file and the report are never written on the server, only offered
    (``case_link``, ``report_link``). When ``watch`` (a widget, the view's results table)
    changes, the links say they were made from earlier inputs.

    An input the engine refuses, or an existing file, shows its message in ``status`` and
    writes nothing. ``path`` is the last workbook written, ``error`` the last message (None
    after a success).
    """

    def __init__(self, spec, filename, folder=None, case=None, report=None, watch=None):
        own = review_folder() if folder is None else None
        #: whether the workbooks go into this page's own folder (under the review server)
        self.private = own is not None
        if folder is None:     # the page's own folder in review mode, else out/ (make sheet)
            folder = own or data_dir().parent / "out"
        self.spec, self.case, self.report = spec, case, report
        self.folder = Setting(Path(folder))
        self.path = None
        self.error = None
        self.button = widgets.Button(description="Export to Excel (.xlsx)",
                                     button_style="primary",
                                     tooltip="write the sizing workbook of these inputs and "
                                     "offer it as a download",
                                     layout=widgets.Layout(width="190px"))
        self.filename = widgets.Text(value=filename, description="file",
                                     layout=widgets.Layout(width="380px"))
        self.filename.style.description_width = "30px"
        self.overwrite = widgets.Checkbox(value=False, description="overwrite", indent=False,
                                          layout=widgets.Layout(width="100px"))
        self.case_button = widgets.Button(description="Case file (.toml)",
                                          tooltip="download the case file of these inputs",
                                          layout=widgets.Layout(width="190px"),
                                          disabled=case is None)
        self.report_button = widgets.Button(description="Review report (.html)",
                                            tooltip="a printable report: inputs, every check "
                                            "and its margin, plots, notes, sign-off",
                                            layout=widgets.Layout(width="190px"),
                                            disabled=report is None)
        self.notes = widgets.Textarea(value="", placeholder="notes for the review report "
                                      "(printed under Notes)",
                                      layout=widgets.Layout(width="580px", height="48px"))
        self.status = widgets.HTML()
        self.status.add_class("ls-export-status")
        self.workbook_link, self.case_link, self.report_link = (widgets.HTML()
                                                                for _ in range(3))
        for w, cls in ((self.workbook_link, "xlsx"), (self.case_link, "toml"),
                       (self.report_link, "html")):
            w.add_class("ls-link")
            w.add_class(f"ls-link-{cls}")
        self._links = {}           # link widget -> its fresh HTML
        self.output = widgets.Output()
        self.button.on_click(self._clicked)
        self.case_button.on_click(lambda b: self._run(self.case_file))
        self.report_button.on_click(lambda b: self._run(self.review))
        if watch is not None:
            watch.observe(self._inputs_changed, names="value")
        row = lambda *c: widgets.HBox(list(c), layout=widgets.Layout(  # noqa: E731
            flex_flow="row wrap", align_items="center"))
        self.widget = widgets.VBox([
            row(self.button, self.filename, self.overwrite),
            row(self.case_button, self.report_button),
            self.notes, self.status, self.workbook_link, self.case_link, self.report_link,
            self.output], layout=widgets.Layout(margin="10px 0 4px 0"))
        self.widget.add_class("ls-export")

    def _clicked(self, button=None):
        self._run(self.export)

    def _run(self, action):
        with self.output:
            action()

    def _fail(self, err):
        """Show ``err`` as the page's message, without the server's folders: the output
        folder's path is written as 'the output folder', and a system error shows only its
        reason and the file name (a visitor learns nothing of the server's file system)."""
        if isinstance(err, OSError):
            text = (f"{safe_filename(self.filename.value)}: could not be written "
                    f"({err.strerror or type(err).__name__})")
        else:
            text = str(err)
        folder = str(Path(self.folder.value).expanduser().absolute())
        self.error = text.replace(folder + os.sep, "").replace(folder, "the output folder")
        self.status.value = message_html(html.escape(self.error))
        return None

    def _offer(self, widget, data, name, mime, what):
        stamp = datetime.datetime.now().strftime("%H:%M:%S")
        fresh = download_link(data, name, mime, note=f"{what} at {stamp}")
        self._links[widget] = fresh
        widget.value = fresh

    def _inputs_changed(self, change=None):
        for widget, fresh in self._links.items():
            if widget.value == fresh:
                widget.value = fresh + (
                    "<span style='font:12px sans-serif;color:#7a5200'> · ⚠ made from earlier "
                    "inputs: click again for the current ones</span>")

    def stem(self):
        """The safe file name without suffix (the case file and the report use it too)."""
        return safe_filename(self.filename.value)[:-len(".xlsx")]

    def target(self):
        """The file a click writes to (absolute): the safe file name inside ``folder``."""
        folder = Path(self.folder.value).expanduser().absolute()
        target = folder / safe_filename(self.filename.value)
        if target.parent != folder:          # cannot happen with a safe name; never write
            raise InputError("file", self.filename.value, "must be a plain file name")
        return target

    def export(self):
        """Write the workbook and offer it as a download; returns its path, or None with the
        message in ``status``."""
        try:
            target = self.target()
            if target.exists() and not self.overwrite.value:
                raise InputError("file", target.name, "already exists; tick 'overwrite' to "
                                 "replace it (nothing was written)")
            axes, meta, candidates = self.spec()
            target.parent.mkdir(parents=True, exist_ok=True)
            written = export_axes(target, axes, meta, candidates=candidates,
                                  overwrite=self.overwrite.value)
            data = Path(written).read_bytes()
        except (InputError, OSError) as err:
            return self._fail(err)
        self.error = None
        self.path = Path(written)
        typed = self.filename.value.strip()
        renamed = (f" (the name typed, <code>{html.escape(typed)}</code>, made safe)"
                   if typed != self.path.name else "")
        where = ("for this page only (no other visitor sees it)" if self.private else
                 "into the workbook's output folder")
        self.status.value = message_html(
            f"wrote <code>{html.escape(self.path.name)}</code>{renamed} {where}; download it "
            "with the link below", ok=True)
        self._offer(self.workbook_link, data, self.path.name, XLSX_MIME, "exported")
        return self.path

    def case_file(self):
        """Offer the case file (.toml) of the current inputs; returns its text, or None with
        the message in ``status``."""
        try:
            text = dumps_case(self.case())
        except InputError as err:
            return self._fail(err)
        self.error = None
        name = self.stem() + ".toml"
        self.status.value = message_html(f"case file <code>{html.escape(name)}</code> ready: "
                                     "download it with the link below", ok=True)
        self._offer(self.case_link, text, name, "application/toml", "made")
        return text

    def review(self):
        """Offer the review report (.html) of the current inputs; returns its HTML text, or
        None with the message in ``status``."""
        try:
            text = self.report(self.notes.value)
        except InputError as err:
            return self._fail(err)
        self.error = None
        name = self.stem() + "-review.html"
        self.status.value = message_html(
            f"review report <code>{html.escape(name)}</code> ready: download it with the link "
            "below, open it in a browser and print it (or save it as PDF)", ok=True)
        self._offer(self.report_link, text, name, "text/html", "made")
        return text


def case_from_spec(axes, meta):
    """A :class:`~leadscrew.cases.Case` from what :func:`export_axes` takes: ``axes``
    ``{name: (axis, profile, screw, installation, motor, requirements)}`` and ``meta``."""
    machine = bool(meta.get("machine")) or len(axes) > 1
    cases = {}
    for name, (axis, profile, screw, inst, motor, req) in axes.items():
        key = name if machine else "main"
        cases[key] = AxisCase(key, axis, profile, inst, motor, req, screw)
    date = meta.get("date") or None
    if isinstance(date, str):
        try:
            date = datetime.date.fromisoformat(date)
        except ValueError:
            pass
    return Case(name=meta.get("name") or "case", axes=cases, revision=meta.get("revision", ""),
                date=date, units=meta.get("units", "metric"), notes=meta.get("notes", ""),
                machine=machine)
