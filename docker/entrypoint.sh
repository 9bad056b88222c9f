#!/bin/bash
# The image's PID 1: starts motionstyle-server and hands it the runtime's SIGTERM or SIGINT
# once the server has its handler. The server as PID 1 would lose a stop sent while libtorch's
# ~280 libraries load (a PID namespace's init is sent only the signals it handles), and the
# runtime would kill it after its grace period (exit 137).
set -u
motionstyle-server "$@" &
server=$!

# Waits until the server catches signal number $2 (SigCgt, its mask of caught signals), then
# sends it $1. Until then the server has not started loading the models: nothing to drain.
forward() {
  local name=$1 bit=$(( 1 << ($2 - 1) )) key mask
  while [ -e "/proc/$server" ]; do
    while read -r key mask; do
      if [ "$key" = SigCgt: ] && (( 0x$mask & bit )); then
        kill -"$name" "$server" 2>/dev/null
        return
      fi
    done <"/proc/$server/status"
    sleep 0.05
  done
}
trap 'forward TERM 15' TERM
trap 'forward INT 2' INT

# wait returns early (above 128) when a trapped signal arrives; the server's own status once it exits.
while true; do
  wait "$server"
  status=$?
  [ -e "/proc/$server" ] || exit "$status"
done
