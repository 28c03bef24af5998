# syntax=docker/dockerfile:1
# MILSTOL HTTP/JSON service image.
#
#   docker build -f docker/Dockerfile -t milstol .
#   docker run --rm -p 8080:8080 milstol
#
# BASE is the Debian bookworm image both stages start from. Without a registry
# (CI), .ci/image makes one with mmdebstrap and passes
# --build-arg BASE=localhost/debian:bookworm.
ARG BASE=debian:bookworm-slim

# ---- build stage: compiler, headers, the source; nothing of it ships --------
FROM ${BASE} AS build
ARG DEBIAN_FRONTEND=noninteractive
RUN apt-get update \
 && apt-get install -y --no-install-recommends \
      build-essential cmake pkg-config \
      libgtest-dev libgmock-dev libbenchmark-dev libeigen3-dev \
      nlohmann-json3-dev libspdlog-dev libssl-dev libbrotli-dev libisal-dev \
 && rm -rf /var/lib/apt/lists/* /var/cache/apt/*.bin
WORKDIR /src
COPY . .
# Release; only the server target (no tests, benchmarks, fuzzers or CLI),
# installed stripped into /out/usr/local/bin.
RUN cmake -S . -B /build -DCMAKE_BUILD_TYPE=Release -DMILSTOL_BUILD_TESTS=OFF \
      -DMILSTOL_BUILD_BENCHMARKS=OFF -DMILSTOL_BUILD_FUZZERS=OFF \
 && cmake --build /build -j"$(nproc)" --target milstol-server \
 && install -D -s -m 0755 /build/server/milstol-server /out/usr/local/bin/milstol-server \
 && /out/usr/local/bin/milstol-server --help >/dev/null

# ---- runtime stage: the binary and the shared libraries it loads ----------
FROM ${BASE}
ARG DEBIAN_FRONTEND=noninteractive
# ldd milstol-server: libspdlog.so.1.10, libfmt.so.9, libcrypto.so.3 (in
# libssl3), libbrotli{enc,common}.so.1, libisal.so.2 (gzip) and
# libstdc++/libgcc_s/libc (already in the base). busybox (0.8 MB, libc only)
# gives the HEALTHCHECK its `wget`; curl would pull ~5 MB of libraries.
# Only milstol-server is installed: -e MILSTOL_...=... or flags configure it.
RUN apt-get update \
 && apt-get install -y --no-install-recommends \
      libspdlog1.10 libfmt9 libssl3 libbrotli1 libisal2 busybox \
 && rm -rf /var/lib/apt/lists/* /var/cache/apt/*.bin /var/cache/apt/archives/*.deb \
      /var/log/apt /var/log/dpkg.log /var/cache/debconf/*-old \
 && groupadd --gid 10001 milstol \
 && useradd --uid 10001 --gid milstol --no-create-home --home-dir /nonexistent \
      --shell /usr/sbin/nologin milstol
COPY --from=build /out/usr/local/bin/ /usr/local/bin/

# Defaults of server/src/config.cpp, spelled out so `docker inspect` shows
# them; override any with -e. The server also takes each as a --flag.
ENV MILSTOL_HOST=0.0.0.0 \
    MILSTOL_PORT=8080 \
    MILSTOL_THREADS=0 \
    MILSTOL_GRID_THREADS=0 \
    MILSTOL_MAX_BODY_BYTES=4194304 \
    MILSTOL_MAX_BODY_BYTES_IN_FLIGHT=16777216 \
    MILSTOL_MAX_IN_FLIGHT=512 \
    MILSTOL_MAX_CONNECTIONS=4096 \
    MILSTOL_HEADER_TIMEOUT_MS=10000 \
    MILSTOL_AIRCRAFT_CACHE_BYTES=67108864 \
    MILSTOL_RESULT_CACHE_BYTES=67108864 \
    MILSTOL_MAX_GRID_CASES=2000 \
    MILSTOL_COMPUTE_DEADLINE_MS=5000 \
    MILSTOL_KEEP_ALIVE_TIMEOUT_S=5 \
    MILSTOL_LOG_LEVEL=info

USER 10001:10001
EXPOSE 8080
HEALTHCHECK --interval=10s --timeout=3s --start-period=5s --retries=3 \
  CMD busybox wget -q -O /dev/null "http://127.0.0.1:${MILSTOL_PORT}/healthz" || exit 1
# The server finishes the requests in flight on SIGTERM, then exits 0.
STOPSIGNAL SIGTERM
ENTRYPOINT ["/usr/local/bin/milstol-server"]

LABEL org.opencontainers.image.title="milstol" \
      org.opencontainers.image.description="The 1973 MILSTOL takeoff/landing program as a stateless HTTP/JSON service"
