# motionstyle-server on the bundled model. docker/check.sh builds it (with Docker or Podman),
# runs it and checks it; by hand, from the repository root:
#   docker build -f docker/Dockerfile --build-arg REVISION=$(git rev-parse --short=12 HEAD) -t motionstyle:0.1 .
#   docker run --rm -p 8080:8080 -e MOTIONSTYLE_WORKERS=2 motionstyle:0.1
# Stage 1 builds the server and the client alone with the README's set-up script (the same apt
# packages less the test tools, the same Release build). The runtime is Debian slim with only
# the shared libraries those two programs load, copied from stage 1 (Debian's libtorch package
# depends on OpenCV, FFmpeg and Qt as packages, 1.18 GB installed, of which libtorch_cpu loads
# a part), flattened into one layer.
ARG BASE=debian:bookworm
ARG RUNTIME_BASE=debian:bookworm-slim

FROM ${BASE} AS build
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
RUN MOTIONSTYLE_CMAKE_ARGS="-DMOTIONSTYLE_BUILD_TESTS=OFF -DMOTIONSTYLE_BUILD_BENCH=OFF" \
    MOTIONSTYLE_TARGETS="motionstyle-server motionstyle" MOTIONSTYLE_JOBS=${JOBS} \
    MOTIONSTYLE_WEB_TESTS=0 MOTIONSTYLE_BLENDER_TESTS=0 MOTIONSTYLE_TEST_TOOLS=0 \
    scripts/setup.sh
# The revision /version reports (the build context has no .git), last: another revision of the
# same sources recompiles one file, and the step above stays cached.
ARG REVISION=unknown
RUN cmake -S . -B build -DMOTIONSTYLE_REVISION=${REVISION} >/dev/null \
 && cmake --build build -j${JOBS} --target motionstyle-server motionstyle \
 && strip build/server/motionstyle-server build/client/motionstyle \
 && scripts/copy_runtime_libraries.sh /runtime-libs build/server/motionstyle-server build/client/motionstyle

# The runtime's file system: Debian slim, the libraries it lacks, the programs, the model, the
# page and the samples; less apt and perl (nothing installs packages at run time), the libraries
# slim has already, glibc's character-set converters and the time zones (the server logs UTC).
# OpenBLAS is among the libraries (libtorch's libblas.so.3 resolves to it): reference BLAS is
# 10x slower (docs/design.md §3.6).
FROM ${RUNTIME_BASE} AS runtime
COPY --from=build /runtime-libs/ /tmp/runtime-libs/
RUN mkdir -p /usr/local/lib/motionstyle \
 && for lib in /tmp/runtime-libs/*; do \
      ldconfig -p | grep -q "^\s${lib##*/} " || mv "$lib" /usr/local/lib/motionstyle/; \
    done \
 && rm -rf /tmp/runtime-libs \
 && echo /usr/local/lib/motionstyle > /etc/ld.so.conf.d/motionstyle.conf \
 && useradd --system --uid 10001 --create-home --home-dir /srv/motionstyle motionstyle \
 && if dpkg-query -W tzdata >/dev/null 2>&1; then dpkg --purge --force-depends tzdata >/dev/null; fi \
 && dpkg --purge --force-remove-essential --force-depends apt libapt-pkg6.0 perl-base >/dev/null \
 && rm -rf /usr/lib/x86_64-linux-gnu/gconv /var/cache/* /var/log/* \
 && ldconfig
COPY --from=build /src/build/server/motionstyle-server /src/build/client/motionstyle /usr/local/bin/
COPY docker/healthcheck.sh /usr/local/bin/motionstyle-healthcheck
COPY docker/entrypoint.sh /usr/local/bin/motionstyle-entrypoint
COPY models/default/ /srv/motionstyle/models/default/
COPY data/samples/ /srv/motionstyle/data/samples/
COPY --from=build /src/web/dist/ /srv/motionstyle/web/dist/

# One layer of that file system: what the stage above removed is not carried underneath.
FROM scratch
COPY --from=runtime / /
USER motionstyle
WORKDIR /srv/motionstyle
# Listen on every interface inside the container; workers x threads should match the CPUs the
# container is given (the default counts the host's cores, not a cgroup's quota).
ENV PATH=/usr/local/bin:/usr/bin:/bin \
    MOTIONSTYLE_HOST=0.0.0.0 \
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
