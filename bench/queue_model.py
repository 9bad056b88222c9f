#!/usr/bin/env python3
"""What p99/p50 a batching server can reach under Poisson arrivals, from its batch cost alone.

A model, not a measurement: `workers` workers each take every waiting request up to
`max_batch` at once (what server/batcher.cpp does) and compute a batch of k requests in
a + b*k ms. Arrivals are Poisson at `load` times the peak (full batches back to back).
Fit a and b from stylize_bench's BM_TransferBatch (ms per request at 1 and 16 requests).

    bench/queue_model.py --one 5.66 --sixteen 4.10 --workers 2
"""
import argparse
import collections
import random


def simulate(a, b, workers, max_batch, load, requests=200000, seed=1):
    rng = random.Random(seed)
    peak = workers * max_batch / (a + b * max_batch)  # Requests per ms.
    t, arrivals = 0.0, []
    for _ in range(requests):
        t += rng.expovariate(load * peak)
        arrivals.append(t)
    free = [0.0] * workers
    waiting = collections.deque()
    latencies, i = [], 0
    while i < len(arrivals) or waiting:
        w = min(range(workers), key=lambda k: free[k])
        now = free[w]
        while i < len(arrivals) and arrivals[i] <= now:
            waiting.append(arrivals[i])
            i += 1
        if not waiting:  # Idle until the next arrival.
            now = arrivals[i]
            waiting.append(now)
            i += 1
        batch = [waiting.popleft() for _ in range(min(max_batch, len(waiting)))]
        free[w] = now + a + b * len(batch)
        latencies += [free[w] - arrived for arrived in batch]
    latencies.sort()
    return latencies[len(latencies) // 2], latencies[int(0.99 * len(latencies))]


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--one", type=float, default=5.66, help="ms per request, one request per call")
    p.add_argument("--sixteen", type=float, default=4.10, help="ms per request, 16 requests per call")
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--max-batch", type=int, default=16)
    args = p.parse_args()
    b = (16 * args.sixteen - args.one) / 15
    a = args.one - b
    print(f"batch of k: {a:.2f} + {b:.2f} k ms (batching gain {args.one / args.sixteen:.2f}x), "
          f"{args.workers} workers")
    print("| load | p50 ms | p99 ms | p99/p50 |\n|---|---|---|---|")
    for load in (0.5, 0.7, 0.8):
        p50, p99 = simulate(a, b, args.workers, args.max_batch, load)
        print(f"| {load:.0%} | {p50:.1f} | {p99:.1f} | {p99 / p50:.2f}x |")
    # The same arrivals when a batch costs no less per request than one alone (M/D/c).
    p50, p99 = simulate(0.0, args.one, args.workers, 1, 0.7)
    print(f"without batching (M/D/{args.workers}) at 70%: p99/p50 {p99 / p50:.2f}x")


if __name__ == "__main__":
    main()
