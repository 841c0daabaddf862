# The one image of every Baton service (planner, executor, viewer): `baton <command>`.
#   docker build -t baton .
#   docker run --rm baton serve --db /app/databases/paper_fig4.yaml --mode client --connect tcp/router:7447
FROM python:3.11-slim

ENV PYTHONDONTWRITEBYTECODE=1 \
    PYTHONUNBUFFERED=1 \
    PIP_NO_CACHE_DIR=1

WORKDIR /app

# Dependencies first, so that code changes rebuild only the last layers.
COPY pyproject.toml README.md ./
RUN mkdir -p schemas service scenes clients \
    && touch schemas/__init__.py service/__init__.py scenes/__init__.py clients/__init__.py \
    && pip install . \
    && pip uninstall -y baton

COPY schemas schemas
COPY service service
COPY scenes scenes
COPY clients clients
COPY databases databases
RUN pip install --no-deps . && baton --help >/dev/null

RUN useradd --system --home /app baton
USER baton

ENTRYPOINT ["baton"]
CMD ["--help"]
