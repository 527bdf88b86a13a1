# vlpg-nav: build in one stage, run the service from a slim one.
# Both stages install their packages with docker/install-deps.sh, the script CI uses.
#   docker build -f docker/Dockerfile -t vlpg-nav .
FROM debian:12 AS build
WORKDIR /src
COPY docker/install-deps.sh docker/install-deps.sh
RUN bash docker/install-deps.sh && rm -rf /var/lib/apt/lists/*
COPY . .
RUN cmake -S . -B /build -DCMAKE_BUILD_TYPE=Release -DVLPG_BUILD_TESTS=OFF -DVLPG_BUILD_BENCH=OFF \
 && cmake --build /build -j"$(nproc)" --target vlpg-nav

FROM debian:12-slim AS runtime
COPY docker/install-deps.sh /tmp/install-deps.sh
RUN VLPG_DEPS=runtime bash /tmp/install-deps.sh && rm -rf /var/lib/apt/lists/* /tmp/install-deps.sh \
 && useradd --system --create-home --home-dir /var/lib/vlpg vlpg
COPY --from=build /build/server/vlpg-nav /usr/local/bin/vlpg-nav
COPY server/worlds /usr/share/vlpg-nav/worlds
COPY web /usr/share/vlpg-nav/web
USER vlpg
WORKDIR /var/lib/vlpg
# The graph, missions and events live in the SQLite file on this volume. The default world and
# the dashboard ship in /usr/share/vlpg-nav, where the binary also finds them without VLPG_*.
VOLUME ["/var/lib/vlpg"]
ENV VLPG_DB=/var/lib/vlpg/vlpg.sqlite \
    VLPG_WORLD=/usr/share/vlpg-nav/worlds/two_bedroom_house \
    VLPG_WEB_ROOT=/usr/share/vlpg-nav/web \
    VLPG_PORT=8080
EXPOSE 8080
# The first start binds the port, then explores the world to build the graph (~10-20 s);
# meanwhile /healthz answers 503 "exploring", so the container turns healthy once it serves.
HEALTHCHECK --interval=10s --timeout=3s --start-period=120s --retries=3 \
  CMD curl -fsS "http://127.0.0.1:${VLPG_PORT}/healthz" || exit 1
ENTRYPOINT ["/usr/local/bin/vlpg-nav"]
CMD ["serve"]
