# syntax=docker/dockerfile:1
# m3plan-server image (docs/deploy.md). Build from the repository root:
#   docker build -f docker/Dockerfile -t m3plan:latest .
#   docker run --rm -p 50051:50051 m3plan:latest

# Builder: the same dependencies and CMake build as CI, then the runtime layout.
FROM debian:12 AS builder
WORKDIR /src
COPY . .
RUN bash scripts/install-deps.sh \
 && bash scripts/build.sh /build -DM3PLAN_WARNINGS_AS_ERRORS=ON -DM3PLAN_BUILD_TESTS=OFF -DM3PLAN_BUILD_BENCH=OFF \
 && cmake --install /build --prefix /install \
 && bash docker/stage-runtime.sh /install /opt/m3plan

# Runtime: the server, the CLI, libm3plan_core, the built-in plugins and configs, and the Debian
# packages their shared libraries come from (listed by stage-runtime.sh); no compiler, no headers.
FROM debian:12-slim AS runtime
COPY --from=builder /opt/m3plan /opt/m3plan
RUN apt-get update -qq \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
      $(cat /opt/m3plan/share/m3plan/runtime-packages.txt) \
 && rm -rf /var/lib/apt/lists/* \
 && useradd --system --uid 10001 --home-dir /nonexistent --shell /usr/sbin/nologin m3plan
USER 10001:10001
ENV PATH=/opt/m3plan/bin:$PATH
EXPOSE 50051
# The gRPC health service, through the CLI (exit 0 when SERVING).
HEALTHCHECK --interval=10s --timeout=5s --start-period=30s --retries=3 \
  CMD ["/opt/m3plan/bin/m3plan", "--server", "127.0.0.1:50051", "--deadline", "3", "health"]
# SIGTERM drains (drain_grace_s in the config), then exits 0.
STOPSIGNAL SIGTERM
ENTRYPOINT ["/opt/m3plan/bin/m3plan-server"]
CMD ["--config", "/opt/m3plan/share/m3plan/configs/server-docker.yaml"]
