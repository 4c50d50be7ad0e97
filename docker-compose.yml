# hollowprint on one host: the API, planning workers, Redis (broker), PostgreSQL (jobs,
# keys) and MinIO (artefact store), plus an optional machine agent.
#
# Settings: put these in a file `.env` beside this one (Compose reads it for the ${...}
# below; never commit it), or export them in the shell. Compose refuses to start while
# a required one is unset.
#
#   required
#     POSTGRES_PASSWORD    password of the PostgreSQL user "hollowprint"; it goes into a URL,
#                          so use URL-safe characters only (A-Z a-z 0-9 - _ . ~), e.g.
#                          `openssl rand -hex 24`
#     MINIO_ROOT_USER      MinIO root user (at least 3 characters); the service uses it as its
#                          S3 access key
#     MINIO_ROOT_PASSWORD  MinIO root password (at least 8 characters); the S3 secret key
#     WEBHOOK_SECRET       HMAC-SHA256 key that signs webhook deliveries (`openssl rand -hex 32`)
#   optional
#     MINIO_BUCKET         bucket of the artefact store, created by minio-init (hollowprint)
#     API_BIND             host address the API is published on (127.0.0.1: this host only).
#                          The API speaks plain HTTP: to serve other hosts, put a TLS-terminating
#                          reverse proxy (Caddy, nginx, Traefik) in front of it on this host and
#                          keep API_BIND at 127.0.0.1; set 0.0.0.0 only on a network you trust
#     API_PORT             host port of the API (8000)
#     MINIO_CONSOLE_PORT   host port of the MinIO console, on 127.0.0.1 only (9001)
#     IMAGE_TAG            tag of the image that `build` produces and all services run (latest)
#     AGENT_CONFIG         the machine agent's configuration file (./agent.toml); it holds the
#                          agent's API key, so keep it out of version control too
#     MQTT_SITE            the {site} level of the MQTT topics hollowprint/{site}/... (default)
#     MQTT_BIND            host address the MQTT broker is published on (127.0.0.1). Its
#                          listener takes anonymous clients: before serving the shop floor, give
#                          it users and an ACL (docs/mes.md), then set 0.0.0.0 on a network you trust
#     MQTT_PORT            host port of the MQTT broker (1883)
#
# Every other setting is a HOLLOWPRINT_<FIELD> of service/settings.py; add it to the
# environment of the services that need it. Webhooks call only the hosts of
# HOLLOWPRINT_WEBHOOK_ALLOW_HOSTS (empty: none). Job and machine state is published to the
# mosquitto service (topics in docs/mes.md); remove HOLLOWPRINT_MQTT_URL to turn that off.
#
# Usage
#   docker compose up -d --build                    # api, one worker, redis, postgres, minio
#   docker compose up -d --scale worker=3           # more planning workers
#   docker compose exec api hollowprint keys create --role admin --name ops   # first API key
#   docker compose --profile shopfloor up -d agent  # the machine agent (needs AGENT_CONFIG)
#
# PostgreSQL and Redis publish no port: only the containers on this project's network
# reach them. To reach one from the host for debugging, publish it on loopback only,
# e.g. `ports: ["127.0.0.1:5432:5432"]`.

name: hollowprint

x-app-image: &app-image
  image: hollowprint:${IMAGE_TAG:-latest}

# the settings of the processes that use the database, the broker and the store
x-server-env: &server-env
  HOLLOWPRINT_DATABASE_URL: "postgresql+psycopg://hollowprint:${POSTGRES_PASSWORD:?set POSTGRES_PASSWORD, see the top of docker-compose.yml}@postgres:5432/hollowprint"
  HOLLOWPRINT_BROKER_URL: "redis://redis:6379/0"
  HOLLOWPRINT_STORE_URL: "s3://${MINIO_BUCKET:-hollowprint}/artefacts"
  HOLLOWPRINT_S3_ENDPOINT_URL: "http://minio:9000"
  HOLLOWPRINT_S3_ACCESS_KEY: "${MINIO_ROOT_USER:?set MINIO_ROOT_USER, see the top of docker-compose.yml}"
  HOLLOWPRINT_S3_SECRET_KEY: "${MINIO_ROOT_PASSWORD:?set MINIO_ROOT_PASSWORD, see the top of docker-compose.yml}"
  HOLLOWPRINT_AUTH: "true"
  HOLLOWPRINT_WEBHOOK_SECRET: "${WEBHOOK_SECRET:?set WEBHOOK_SECRET, see the top of docker-compose.yml}"
  HOLLOWPRINT_DATA_DIR: /app/hollowprint-data
  HOLLOWPRINT_MQTT_URL: "mqtt://mosquitto:1883"
  HOLLOWPRINT_MQTT_SITE: "${MQTT_SITE:-default}"

# what the api and the workers wait for: the schema is migrated by whichever starts first
# (under a PostgreSQL advisory lock), the bucket exists before the first upload
x-server-deps: &server-deps
  postgres:
    condition: service_healthy
  redis:
    condition: service_healthy
  minio:
    condition: service_healthy
  minio-init:
    condition: service_completed_successfully
  mosquitto:
    condition: service_healthy

x-hardening: &hardening
  init: true                          # tini as PID 1: forwards SIGTERM, reaps the workers' children
  restart: unless-stopped
  security_opt:
    - no-new-privileges:true
  cap_drop:
    - ALL

services:
  api:
    <<: [*app-image, *hardening]
    build:
      context: .
      dockerfile: Dockerfile
    command: ["hollowprint", "serve", "--host", "0.0.0.0", "--port", "8000", "--no-worker"]
    environment:
      <<: *server-env
      HOLLOWPRINT_HOST: 0.0.0.0
      HOLLOWPRINT_PORT: "8000"
    ports:
      - "${API_BIND:-127.0.0.1}:${API_PORT:-8000}:8000"     # loopback by default: TLS goes in front
    depends_on: *server-deps
    healthcheck:
      test: ["CMD", "python", "-c", "import urllib.request; urllib.request.urlopen('http://127.0.0.1:8000/healthz', timeout=4)"]
      interval: 15s
      timeout: 5s
      retries: 3
      start_period: 30s
    stop_grace_period: 30s

  worker:
    # no container_name and no published port: `docker compose up --scale worker=N` works
    <<: [*app-image, *hardening]
    command: ["hollowprint", "worker", "--concurrency", "2"]
    environment:
      <<: *server-env
    depends_on: *server-deps
    # SIGTERM is Celery's warm shutdown: a running plan checkpoints and its message goes
    # back to the queue (acks_late); give it that long before SIGKILL
    stop_grace_period: 60s
    healthcheck:
      # this container's worker answers a broadcast ping through the broker
      test: ["CMD", "python", "-c", "import socket, sys; from worker.celery_app import app; r = app.control.inspect(timeout=5).ping() or {}; sys.exit(0 if any(n.endswith('@' + socket.gethostname()) for n in r) else 1)"]
      interval: 60s
      timeout: 20s
      retries: 3
      start_period: 60s

  redis:
    image: redis:7
    # append-only file: queued plan messages survive a restart of redis
    command: ["redis-server", "--appendonly", "yes", "--appendfsync", "everysec"]
    volumes:
      - redis-data:/data
    restart: unless-stopped
    healthcheck:
      test: ["CMD", "redis-cli", "ping"]
      interval: 10s
      timeout: 5s
      retries: 5
      start_period: 5s

  postgres:
    image: postgres:15
    environment:
      POSTGRES_DB: hollowprint
      POSTGRES_USER: hollowprint
      POSTGRES_PASSWORD: "${POSTGRES_PASSWORD:?set POSTGRES_PASSWORD, see the top of docker-compose.yml}"
    volumes:
      - pg-data:/var/lib/postgresql/data
    restart: unless-stopped
    healthcheck:
      test: ["CMD", "pg_isready", "-U", "hollowprint", "-d", "hollowprint"]
      interval: 10s
      timeout: 5s
      retries: 5
      start_period: 10s

  minio:
    image: minio/minio
    command: ["server", "/data", "--console-address", ":9001"]
    environment:
      MINIO_ROOT_USER: "${MINIO_ROOT_USER:?set MINIO_ROOT_USER, see the top of docker-compose.yml}"
      MINIO_ROOT_PASSWORD: "${MINIO_ROOT_PASSWORD:?set MINIO_ROOT_PASSWORD, see the top of docker-compose.yml}"
    volumes:
      - minio-data:/data
    ports:
      - "127.0.0.1:${MINIO_CONSOLE_PORT:-9001}:9001"     # the console, from this host only
    restart: unless-stopped
    healthcheck:
      test: ["CMD", "mc", "ready", "local"]
      interval: 10s
      timeout: 5s
      retries: 5
      start_period: 10s

  mosquitto:
    # job and machine state for the shop floor (service/mqtt.py); no persistence: after a restart
    # the publisher sends the retained states again
    image: eclipse-mosquitto:2
    command: ["mosquitto", "-c", "/mosquitto-no-auth.conf"]
    volumes:
      - mosquitto-data:/mosquitto/data
    ports:
      - "${MQTT_BIND:-127.0.0.1}:${MQTT_PORT:-1883}:1883"
    restart: unless-stopped
    healthcheck:
      test: ["CMD", "mosquitto_sub", "-t", "$$SYS/broker/uptime", "-C", "1", "-W", "4", "-i", "healthcheck"]
      interval: 10s
      timeout: 5s
      retries: 5
      start_period: 5s

  minio-init:
    # one-shot: creates the bucket (idempotent), then exits 0
    image: minio/mc
    depends_on:
      minio:
        condition: service_healthy
    environment:
      MINIO_ROOT_USER: "${MINIO_ROOT_USER:?set MINIO_ROOT_USER, see the top of docker-compose.yml}"
      MINIO_ROOT_PASSWORD: "${MINIO_ROOT_PASSWORD:?set MINIO_ROOT_PASSWORD, see the top of docker-compose.yml}"
      MINIO_BUCKET: "${MINIO_BUCKET:-hollowprint}"
    entrypoint: ["/bin/sh", "-c"]
    command:
      - >-
        set -e;
        mc alias set hp http://minio:9000 "$$MINIO_ROOT_USER" "$$MINIO_ROOT_PASSWORD" > /dev/null;
        mc mb --ignore-existing "hp/$$MINIO_BUCKET"
    restart: "no"

  agent:
    # the machine agent: talks to the API with its own key (in its config), not to the
    # database or the store, so it gets none of their credentials
    <<: [*app-image, *hardening]
    profiles: ["shopfloor"]
    command: ["hollowprint", "agent", "--config", "/etc/hollowprint/agent.toml"]
    volumes:
      - type: bind
        source: ${AGENT_CONFIG:-./agent.toml}
        target: /etc/hollowprint/agent.toml
        read_only: true
        bind:
          create_host_path: false
      # the journal of executed layers must outlive the container (never print a layer twice)
      - type: volume
        source: agent-data
        target: /var/lib/hollowprint
    depends_on:
      api:
        condition: service_healthy
    healthcheck:
      disable: true                   # no HTTP port; restart: unless-stopped covers a crash and
                                      # the agent's exit 75 (a robot session it must rebuild)
    stop_grace_period: 30s

volumes:
  pg-data:
  redis-data:
  minio-data:
  agent-data:
  mosquitto-data:
