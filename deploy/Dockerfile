# syntax=docker/dockerfile:1
# Clicker's container image (docs/OPERATIONS.md, "Containers"). From the
# repository root:
#   docker build -f deploy/Dockerfile -t clicker .
#   docker run -d -p 127.0.0.1:8080:8080 -v clicker-data:/var/lib/clicker clicker
# Every step is deploy/image.sh, which tests/deploy/image_recipe_test.sh runs
# on each CI run (with the ENTRYPOINT, CMD and HEALTHCHECK below), so this
# recipe cannot rot unnoticed.

# Build on Debian 12 with the full tool chain.
FROM debian:12 AS build
WORKDIR /src
COPY . .
RUN deploy/image.sh build /stage

# Run on Debian 12 slim with only the libraries clicker links.
FROM debian:12-slim
COPY deploy/image.sh deploy/runtime-packages.txt /tmp/image/
RUN /tmp/image/image.sh runtime && rm -rf /tmp/image
COPY --from=build /stage/ /
USER clicker
WORKDIR /var/lib/clicker
# The database (and its -wal, -shm and .lock) lives here: keep it in a volume.
VOLUME ["/var/lib/clicker"]
EXPOSE 8080
# SIGTERM lets the writer commit what is queued; give it time (docker stop -t 30).
STOPSIGNAL SIGTERM
HEALTHCHECK --interval=30s --timeout=10s --start-period=30s --retries=3 \
  CMD ["/usr/local/bin/clicker", "health", "--url", "http://127.0.0.1:8080/healthz"]
ENTRYPOINT ["/usr/local/bin/clicker"]
# Another study: mount its folder (read-only) and name it, e.g.
#   -v ./studies/my-study:/study:ro ... clicker serve --listen 0.0.0.0:8080 --db /var/lib/clicker/clicker.sqlite --study /study
CMD ["serve", "--listen", "0.0.0.0:8080", "--db", "/var/lib/clicker/clicker.sqlite", "--study", "/usr/local/share/clicker/studies/need-for-speed"]
