# motionstyle-server on the bundled model. docker/check.sh builds it (with Docker or Podman),
# runs it and checks it; by hand, from the repository root:
#   docker build -f docker/Dockerfile --build-arg REVISION=$(git rev-parse --short=12 HEAD) -t motionstyle:0.1 .
#   docker run --rm -p 8080:8080 -e MOTIONSTYLE_WORKERS=2 motionstyle:0.1
# Stage 1 builds the server and the client alone with the README's set-up script (the same apt
# packages less the test tools, the same Release build). Stage 2 is Debian slim with only the
# shared libraries those two programs load, copied from stage 1: Debian's libtorch package
# depends on OpenCV, FFmpeg and Qt as packages (1.18 GB installed), of which libtorch_cpu loads
# a fraction.
ARG BASE=debian:bookworm
ARG RUNTIME_BASE=debian:bookworm-slim

FROM ${BASE} AS build
# The revision /version reports (the build context has no .git).
ARG REVISION=unknown
ARG JOBS=2
WORKDIR /src
# Certificate authorities beyond Debian's, for npm behind a TLS-inspecting proxy (docker/ca/).
COPY docker/ca/ /usr/local/share/motionstyle-ca/
ENV NODE_EXTRA_CA_CERTS=/usr/local/share/motionstyle-ca/bundle.pem
COPY CMakeLists.txt openapi.yaml ./
COPY scripts/ scripts/
COPY web/ web/
COPY data/samples/ data/samples/
COPY core/ core/
COPY server/ server/
COPY client/ client/
RUN MOTIONSTYLE_CMAKE_ARGS="-DMOTIONSTYLE_BUILD_TESTS=OFF -DMOTIONSTYLE_BUILD_BENCH=OFF -DMOTIONSTYLE_REVISION=${REVISION}" \
    MOTIONSTYLE_TARGETS="motionstyle-server motionstyle" MOTIONSTYLE_JOBS=${JOBS} \
    MOTIONSTYLE_WEB_TESTS=0 MOTIONSTYLE_BLENDER_TESTS=0 MOTIONSTYLE_TEST_TOOLS=0 \
    scripts/setup.sh \
 && strip build/server/motionstyle-server build/client/motionstyle \
 && scripts/copy_runtime_libraries.sh /runtime-libs build/server/motionstyle-server build/client/motionstyle

FROM ${RUNTIME_BASE}
COPY --from=build /runtime-libs/ /usr/local/lib/motionstyle/
# OpenBLAS is among them (libtorch's libblas.so.3 resolves to it): reference BLAS is 10x slower
# (docs/design.md §3.6).
RUN echo /usr/local/lib/motionstyle > /etc/ld.so.conf.d/motionstyle.conf && ldconfig \
 && useradd --system --uid 10001 --create-home --home-dir /srv/motionstyle motionstyle
COPY --from=build /src/build/server/motionstyle-server /src/build/client/motionstyle /usr/local/bin/
COPY docker/healthcheck.sh /usr/local/bin/motionstyle-healthcheck
COPY docker/entrypoint.sh /usr/local/bin/motionstyle-entrypoint
COPY models/default/ /srv/motionstyle/models/default/
COPY data/samples/ /srv/motionstyle/data/samples/
COPY --from=build /src/web/dist/ /srv/motionstyle/web/dist/
USER motionstyle
WORKDIR /srv/motionstyle
# Listen on every interface inside the container; workers x threads should match the CPUs the
# container is given (the default counts the host's cores, not a cgroup's quota).
ENV MOTIONSTYLE_HOST=0.0.0.0 \
    MOTIONSTYLE_PORT=8080 \
    MOTIONSTYLE_MODELS=/srv/motionstyle/models/default \
    MOTIONSTYLE_WEB_DIR=/srv/motionstyle/web/dist
EXPOSE 8080
# On whatever port MOTIONSTYLE_PORT names (the script reads it when it runs).
HEALTHCHECK --interval=15s --timeout=3s --start-period=60s --retries=3 CMD ["motionstyle-healthcheck"]
STOPSIGNAL SIGTERM
# A small PID 1 that hands the stop to the server once it can take it (docker/entrypoint.sh);
# arguments go to motionstyle-server.
ENTRYPOINT ["motionstyle-entrypoint"]
