# taskbench workbench image: docker build -f docker/Dockerfile -t taskbench .
# Run it with docker/compose.yaml (data volume, ports, TASKBENCH_ADMIN_TOKEN, health check).
FROM python:3.11-slim AS build
WORKDIR /src
COPY pyproject.toml constraints.txt README.md ./
COPY controlcore controlcore
COPY server server
COPY web web
COPY skill_library skill_library
RUN python -m venv /opt/taskbench \
 && /opt/taskbench/bin/pip install --no-cache-dir -c constraints.txt .

FROM python:3.11-slim
RUN useradd --create-home --uid 1000 taskbench
COPY --from=build /opt/taskbench /opt/taskbench
COPY --from=build /src/web /opt/taskbench/web
ENV PATH=/opt/taskbench/bin:$PATH \
    TASKBENCH_HOST=0.0.0.0 \
    TASKBENCH_DATA_DIR=/data \
    TASKBENCH_WEB_DIR=/opt/taskbench/web \
    NUMBA_CACHE_DIR=/data/numba-cache \
    TASKBENCH_LOG_FORMAT=json
RUN mkdir /data && chown taskbench /data
USER taskbench
VOLUME /data
EXPOSE 8000 8080
HEALTHCHECK --interval=10s --timeout=3s --start-period=60s \
  CMD python -c "import urllib.request; urllib.request.urlopen('http://127.0.0.1:8000/api/v1/health', timeout=2)"
CMD ["taskbench", "serve"]
