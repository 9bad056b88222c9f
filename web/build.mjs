// Builds the page into dist/: our sources, three.js (pinned in package-lock.json) and the
// sample clips, so that the page fetches nothing from the internet. Run by scripts/setup.sh
// after `npm ci`; the server serves dist/ at GET / (--web-dir).
import { cpSync, mkdirSync, readdirSync, rmSync, writeFileSync } from "node:fs";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";

const web = dirname(fileURLToPath(import.meta.url));
const dist = join(web, "dist");
const three = join(web, "node_modules", "three");
rmSync(dist, { recursive: true, force: true });
mkdirSync(join(dist, "vendor", "addons", "controls"), { recursive: true });
cpSync(join(web, "src"), dist, { recursive: true });
cpSync(join(three, "build", "three.module.js"), join(dist, "vendor", "three.module.js"));
// The addons the page imports, with what they import in turn, and the Draco decoder (WebAssembly).
for (const addon of ["controls/OrbitControls.js", "loaders/GLTFLoader.js", "loaders/DRACOLoader.js",
                     "utils/BufferGeometryUtils.js"]) {
  mkdirSync(dirname(join(dist, "vendor", "addons", addon)), { recursive: true });
  cpSync(join(three, "examples", "jsm", addon), join(dist, "vendor", "addons", addon));
}
mkdirSync(join(dist, "vendor", "draco"));
for (const f of ["draco_decoder.wasm", "draco_wasm_wrapper.js", "draco_decoder.js"]) {
  cpSync(join(three, "examples", "jsm", "libs", "draco", f), join(dist, "vendor", "draco", f));
}
cpSync(join(three, "LICENSE"), join(dist, "vendor", "three.LICENSE.txt"));

// The sample clips (data/samples, with their licence notice) offered by the page.
const samples = join(web, "..", "data", "samples");
mkdirSync(join(dist, "samples"));
const names = readdirSync(samples).filter((f) => f.endsWith(".bvh")).sort();
for (const f of [...names, "NOTICE.md", "LICENSE"]) cpSync(join(samples, f), join(dist, "samples", f));
writeFileSync(join(dist, "samples", "index.json"), JSON.stringify(names.map((f) => f.replace(/\.bvh$/, ""))));
console.log(`web: built ${dist} (${names.length} sample clips)`);
