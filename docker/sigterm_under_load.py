# docker/check.sh's stop under load: sends N transfers at once to a running server, sends the
# container a SIGTERM (the command in argv[3:]) while they are in flight, and counts the answers.
# Every request whose bytes were sent before the signal must be answered 200.
#   python3 docker/sigterm_under_load.py PORT N COMMAND...
import json, socket, subprocess, sys, threading, time

port, count, stop_command = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3:]
clip = open('data/samples/dataset-2_walk_normal_001.bvh').read()
body = json.dumps({"content": {"bvh": clip}, "style": {"name": "elderly"}}).encode()
request = (f'POST /transfer HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n'
           f'Content-Length: {len(body)}\r\nConnection: close\r\n\r\n').encode() + body
answers, finished_at = {}, {}

def send_and_read(i, sock):
    data = b''
    try:
        while chunk := sock.recv(65536):
            data += chunk
    except OSError:
        pass
    finished_at[i] = time.monotonic()
    answers[i] = data.split(b'\r\n', 1)[0].decode(errors='replace') or 'no answer'

sockets = [socket.create_connection(('127.0.0.1', port), timeout=120) for _ in range(count)]
for s in sockets:
    s.sendall(request)
threads = [threading.Thread(target=send_and_read, args=(i, s)) for i, s in enumerate(sockets)]
for t in threads:
    t.start()
signalled = time.monotonic()
subprocess.run(stop_command, check=True, stdout=subprocess.DEVNULL)
for t in threads:
    t.join()
ok = sum(a.startswith('HTTP/1.1 200') for a in answers.values())
after = sum(finished_at[i] > signalled for i in answers)
print(f'{count} transfers sent before the SIGTERM: {ok} answered 200, {after} of them after the signal')
others = sorted({a for a in answers.values() if not a.startswith('HTTP/1.1 200')})
if others:
    print('other answers:', others)
sys.exit(0 if ok == count else 1)
