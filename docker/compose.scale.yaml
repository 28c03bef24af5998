# Scale-out: two MILSTOL replicas behind nginx on http://localhost:8080.
#
#   docker compose -f docker/compose.scale.yaml up --build
#   curl -i http://localhost:8080/v1/aircraft/milstol-1973-sample   # X-Upstream: which replica
#
# nginx (docker/nginx.conf) hashes the aircraft id in the path onto the
# replicas (consistent hashing), so each id's definition and results stay in
# one replica's cache; a dead replica's ids move to the live one, which answers
# 404 until the client posts the definition again (docs/deployment.md).
# More replicas: another service like milstol-2 and its `server` line in
# docker/nginx.conf's upstream.
name: milstol-scale

x-milstol: &milstol
  build:
    context: ..
    dockerfile: docker/Dockerfile
  image: milstol:latest
  environment:
    MILSTOL_PORT: "8080"
    MILSTOL_THREADS: "4"
    MILSTOL_GRID_THREADS: "2"
    MILSTOL_AIRCRAFT_CACHE_BYTES: "67108864"
    MILSTOL_RESULT_CACHE_BYTES: "67108864"
    MILSTOL_LOG_LEVEL: info
  expose: ["8080"]
  healthcheck:
    test: ["CMD", "busybox", "wget", "-q", "-O", "/dev/null", "http://127.0.0.1:8080/healthz"]
    interval: 10s
    timeout: 3s
    retries: 3
    start_period: 5s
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

services:
  milstol-1:
    <<: *milstol
    hostname: milstol-1
  milstol-2:
    <<: *milstol
    hostname: milstol-2

  nginx:
    # The official image is Debian's nginx build with the same modules this
    # file uses (map, upstream hash, proxy); Debian's nginx package reads it too.
    image: nginx:1.22
    command: ["nginx", "-c", "/etc/nginx/milstol.conf", "-g", "daemon off;"]
    volumes:
      - ./nginx.conf:/etc/nginx/milstol.conf:ro
    ports:
      - "8080:8080"
    depends_on:
      milstol-1:
        condition: service_healthy
      milstol-2:
        condition: service_healthy
    restart: unless-stopped
