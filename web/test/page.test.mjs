// The page and CORS in a real browser: Debian's Chromium, driven by playwright-core, against
// real motionstyle servers on loopback (one open, one with an API key), with pages on two
// other origins (one allowed by --cors-origins, one not).
import { after, before, test } from "node:test";
import assert from "node:assert/strict";
import { mkdtempSync, readFileSync, writeFileSync } from "node:fs";
import http from "node:http";
import { tmpdir } from "node:os";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";
import { chromium } from "playwright-core";
import { startMotionstyle as startServer } from "./motionstyle_server.mjs";

const root = join(dirname(fileURLToPath(import.meta.url)), "..", "..");
const serverBinary = process.env.MOTIONSTYLE_SERVER_BINARY || join(root, "build", "server", "motionstyle-server");
const chromiumPath = process.env.CHROMIUM || "/usr/bin/chromium";
const KEY = "browser-test-key";

// A page on another origin: an empty document the tests run fetch() from.
function originServer() {
  return new Promise((resolve) => {
    const server = http.createServer((_, res) => res.end("<!doctype html><title>tool</title>"));
    server.listen(0, "127.0.0.1", () => resolve(server));
  });
}

function startMotionstyle(extra) {
  return startServer(serverBinary, root, ["--web-dir", join(root, "web", "dist"), "--workers", "2", ...extra]);
}

let allowed, denied, open, keyed, browser;

before(async () => {
  allowed = await originServer();
  denied = await originServer();
  const allowedOrigin = `http://127.0.0.1:${allowed.address().port}`;
  const keyFile = join(mkdtempSync(join(tmpdir(), "motionstyle-web-")), "keys.txt");
  writeFileSync(keyFile, `${KEY}\n`);
  open = await startMotionstyle(["--cors-origins", allowedOrigin]);
  keyed = await startMotionstyle(["--cors-origins", allowedOrigin, "--api-key-file", keyFile]);
  browser = await chromium.launch({
    executablePath: chromiumPath,
    args: ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
           "--disable-component-update", "--disable-sync", "--enable-unsafe-swiftshader", "--use-angle=swiftshader"],
  });
});

after(async () => {
  await browser?.close();
  for (const s of [open, keyed]) s?.child.kill("SIGTERM");
  allowed?.close();
  denied?.close();
});

// Our page, loaded with its sample clip shown, and the console errors seen on the way.
async function loadedPage() {
  const page = await browser.newPage({ acceptDownloads: true, viewport: { width: 1320, height: 900 } });
  const errors = [];
  page.on("console", (m) => m.type() === "error" && errors.push(m.text()));
  page.on("pageerror", (e) => errors.push(String(e)));
  await page.goto(`${open.url}/`);
  await page.waitForSelector("body[data-loaded=yes]");
  await page.waitForFunction(() => document.getElementById("content-name").textContent.includes("frames"));
  return { page, errors };
}

// Our page with its transfer run.
async function pageWithResult() {
  const { page, errors } = await loadedPage();
  await page.selectOption("#style-name", "elderly");
  await page.click("#run");
  await page.waitForSelector("body[data-result]", { timeout: 60000 });
  return { page, errors };
}

test("the page loads, runs a transfer and downloads exactly the API's answer", async () => {
  const { page, errors } = await pageWithResult();
  assert.equal(await page.getAttribute("body", "data-result"), "ready", await page.textContent("#error"));
  const [download] = await Promise.all([page.waitForEvent("download"), page.click("#download")]);
  const downloaded = readFileSync(await download.path(), "utf8");
  const request = await page.evaluate(() => window.motionstyle.transferRequest());
  const answer = await (await fetch(`${open.url}/transfer`, { method: "POST", headers: { "Content-Type": "application/json" },
                                                              body: JSON.stringify(request) })).json();
  assert.equal(downloaded, answer.motion.bvh);
  assert.match(await page.textContent("#figures"), /contact precision/);
  assert.deepEqual(errors, []);
  // The README's picture of the page: MOTIONSTYLE_UPDATE_SCREENSHOT=1 writes it into docs/.
  await page.waitForTimeout(1000);
  const shot = process.env.MOTIONSTYLE_UPDATE_SCREENSHOT === "1" ? join(root, "docs", "figures", "web-page.png")
                                                                 : join(tmpdir(), "motionstyle-web-page.png");
  await page.screenshot({ path: shot });
  await page.close();
});

test("a mix of two styles is asked for and answered", async () => {
  const { page, errors } = await loadedPage();
  assert.equal(await page.isDisabled("#mix-weight"), true);
  await page.selectOption("#style-name", "feminine");
  await page.selectOption("#mix-name", "youthful");
  assert.equal(await page.isDisabled("#mix-weight"), false);
  await page.fill("#mix-weight", "0.75");
  const request = await page.evaluate(() => window.motionstyle.transferRequest());
  assert.deepEqual(request.style, { mix: [{ name: "feminine", weight: 0.25 }, { name: "youthful", weight: 0.75 }] });
  await page.click("#run");
  await page.waitForSelector("body[data-result]", { timeout: 60000 });
  assert.equal(await page.getAttribute("body", "data-result"), "ready", await page.textContent("#error"));
  assert.match(await page.textContent("#figures"), /style \(classifier\)/);
  assert.deepEqual(errors, []);
  await page.close();
});

// The rigs users bring, dropped onto the page as a file manager drops them: real CMU capture
// (BVH, CMU units and rest pose), an animation-only Mixamo node tree (as Babylon.js writes it),
// a Mixamo character whose mesh is declared Draco-compressed (as three.js's Xbot; its bytes are
// no real Draco stream, so the page shows its bones), Blender's skinned character, and Rigify's
// metarig animated in Blender (Z-up BVH, and a GLB with a skinned mesh).
const droppedRigs = [
  { file: "tests/data/cmu/131_01.bvh", mesh: false },
  { file: "tests/data/gltf_rigs/walk_node_tree.glb", mesh: false },
  { file: "tests/data/gltf_rigs/walk_wave_draco.glb", mesh: false, expectErrors: /DRACOLoader/ },
  { file: "tests/data/blender/walk.glb", mesh: true },
  { file: "tests/data/blender_metarig/metarig_walk.bvh", mesh: false },
  { file: "tests/data/blender_metarig/metarig_walk.glb", mesh: true },
  // Extra files of other rigs, tried where they are (not committed: their licences are unclear),
  // e.g. MOTIONSTYLE_PAGE_RIGS=/tmp/xbot.glb:mesh (three.js's Xbot, real Draco).
  ...(process.env.MOTIONSTYLE_PAGE_RIGS || "").split(",").filter(Boolean).map((entry) => {
    const [file, mesh] = entry.split(":");
    return { file, mesh: mesh === "mesh" };
  }),
];

for (const rig of droppedRigs) {
  test(`dropping ${rig.file} restyles it and shows it on its own rig`, async () => {
    const { page, errors } = await loadedPage();
    const name = rig.file.split("/").pop();
    const bytes = readFileSync(rig.file.startsWith("/") ? rig.file : join(root, rig.file)).toString("base64");
    const dataTransfer = await page.evaluateHandle(({ bytes, name }) => {
      const data = Uint8Array.from(atob(bytes), (c) => c.charCodeAt(0));
      const transfer = new DataTransfer();
      transfer.items.add(new File([data], name));
      return transfer;
    }, { bytes, name });
    await page.dispatchEvent("#content-drop", "drop", { dataTransfer });
    await page.waitForFunction((name) => document.getElementById("content-name").textContent.startsWith(`${name}:`) ||
                                         document.body.dataset.content === "error", name, { timeout: 30000 });
    assert.equal(await page.getAttribute("body", "data-content"), "shown", await page.textContent("#error"));
    assert.match(await page.textContent("#content-name"), new RegExp(`^${name.replace(".", "\\.")}: \\d+ frames`));
    await page.selectOption("#style-name", "elderly");
    await page.click("#run");
    await page.waitForSelector("body[data-result]", { timeout: 90000 });
    assert.equal(await page.getAttribute("body", "data-result"), "ready", await page.textContent("#error"));
    assert.match(await page.textContent("#figures"), /contact precision/);
    // Two characters on their own rig: the mesh where the file has one (and decodes), else bones.
    const shown = await page.evaluate(() => window.motionstyle.player.figures.map((f) => ({
      gltf: Boolean(f.gltf), mesh: Boolean(f.hasMesh), lines: f.lines.visible })));
    assert.equal(shown.length, 2);
    for (const f of shown) {
      assert.equal(f.gltf, !name.endsWith(".bvh"));
      assert.equal(f.mesh, rig.mesh);
      assert.equal(f.lines, !rig.mesh);
    }
    if (process.env.MOTIONSTYLE_PAGE_SHOTS) {  // A folder: a picture of each rig's page, to look at.
      await page.waitForTimeout(800);
      await page.screenshot({ path: join(process.env.MOTIONSTYLE_PAGE_SHOTS, `${name}.png`) });
    }
    // The download is the API's answer in the file's own kind: a GLB for a GLB.
    const [download] = await Promise.all([page.waitForEvent("download"), page.click("#download")]);
    assert.equal(download.suggestedFilename(), name.replace(/\.(bvh|glb)$/, "_styled.$1"));
    const downloaded = readFileSync(await download.path());
    assert.equal(downloaded.subarray(0, 4).toString(), name.endsWith(".glb") ? "glTF" : "HIER");
    // The decoder's own complaint about the fixture's stand-in bytes is expected; nothing else.
    assert.deepEqual(errors.filter((e) => !(rig.expectErrors && rig.expectErrors.test(e))), []);
    await page.close();
  });
}

test("the player draws the two characters and they move", async () => {
  const { page } = await pageWithResult();
  // Pixels of the WebGL canvas (it keeps its drawing buffer), read through a 2D canvas and
  // compared in the page: how many differ from the background, and from 400 ms later.
  const { drawn, moved } = await page.evaluate(async () => {
    const scene = document.getElementById("scene");
    const pixels = () => {
      const c = document.createElement("canvas");
      c.width = scene.width;
      c.height = scene.height;
      const g = c.getContext("2d");
      g.drawImage(scene, 0, 0);
      return g.getImageData(0, 0, c.width, c.height).data;
    };
    const a = pixels();
    await new Promise((r) => setTimeout(r, 400));
    const b = pixels();
    let drawn = 0, moved = 0;
    for (let i = 0; i < a.length; i += 4) {
      drawn += Math.abs(a[i] - 0xec) + Math.abs(a[i + 1] - 0xef) + Math.abs(a[i + 2] - 0xf1) >= 12;
      moved += Math.abs(a[i] - b[i]) + Math.abs(a[i + 1] - b[i + 1]) + Math.abs(a[i + 2] - b[i + 2]) > 30;
    }
    return { drawn, moved };
  });
  assert.ok(drawn > 1000, `only ${drawn} pixels differ from the background`);
  assert.ok(moved > 50, `only ${moved} pixels changed between two frames`);
  await page.close();
});

// Runs `calls` (fetch requests against the keyed server) from a page on `origin`.
async function fromOrigin(origin, calls) {
  const page = await browser.newPage();
  await page.goto(`http://127.0.0.1:${origin.address().port}/`);
  const walk = readFileSync(join(root, "data", "samples", "dataset-2_walk_normal_001.bvh"), "utf8");
  const results = await page.evaluate(async ({ url, walk, key, calls }) => {
    const out = [];
    for (const c of calls) {
      const headers = { "Content-Type": c.json ? "application/json" : "text/plain" };
      if (c.key) headers["X-API-Key"] = key;
      const body = c.json ? JSON.stringify({ content: { bvh: walk }, style: { name: "elderly" } }) : walk;
      try {
        const r = await fetch(`${url}/transfer${c.json ? "" : "?style=elderly"}`, { method: "POST", headers, body });
        const text = await r.text();
        out.push({ status: r.status, id: r.headers.get("X-Request-Id"), frames: r.headers.get("X-Motion-Frames"), text: text.slice(0, 200) });
      } catch (e) {
        out.push({ failed: String(e) });
      }
    }
    return out;
  }, { url: keyed.url, walk, key: KEY, calls });
  await page.close();
  return results;
}

test("a page on an allowed origin calls /transfer, with and without a key, and reads the answers", async () => {
  const [json, text, noKeyJson, noKeyText] = await fromOrigin(allowed, [
    { json: true, key: true }, { json: false, key: true }, { json: true, key: false }, { json: false, key: false }]);
  assert.equal(json.status, 200);
  assert.match(json.text, /"motion"|"contacts"/);
  assert.ok(json.id, "X-Request-Id is readable");
  assert.equal(text.status, 200);
  assert.match(text.text, /^HIERARCHY/);
  assert.ok(Number(text.frames) > 0, "X-Motion-Frames is readable");
  for (const r of [noKeyJson, noKeyText]) {
    assert.equal(r.status, 401);
    assert.match(r.text, /unauthorised/);
    assert.ok(r.id);
  }
});

test("a page on another origin is refused", async () => {
  const [r] = await fromOrigin(denied, [{ json: true, key: true }]);
  assert.ok(r.failed, `the browser let it through: ${JSON.stringify(r)}`);
});
