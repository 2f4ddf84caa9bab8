# Clicker behind Caddy (automatic HTTPS) with Docker Compose or Podman
# Compose (docs/OPERATIONS.md, "Containers"). From the repository root:
#   CLICKER_DOMAIN=study.example.org docker compose -f deploy/compose.yaml up -d --build
# The domain's DNS must point at this machine, ports 80 and 443 open.
services:
  clicker:
    build:
      context: ..
      dockerfile: deploy/Dockerfile
    image: clicker:latest
    restart: unless-stopped
    # Your own study instead of need-for-speed: mount it and name it.
    # command: ["serve", "--listen", "0.0.0.0:8080", "--db", "/var/lib/clicker/clicker.sqlite", "--study", "/study"]
    volumes:
      - clicker-data:/var/lib/clicker
      # - ../studies/my-study:/study:ro
      # Backups (docs/OPERATIONS.md, "Containers"): a volume of their own.
      - clicker-backups:/var/backups/clicker
    # Only Caddy reaches it; nothing is published on the host.
    expose:
      - "8080"
    # SIGTERM, then time for the writer to commit what is queued.
    stop_grace_period: 30s
    ulimits:
      nofile:
        soft: 65536
        hard: 65536
    # Nothing is written outside the volumes but temporary export files.
    read_only: true
    tmpfs:
      - /tmp
    security_opt:
      - no-new-privileges:true
    cap_drop:
      - ALL
  caddy:
    image: caddy:2
    restart: unless-stopped
    environment:
      CLICKER_DOMAIN: ${CLICKER_DOMAIN:?set CLICKER_DOMAIN to the study's domain}
    ports:
      - "80:80"
      - "443:443"
      - "443:443/udp"
    volumes:
      - ./compose.Caddyfile:/etc/caddy/Caddyfile:ro
      - caddy-data:/data
      - caddy-config:/config
    depends_on:
      clicker:
        condition: service_healthy
volumes:
  clicker-data:
  clicker-backups:
  caddy-data:
  caddy-config:
