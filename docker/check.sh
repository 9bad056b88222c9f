#!/usr/bin/env bash
# Builds the container image with whatever container tool the machine has (Docker, or Podman
# from Debian's archive, which needs no daemon), runs it and checks it: /readyz, a /transfer of
# a sample clip, GET /, /version's revision, the user, the HEALTHCHECK on a non-default port,
# and a SIGTERM 0.5 s after start and under load (exit 0, every request answered). Slow (the
# build compiles the server), so not part of the tests. From the repository root:
#   docker/check.sh                   (MOTIONSTYLE_IMAGE=NAME:TAG, JOBS=N for the build)
# Where no base image can be pulled (no registry reachable), it makes debian:bookworm and
# debian:bookworm-slim from Debian's archive with debootstrap (apt-get install debootstrap).
set -euo pipefail
cd "$(dirname "$0")/.."
image=${MOTIONSTYLE_IMAGE:-motionstyle:check}
jobs=${JOBS:-2}
port=${MOTIONSTYLE_CHECK_PORT:-18931}
mirror=${MOTIONSTYLE_DEBIAN_MIRROR:-http://deb.debian.org/debian}
say() { printf 'check: %s\n' "$*"; }
fail() { printf 'check: FAILED: %s\n' "$*" >&2; exit 1; }
trap 'fail "line $LINENO: $BASH_COMMAND"' ERR

if command -v docker >/dev/null && docker info >/dev/null 2>&1; then
  tool=docker
elif command -v podman >/dev/null; then
  tool=podman
else
  fail "neither a running Docker nor Podman (apt-get install podman)"
fi
say "container tool: $tool ($($tool --version))"

image_exists() { $tool image inspect "$1" >/dev/null 2>&1; }

# debian:bookworm and debian:bookworm-slim from the archive: a minbase root file system,
# imported whole as the build base and, less documentation, manuals, locales and apt's lists
# (what Debian's slim image leaves out), as the runtime base.
make_base_images() {
  command -v debootstrap >/dev/null || fail "no base image can be pulled and debootstrap is missing (apt-get install debootstrap)"
  local root
  root=$(mktemp -d)
  say "making debian:bookworm with debootstrap from $mirror"
  debootstrap --variant=minbase bookworm "$root" "$mirror" >/dev/null
  rm -rf "$root"/var/cache/apt/archives/*.deb
  tar -C "$root" -c . | $tool import - debian:bookworm >/dev/null
  rm -rf "$root"/usr/share/doc/* "$root"/usr/share/man/* "$root"/usr/share/info/* "$root"/var/lib/apt/lists/*
  find "$root"/usr/share/locale -mindepth 1 -maxdepth 1 ! -name locale.alias -exec rm -rf {} +
  tar -C "$root" -c . | $tool import - debian:bookworm-slim >/dev/null
  rm -rf "$root"
}
for base in debian:bookworm debian:bookworm-slim; do
  image_exists "$base" || timeout 60 $tool pull -q "docker.io/library/$base" >/dev/null 2>&1 ||
    { make_base_images; break; }
done

# The runtime flags this machine needs: none where the runtime runs containers as it is;
# inside another sandbox, runc in place of crun (which refuses cgroups in hybrid mode) and
# resource limits no higher than the machine's (no CAP_SYS_RESOURCE to raise them).
runtime_flags=()
for candidate in "" "--runtime runc" \
    "--runtime runc --ulimit nofile=$(ulimit -Sn):$(ulimit -Hn) --ulimit nproc=4096:4096"; do
  read -r -a flags <<<"$candidate"
  if $tool run --rm "${flags[@]}" --network host debian:bookworm-slim true >/dev/null 2>&1; then
    runtime_flags=("${flags[@]}")
    break
  fi
  [ -n "$candidate" ] || say "the runtime cannot run a container as it is; trying other flags"
done
[ ${#runtime_flags[@]} -eq 0 ] || say "runtime flags needed here: ${runtime_flags[*]}"

# The machine's own certificate authorities, for npm behind a TLS-inspecting proxy.
rm -f docker/ca/bundle.pem
if compgen -G "/usr/local/share/ca-certificates/*.crt" >/dev/null; then
  cat /usr/local/share/ca-certificates/*.crt > docker/ca/bundle.pem
  say "passing $(ls /usr/local/share/ca-certificates/*.crt | wc -l) local certificate authorities to the build"
fi

revision=$(git rev-parse --short=12 HEAD 2>/dev/null || echo unknown)
say "building $image at revision $revision with $jobs jobs"
started=$(date +%s)
# Podman writes OCI images by default, which have no HEALTHCHECK; Docker's format keeps it.
format=()
[ "$tool" = podman ] && format=(--format docker)
$tool build "${runtime_flags[@]}" "${format[@]}" --network host -f docker/Dockerfile --build-arg REVISION="$revision" --build-arg JOBS="$jobs" \
  -t "$image" . >/tmp/motionstyle-image-build.log 2>&1 || { tail -30 /tmp/motionstyle-image-build.log; fail "build (log: /tmp/motionstyle-image-build.log)"; }
say "built in $(( $(date +%s) - started )) s"
size=$($tool image inspect "$image" --format '{{.Size}}')
say "image size $(( size / 1000000 )) MB (goal 600 MB or less)"
[ "$size" -le 600000000 ] || fail "image larger than 600 MB"

# Resource limits, where the runtime can set them (a container without cgroup delegation cannot).
limits=(--memory 1g --cpus 2)
if ! $tool run --rm "${runtime_flags[@]}" "${limits[@]}" --entrypoint true "$image" >/dev/null 2>&1; then
  say "this runtime cannot set resource limits (${limits[*]}): running without them"
  limits=()
fi
run() {  # NAME [ARGS]: a detached container on the host's network, read-only, on $port.
  local name=$1
  shift
  $tool rm -f "$name" >/dev/null 2>&1 || true
  $tool run -d --name "$name" "${runtime_flags[@]}" --network host --read-only --tmpfs /tmp "${limits[@]}" \
    -e MOTIONSTYLE_PORT="$port" -e MOTIONSTYLE_WORKERS=2 -e MOTIONSTYLE_THREADS=1 "$@" "$image" >/dev/null
}
exit_code() { $tool wait "$1" 2>/dev/null | tail -1; }
wait_ready() {
  for _ in $(seq 1 120); do
    curl -fsS "http://127.0.0.1:$port/readyz" >/dev/null 2>&1 && return 0
    sleep 0.5
  done
  $tool logs "$1" | tail -20
  fail "not ready within 60 s"
}
cleanup() { $tool rm -f motionstyle-check motionstyle-check-stop >/dev/null 2>&1 || true; }
trap cleanup EXIT

say "serving on port $port (not the default 8080)"
run motionstyle-check
wait_ready motionstyle-check
say "ready in $($tool logs motionstyle-check 2>&1 | grep -o '"startup":{[^}]*}' | head -1)"
user=$($tool exec motionstyle-check id -u)
[ "$user" = 10001 ] || fail "the server runs as uid $user, not 10001"
say "user: uid $user, read-only root file system"
version=$(curl -fsS "http://127.0.0.1:$port/version")
grep -q "\"git_revision\":\"$revision\"" <<<"$version" || fail "/version does not say $revision: $version"
say "/version: $version"
page=$(curl -fsS -o /dev/null -w '%{http_code} %{content_type}' "http://127.0.0.1:$port/")
[[ $page == 200\ text/html* ]] || fail "GET / answered $page"
say "GET /: $page"
$tool exec motionstyle-check motionstyle transfer --server "http://127.0.0.1:$port" \
  --content data/samples/dataset-2_walk_normal_001.bvh --style-name elderly -o /tmp/out.bvh >/dev/null
frames=$($tool exec motionstyle-check grep -m1 '^Frames:' /tmp/out.bvh)
say "/transfer of a sample clip with the image's client: 200, $frames"
# The HEALTHCHECK as the runtime runs it (Podman runs it on demand: no systemd timer needed).
if [ "$tool" = podman ]; then
  podman healthcheck run motionstyle-check >/dev/null || fail "HEALTHCHECK unhealthy on port $port"
  say "HEALTHCHECK on port $port: healthy"
else
  for _ in $(seq 1 40); do
    health=$(docker inspect --format '{{.State.Health.Status}}' motionstyle-check)
    [ "$health" = healthy ] && break
    sleep 2
  done
  [ "$health" = healthy ] || fail "HEALTHCHECK $health on port $port"
  say "HEALTHCHECK on port $port: $health"
fi
rss=$($tool exec motionstyle-check bash -c \
  'for p in /proc/[0-9]*; do [ "$(cat $p/comm 2>/dev/null)" = motionstyle-ser ] && exec grep VmRSS $p/status; done; exit 1' | awk '{print $2}')
say "server resident memory after a transfer: $(( rss / 1024 )) MB"

say "SIGTERM under load"
python3 docker/sigterm_under_load.py "$port" 32 $tool kill --signal TERM motionstyle-check
code=$(exit_code motionstyle-check)
[ "$code" = 0 ] || fail "exit $code after a SIGTERM under load"
say "exit $code after the drain"

say "SIGTERM 0.5 s after start"
run motionstyle-check-stop
sleep 0.5
$tool kill --signal TERM motionstyle-check-stop >/dev/null
code=$(exit_code motionstyle-check-stop)
[ "$code" = 0 ] || fail "exit $code after a SIGTERM at 0.5 s"
say "exit $code: $($tool logs motionstyle-check-stop 2>&1 | grep -o '"message":"[^"]*"' | tail -1)"
say "all checks passed"
