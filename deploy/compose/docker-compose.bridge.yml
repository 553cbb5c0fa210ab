# The compose run with emulated robots: the world as the bridge to real robots (run.mode bridge),
# grf-robot-emu standing in for them (Twist in on rt/robot_<id>/cmd_vel, poses out on
# rt/robot_<id>/pose, as e-pucks under motion capture), a monitor and one agent per robot, each
# its own container of the grf-swarm image on a bridge network over UDP. Real time at 10 Hz, so
# not byte-identical to grf-sim: the swarm must segregate (tests/containers/compose_test.sh with
# GRF_COMPOSE_VARIANT=bridge checks it). For docker-compose 1.29 (v1) and the v2 plugin alike.
#
#   deploy/compose/image.sh
#   cd deploy/compose
#   docker-compose -f docker-compose.bridge.yml up --no-build --abort-on-container-exit --exit-code-from world
#   cat runs/summary.json runs/world.json  # segregation; the bridge's safety stops and latency
#   docker-compose -f docker-compose.bridge.yml down -v
#
# The scenario: deploy/scenarios/epuck-bridge-2x3.yaml (2 groups x 3 e-pucks, ids 0-5: one agent-N
# service per robot, GRF_AGENTS their number). With real robots, leave out the robots service and
# run the other containers with host networking on the robots' LAN (network_mode: host).

x-grf-env: &grf-env
  GRF_FASTDDS_PROFILES: /opt/grf-swarm/deploy/fastdds
  GRF_SCENARIO: ${GRF_BRIDGE_SCENARIO:-/opt/grf-swarm/deploy/scenarios/epuck-bridge-2x3.yaml}
  GRF_DOMAIN: ${GRF_DOMAIN:-0}
  GRF_AGENTS: "6"            # the number of agent services (service.sh waits for them all)

x-grf: &grf
  image: grf-swarm:latest
  pull_policy: never         # made by image.sh, never pulled
  init: true
  stop_signal: SIGINT
  stop_grace_period: 10s
  networks: [swarm]
  volumes:
    - sync:/sync
  environment: *grf-env

x-agent: &agent
  <<: *grf
  restart: on-failure
  command:
    - sh
    - -c
    - >-
      exec /opt/grf-swarm/deploy/compose/service.sh agent
      grf-agent --id "$$GRF_ROBOT_ID" --scenario "$$GRF_SCENARIO"
      --set run.transport=udp --set run.domain="$$GRF_DOMAIN"

services:
  # The robots: they run until compose stops them at the end of the run (exit 130, SIGINT).
  robots:
    <<: *grf
    command:
      - sh
      - -c
      - >-
        exec grf-robot-emu "$$GRF_SCENARIO" --set run.transport=udp --set run.domain="$$GRF_DOMAIN"

  world:
    <<: *grf
    volumes:
      - sync:/sync
      - ${GRF_RUNS:-./runs}:/runs
    command:
      - sh
      - -c
      - >-
        exec /opt/grf-swarm/deploy/compose/service.sh world
        grf-world "$$GRF_SCENARIO" --set run.transport=udp --set run.domain="$$GRF_DOMAIN"
        --wait-agents-s 300 --report /runs/world.json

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

networks:
  swarm:
    driver: bridge

volumes:
  sync: {}
