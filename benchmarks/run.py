"""Run the benchmarks in this folder (make bench); each prints its times beside its baseline.

    python benchmarks/run.py                    # every benchmarks/*.py, one after the other
    python benchmarks/run.py engine selection   # only these
    python benchmarks/run.py --skip serve       # all but serve.py (it needs Chromium, minutes)

Each runs in its own Python process, so that one's memory and caches do not slow the next and
one that crashes does not stop the others. The exit status is non-zero only when a benchmark
crashes: times are printed, never judged (a busy machine prints slower times, not failures).
"""

import argparse
import pathlib
import subprocess
import sys
import time

here = pathlib.Path(__file__).resolve().parent


def main(argv=None):
    found = sorted(p.stem for p in here.glob("*.py") if p.name != "run.py")
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("names", nargs="*", metavar="NAME",
                        help=f"benchmarks to run (default all: {', '.join(found)})")
    parser.add_argument("--skip", action="append", default=[], metavar="NAME",
                        help="leave this benchmark out (repeatable), e.g. --skip serve")
    args = parser.parse_args(argv)
    unknown = sorted(set(args.names + args.skip) - set(found))
    if unknown:
        parser.error(f"no such benchmark: {', '.join(unknown)} (there are {', '.join(found)})")
    status = 0
    for name in args.names or found:
        if name in args.skip:
            continue
        print(f"== {name}.py", flush=True)
        t = time.perf_counter()
        code = subprocess.call([sys.executable, str(here / f"{name}.py")])
        if code:
            print(f"   failed: exit status {code}")
            status = 1
        print(f"   ({time.perf_counter() - t:.1f} s)", flush=True)
    return status


if __name__ == "__main__":
    sys.exit(main())
