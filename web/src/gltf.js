// glTF and GLB clips for the player: three.js's GLTFLoader reads the file (Draco meshes through
// the vendored decoder), and the player shows the skinned mesh where the file has one, else
// the animated node tree as bones. A mesh that cannot be decoded is left out (the skeleton and
// its animation are what the server restyles, and what the page shows then).
import * as THREE from "three";
import { GLTFLoader } from "three/addons/loaders/GLTFLoader.js";
import { DRACOLoader } from "three/addons/loaders/DRACOLoader.js";

const draco = new DRACOLoader().setDecoderPath("vendor/draco/");

function loader() {
  return new GLTFLoader().setDRACOLoader(draco);
}

// The file with its meshes (and what refers to them) removed: for a mesh the loader cannot read.
function withoutMeshes(buffer) {
  const bytes = new Uint8Array(buffer);
  const view = new DataView(buffer);
  if (view.getUint32(0, true) !== 0x46546c67) {  // "glTF": a .glb; else a .gltf's JSON text.
    const json = JSON.parse(new TextDecoder().decode(bytes));
    return new TextEncoder().encode(JSON.stringify(stripMeshes(json))).buffer;
  }
  const jsonLength = view.getUint32(12, true);
  const json = stripMeshes(JSON.parse(new TextDecoder().decode(bytes.subarray(20, 20 + jsonLength))));
  let text = new TextEncoder().encode(JSON.stringify(json));
  const padded = new Uint8Array(Math.ceil(text.length / 4) * 4).fill(0x20);
  padded.set(text);
  text = padded;
  const rest = bytes.subarray(20 + jsonLength);  // The binary chunk, untouched.
  const out = new Uint8Array(20 + text.length + rest.length);
  const outView = new DataView(out.buffer);
  outView.setUint32(0, 0x46546c67, true);
  outView.setUint32(4, 2, true);
  outView.setUint32(8, out.length, true);
  outView.setUint32(12, text.length, true);
  outView.setUint32(16, 0x4e4f534a, true);  // "JSON"
  out.set(text, 20);
  out.set(rest, 20 + text.length);
  return out.buffer;
}

function stripMeshes(json) {
  for (const node of json.nodes || []) delete node.mesh;
  delete json.meshes;
  const drop = ["KHR_draco_mesh_compression", "EXT_meshopt_compression"];
  for (const key of ["extensionsUsed", "extensionsRequired"]) {
    if (json[key]) json[key] = json[key].filter((e) => !drop.includes(e));
  }
  return json;
}

// Whether an animation clip moves anything: a track whose values change.
function moves(clip) {
  return clip.tracks.some((t) => {
    const n = t.getValueSize();
    for (let i = n; i < t.values.length; ++i) if (Math.abs(t.values[i] - t.values[i % n]) > 1e-5) return true;
    return false;
  });
}

// Reads a glTF or GLB file: {gltf, animation (index), frameTime, frames: {length}, meshLeftOut}.
// `animation`: the index to show, else the first that moves (as the server reads by default).
export async function loadGltf(buffer, animation = -1) {
  let gltf, meshLeftOut = false;
  try {
    gltf = await loader().parseAsync(buffer.slice(0), "");
  } catch (e) {
    gltf = await loader().parseAsync(withoutMeshes(buffer), "");
    meshLeftOut = true;
  }
  if (!gltf.animations.length) throw new Error("the glTF has no animation to show");
  const index = animation >= 0 ? animation : Math.max(0, gltf.animations.findIndex(moves));
  const clip = gltf.animations[index];
  const times = clip.tracks.find((t) => t.times.length > 1)?.times || [0, 1 / 30];
  const frameTime = times[1] - times[0];
  const frames = Math.round(clip.duration / frameTime) + 1;
  return { gltf, animation: index, frameTime, frames: { length: frames }, meshLeftOut };
}

// Which of an answer's animations the server replaced: the first whose values differ from the
// input's (the answer is the input file with one animation restyled).
export function restyledAnimation(input, output) {
  const a = input.gltf.animations, b = output.gltf.animations;
  for (let i = 0; i < b.length; ++i) {
    if (!a[i] || a[i].tracks.length !== b[i].tracks.length) return i;
    const differs = b[i].tracks.some((t, k) => t.values.length !== a[i].tracks[k].values.length ||
                                               t.values.some((v, j) => Math.abs(v - a[i].tracks[k].values[j]) > 1e-5));
    if (differs) return i;
  }
  return output.animation;
}

const HEIGHT_CM = 170;  // Every character is shown at about a person's height, whatever its units.

// One glTF character in the player's scene (the interface of player.js's Figure).
export class GltfFigure {
  constructor(scene, loaded, color, shiftX) {
    this.clip = loaded;
    this.gltf = loaded.gltf;
    this.animation = this.gltf.animations[loaded.animation];
    this.mixer = new THREE.AnimationMixer(this.gltf.scene);
    this.mixer.clipAction(this.animation).play();
    // The animated nodes, as bones between each and its animated parent.
    const names = new Set(this.animation.tracks.map((t) => t.name.slice(0, t.name.lastIndexOf("."))));
    this.nodes = [];
    this.gltf.scene.traverse((o) => { if (names.has(o.name) || names.has(o.uuid)) this.nodes.push(o); });
    this.bones = [];
    for (const n of this.nodes) if (this.nodes.includes(n.parent)) this.bones.push([n.parent, n]);
    this.hasMesh = false;
    this.gltf.scene.traverse((o) => { if (o.isSkinnedMesh || o.isMesh) this.hasMesh = true; });
    this.holder = new THREE.Group();
    this.holder.add(this.gltf.scene);
    scene.add(this.holder);
    // Size and place from the first frame: feet on the floor, the body above shiftX.
    this.pose(0);
    const points = this.worldPoints();
    const box = new THREE.Box3().setFromPoints(points);
    const height = box.max.y - box.min.y;
    const scale = height > 1e-6 ? HEIGHT_CM / height : 1;
    this.holder.scale.setScalar(scale);
    this.start = this.bodyPoint(points);
    this.holder.position.set(shiftX - this.start.x * scale, -box.min.y * scale, -this.start.z * scale);
    this.lineGeometry = new THREE.BufferGeometry();
    this.lineGeometry.setAttribute("position", new THREE.Float32BufferAttribute(new Float32Array(this.bones.length * 6), 3));
    this.lines = new THREE.LineSegments(this.lineGeometry, new THREE.LineBasicMaterial({ color }));
    this.lines.visible = !this.hasMesh;  // The mesh shows the motion where there is one.
    scene.add(this.lines);
  }

  pose(frame) {
    this.mixer.setTime(Math.min(frame * this.clip.frameTime, Math.max(0, this.animation.duration - 1e-6)));
    this.holder.updateMatrixWorld(true);
  }

  worldPoints() { return this.nodes.map((n) => n.getWorldPosition(new THREE.Vector3())); }

  // The body's point on the floor: the animated node highest in the tree with a moving position.
  bodyPoint(points) {
    const k = this.nodes.findIndex((n) => this.animation.tracks.some((t) => t.name === `${n.name}.position`));
    const p = points[k >= 0 ? k : 0] || new THREE.Vector3();
    return p.clone();
  }

  show(frame) {
    this.pose(Math.min(frame, this.clip.frames.length - 1));
    const line = this.lineGeometry.attributes.position;
    this.bones.forEach(([a, b], k) => {
      const pa = a.getWorldPosition(new THREE.Vector3()), pb = b.getWorldPosition(new THREE.Vector3());
      line.setXYZ(2 * k, pa.x, pa.y, pa.z);
      line.setXYZ(2 * k + 1, pb.x, pb.y, pb.z);
    });
    line.needsUpdate = true;
    const body = this.bodyPoint(this.worldPoints());
    return [body.x, body.y, body.z];
  }

  dispose(scene) {
    this.mixer.stopAllAction();
    this.holder.remove(this.gltf.scene);
    scene.remove(this.holder, this.lines);
    this.lineGeometry.dispose();
  }
}

// Bytes to base64 and back, for the JSON API's {"gltf": ...}.
export function toBase64(buffer) {
  const bytes = new Uint8Array(buffer);
  let text = "";
  for (let i = 0; i < bytes.length; i += 0x8000) text += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(text);
}

export function fromBase64(text) {
  const binary = atob(text);
  const bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; ++i) bytes[i] = binary.charCodeAt(i);
  return bytes.buffer;
}
