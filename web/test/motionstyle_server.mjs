// A real motionstyle-server for the node tests: started on a free loopback port with the bundled
// model; resolves once it says where it listens.
import { spawn } from "node:child_process";
import { join } from "node:path";

export function startMotionstyle(binary, root, args) {
  return new Promise((resolve, reject) => {
    const child = spawn(binary, ["--port", "0", "--models", join(root, "models", "default"), ...args],
                        { stdio: ["ignore", "pipe", "ignore"] });
    let seen = "";
    child.stdout.on("data", (chunk) => {
      seen += chunk;
      const m = seen.match(/127\.0\.0\.1:(\d+)/);
      if (m) resolve({ child, url: `http://127.0.0.1:${m[1]}` });
    });
    child.on("exit", (code) => reject(new Error(`motionstyle-server exited (${code}) before listening`)));
  });
}
