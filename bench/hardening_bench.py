#!/usr/bin/env python3
"""Hostile-client figures for bench/RESULTS.md (issue 11), against a real motionstyle-server.

  bench/hardening_bench.py [--server build/server/motionstyle-server] [--drips 200]

Three runs, each on a fresh server (bundled model) on a free loopback port:
  slow clients  /healthz and /transfer latency (median of 9) unloaded, then while DRIPS
                connections send their headers or body a byte every 200 ms; how many of those
                were answered 408 and closed.
  overload      32 simultaneous /transfer requests against --workers 1 --max-queue 2: answers
                by status, and connections reset or closed without one.
  drain         16 requests sent on their own connections with --http-threads 4, then SIGTERM:
                how many were answered 200.
"""
import argparse, os, socket, subprocess, sys, threading, time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
WALK = open(os.path.join(ROOT, "data/samples/dataset-2_walk_normal_001.bvh"), "rb").read()


def start(binary, *flags):
    p = subprocess.Popen([binary, "--port", "0", "--models", os.path.join(ROOT, "models/default"), *flags],
                         stdout=subprocess.PIPE, stderr=subprocess.DEVNULL)
    line = p.stdout.readline().decode()
    port = int(line.split("127.0.0.1:")[1].split()[0])
    return p, port


def request(path, body=b"", ctype="text/plain", method=None):
    method = method or ("POST" if body else "GET")
    head = f"{method} {path} HTTP/1.1\r\nHost: x\r\n"
    if body:
        head += f"Content-Type: {ctype}\r\nContent-Length: {len(body)}\r\n"
    return head.encode() + b"\r\n" + body


def exchange(port, data, timeout=120):
    """The status of the answer to `data` on a new connection; 'reset' or 'closed' if none."""
    s = socket.create_connection(("127.0.0.1", port))
    s.settimeout(timeout)
    try:
        s.sendall(data)
        got = b""
        while b"\r\n\r\n" not in got:
            chunk = s.recv(65536)
            if not chunk:
                return "closed"
            got += chunk
        head, _, rest = got.partition(b"\r\n\r\n")
        length = int([l.split(b":")[1] for l in head.split(b"\r\n") if l.lower().startswith(b"content-length")][0])
        while len(rest) < length:
            chunk = s.recv(65536)
            if not chunk:
                return "closed"
            rest += chunk
        return int(head.split()[1])
    except ConnectionResetError:
        return "reset"
    finally:
        s.close()


def timed(port, data, n=9):
    times = []
    for _ in range(n):
        t = time.perf_counter()
        status = exchange(port, data)
        times.append(time.perf_counter() - t)
        assert status == 200, status
    return sorted(times)[n // 2]


def slow_clients(binary, drips):
    p, port = start(binary, "--workers", "1", "--header-timeout-ms", "3000", "--body-timeout-ms", "3000")
    health, transfer = request("/healthz"), request("/transfer?style=elderly", WALK)
    base = (timed(port, health), timed(port, transfer, 5))
    conns = []
    for i in range(drips):
        s = socket.create_connection(("127.0.0.1", port))
        s.sendall(b"GET /healthz HTTP/1.1\r\nX-Slow: " if i % 2 else
                  b"POST /transfer HTTP/1.1\r\nContent-Type: application/json\r\nContent-Length: 1000\r\n\r\n{")
        conns.append(s)
    stop = threading.Event()

    def drip():
        while not stop.is_set():
            for s in conns:
                try:
                    s.send(b"a")
                except OSError:
                    pass
            time.sleep(0.2)
    t = threading.Thread(target=drip)
    t.start()
    time.sleep(0.5)
    loaded = (timed(port, health, 5), timed(port, transfer, 3))
    answered = 0
    for s in conns:
        s.settimeout(10)
        try:
            data = s.recv(4096)
            answered += data.startswith(b"HTTP/1.1 408")
        except OSError:
            pass
    stop.set()
    t.join()
    for s in conns:
        s.close()
    p.terminate()
    p.wait()
    print(f"slow clients ({drips} dripping): /healthz {base[0]*1e3:.1f} -> {loaded[0]*1e3:.1f} ms, "
          f"/transfer {base[1]*1e3:.1f} -> {loaded[1]*1e3:.1f} ms ({loaded[1]/base[1]:.2f}x); "
          f"408 and closed: {answered}/{drips}")


def overload(binary):
    p, port = start(binary, "--workers", "1", "--max-queue", "2", "--max-batch", "1")
    results = [None] * 32
    data = request("/transfer?style=elderly", WALK)

    def one(i):
        results[i] = exchange(port, data)
    threads = [threading.Thread(target=one, args=(i,)) for i in range(32)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    p.terminate()
    p.wait()
    counts = {str(k): results.count(k) for k in set(results)}
    print(f"overload (32 clients, --workers 1 --max-queue 2): {counts}")


def drain(binary):
    p, port = start(binary, "--workers", "1", "--http-threads", "4")
    data = request("/transfer?style=elderly", WALK)
    socks = []
    for _ in range(16):
        s = socket.create_connection(("127.0.0.1", port))
        s.sendall(data)
        socks.append(s)
    time.sleep(0.2)
    p.terminate()
    answered = 0
    for s in socks:
        s.settimeout(120)
        got = b""
        try:
            while b"\r\n\r\n" not in got:
                chunk = s.recv(65536)
                if not chunk:
                    break
                got += chunk
        except OSError:
            pass
        answered += got.startswith(b"HTTP/1.1 200")
        s.close()
    code = p.wait()
    print(f"drain (16 requests, --http-threads 4, SIGTERM): {answered}/16 answered 200, exit {code}")


def main():
    a = argparse.ArgumentParser()
    a.add_argument("--server", default=os.path.join(ROOT, "build/server/motionstyle-server"))
    a.add_argument("--drips", type=int, default=200)
    args = a.parse_args()
    slow_clients(args.server, args.drips)
    overload(args.server)
    drain(args.server)


if __name__ == "__main__":
    sys.exit(main())
