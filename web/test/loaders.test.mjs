// three.js reads what the service answers: BVHLoader sees the rig's bone lengths in a BVH written
// with channels=rotations, and GLTFLoader reads a GLB answer with the input's joints and length.
// Real motionstyle server on loopback, real Blender export, three.js from web/node_modules.
import { after, before, test } from "node:test";
import assert from "node:assert/strict";
import { spawnSync } from "node:child_process";
import { mkdtempSync, readFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";
import { AnimationMixer, Vector3 } from "three";
import { BVHLoader } from "three/examples/jsm/loaders/BVHLoader.js";
import { GLTFLoader } from "three/examples/jsm/loaders/GLTFLoader.js";
import { startMotionstyle } from "./motionstyle_server.mjs";

const root = join(dirname(fileURLToPath(import.meta.url)), "..", "..");
const build = process.env.MOTIONSTYLE_BUILD_DIR || join(root, "build");
const sample = join(root, "data", "samples", "dataset-2_walk_normal_001.bvh");
const blenderGlb = join(root, "tests", "data", "blender", "walk.glb");

let server;

before(async () => {
  server = await startMotionstyle(join(build, "server", "motionstyle-server"), root, ["--workers", "1"]);
});
after(() => server?.child.kill("SIGTERM"));

async function post(path, body, type) {
  const res = await fetch(server.url + path, { method: "POST", body, headers: { "Content-Type": type } });
  assert.equal(res.status, 200, await res.clone().text());
  return res;
}

function arrayBuffer(buffer) {
  return buffer.buffer.slice(buffer.byteOffset, buffer.byteOffset + buffer.byteLength);
}

function parseGltf(buffer) {
  return new Promise((resolve, reject) => new GLTFLoader().parse(arrayBuffer(buffer), "", resolve, reject));
}

// Distance from each bone to its parent bone at time t of the clip, by name.
function boneLengths(bvh, t) {
  const bones = bvh.skeleton.bones;
  const mixer = new AnimationMixer(bones[0]);
  mixer.clipAction(bvh.clip).play();
  mixer.setTime(t);
  bones[0].updateMatrixWorld(true);
  const lengths = {};
  for (const bone of bones) {
    if (!bone.parent?.isBone || bone.name === "ENDSITE") continue;
    lengths[bone.name] = bone.getWorldPosition(new Vector3()).distanceTo(bone.parent.getWorldPosition(new Vector3()));
  }
  return lengths;
}

test("BVHLoader sees the rig's bone lengths in an answer written with channels=rotations", async () => {
  const res = await post("/transfer?style=elderly&channels=rotations", readFileSync(sample, "utf8"), "text/plain");
  const answer = new BVHLoader().parse(await res.text());
  // The rig's lengths: its OFFSETs, as the loader reads them from the input file.
  const rig = {};
  for (const bone of new BVHLoader().parse(readFileSync(sample, "utf8")).skeleton.bones) {
    if (bone.parent?.isBone && bone.name !== "ENDSITE") rig[bone.name] = bone.position.length();
  }
  assert.equal(Object.keys(rig).length, 21);
  for (const t of [0, 1.5, 4.0, answer.clip.duration * 0.99]) {
    const lengths = boneLengths(answer, t);
    for (const [name, length] of Object.entries(rig)) {
      assert.ok(Math.abs(lengths[name] - length) < 0.1, `${name} at ${t} s: ${lengths[name]} against the rig's ${length}`);
    }
  }
  // And the hips are at standing height, not at twice it (what the input layout gives three.js).
  const hips = answer.skeleton.bones.find((b) => b.name === "Hips");
  assert.ok(hips.getWorldPosition(new Vector3()).y < 120);
});

test("GLTFLoader reads a GLB answer with the input's joints, meshes and duration", async () => {
  const input = await parseGltf(readFileSync(blenderGlb));
  const res = await post("/transfer?style=exhausted", readFileSync(blenderGlb), "model/gltf-binary");
  assert.equal(res.headers.get("content-type"), "model/gltf-binary");
  assert.equal(res.headers.get("x-motion-rig"), "bandai-namco");
  const answer = await parseGltf(Buffer.from(await res.arrayBuffer()));
  const skinned = (gltf) => {
    const meshes = [];
    gltf.scene.traverse((o) => { if (o.isSkinnedMesh) meshes.push(o); });
    return meshes;
  };
  assert.equal(skinned(answer).length, skinned(input).length);
  assert.equal(skinned(answer)[0].skeleton.bones.length, skinned(input)[0].skeleton.bones.length);
  assert.deepEqual(skinned(answer)[0].skeleton.bones.map((b) => b.name), skinned(input)[0].skeleton.bones.map((b) => b.name));
  assert.equal(answer.animations.length, input.animations.length);
  assert.ok(Math.abs(answer.animations[0].duration - input.animations[0].duration) < 1 / 24 + 1e-6,
            `${answer.animations[0].duration} s against ${input.animations[0].duration} s`);
});

test("GLTFLoader reads a new GLB the client makes from a BVH answer, in metres", async () => {
  const out = join(mkdtempSync(join(tmpdir(), "motionstyle-three-")), "walk.glb");
  const run = spawnSync(join(build, "client", "motionstyle"),
                        ["transfer", "--server", server.url, "--content", sample, "--style-name", "feminine", "-o", out]);
  assert.equal(run.status, 0, String(run.stderr));
  const gltf = await parseGltf(readFileSync(out));
  const bones = [];
  gltf.scene.traverse((o) => { if (o.isBone) bones.push(o); });
  assert.equal(bones.length, 22);
  const input = new BVHLoader().parse(readFileSync(sample, "utf8"));
  assert.ok(Math.abs(gltf.animations[0].duration - input.clip.duration) < 0.034);
  const mixer = new AnimationMixer(gltf.scene);
  mixer.clipAction(gltf.animations[0]).play();
  mixer.setTime(1.0);
  gltf.scene.updateMatrixWorld(true);
  const hips = bones.find((b) => b.name === "Hips").getWorldPosition(new Vector3());
  assert.ok(hips.y > 0.7 && hips.y < 1.1, `hips at ${hips.y} m`);
});
