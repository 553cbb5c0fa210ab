# A whole grf-swarm run as containers: one world, one monitor and one agent per robot, each its
# own container of the grf-swarm image, talking over DDS on a bridge network with the UDP profile
# (deploy/fastdds/udp.xml: UDPv4 only, multicast discovery; containers share no /dev/shm).
# For docker-compose 1.29 (v1, Debian 12's) and the compose v2 plugin alike (no v1-only keys).
#
#   deploy/compose/image.sh              # the image (Debian 12, deploy/setup.sh, deploy/build.sh)
#   cd deploy/compose
#   docker-compose up --no-build --abort-on-container-exit --exit-code-from world
#   ls runs/                             # metrics.csv, summary.json, trajectory.csv
#   docker-compose down -v
#
# The scenario (deploy/scenarios/default.yaml: 3 groups x 6 robots = 18 robots, ids 0-17) and the
# DDS domain come from .env (GRF_SCENARIO, GRF_DOMAIN); a scenario with another number of robots
# needs one agent-N service per robot id and GRF_AGENTS set to their number (deploy/compose/check.sh
# verifies both).
# Lock-step as in the scenario: the world waits for every agent, then runs; agents and the monitor
# end with the run. Containers are stopped with SIGINT (stop_signal), like Ctrl-C; a process
# stopped that way exits 130 (restart: on-failure never restarts a container docker stopped).
# Every program runs under service.sh, which passes the stop signals on and keeps a container whose
# program ended well from exiting before every program of the run has ended (each marks its end in
# the shared `sync` volume; GRF_AGENTS agents are waited for): --abort-on-container-exit then stops
# only containers whose programs are done, and every exit code is the program's own, never a stop
# that raced with its leaving.

x-grf-env: &grf-env
  GRF_FASTDDS_PROFILES: /opt/grf-swarm/deploy/fastdds
  GRF_SCENARIO: ${GRF_SCENARIO:-/opt/grf-swarm/deploy/scenarios/default.yaml}
  GRF_DOMAIN: ${GRF_DOMAIN:-0}
  GRF_AGENTS: ${GRF_AGENTS:-18}   # the number of agent services (service.sh waits for them all)

x-grf: &grf
  image: grf-swarm:latest
  pull_policy: never         # built here (by the world service), never pulled
  init: true                 # a real PID 1: forwards signals, reaps
  stop_signal: SIGINT
  stop_grace_period: 10s
  networks: [swarm]
  volumes:
    - sync:/sync
  environment: *grf-env

# One agent: its robot id comes from GRF_ROBOT_ID ($$ defers expansion to the container's shell).
x-agent: &agent
  <<: *grf
  restart: on-failure        # a restarted agent rejoins with the same id
  command:
    - sh
    - -c
    - >-
      exec /opt/grf-swarm/deploy/compose/service.sh agent
      grf-agent --id "$$GRF_ROBOT_ID" --scenario "$$GRF_SCENARIO"
      --set run.transport=udp --set run.domain="$$GRF_DOMAIN"

services:
  world:
    <<: *grf
    pull_policy: build
    build:
      context: ../..
      dockerfile: deploy/compose/Dockerfile
    command:
      - sh
      - -c
      - >-
        exec /opt/grf-swarm/deploy/compose/service.sh world
        grf-world "$$GRF_SCENARIO" --set run.transport=udp --set run.domain="$$GRF_DOMAIN"
        --monitor --wait-agents-s 300

  monitor:
    <<: *grf
    volumes:
      - sync:/sync
      - ${GRF_RUNS:-./runs}:/runs
    command:
      - sh
      - -c
      - >-
        exec /opt/grf-swarm/deploy/compose/service.sh monitor
        grf-monitor --out /runs --trajectory --scenario "$$GRF_SCENARIO"
        --set run.transport=udp --set run.domain="$$GRF_DOMAIN"

  agent-0:
    <<: *agent
    environment: {<<: *grf-env, GRF_ROBOT_ID: "0"}
  agent-1:
    <<: *agent
    environment: {<<: *grf-env, GRF_ROBOT_ID: "1"}
  agent-2:
    <<: *agent
    environment: {<<: *grf-env, GRF_ROBOT_ID: "2"}
  agent-3:
    <<: *agent
    environment: {<<: *grf-env, GRF_ROBOT_ID: "3"}
  agent-4:
    <<: *agent
    environment: {<<: *grf-env, GRF_ROBOT_ID: "4"}
  agent-5:
    <<: *agent
    environment: {<<: *grf-env, GRF_ROBOT_ID: "5"}
  agent-6:
    <<: *agent
    environment: {<<: *grf-env, GRF_ROBOT_ID: "6"}
  agent-7:
    <<: *agent
    environment: {<<: *grf-env, GRF_ROBOT_ID: "7"}
  agent-8:
    <<: *agent
    environment: {<<: *grf-env, GRF_ROBOT_ID: "8"}
  agent-9:
    <<: *agent
    environment: {<<: *grf-env, GRF_ROBOT_ID: "9"}
  agent-10:
    <<: *agent
    environment: {<<: *grf-env, GRF_ROBOT_ID: "10"}
  agent-11:
    <<: *agent
    environment: {<<: *grf-env, GRF_ROBOT_ID: "11"}
  agent-12:
    <<: *agent
    environment: {<<: *grf-env, GRF_ROBOT_ID: "12"}
  agent-13:
    <<: *agent
    environment: {<<: *grf-env, GRF_ROBOT_ID: "13"}
  agent-14:
    <<: *agent
    environment: {<<: *grf-env, GRF_ROBOT_ID: "14"}
  agent-15:
    <<: *agent
    environment: {<<: *grf-env, GRF_ROBOT_ID: "15"}
  agent-16:
    <<: *agent
    environment: {<<: *grf-env, GRF_ROBOT_ID: "16"}
  agent-17:
    <<: *agent
    environment: {<<: *grf-env, GRF_ROBOT_ID: "17"}

networks:
  swarm:
    driver: bridge

# The end-of-run marks of service.sh (world.done, monitor.done); `down -v` removes it.
volumes:
  sync: {}
