# taskbench on one host: docker compose -f docker/compose.yaml up -d
# The admin token comes from the environment (TASKBENCH_ADMIN_TOKEN=... docker compose up);
# without it the server generates one at first start and prints the login address to its log
# (docker compose logs taskbench). Ports are published on the host's loopback unless
# TASKBENCH_PUBLISH is set to an address (0.0.0.0 exposes them to the network; the 3D view
# on 8080 has no authentication).
name: taskbench
services:
  taskbench:
    build:
      context: ..
      dockerfile: docker/Dockerfile
    image: taskbench:latest
    restart: unless-stopped
    init: true  # reaps the control processes should their fork server end first
    environment:
      TASKBENCH_HOST: 0.0.0.0  # inside the container; the published ports decide exposure
      TASKBENCH_DATA_DIR: /data
      TASKBENCH_ADMIN_TOKEN: ${TASKBENCH_ADMIN_TOKEN:-}
      TASKBENCH_ROBOT: ${TASKBENCH_ROBOT:-ur5}
      TASKBENCH_LOG_FORMAT: json
      # the control thread under SCHED_FIFO; without the rtprio limit below (or on a host
      # that refuses real-time scheduling) it logs a warning and runs as an ordinary thread
      TASKBENCH_LOOP_PRIORITY: ${TASKBENCH_LOOP_PRIORITY:-50}
    ulimits:
      rtprio: 50  # lets the non-root user set that priority
    ports:
      - "${TASKBENCH_PUBLISH:-127.0.0.1}:8000:8000"  # API, web page, stream, /metrics
      - "${TASKBENCH_PUBLISH:-127.0.0.1}:8080:8080"  # 3D view (view only, no auth)
    volumes:
      - taskbench-data:/data
    healthcheck:
      test: ["CMD", "python", "-c", "import urllib.request; urllib.request.urlopen('http://127.0.0.1:8000/api/v1/health', timeout=2)"]
      interval: 10s
      timeout: 3s
      retries: 3
      start_period: 60s
volumes:
  taskbench-data:
