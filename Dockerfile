# hollowprint: one image for the API (`hollowprint serve`), the Celery workers
# (`hollowprint worker`) and the machine agent (`hollowprint agent`).
#
#   docker build -t hollowprint:latest .
#   docker build --build-arg EXTRAS='[service]' -t hollowprint:latest .   # API and workers only (default: [all])
#
# No secret is baked in: database, broker, store and webhook settings come from
# HOLLOWPRINT_* environment variables at run time (see service/settings.py and
# docker-compose.yml). Without any, the container runs the embedded mode (SQLite,
# filesystem broker and artefacts under /app/hollowprint-data).

# ---- build: the project and its dependencies in a venv ----------------------------------------
FROM python:3.11-slim AS build

ENV PIP_NO_CACHE_DIR=1 \
    PIP_DISABLE_PIP_VERSION_CHECK=1 \
    PYTHONDONTWRITEBYTECODE=1

RUN python -m venv /opt/venv
ENV PATH=/opt/venv/bin:$PATH

WORKDIR /src
# dependencies first (the ranges pinned in pyproject.toml), so a source change does not
# reinstall them
COPY pyproject.toml README.md ./
RUN python -c "import tomllib; p = tomllib.load(open('pyproject.toml', 'rb'))['project']; \
print('\n'.join(p['dependencies'] + p['optional-dependencies']['service'] + p['optional-dependencies']['agent']))" \
        > /tmp/requirements.txt \
    && pip install -r /tmp/requirements.txt

COPY planner ./planner
COPY service ./service
COPY worker ./worker
COPY machine_agent ./machine_agent
ARG EXTRAS="[all]"
RUN pip install ".${EXTRAS}" \
    && python -c "import planner, service, worker, machine_agent" \
    && hollowprint --help > /dev/null

# ---- runtime ----------------------------------------------------------------------------------
FROM python:3.11-slim

LABEL org.opencontainers.image.title="hollowprint" \
      org.opencontainers.image.description="Support-free, hollowed 3+2-axis print planning service"

RUN groupadd --system --gid 10001 hollowprint \
    && useradd --system --uid 10001 --gid hollowprint --home-dir /app --no-create-home \
               --shell /usr/sbin/nologin hollowprint \
    && mkdir -p /app/hollowprint-data \
    && chown -R hollowprint:hollowprint /app

COPY --from=build /opt/venv /opt/venv

ENV PATH=/opt/venv/bin:$PATH \
    PYTHONUNBUFFERED=1 \
    PYTHONDONTWRITEBYTECODE=1 \
    MPLBACKEND=Agg \
    MPLCONFIGDIR=/tmp/matplotlib \
    HOME=/app \
    HOLLOWPRINT_DATA_DIR=/app/hollowprint-data

# two glibc malloc arenas instead of one per thread: a plan's threaded programs stage peaked
# ~180 MB lower at the same speed (bench/RESULTS.md, 2026-12-21 (session 3))
ENV MALLOC_ARENA_MAX=2

# the machine agent's journal and downloads (a named volume in docker-compose.yml)
RUN mkdir -p /var/lib/hollowprint && chown 10001:10001 /var/lib/hollowprint

WORKDIR /app
USER 10001:10001

EXPOSE 8000

# liveness of the API; the worker and agent services of docker-compose.yml replace it
HEALTHCHECK --interval=30s --timeout=5s --start-period=30s --retries=3 \
    CMD ["python", "-c", "import urllib.request; urllib.request.urlopen('http://127.0.0.1:8000/healthz', timeout=4)"]

CMD ["hollowprint", "serve", "--host", "0.0.0.0", "--port", "8000", "--no-worker"]
