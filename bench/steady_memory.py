# Issue 31's steady load: an open-loop Poisson run at RATE requests/s of a 9 s walk for DURATION
# seconds against a running motionstyle-server, sampling its memory from GET /metrics every 15 s
# (resident size; malloc's heap in use, of it mapped, freed but kept). Prints the samples, the
# load's summary and the growth of the resident size over the last 10 minutes.
#   python3 bench/steady_memory.py PORT [RATE] [DURATION_S] [CSV]   (from the repository root)
import subprocess, sys, threading, time, urllib.request

port = int(sys.argv[1])
rate = sys.argv[2] if len(sys.argv) > 2 else '36'
duration = int(sys.argv[3]) if len(sys.argv) > 3 else 1200
csv_path = sys.argv[4] if len(sys.argv) > 4 else 'steady_memory.csv'
gauges = ['motionstyle_process_resident_bytes', 'motionstyle_heap_in_use_bytes',
          'motionstyle_heap_mapped_bytes', 'motionstyle_heap_free_bytes']

def sample():
    text = urllib.request.urlopen(f'http://127.0.0.1:{port}/metrics', timeout=10).read().decode()
    values = {}
    for line in text.splitlines():
        name, _, value = line.partition(' ')
        if name in gauges:
            values[name] = float(value) / 1e6
    return values

samples = []
def sampler(stop):
    start = time.monotonic()
    while not stop.is_set():
        samples.append((time.monotonic() - start, sample()))
        stop.wait(15)

stop = threading.Event()
thread = threading.Thread(target=sampler, args=(stop,))
thread.start()
load = subprocess.run(['build/client/motionstyle', 'load', '--server', f'http://127.0.0.1:{port}',
                       '--rate', rate, '--duration', str(duration), '--arrival', 'poisson',
                       '--content', 'data/samples/dataset-2_walk_normal_001.bvh', '--style-name', 'elderly',
                       '--csv', csv_path + '.load.csv'], capture_output=True, text=True)
stop.set()
thread.join()
samples.append((samples[-1][0] + 1, sample()))
with open(csv_path, 'w') as f:
    f.write('seconds,' + ','.join(g.replace('motionstyle_', '') + '_mb' for g in gauges) + '\n')
    for t, v in samples:
        f.write(f'{t:.0f},' + ','.join(f'{v.get(g, 0):.1f}' for g in gauges) + '\n')
print(load.stdout.strip())
print('\n'.join(load.stderr.strip().splitlines()[-5:]))
rss = [(t, v[gauges[0]]) for t, v in samples]
print('seconds  RSS MB  heap in use  mapped  free kept')
for t, v in samples[::4] + [samples[-1]]:
    print(f'{t:7.0f}  ' + '  '.join(f'{v.get(g, 0):8.1f}' for g in gauges))
last_ten = [r for t, r in rss if t >= rss[-1][0] - 600]
print(f'RSS growth over the last 10 minutes: {100 * (last_ten[-1] - last_ten[0]) / last_ten[0]:.2f}% '
      f'({last_ten[0]:.0f} -> {last_ten[-1]:.0f} MB); peak {max(r for _, r in rss):.0f} MB')
