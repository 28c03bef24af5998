# One MILSTOL server on http://localhost:8080.
#
#   docker compose -f docker/compose.yaml up --build
#   curl http://localhost:8080/healthz
#
# Two replicas behind nginx: docker/compose.scale.yaml. Every variable below
# is optional (the values are the server's defaults); see docs/deployment.md.
name: milstol

services:
  milstol:
    build:
      context: ..
      dockerfile: docker/Dockerfile
      # args:
      #   BASE: debian:bookworm-slim
    image: milstol:latest
    ports:
      - "8080:8080"
    environment:
      MILSTOL_HOST: 0.0.0.0
      MILSTOL_PORT: "8080"
      MILSTOL_THREADS: "64"
      MILSTOL_MAX_BODY_BYTES: "8388608"
      MILSTOL_MAX_IN_FLIGHT: "512"
      MILSTOL_AIRCRAFT_CACHE_BYTES: "67108864"
      MILSTOL_RESULT_CACHE_BYTES: "67108864"
      MILSTOL_MAX_GRID_CASES: "2000"
      MILSTOL_COMPUTE_DEADLINE_MS: "5000"
      MILSTOL_KEEP_ALIVE_TIMEOUT_S: "5"
      MILSTOL_LOG_LEVEL: info
    healthcheck:
      test: ["CMD", "busybox", "wget", "-q", "-O", "/dev/null", "http://127.0.0.1:8080/healthz"]
      interval: 10s
      timeout: 3s
      retries: 3
      start_period: 5s
    # SIGTERM (the image's STOPSIGNAL): the server finishes the requests in
    # flight and exits 0; after stop_grace_period it is killed.
    stop_grace_period: 15s
    read_only: true
    cap_drop: [ALL]
    security_opt: ["no-new-privileges:true"]
    restart: unless-stopped
    deploy:
      resources:
        limits:
          cpus: "2"
          memory: 512M
