# Two commands set everything up on a fresh machine:
#   make lab    the workbook in JupyterLab          make test   the everyday test suite
# Also: make check (every test: LibreOffice, Gnumeric, Chromium, the server; what CI runs),
# make app (review mode in Voila), make sheet (an example Excel workbook), make bench.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed

.PHONY: lab test check app sheet bench clean

$(STAMP): requirements.txt pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -r requirements.txt
	touch $(STAMP)

lab: $(STAMP)
	$(BIN)/jupyter lab --notebook-dir=. notebooks/00_start.ipynb $(if $(filter 0,$(shell id -u)),--allow-root,)

# Review mode: Voila behind tools/review_server.py (a Host allow-list, no request of another
# site, a folder per page for the exports); Voila reads voila.json from this folder: a closed
# tab shuts its kernel down, a lost page's kernel is culled after 5 idle minutes (README
# "Serving a class"; benchmarks/serve.py measures). make app ROOM=1 serves a classroom network
# with a login: every address, the machine's names, a token (JUPYTER_TOKEN, or one printed).
app: $(STAMP)
	$(BIN)/python tools/review_server.py --no-browser --port=8866 --Voila.ip=127.0.0.1 notebooks/ $(if $(ROOM),--room)

# Tests keep Jupyter, IPython and matplotlib configuration in a throw-away folder.
# make test leaves out the tests that run a system program (mark `external`) and runs on every
# core (pytest-xdist, one test file per worker); make check runs every test in one process (one
# browser, one LibreOffice run per set of books, the server tests' timings undisturbed), and is
# what CI runs.
PYTEST = tmp=$$(mktemp -d) && \
	JUPYTER_CONFIG_DIR=$$tmp/jupyter JUPYTER_DATA_DIR=$$tmp/jupyter-data \
	JUPYTER_RUNTIME_DIR=$$tmp/jupyter-runtime IPYTHONDIR=$$tmp/ipython MPLCONFIGDIR=$$tmp/mpl \
	MPLBACKEND=Agg LEADSCREW_TMP=$$tmp \
	$(BIN)/python -m pytest

test: $(STAMP)
	@$(PYTEST) -m "not external" -n auto --dist loadfile $(PYTEST_ARGS); status=$$?; rm -rf $$tmp; exit $$status

check: $(STAMP)
	@LEADSCREW_CHECK=1 $(PYTEST) $(PYTEST_ARGS); status=$$?; rm -rf $$tmp; exit $$status

sheet: $(STAMP)
	$(BIN)/python -m leadscrew export data/cases/thk_transfer.toml -o out/thk_transfer.xlsx --force

bench: $(STAMP)
	$(BIN)/python benchmarks/run.py $(BENCH_ARGS)

clean:
	rm -rf $(VENV) out .pytest_cache .hypothesis
