# The one image of every Baton service (planner, executor, viewer): `baton <command>`.
# It installs the built wheel, so compose runs exactly what users install.
#   docker build -t baton .
#   docker run --rm baton serve --db paper_fig4 --mode client --connect tcp/router:7447
FROM python:3.11-slim AS build
WORKDIR /src
COPY pyproject.toml README.md ./
COPY baton baton
RUN pip wheel --no-deps --wheel-dir /wheels .

FROM python:3.11-slim

ENV PYTHONDONTWRITEBYTECODE=1 \
    PYTHONUNBUFFERED=1 \
    PIP_NO_CACHE_DIR=1

WORKDIR /app
COPY --from=build /wheels /wheels
RUN pip install /wheels/*.whl && rm -rf /wheels && baton --version

RUN useradd --system --home /app baton
USER baton

ENTRYPOINT ["baton"]
CMD ["--help"]
