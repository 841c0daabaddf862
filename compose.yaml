# Baton as a Zenoh deployment: one router, the planner service, the MuJoCo executor and
# the viewer, all from the one image of ./Dockerfile, meeting only through the router
# (explicit TLS endpoints, multicast scouting off; Baton processes are Zenoh clients of it).
#
#   scripts/make-certs.sh certs               # once: the cell's CA and one certificate per role
#   docker compose up -d                       # router, planner, executor, viewer (http://127.0.0.1:9090)
#   baton plan --mode client --connect tls/127.0.0.1:7447 --tls-root-ca certs/ca.pem \
#     --tls-certificate certs/client.pem --tls-private-key certs/client.key \
#     --object cylinder --start table:table_upright:right --target table:table_upright:left
#   (from this host, with the client certificate; `docker compose run planner ...` would
#   run the command with the planner's certificate, and the planner's rights)
#
# Security (deploy/README.md): the router accepts mutual TLS only and grants each role, by
# its certificate's common name, only the keys it needs (deploy/zenohd.json5, default deny).
# Each service mounts the CA certificate and its OWN certificate and key, nothing else.
# Ports are published on 127.0.0.1 only: the router's for `baton` commands on this host
# (with a client certificate), the viewer's for a browser on this host.
#
# Baton reads BATON_* variables for every setting (see baton/settings.py); the healthcheck
# (`baton info`) reads the same ones as `baton serve`, so they cannot disagree.
# tests/test_compose.py validates this file with docker-compose and runs each service's
# command as a local process in the same topology.

x-baton-zenoh: &baton-zenoh
  BATON_MODE: client
  BATON_CONNECT: tls/router:7447
  BATON_PREFIX: baton
  BATON_TLS_ROOT_CA: /etc/baton/certs/ca.pem

# Each service's log, rotated: the planner logs a line per request at INFO (about 180 bytes),
# some 150 MB a day at 10 requests a second, which an unrotated json-file log keeps for ever.
x-logging: &logging
  driver: json-file
  options:
    max-size: "20m"
    max-file: "5"

services:
  router:
    logging: *logging
    image: eclipse/zenoh:1.10.2
    command: ["--config", "/etc/zenoh/zenohd.json5"]
    volumes:
      - ./deploy/zenohd.json5:/etc/zenoh/zenohd.json5:ro
      - ./certs/ca.pem:/etc/baton/certs/ca.pem:ro
      - ./certs/router.pem:/etc/baton/certs/router.pem:ro
      - ./certs/router.key:/etc/baton/certs/router.key:ro
    ports:
      - "127.0.0.1:7447:7447"
    environment:
      RUST_LOG: info
      # Zenoh's receive, accept and network stages on one thread, sending on its own: fewer
      # thread hops per message (bench_service). baton.zenoh_config.ROUTER_RUNTIME.
      ZENOH_RUNTIME: "(rx: (handover: app), acc: (handover: app), net: (handover: app))"
    healthcheck:
      test: ["CMD-SHELL", "nc -z 127.0.0.1 7447"]
      interval: 5s
      timeout: 3s
      retries: 10
      start_period: 2s
    restart: unless-stopped

  planner:
    logging: *logging
    build: .
    image: baton:latest
    command: ["--log-level", "INFO", "serve"]
    environment:
      <<: *baton-zenoh
      BATON_TLS_CERTIFICATE: /etc/baton/certs/planner.pem
      BATON_TLS_PRIVATE_KEY: /etc/baton/certs/planner.key
      # The Vito cell's database and scene, the ones the executor simulates: plans asked with
      # execute: true are planned on the executor's world and run there.
      BATON_DB: /app/databases/vito_cylinder.yaml
      BATON_SCENE: vito
      BATON_WORKERS: "2"
    volumes:
      # Edit the databases on the host: the planner reloads a changed file by itself.
      - ./baton/databases:/app/databases:ro
      - ./certs/ca.pem:/etc/baton/certs/ca.pem:ro
      - ./certs/planner.pem:/etc/baton/certs/planner.pem:ro
      - ./certs/planner.key:/etc/baton/certs/planner.key:ro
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
    logging: *logging
    image: baton:latest
    # INFO: every command it takes or refuses, and every plan it runs, in the log
    command: ["--log-level", "INFO", "execute", "--scene", "vito"]
    environment:
      <<: *baton-zenoh
      BATON_TLS_CERTIFICATE: /etc/baton/certs/executor.pem
      BATON_TLS_PRIVATE_KEY: /etc/baton/certs/executor.key
    volumes:
      - ./certs/ca.pem:/etc/baton/certs/ca.pem:ro
      - ./certs/executor.pem:/etc/baton/certs/executor.pem:ro
      - ./certs/executor.key:/etc/baton/certs/executor.key:ro
    depends_on:
      planner:
        condition: service_healthy
    restart: unless-stopped

  # The Rerun viewer, served headless: open http://127.0.0.1:9090 in a browser on this host.
  # Without --scene it draws the planner's scene, if that is a scene shipped with Baton.
  # Its two ports have no TLS and no access control: whoever reaches them reads the
  # recording and can log into it. The container listens on its own interfaces (--bind
  # 0.0.0.0, so that the ports below can be published) and the host publishes them on its
  # loopback only; never publish them on an interface of the cell's network.
  viewer:
    logging: *logging
    image: baton:latest
    command: ["viewer", "--serve", "--web-port", "9090", "--grpc-port", "9876", "--bind", "0.0.0.0"]
    environment:
      <<: *baton-zenoh
      BATON_TLS_CERTIFICATE: /etc/baton/certs/viewer.pem
      BATON_TLS_PRIVATE_KEY: /etc/baton/certs/viewer.key
    volumes:
      - ./certs/ca.pem:/etc/baton/certs/ca.pem:ro
      - ./certs/viewer.pem:/etc/baton/certs/viewer.pem:ro
      - ./certs/viewer.key:/etc/baton/certs/viewer.key:ro
    ports:
      - "127.0.0.1:9090:9090"
      - "127.0.0.1:9876:9876"
    depends_on:
      planner:
        condition: service_healthy
    restart: unless-stopped
