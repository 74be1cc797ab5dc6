// Third-party readers of handcode-cli's exports (tests/interop/README.md):
//   node check_readers.mjs NPMDIR validate FILE.gltf|FILE.glb [--animations N]
//   node check_readers.mjs NPMDIR gltf EXPECTED.json FILE.gltf|FILE.glb
//   node check_readers.mjs NPMDIR bvh EXPECTED.json FILE.bvh
// `validate` runs the Khronos glTF validator: no error, no warning, a skin, and N animations.
// `gltf` and `bvh` load the file with three.js (GLTFLoader, BVHLoader), play each animation
// to the expected frames and compare every joint's world rotation and position with the
// values handcode_export_expect computed from core's forward kinematics.
import fs from 'node:fs';
import path from 'node:path';
import { createRequire } from 'node:module';
import { pathToFileURL } from 'node:url';

const [npmDir, mode, ...rest] = process.argv.slice(2);
const require = createRequire(path.join(npmDir, 'package.json'));
const modulePath = (p) => pathToFileURL(path.join(npmDir, 'node_modules', p)).href;
const kRotationTolerance = 5e-4; // radians (0.03 degrees): float32 storage, thinned keys
const kPositionTolerance = 0.05;  // millimetres

// three.js's FileLoader reports progress with the browser's ProgressEvent, which Node lacks.
globalThis.ProgressEvent ??= class extends Event {
  constructor(type, init = {}) { super(type); Object.assign(this, init); }
};

let failures = 0;
function fail(message) {
  failures += 1;
  if (failures <= 20) console.error(`FAIL ${message}`);
}

function angleBetween(a, b) { // quaternions as [x, y, z, w], either sign
  // 4 asin(|a - b| / 2) on unit quaternions: exact to rounding even for tiny angles, where
  // acos of their dot product loses half the digits.
  const unit = (q) => { const n = Math.hypot(...q); return q.map((c) => c / n); };
  const [p, q] = [unit(a), unit(b)];
  const s = p[0] * q[0] + p[1] * q[1] + p[2] * q[2] + p[3] * q[3] < 0 ? -1 : 1;
  const d = Math.hypot(p[0] - s * q[0], p[1] - s * q[1], p[2] - s * q[2], p[3] - s * q[3]);
  return 4 * Math.asin(Math.min(1, d / 2));
}

async function validate(file, animations) {
  const validator = require('gltf-validator');
  const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(file)), {
    uri: path.basename(file),
    externalResourceFunction: (uri) =>
      Promise.resolve(new Uint8Array(fs.readFileSync(path.join(path.dirname(file), decodeURIComponent(uri))))),
  });
  const { numErrors, numWarnings, numInfos } = report.issues;
  for (const m of report.issues.messages.slice(0, 20))
    console.log(`  ${['error', 'warning', 'info', 'hint'][m.severity]} ${m.code}: ${m.message} ${m.pointer ?? ''}`);
  console.log(`${file}: ${numErrors} errors, ${numWarnings} warnings, ${numInfos} infos; ` +
              `skins: ${report.info.hasSkins}, animations: ${report.info.animationCount}, ` +
              `vertices: ${report.info.totalVertexCount}, max influences: ${report.info.maxInfluences}`);
  if (numErrors || numWarnings) fail(`${file}: the validator reports ${numErrors} errors and ${numWarnings} warnings`);
  if (!report.info.hasSkins) fail(`${file}: no skin`);
  if (report.info.animationCount !== animations)
    fail(`${file}: ${report.info.animationCount} animations, expected ${animations}`);
}

function compareJoint(where, name, q, p, want, toMm) {
  const angle = angleBetween(q, want.q);
  if (angle > kRotationTolerance) fail(`${where} ${name}: rotation off by ${(angle * 180 / Math.PI).toFixed(3)} degrees`);
  const d = Math.hypot(p[0] * toMm - want.p[0], p[1] * toMm - want.p[1], p[2] * toMm - want.p[2]);
  if (d > kPositionTolerance) fail(`${where} ${name}: position off by ${d.toFixed(3)} mm`);
  return angle;
}

async function readGltf(expected, file) {
  const THREE = await import(modulePath('three/build/three.module.js'));
  const { GLTFLoader } = await import(modulePath('three/examples/jsm/loaders/GLTFLoader.js'));
  let data;
  if (file.endsWith('.glb')) {
    const bytes = fs.readFileSync(file);
    data = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
  } else { // a .gltf: its .bin inlined as a data URI (Node's fetch reads no file: URLs)
    const json = JSON.parse(fs.readFileSync(file, 'utf8'));
    for (const b of json.buffers)
      b.uri = 'data:application/octet-stream;base64,' +
              fs.readFileSync(path.join(path.dirname(file), b.uri)).toString('base64');
    data = JSON.stringify(json);
  }
  const gltf = await new Promise((resolve, reject) => new GLTFLoader().parse(data, '', resolve, reject));
  const scene = gltf.scene;
  let skinned = 0;
  scene.traverse((o) => { if (o.isSkinnedMesh) skinned += 1; });
  if (skinned !== 1) fail(`${file}: ${skinned} skinned meshes, expected 1`);
  let worst = 0;
  let checked = 0;
  for (const clip of expected.clips) {
    const mixer = new THREE.AnimationMixer(scene);
    const animation = gltf.animations.find((a) => a.name === clip.name) ?? (expected.clips.length === 1 ? gltf.animations[0] : undefined);
    if (clip.animated && !animation) { fail(`${file}: no animation '${clip.name}'`); continue; }
    let action;
    if (animation) {
      action = mixer.clipAction(animation);
      action.setLoop(THREE.LoopOnce);
      action.clampWhenFinished = true;
      action.play();
    }
    for (const frame of clip.frames) {
      if (action) { action.time = frame.t; mixer.update(0); }
      scene.updateMatrixWorld(true);
      for (const [name, want] of Object.entries(frame.joints)) {
        const node = scene.getObjectByName(name);
        if (!node) { fail(`${file}: no node '${name}'`); continue; }
        const q = node.getWorldQuaternion(new THREE.Quaternion());
        const p = node.getWorldPosition(new THREE.Vector3());
        worst = Math.max(worst, compareJoint(`${file} '${clip.name}' frame ${frame.frame}`, name,
                                             [q.x, q.y, q.z, q.w], [p.x, p.y, p.z], want, 1000));
        checked += 1;
      }
    }
    if (action) action.stop();
  }
  console.log(`${file}: three.js GLTFLoader, ${gltf.animations.length} animations, ${checked} joint poses ` +
              `checked, largest rotation difference ${(worst * 180 / Math.PI).toFixed(4)} degrees`);
}

function multiply(a, b) { // quaternion product a * b, [x, y, z, w]
  const [ax, ay, az, aw] = a, [bx, by, bz, bw] = b;
  return [aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx,
          aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz];
}

async function readBvh(expected, file) {
  const THREE = await import(modulePath('three/build/three.module.js'));
  const { BVHLoader } = await import(modulePath('three/examples/jsm/loaders/BVHLoader.js'));
  const { skeleton, clip: animation } = new BVHLoader().parse(fs.readFileSync(file, 'utf8'));
  const root = skeleton.bones[0];
  const group = new THREE.Group();
  group.add(root);
  const mixer = new THREE.AnimationMixer(group);
  const action = mixer.clipAction(animation);
  action.setLoop(THREE.LoopOnce);
  action.clampWhenFinished = true;
  action.play();
  const clip = expected.clips[0];
  let worst = 0;
  let checked = 0;
  for (const frame of clip.frames) {
    action.time = frame.t;
    mixer.update(0);
    group.updateMatrixWorld(true);
    for (const bone of skeleton.bones) {
      // A BVH joint's frame at rest is the world's: its rotation is the joint's world
      // rotation relative to its neutral one. An end site is its parent's tip.
      let name = bone.name;
      if (name === 'ENDSITE')
        name = Object.keys(frame.joints).find((j) => frame.joints[j].parent === bone.parent.name);
      const want = frame.joints[name];
      if (!want) { fail(`${file}: unexpected joint '${bone.name}'`); continue; }
      const rest = expected.rest[name].q;
      const relative = { q: multiply(want.q, [-rest[0], -rest[1], -rest[2], rest[3]]), p: want.p };
      const q = bone.getWorldQuaternion(new THREE.Quaternion());
      const p = bone.getWorldPosition(new THREE.Vector3());
      const angle = compareJoint(`${file} frame ${frame.frame}`, name, [q.x, q.y, q.z, q.w],
                                 [p.x, p.y, p.z], bone.name === 'ENDSITE' ? { q: [q.x, q.y, q.z, q.w], p: want.p } : relative, 1);
      worst = Math.max(worst, angle);
      checked += 1;
    }
  }
  console.log(`${file}: three.js BVHLoader, ${skeleton.bones.length} bones, ${checked} joint poses checked, ` +
              `largest rotation difference ${(worst * 180 / Math.PI).toFixed(4)} degrees`);
}

try {
  if (mode === 'validate') await validate(rest[0], Number(rest[2] ?? 0));
  else if (mode === 'gltf') await readGltf(JSON.parse(fs.readFileSync(rest[0], 'utf8')), rest[1]);
  else if (mode === 'bvh') await readBvh(JSON.parse(fs.readFileSync(rest[0], 'utf8')), rest[1]);
  else fail(`unknown mode '${mode}'`);
} catch (e) {
  fail(`${mode} ${rest.join(' ')}: ${e.stack ?? e}`);
}
if (failures) console.error(`${failures} failures`);
process.exit(failures ? 1 : 0);
