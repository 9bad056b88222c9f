// The 3D player: input and output side by side on a floor, orbit with the mouse, play/pause,
// scrub and loop. BVH clips are drawn as bones (lines) and joints (points); glTF clips with their
// skinned mesh where they have one (gltf.js). Each character is shown at a person's height
// whatever its units, seen from three-quarters in front, large in the view.
import * as THREE from "three";
import { OrbitControls } from "three/addons/controls/OrbitControls.js";
import { framePositions } from "./bvh.js";
import { GltfFigure } from "./gltf.js";

const SIDE_BY_SIDE_CM = 120;  // Between the two characters.
const HEIGHT_CM = 170;

class Figure {
  constructor(scene, clip, color, shiftX) {
    this.clip = clip;
    this.shiftX = shiftX;
    // Bones join each joint to its parent, except to a root that stays put on the floor (the
    // Bandai-Namco rig's joint_Root): that is an anchor, not a bone. The characters are placed
    // by the joint that carries the body (the root, or the anchor's child).
    const first = framePositions(clip, 0), last = framePositions(clip, clip.frames.length - 1);
    const anchored = clip.joints.length > 1 && first[0].every((v, i) => Math.abs(v - last[0][i]) < 1e-6) &&
                     first[1].some((v, i) => Math.abs(v - last[1][i]) > 1e-3);
    this.bones = clip.joints.map((j, i) => [j.parent, i]).filter(([p]) => p >= 0 && !(anchored && p === 0));
    this.body = anchored ? 1 : 0;
    // Shown at a person's height, feet on the floor (CMU's units are 5.6 cm, Mixamo's often m).
    const ys = first.filter((_, i) => !(anchored && i === 0)).map((q) => q[1]);
    const height = Math.max(...ys) - Math.min(...ys);
    this.scale = height > 1e-6 ? HEIGHT_CM / height : 1;
    this.floor = Math.min(...ys);
    this.lineGeometry = new THREE.BufferGeometry();
    this.lineGeometry.setAttribute("position", new THREE.Float32BufferAttribute(new Float32Array(this.bones.length * 6), 3));
    this.pointGeometry = new THREE.BufferGeometry();
    this.pointGeometry.setAttribute("position", new THREE.Float32BufferAttribute(new Float32Array(clip.joints.length * 3), 3));
    this.lines = new THREE.LineSegments(this.lineGeometry, new THREE.LineBasicMaterial({ color }));
    this.points = new THREE.Points(this.pointGeometry, new THREE.PointsMaterial({ color, size: 5, sizeAttenuation: false }));
    scene.add(this.lines, this.points);
    this.origin = first[this.body];
    if (anchored) this.points.geometry.setDrawRange(1, clip.joints.length - 1);
  }

  // Draws `frame`; returns where the body is (on the floor plane).
  show(frame) {
    const p = framePositions(this.clip, Math.min(frame, this.clip.frames.length - 1));
    // Both start above the same spot, side by side; each keeps its own path from there.
    const s = this.scale;
    const place = (q) => [(q[0] - this.origin[0]) * s + this.shiftX, (q[1] - this.floor) * s, (q[2] - this.origin[2]) * s];
    const body = place(p[this.body]);
    const line = this.lineGeometry.attributes.position;
    this.bones.forEach(([a, b], k) => {
      line.setXYZ(2 * k, ...place(p[a]));
      line.setXYZ(2 * k + 1, ...place(p[b]));
    });
    line.needsUpdate = true;
    const points = this.pointGeometry.attributes.position;
    p.forEach((q, j) => points.setXYZ(j, ...place(q)));
    points.needsUpdate = true;
    return body;
  }

  dispose(scene) {
    scene.remove(this.lines, this.points);
    this.lineGeometry.dispose();
    this.pointGeometry.dispose();
  }
}

export class Player {
  constructor(canvas) {
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
    this.renderer.setClearColor(0xeceff1);
    this.scene = new THREE.Scene();
    this.camera = new THREE.PerspectiveCamera(45, canvas.width / canvas.height, 1, 10000);
    this.camera.position.set(0, 160, 400);
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.target.set(0, 90, 0);
    this.controls.update();
    const grid = new THREE.GridHelper(1200, 24, 0x90a4ae, 0xcfd8dc);
    this.scene.add(grid);
    // For the meshes of glTF characters.
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8d99ae, 2.0));
    const sun = new THREE.DirectionalLight(0xffffff, 1.5);
    sun.position.set(200, 400, 300);
    this.scene.add(sun);
    this.figures = [];
    this.playing = true;
    this.loop = true;
    this.time = 0;
    this.onFrame = () => {};
    let last = performance.now();
    const tick = (now) => {
      if (this.playing && this.figures.length) this.advance((now - last) / 1000);
      last = now;
      this.render();
      requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  }

  // Shows `input` alone, or `input` and `output` side by side: each a parsed BVH (bvh.js) or a
  // loaded glTF (gltf.js's loadGltf).
  setClips(input, output) {
    for (const f of this.figures) f.dispose(this.scene);
    const figure = (clip, color, x) => (clip.gltf ? new GltfFigure(this.scene, clip, color, x)
                                                  : new Figure(this.scene, clip, color, x));
    this.figures = [figure(input, 0x455a64, output ? -SIDE_BY_SIDE_CM / 2 : 0)];
    if (output) this.figures.push(figure(output, 0xd84315, SIDE_BY_SIDE_CM / 2));
    this.time = 0;
    // Three-quarters in front, near enough that the two fill most of the view's height.
    this.controls.target.set(0, 90, 0);
    this.camera.position.set(output ? 160 : 120, 140, output ? 250 : 200);
    this.showTime();
  }

  get frameTime() { return this.figures.length ? this.figures[0].clip.frameTime : 1 / 30; }
  get frameCount() { return Math.max(0, ...this.figures.map((f) => f.clip.frames.length)); }
  get frame() { return Math.floor(this.time / this.frameTime + 1e-6); }

  advance(seconds) {
    const duration = this.frameCount * this.frameTime;
    this.time += seconds;
    if (this.time >= duration) {
      if (this.loop) this.time %= duration;
      else { this.time = duration - this.frameTime; this.playing = false; }
    }
    this.showTime();
  }

  seek(frame) {
    this.time = frame * this.frameTime;
    this.showTime();
  }

  showTime() {
    const bodies = this.figures.map((f) => f.show(Math.floor(this.time / f.clip.frameTime + 1e-6)));
    // The camera follows the characters along the floor, keeping the angle the user orbited to.
    if (bodies.length) {
      const x = bodies.reduce((a, b) => a + b[0], 0) / bodies.length;
      const z = bodies.reduce((a, b) => a + b[2], 0) / bodies.length;
      const move = new THREE.Vector3(x - this.controls.target.x, 0, z - this.controls.target.z);
      this.controls.target.add(move);
      this.camera.position.add(move);
      this.controls.update();
    }
    this.onFrame(this.frame);
  }

  render() { this.renderer.render(this.scene, this.camera); }
}
