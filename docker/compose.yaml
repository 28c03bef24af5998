# One MILSTOL server behind its nginx front on http://localhost:8080.
#
#   docker compose -f docker/compose.yaml up --build
#   curl http://localhost:8080/healthz
#
# The server listens on 127.0.0.1:8081 of its own network namespace; nginx
# shares that namespace (as the sidecar of a Kubernetes pod does) and takes the
# clients on 8080, buffering each request whole before the server sees it
# (deploy/k8s/nginx-front.conf; docs/deployment.md says why). Two replicas
# behind a hashing nginx: docker/compose.scale.yaml. Every variable below is
# optional (the values are the server's defaults but host and port).
name: milstol

services:
  milstol:
    build:
      context: ..
      dockerfile: docker/Dockerfile
      # args:
      #   BASE: debian:bookworm-slim
    image: milstol:latest
    # nginx's port, published from the namespace the two share.
    ports:
      - "8080:8080"
    environment:
      MILSTOL_HOST: 127.0.0.1
      MILSTOL_PORT: "8081"
      MILSTOL_THREADS: "4"
      MILSTOL_GRID_THREADS: "2"
      MILSTOL_MAX_BODY_BYTES: "4194304"
      MILSTOL_MAX_BODY_BYTES_IN_FLIGHT: "16777216"
      MILSTOL_MAX_IN_FLIGHT: "512"
      MILSTOL_MAX_CONNECTIONS: "4096"
      MILSTOL_HEADER_TIMEOUT_MS: "10000"
      MILSTOL_AIRCRAFT_CACHE_BYTES: "67108864"
      MILSTOL_RESULT_CACHE_BYTES: "67108864"
      MILSTOL_MAX_GRID_CASES: "2000"
      MILSTOL_COMPUTE_DEADLINE_MS: "5000"
      MILSTOL_KEEP_ALIVE_TIMEOUT_S: "5"
      MILSTOL_LOG_LEVEL: info
    healthcheck:
      test: ["CMD", "busybox", "wget", "-q", "-O", "/dev/null", "http://127.0.0.1:8081/healthz"]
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

  nginx:
    image: nginx:1.22
    network_mode: "service:milstol"
    user: "101:101"  # the image's nginx user: no root, no privileged port
    command: ["nginx", "-c", "/etc/nginx/milstol-front.conf", "-g", "daemon off;"]
    volumes:
      - ../deploy/k8s/nginx-front.conf:/etc/nginx/milstol-front.conf:ro
    tmpfs:
      - /tmp
    read_only: true
    cap_drop: [ALL]
    security_opt: ["no-new-privileges:true"]
    depends_on:
      milstol:
        condition: service_healthy
    restart: unless-stopped
    deploy:
      resources:
        limits:
          cpus: "1"
          memory: 128M
