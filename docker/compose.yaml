# docker compose -f docker/compose.yaml up --build
# The service listens on all interfaces inside the container, which it only does with a bearer
# token: set VLPG_TOKEN (e.g. in docker/.env); without one it refuses to start. The port is
# published on the host's loopback only.
services:
  vlpg-nav:
    build:
      context: ..
      dockerfile: docker/Dockerfile
    image: vlpg-nav:latest
    environment:
      VLPG_BIND: 0.0.0.0
      VLPG_TOKEN: ${VLPG_TOKEN:-}
    ports:
      - "127.0.0.1:8080:8080"
    volumes:
      - vlpg-data:/var/lib/vlpg
      - ../../shared/worlds:/worlds:ro
    restart: unless-stopped
volumes:
  vlpg-data:
