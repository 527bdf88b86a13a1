# VLPG_TOKEN=$(openssl rand -hex 16) docker-compose -f docker/compose.yaml up --build
# (docker-compose 1.29, Debian 12's package; `docker compose` v2 reads the same file.)
# Two containers from one image: the service, which drives whatever robot connects to its robot
# link (VLPG_ROBOT=remote), and the simulated robot as a separate process that speaks only that
# link, as a real robot would. The service listens on all interfaces inside the container,
# which it only does with a bearer token: set VLPG_TOKEN (e.g. in docker/.env); without one
# compose itself stops with the message below instead of starting a service that would refuse
# to run and restart in a loop. The port is published on the host's loopback only.
services:
  vlpg-nav:
    build:
      context: ..
      dockerfile: docker/Dockerfile
    image: vlpg-nav:latest
    environment:
      VLPG_BIND: 0.0.0.0
      VLPG_TOKEN: ${VLPG_TOKEN:?set VLPG_TOKEN, e.g. VLPG_TOKEN=$(openssl rand -hex 16); the service listens beyond loopback only with a token}
      VLPG_ROBOT: remote
      # The robot container reaches the service by this name; other Host names get 403.
      VLPG_ALLOWED_HOSTS: vlpg-nav
    ports:
      - "127.0.0.1:8080:8080"
    volumes:
      - vlpg-data:/var/lib/vlpg
    restart: unless-stopped
  sim-robot:
    image: vlpg-nav:latest
    depends_on:
      vlpg-nav:
        condition: service_healthy
    environment:
      VLPG_TOKEN: ${VLPG_TOKEN:?set VLPG_TOKEN}
    command:
      - sim-robot
      - --connect
      - ws://vlpg-nav:8080/api/v1/robot
      - --world
      - /usr/share/vlpg-nav/worlds/two_bedroom_house
    healthcheck:
      disable: true  # The image's check is the service's /healthz; this container serves none.
    restart: unless-stopped
volumes:
  vlpg-data:
