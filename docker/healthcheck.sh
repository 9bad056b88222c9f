#!/bin/bash
# The image's HEALTHCHECK: GET /healthz on the port the server listens on (MOTIONSTYLE_PORT),
# with bash's own /dev/tcp, so that the image needs no curl. Exit 0 on a 200.
port=${MOTIONSTYLE_PORT:-8080}
exec 3<>"/dev/tcp/127.0.0.1/$port" || exit 1
printf 'GET /healthz HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n' >&3
read -r -t 3 _ status _ <&3 || exit 1
[ "$status" = 200 ]
