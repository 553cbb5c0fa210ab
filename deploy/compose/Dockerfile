# The grf-swarm image: Debian 12, the packages of deploy/setup.sh, the project built in Release.
# Build from the repository root (docker-compose.yml does this):
#   docker build -f deploy/compose/Dockerfile -t grf-swarm:latest .
# Every binary is on PATH: grf-world, grf-agent, grf-monitor, grf-sim, grf-launch.
FROM debian:12

ENV DEBIAN_FRONTEND=noninteractive \
    LANG=C.UTF-8
WORKDIR /opt/grf-swarm

# The package list first (its own layer: source edits do not reinstall the packages).
COPY deploy/setup.sh deploy/setup.sh
RUN ./deploy/setup.sh && rm -rf /var/lib/apt/lists/*

COPY . .
RUN BUILD_DIR=/opt/grf-swarm/build JOBS="$(nproc)" ./deploy/build.sh \
      -DGRF_BUILD_TESTS=OFF -DGRF_BUILD_BENCHMARKS=OFF \
 && find build -name '*.o' -delete

ENV PATH=/opt/grf-swarm/build/world:/opt/grf-swarm/build/sim:/opt/grf-swarm/build/agent:/opt/grf-swarm/build/monitor:/opt/grf-swarm/build/launcher:$PATH \
    GRF_FASTDDS_PROFILES=/opt/grf-swarm/deploy/fastdds

# A one-container run by default (shared memory inside it); compose runs one process per container.
CMD ["grf-launch", "/opt/grf-swarm/deploy/scenarios/default.yaml", "--out", "/runs"]
