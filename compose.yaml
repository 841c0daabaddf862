# Baton as a Zenoh deployment: one router, the planner service, the MuJoCo executor and
# the viewer, all from the one image of ./Dockerfile, meeting only through the router
# (explicit TCP endpoints, multicast scouting off; Baton processes are Zenoh clients of it).
#
#   docker compose up -d                       # router, planner, executor, viewer (http://localhost:9090)
#   docker compose run --rm planner plan --object cylinder --start e1:g3:w3 --target e1:g1:w1
#
# Baton reads BATON_* variables for every setting (see baton/settings.py); the healthcheck
# (`baton info`) reads the same ones as `baton serve`, so they cannot disagree.
# tests/test_compose.py validates this file with docker-compose and runs each service's
# command as a local process in the same topology.

x-baton-zenoh: &baton-zenoh
  BATON_MODE: client
  BATON_CONNECT: tcp/router:7447
  BATON_PREFIX: baton

services:
  router:
    image: eclipse/zenoh:1.10.2
    command: ["--config", "/etc/zenoh/zenohd.json5"]
    volumes:
      - ./deploy/zenohd.json5:/etc/zenoh/zenohd.json5:ro
    ports:
      - "7447:7447"
    environment:
      RUST_LOG: info
    healthcheck:
      test: ["CMD-SHELL", "nc -z 127.0.0.1 7447"]
      interval: 5s
      timeout: 3s
      retries: 10
      start_period: 2s
    restart: unless-stopped

  planner:
    build: .
    image: baton:latest
    command: ["--log-level", "INFO", "serve"]
    environment:
      <<: *baton-zenoh
      BATON_DB: /app/databases/paper_fig4.yaml
      BATON_WORKERS: "2"
    volumes:
      # Edit the databases on the host: the planner reloads a changed file by itself.
      - ./baton/databases:/app/databases:ro
    healthcheck:
      test: ["CMD", "baton", "info", "--timeout", "3"]
      interval: 10s
      timeout: 10s
      retries: 5
      start_period: 10s
    depends_on:
      router:
        condition: service_healthy
    stop_signal: SIGTERM
    stop_grace_period: 10s
    restart: unless-stopped

  # The MuJoCo executor: runs the plans the planner sends with execute: true.
  executor:
    image: baton:latest
    command: ["execute", "--scene", "vito"]
    environment:
      <<: *baton-zenoh
    depends_on:
      planner:
        condition: service_healthy
    restart: unless-stopped

  # The Rerun viewer, served headless: open http://localhost:9090 in a browser.
  viewer:
    image: baton:latest
    command: ["viewer", "--serve", "--web-port", "9090", "--grpc-port", "9876"]
    environment:
      <<: *baton-zenoh
    ports:
      - "9090:9090"
      - "9876:9876"
    depends_on:
      planner:
        condition: service_healthy
    restart: unless-stopped
