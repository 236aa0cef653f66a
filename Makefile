# versor: two commands for a newcomer, `make run` and `make test`.
# Every target installs what it needs into .venv from the committed lock files.

PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
RUNTIME_STAMP := $(VENV)/.installed-runtime
COMPOSE_STAMP := $(VENV)/.installed-compose
PIP := $(BIN)/python -m pip install --quiet --disable-pip-version-check
UV_PIP := $(BIN)/uv pip install --quiet --python $(BIN)/python
# $(call excerpt,PACKAGE,FILE): PACKAGE's lines in the dev lock (its pin and hashes), as FILE.
excerpt = awk '/^$(1)==/ {p = 1} p {print} p && !/\\$$/ {exit}' requirements/dev.lock > $(2)

.DEFAULT_GOAL := help
.PHONY: help install run test test-all lint typecheck unit unit-all k8s-validate openapi lock clean \
	container-test fuzz bench bench-smoke load load-smoke browser-test screenshots vendor-web \
	scale-test client-check attack attack-smoke image container-health compose-up compose-ps \
	compose-down deploy-check test-latest web-client

help:  ## List the targets
	@grep -E '^[a-z0-9-]+:.*## ' $(MAKEFILE_LIST) | awk -F':.*## ' '{printf "  make %-16s %s\n", $$1, $$2}'

# What the server needs, and nothing else: the runtime lock, then versor itself (built with
# the setuptools pinned in the dev lock). `make run` stops here. The pip pinned in the dev lock
# replaces the venv's own first: older pips refuse a locked package asked for with an extra
# (selenium's urllib3[socks]) in hash-checking mode once a newer release of it is out. pip then
# installs uv from the dev lock, and uv the rest from the same hash-pinned locks: the same
# packages, several times faster (it fetches and unpacks in parallel).
$(RUNTIME_STAMP): requirements/runtime.lock requirements/dev.lock pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(call excerpt,pip,$(VENV)/pip.lock)
	$(PIP) --require-hashes -r $(VENV)/pip.lock
	$(call excerpt,uv,$(VENV)/uv.lock)
	$(PIP) --require-hashes -r $(VENV)/uv.lock
	$(call excerpt,setuptools,$(VENV)/build.lock)
	$(UV_PIP) --require-hashes -r requirements/runtime.lock -r $(VENV)/build.lock
	$(UV_PIP) --no-deps --no-build-isolation -e .
	@touch $@

# The development tools on top, and the Python client (clients/python) from the source tree.
$(STAMP): $(RUNTIME_STAMP) requirements/dev.lock clients/python/pyproject.toml
	$(UV_PIP) --require-hashes -r requirements/dev.lock
	$(UV_PIP) --no-deps --no-build-isolation -e ./clients/python
	@touch $@

# podman-compose alone, pinned with its hashes in the dev lock (its dependencies are in the
# runtime lock), for the Compose targets after `make run`.
$(COMPOSE_STAMP): $(RUNTIME_STAMP) requirements/dev.lock
	$(call excerpt,podman-compose,$(VENV)/compose.lock)
	$(PIP) --require-hashes --no-deps -r $(VENV)/compose.lock
	@touch $@

install: $(STAMP)  ## Create .venv from the lock files, dev tools included (done by other targets)

run: $(RUNTIME_STAMP)  ## Start the server (VERSOR_HOST, VERSOR_PORT, ... are honoured)
	$(BIN)/python -m service

test: lint typecheck unit k8s-validate  ## Lint, type-check, the fast tests, the manifests (~2 min)

test-all: lint typecheck unit-all k8s-validate browser-test  ## All of make test's checks, the slow tests too, the browser tests (~6 min)

lint: $(STAMP)  ## ruff check and ruff format --check
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .

typecheck: $(STAMP)  ## mypy --strict
	$(BIN)/mypy

# pytest-xdist: one process per core, each with its own in-process server; scripts.leftovers
# fails the run if a process it started outlives it.
PYTEST_WORKERS ?= auto
PYTEST := $(BIN)/python -m scripts.leftovers $(BIN)/pytest -n $(PYTEST_WORKERS) --dist worksteal

unit: $(STAMP)  ## The fast tests in parallel: property (fewer examples), reference, contract over real HTTP
	$(PYTEST) -m "not slow and not browser"

unit-all: $(STAMP)  ## Every test but the browser's, the slow ones too, hypothesis at full example counts
	HYPOTHESIS_PROFILE=full $(PYTEST) -m "not browser"

test-latest:  ## The suite against the newest FastAPI, pydantic, uvicorn, NumPy, orjson... (.venv-latest)
	$(PYTHON) scripts/test_latest.py

fuzz: $(STAMP)  ## schemathesis against a live server, a long campaign (a few minutes)
	$(BIN)/python -m scripts.fuzz --max-examples 500

bench: $(STAMP)  ## Benchmarks: core vs SciPy, HTTP, batch, memory (a few minutes; bench/results/)
	$(BIN)/python -m bench.run

bench-smoke: $(STAMP)  ## A quick smoke run of the benchmark runner (tiny sizes, ~40 s)
	$(BIN)/python -m bench.run --quick

load: $(STAMP)  ## Load run: 60 s, 2 workers, 64 connections of mixed requests (load/README.md)
	$(BIN)/python -m load.run

load-smoke: $(STAMP)  ## The load run in 10 s: fails on any 5xx or dropped connection
	$(BIN)/python -m load.run --short

client-check: $(STAMP)  ## pip install ./clients/python into a fresh venv; its README example vs a server
	$(BIN)/python -m scripts.client_check

# The TypeScript client: Node and npm from the machine, else Debian's packages (as root); its
# npm packages from clients/typescript/package-lock.json. `build` is tsc --strict over src,
# `test` over the tests, examples and benchmark before running them; the tests start
# `python -m service` from .venv themselves.
.PHONY: ts-client-test
ts-client-test: $(STAMP)  ## clients/typescript: npm ci, generated types vs the spec, tsc strict, build, node --test vs a server
	@command -v npm >/dev/null || { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq nodejs npm; }
	cd clients/typescript && npm ci --no-audit --no-fund && npm run check && npm run build \
		&& VERSOR_PYTHON=$(CURDIR)/$(BIN)/python npm test
	$(BIN)/pytest -q tests/web/test_served_client.py

# The playground's copy of the client: the ES modules tsc makes of clients/typescript/src
# (no types, no source maps), served from the service's static files, so that neither the
# image nor a page needs Node or another origin. tests/web/test_served_client.py fails where
# the copy is not what a fresh build gives.
WEB_CLIENT := service/web/static/client
web-client: $(STAMP)  ## Rebuild service/web/static/client/, the TypeScript client the playground loads
	@command -v npm >/dev/null || { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq nodejs npm; }
	cd clients/typescript && npm ci --no-audit --no-fund
	rm -rf $(WEB_CLIENT)
	clients/typescript/node_modules/.bin/tsc -p clients/typescript/tsconfig.json \
		--outDir $(CURDIR)/$(WEB_CLIENT) --declaration false --sourceMap false
	$(BIN)/pytest -q tests/web/test_served_client.py

attack: $(STAMP)  ## Adversarial run on loopback, 2 workers, then every endpoint at its item limit (~2.5 min)
	$(BIN)/python -m attack.run

attack-smoke: $(STAMP)  ## The attack run in its short form (~80 s), as CI runs it
	$(BIN)/python -m attack.run --short

openapi: $(STAMP)  ## Regenerate openapi/openapi.json from the app
	$(BIN)/python -m scripts.export_openapi

lock: $(STAMP)  ## Re-resolve requirements/*.lock from pyproject.toml
	$(BIN)/uv pip compile pyproject.toml --python-version 3.11 --universal --generate-hashes -q -o requirements/runtime.lock
	$(BIN)/uv pip compile pyproject.toml --extra dev --python-version 3.11 --universal --generate-hashes -q -o requirements/dev.lock

container-test: $(STAMP)  ## Build the image with podman and test it (as root; installs podman if missing)
	bash scripts/container/test.sh

scale-test: $(STAMP)  ## deploy/compose.yaml: 3 replicas behind HAProxy, replicas killed under load (as root; ~3 min)
	bash scripts/container/scale-test.sh

# The README's Deploy section. Docker when `docker info` succeeds, else podman (installed with
# apt when missing, as root); VERSOR_ENGINE=docker|podman chooses.
DEPLOY := bash scripts/container/deploy.sh
NAME ?= versor

image:  ## Build the image versor:VERSION (Docker, or podman with --format docker)
	@$(DEPLOY) image

container-health:  ## Wait until container NAME (versor) passes its health check; print its health
	@$(DEPLOY) health $(NAME)

compose-up: $(COMPOSE_STAMP)  ## deploy/compose.yaml: build once, VERSOR_REPLICAS (3) replicas behind HAProxy, wait until healthy
	@$(DEPLOY) compose-up

compose-ps: $(COMPOSE_STAMP)  ## The Compose project's containers and their health
	@$(DEPLOY) compose-ps

compose-down: $(COMPOSE_STAMP)  ## Remove the Compose project: every replica, the balancer, the network
	@$(DEPLOY) compose-down

deploy-check: $(COMPOSE_STAMP)  ## Replay the README's Deploy section (podman) and check what it shows (as root)
	$(BIN)/python -m scripts.deploy_check

K8S_VERSIONS ?= 1.29.0 1.33.0 1.37.0
k8s-validate: $(STAMP)  ## Validate deploy/kubernetes/*.yaml against the Kubernetes schemas, offline
	@for v in $(K8S_VERSIONS); do \
		$(BIN)/kubernetes-validate --strict --quiet --kubernetes-version $$v deploy/kubernetes/*.yaml || exit 1; \
		echo "deploy/kubernetes: valid for Kubernetes $$v (strict)"; \
	done
	$(BIN)/python scripts/check_kubernetes.py

browser-test: $(STAMP)  ## The playground and docs pages in headless Chromium (installs Debian's chromium if missing)
	$(BIN)/python -m scripts.browser --install
	$(BIN)/pytest -n 2 --dist worksteal -m browser tests/web/test_browser_pages.py

screenshots: $(STAMP)  ## Regenerate docs/playground.png, the README's picture (headless Chromium)
	$(BIN)/python -m scripts.browser --install --screenshot docs/playground.png

vendor-web: $(STAMP)  ## Re-vendor Swagger UI and ReDoc from the npm registry (needs npm)
	$(BIN)/python -m scripts.vendor_web_assets

clean:  ## Remove .venv and caches
	rm -rf $(VENV) .venv-latest .mypy_cache .pytest_cache .ruff_cache .hypothesis
	find . -name __pycache__ -type d -prune -exec rm -rf {} +
