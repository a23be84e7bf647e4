"""``python -m leadscrew``: the command line, :func:`leadscrew.cli.main`."""

import sys

from .cli import main

if __name__ == "__main__":
    sys.exit(main())
