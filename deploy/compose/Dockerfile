# The grf-swarm image: Debian 12, the packages of deploy/setup.sh, the project built in Release.
# deploy/compose/image.sh builds it from the checkout's git tree (and makes debian:12 from Debian
# packages when no registry gives it: base-image.sh); by hand, from the repository root:
#   docker build -f deploy/compose/Dockerfile -t grf-swarm:latest .
# Build arguments: JOBS (parallel build jobs, default: the build machine's cores), NICE (niceness
# of the package installation and the build, default 0: a shared machine keeps its other work).
# Every binary is on PATH: grf-world, grf-agent, grf-monitor, grf-sim, grf-launch, grf-robot-emu.
FROM debian:12

ENV DEBIAN_FRONTEND=noninteractive \
    LANG=C.UTF-8
WORKDIR /opt/grf-swarm

# The package list first (its own layer: source edits do not reinstall the packages).
ARG NICE=0
COPY deploy/setup.sh deploy/setup.sh
RUN nice -n "$NICE" ./deploy/setup.sh && rm -rf /var/lib/apt/lists/*

# A build tree that came with the sources (a context without the .dockerignore) is not reused:
# its CMake cache names another directory.
ARG JOBS=
COPY . .
RUN rm -rf build build.configure.log \
 && BUILD_DIR=/opt/grf-swarm/build JOBS="${JOBS:-$(nproc)}" nice -n "$NICE" ./deploy/build.sh \
      -DGRF_BUILD_TESTS=OFF -DGRF_BUILD_BENCHMARKS=OFF \
 && find build -name '*.o' -delete

ENV PATH=/opt/grf-swarm/build/world:/opt/grf-swarm/build/sim:/opt/grf-swarm/build/agent:/opt/grf-swarm/build/monitor:/opt/grf-swarm/build/launcher:/opt/grf-swarm/build/emulator:$PATH \
    GRF_FASTDDS_PROFILES=/opt/grf-swarm/deploy/fastdds

# A one-container run by default (shared memory inside it); compose runs one process per container.
CMD ["grf-launch", "/opt/grf-swarm/deploy/scenarios/default.yaml", "--out", "/runs"]
