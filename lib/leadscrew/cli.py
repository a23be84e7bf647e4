"""The command line: size an axis, screen the catalogues, export a workbook
(``python -m leadscrew`` and the ``leadscrew`` script both run :func:`main`).

    python -m leadscrew report CASE [--axis X] [--units inch|metric] [--format text|json|html]
    python -m leadscrew select CASE [--axis X] [--top N] [--units inch|metric] [--min-margin M]
                                    [--all]
    python -m leadscrew export CASE -o FILE.xlsx [--force] [--no-candidates]
    python -m leadscrew import FILE.xlsx -o CASE.toml [--force]

An error in the input (a bad case file, a missing file, an unknown axis) prints one line to
stderr and exits with status 2, without a traceback.
"""

import argparse
import errno
import json
import math
import os
import sys

from .errors import InputError, Shown

__all__ = ["main", "build_parser"]


def build_parser():
    p = argparse.ArgumentParser(prog="python -m leadscrew",
                                description="Lead-screw and ball-screw sizing from a case file.")
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")

    r = sub.add_parser("report", help="every check of one axis (or every axis) of a case")
    r.add_argument("case", help="case file (.toml)")
    r.add_argument("--axis", help="axis of a machine case (default: every axis)")
    r.add_argument("--units", choices=("metric", "inch"), help="display units (default: the "
                   "case's)")
    r.add_argument("--format", choices=("text", "json", "html"), default="text",
                   help="html: the printable review report (leadscrew.review) on stdout")

    s = sub.add_parser("select", help="rank the catalogue screws for an axis")
    s.add_argument("case", help="case file (.toml)")
    s.add_argument("--axis", help="axis of a machine case (default: every axis)")
    s.add_argument("--top", type=int, default=None, help="how many candidates to list "
                   "(default: the case's [selection] top, 10)")
    s.add_argument("--units", choices=("metric", "inch"), help="display units")
    s.add_argument("--min-margin", metavar="M", default=None,
                   help="the least governing margin a candidate must have to pass, a fraction "
                   "(0.1) or a percentage (10%%); default: the case's [selection] min_margin, "
                   "0. A candidate that passes every check by less is listed as 'below the "
                   "minimum margin'")
    s.add_argument("--all", action="store_true", help="list every candidate: the rejected "
                   "ones too, and each screw on every mounting screened (by default each screw "
                   "is listed once, on its best mounting)")

    e = sub.add_parser("export", help="write the case to an Excel workbook")
    e.add_argument("case", help="case file (.toml)")
    e.add_argument("-o", "--output", required=True, help="workbook to write (.xlsx)")
    e.add_argument("--force", action="store_true", help="overwrite an existing file")
    e.add_argument("--no-candidates", action="store_true", help="leave out the Candidates "
                   "sheet (the catalogue selection of each axis)")

    m = sub.add_parser("import", help="read an edited workbook back into a case file")
    m.add_argument("workbook", help="sizing workbook written by export (.xlsx)")
    m.add_argument("-o", "--output", required=True, help="case file to write (.toml)")
    m.add_argument("--force", action="store_true", help="overwrite an existing file")
    return p


def _axes(case, axis):
    return [axis] if axis is not None else list(case.axes)


def _title(case, name):
    return f"{case.name} - axis {name}" if case.machine else case.name


def _report_text(case, names, units, out):
    import pandas as pd
    for name in names:
        report = case.report(name)
        frame = report.to_frame(units)
        print(_title(case, name), file=out)
        if case.revision or case.date:
            print(f"revision {case.revision or '-'}, {case.date or ''}".rstrip(", "), file=out)
        ax = case.axis(name)
        print(f"screw: {ax.screw.designation} ({ax.screw.kind})", file=out)
        with pd.option_context("display.width", 120, "display.max_columns", 20):
            shown = frame.copy()
            shown["margin"] = ["" if m is None or m != m else f"{m:+.1%}"
                               for m in shown["margin"]]
            shown["governing"] = ["<--" if g else "" for g in shown["governing"]]
            print(shown.to_string(float_format=lambda v: f"{v:.4g}", na_rep=""), file=out)
        g = report.governing
        verdict = "PASS" if report.passed else "FAIL"
        print(f"{verdict}; governing: {g.name} (margin {g.margin:+.1%})" if g else verdict,
              file=out)
        print(file=out)


def _jsonable(x):
    if isinstance(x, dict):
        return {str(k): _jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_jsonable(v) for v in x]
    if isinstance(x, float):
        return x if math.isfinite(x) else (None if math.isnan(x) else
                                           ("inf" if x > 0 else "-inf"))
    if hasattr(x, "isoformat"):
        return x.isoformat()
    if hasattr(x, "item"):
        return _jsonable(x.item())
    return x


def _report_json(case, names, units, out):
    from .case_writer import case_to_dict
    inputs = case_to_dict(case)
    doc = {"case": case.name, "revision": case.revision, "date": case.date,
           "units": units, "quantity": case.quantity, "axes": {}}
    for name in names:
        report = case.report(name)
        d = report.to_dict(units)
        d["passed"] = report.passed
        d["inputs"] = inputs["axes"][name] if case.machine else {
            k: v for k, v in inputs.items() if isinstance(v, dict)}
        doc["axes"][name] = d
    json.dump(_jsonable(doc), out, indent=2, ensure_ascii=False)
    out.write("\n")


def _min_margin(text):
    """``--min-margin``: a fraction ('0.1') or a percentage ('10%'), >= 0."""
    if text is None:
        return None
    t = str(text).strip()
    try:
        value = float(t[:-1]) / 100 if t.endswith("%") else float(t)
    except ValueError:
        raise InputError("--min-margin", text, "must be a fraction such as 0.1 or a "
                         "percentage such as 10%") from None
    if not (math.isfinite(value) and value >= 0):
        raise InputError("--min-margin", text, "must be a margin >= 0 (0.1 or 10%)")
    if value > 1 and not t.endswith("%"):
        raise InputError("--min-margin", text, "must be a fraction <= 1 (0.05 for 5 %); "
                         "write a margin above 100 % with a % sign")
    return value


def _percent(fraction):
    return f"{100 * fraction:+.1f} %" if math.isfinite(fraction) else ""


def _select(case, names, top, units, show_all, out, min_margin=None):
    import pandas as pd
    from .selection import candidate_table
    for name in names:
        result, shown = candidate_table(case.axis(name), top, units, show_all,
                                        unique=not show_all, min_margin=min_margin)
        print(f"{_title(case, name)}: {result.summary(unique=not show_all)}", file=out)
        if shown.empty:
            print("no candidate passes every check" + (" with the minimum margin"
                                                       if result.required_margin > 0 else "")
                  + "; what rejects each screw (on its best mounting):", file=out)
            print(result.rejections(unique=True).head(10).to_string(), file=out)
        else:
            shown = shown.copy()
            shown["margin"] = [_percent(m) for m in shown["margin"]]
            with pd.option_context("display.width", 200, "display.max_columns", 30,
                                   "display.max_colwidth", 48):
                print(shown.to_string(float_format=lambda v: f"{v:.4g}"), file=out)
        print(file=out)


def _candidates(case):
    """``{axis: table}`` for the workbook's Candidates sheet: what ``select`` lists (the
    passing candidates, the case's [selection] top); where none passes, the nearest rejected
    ones with the check that rejects them. An axis the selection cannot screen is left out,
    with a note on stderr."""
    from .selection import candidate_table
    tables = {}
    for name, ax in case.axes.items():
        try:
            _, table = candidate_table(ax, units=case.units)
            if table.empty:
                _, table = candidate_table(ax, units=case.units, show_all=True)
        except InputError as e:
            print(f"leadscrew export: no candidates for axis {name}: {e}", file=sys.stderr)
            continue
        tables[name] = table
    return tables


def _export(case, output, force, out, candidates=True):
    from pathlib import Path
    from .excel import export_case
    for name, ax in case.axes.items():
        if ax.screw is None:
            where = f"axes.{name}.screw" if case.machine else "screw"
            raise InputError(f"{case.source}: {where}", Shown("no [screw] table"),
                             "the workbook sizes the chosen screw: pick one with `python -m "
                             "leadscrew select` and write it in the case file's [screw]")
    Path(output).parent.mkdir(parents=True, exist_ok=True)     # `make sheet` writes to out/
    tables = _candidates(case) if candidates else None
    shown = tables if case.machine or not tables else next(iter(tables.values()))
    path = export_case(case, output, overwrite=force, candidates=shown)
    print(f"wrote {path or output}" + (f" with candidates for {len(tables)} "
          f"ax{'es' if len(tables) > 1 else 'is'}" if tables else ""), file=out)
    return 0


def _import(workbook, output, force, out):
    from pathlib import Path
    from .case_writer import dump_case, dumps_case
    from .cases import loads_case
    from .excel import read_case
    target = Path(output)
    if target.suffix.lower() != ".toml":
        raise InputError("-o", str(output), "must name a .toml case file")
    if target.exists() and not force:
        raise InputError("-o", str(output), "already exists")
    try:
        case = read_case(workbook)
    except InputError as e:             # name the workbook as well as its cell
        name = os.path.basename(str(workbook))
        if name in str(e):
            raise
        raise InputError(f"{name}: {e.parameter}", e.value, e.allowed) from None
    # what is written, the case loader reads back: its rules (an accuracy class the tables
    # hold ...) apply to the workbook's values as to a case file's, naming the field
    loads_case(dumps_case(case), source=os.path.basename(str(workbook)))
    target.parent.mkdir(parents=True, exist_ok=True)
    try:
        dump_case(case, target, overwrite=force)
    except FileExistsError:
        raise InputError("-o", str(output), "already exists (written by another process "
                         "meanwhile)") from None
    n = len(case.axes)
    print(f"wrote {target} ({n} {'axes' if n > 1 else 'axis'})", file=out)
    return 0


def _os_error(e, output):
    """One line for an OSError: the file it concerns (the -o target rather than the
    temporary file a write goes through), what went wrong and, for a write that failed,
    that nothing was left behind."""
    name = getattr(e, "filename", None)
    if output is not None and (name is None or os.path.basename(str(name)).startswith(
            ".leadscrew-")):
        name = output
    text = e.strerror or str(e) or type(e).__name__
    if output is not None and e.errno in (errno.ENOSPC, errno.EDQUOT, errno.EFBIG):
        text += f"; nothing was written to {output}"
    return f"{name}: {text}" if name else text


def main(argv=None):
    """Entry point of ``python -m leadscrew`` and the ``leadscrew`` script; returns the exit
    status."""
    args = build_parser().parse_args(argv)
    out = sys.stdout
    try:
        if args.command == "import":
            return _import(args.workbook, args.output, args.force, out)
        from .cases import load_case
        case = load_case(args.case)
        units = getattr(args, "units", None) or case.units
        if args.command in ("report", "select"):
            if args.axis is not None:
                case.axis(args.axis)
            names = _axes(case, args.axis)
        if args.command == "report":
            missing = [n for n in names if case.axes[n].screw is None]
            if missing and args.axis is None and len(missing) < len(names):
                names = [n for n in names if n not in missing]
            if args.format == "json":
                _report_json(case, names, units, out)
            elif args.format == "html":
                from .review import sizing_review
                out.write(sizing_review(case, names, units))
            else:
                _report_text(case, names, units, out)
            return 0
        if args.command == "select":
            if args.top is not None and args.top < 1:
                raise InputError("--top", args.top, "must be a whole number >= 1")
            _select(case, names, args.top, units, args.all, out,
                    _min_margin(args.min_margin))
            return 0
        if args.command == "export":
            return _export(case, args.output, args.force, out, not args.no_candidates)
    except InputError as e:
        source = getattr(locals().get("case"), "source", None)
        if source and source not in str(e):     # raised while sizing: name the file too
            e = InputError(f"{source}: {e.parameter}", e.value, e.allowed)
        hint = " (use --force to overwrite)" if args.command in ("export", "import") and \
            "exists" in str(e) and "--force" not in str(e) else ""
        print(f"leadscrew {args.command}: {e}{hint}", file=sys.stderr)
        return 2
    except FileExistsError as e:
        target = getattr(args, "output", None)
        blocker = getattr(e, "filename", None)
        if target is not None and blocker is not None and not os.path.basename(
                str(blocker)).startswith(".leadscrew-") and \
                os.path.abspath(str(blocker)) != os.path.abspath(target):
            # a file where a folder of -o should be: --force cannot help
            print(f"leadscrew {args.command}: {blocker}: is a file, not a folder, so {target} "
                  "cannot be written in it", file=sys.stderr)
        else:
            print(f"leadscrew {args.command}: {e} (use --force to overwrite)", file=sys.stderr)
        return 2
    except BrokenPipeError:
        # the reader went away (`report ... | head -1`): stop quietly, as other tools do
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 141
    except OSError as e:      # permission denied, a directory as -o, a full disk ...
        print(f"leadscrew {args.command}: {_os_error(e, getattr(args, 'output', None))}",
              file=sys.stderr)
        return 1
    except KeyboardInterrupt:  # Ctrl-C: one line, and the shell's status for SIGINT
        print(f"leadscrew {args.command}: interrupted", file=sys.stderr)
        return 130
    return 0
