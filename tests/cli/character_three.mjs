// Loads a character export with three.js's GLTFLoader (and its meshopt decoder) in node, as a
// web page would, and checks that the mesh named MESH (the glTF mesh's name) has VERTICES
// vertices and every morph target NAME. With --vrm, @pixiv/three-vrm's VRMLoaderPlugin loads
// it too, and setting the expression "aa" to 1 must set viseme_aa (or vrc.v_aa), and nothing
// else, to 1 and move that mesh's vertices (the lips, the jaw) by at least 5 mm.
// Images are removed first: GLTFLoader builds textures with the DOM's Image, which node lacks.
// Usage: node character_three.mjs TOOLS_THREE_DIR FILE MESH VERTICES [--vrm] NAME...
// Prints what it found; exits 1 when a check fails, 2 when the file does not load.
import fs from 'fs';
import path from 'path';
import { pathToFileURL } from 'url';

globalThis.self = globalThis;  // the meshopt decoder looks for a worker-like global
const [toolsDir, file, meshName, verticesText, ...rest] = process.argv.slice(2);
const vrm = rest[0] === '--vrm';
const names = vrm ? rest.slice(1) : rest;
const modules = path.resolve(toolsDir, 'node_modules');
const url = (p) => pathToFileURL(path.join(modules, p)).href;
const THREE = await import(url('three/build/three.module.js'));
const { GLTFLoader } = await import(url('three/examples/jsm/loaders/GLTFLoader.js'));
const { MeshoptDecoder } = await import(url('three/examples/jsm/libs/meshopt_decoder.module.js'));

// The GLB (or .gltf) without images, textures or texture references.
function withoutImages(bytes) {
  const glb = bytes.subarray(0, 4).toString() === 'glTF';
  const jsonLength = glb ? bytes.readUInt32LE(12) : bytes.length;
  const doc = JSON.parse(bytes.subarray(glb ? 20 : 0, glb ? 20 + jsonLength : bytes.length).toString());
  delete doc.images;
  delete doc.textures;
  delete doc.samplers;
  const strip = (o) => {
    if (!o || typeof o !== 'object') return;
    for (const k of Object.keys(o)) {
      if (/Texture$/.test(k)) delete o[k];
      else strip(o[k]);
    }
  };
  strip(doc.materials);
  for (const list of ['extensionsUsed', 'extensionsRequired'])
    if (doc[list]) doc[list] = doc[list].filter((e) => !/texture/i.test(e));
  let text = Buffer.from(JSON.stringify(doc));
  if (!glb) return text.buffer.slice(text.byteOffset, text.byteOffset + text.length);
  text = Buffer.concat([text, Buffer.alloc((4 - (text.length % 4)) % 4, 0x20)]);
  const bin = bytes.subarray(20 + jsonLength);
  const head = Buffer.alloc(20);
  head.write('glTF', 0);
  head.writeUInt32LE(2, 4);
  head.writeUInt32LE(20 + text.length + bin.length, 8);
  head.writeUInt32LE(text.length, 12);
  head.writeUInt32LE(0x4e4f534a, 16);
  const out = Buffer.concat([head, text, bin]);
  return out.buffer.slice(out.byteOffset, out.byteOffset + out.length);
}

const loader = new GLTFLoader();
loader.setMeshoptDecoder(MeshoptDecoder);
if (vrm) {
  const { VRMLoaderPlugin } = await import(url('@pixiv/three-vrm/lib/three-vrm.module.js'));
  loader.register((parser) => new VRMLoaderPlugin(parser));
}
let gltf;
try {
  gltf = await new Promise((resolve, reject) =>
    loader.parse(withoutImages(fs.readFileSync(file)), '', resolve, reject));
} catch (e) {
  console.log(`${file}: three.js cannot load it: ${e && e.message ? e.message : e}`);
  process.exit(2);
}
let bad = 0;
const meshes = [];
gltf.scene.traverse((o) => {
  if (!o.isMesh) return;
  const a = gltf.parser.associations.get(o);
  const def = a && gltf.parser.json.meshes[a.meshes];
  if (def && def.name === meshName) meshes.push(o);
});
if (meshes.length === 0) {
  console.log(`${file}: no mesh named ${meshName}`);
  process.exit(1);
}
for (const mesh of meshes) {
  const count = mesh.geometry.attributes.position.count;
  const dict = mesh.morphTargetDictionary || {};
  const missing = names.filter((n) => !(n in dict));
  console.log(`${file}: ${meshName}: ${count} vertices, ${Object.keys(dict).length} morph targets` +
              (missing.length ? `, MISSING ${missing.join(' ')}` : ', every name present'));
  if (String(count) !== verticesText) {
    console.log(`  FAIL: ${count} vertices, the input has ${verticesText}`);
    bad = 1;
  }
  if (missing.length) bad = 1;
}
if (vrm) {
  const v = gltf.userData.vrm;
  if (!v || !v.expressionManager) {
    console.log(`${file}: three-vrm found no VRM in it`);
    process.exit(1);
  }
  const mesh = meshes[0];
  const rest = mesh.morphTargetInfluences.slice();
  v.expressionManager.setValue('aa', 1.0);
  v.update(0);
  // The morphed positions, as the GPU computes them (relative targets).
  const pos = mesh.geometry.attributes.position;
  const morphs = mesh.geometry.morphAttributes.position;
  let moved = 0, most = 0;
  for (let i = 0; i < pos.count; ++i) {
    let dx = 0, dy = 0, dz = 0;
    mesh.morphTargetInfluences.forEach((w, t) => {
      const d = w - rest[t];
      if (d === 0) return;
      dx += d * morphs[t].getX(i); dy += d * morphs[t].getY(i); dz += d * morphs[t].getZ(i);
    });
    const m = Math.hypot(dx, dy, dz);
    if (m > 1e-4) ++moved;
    most = Math.max(most, m);
  }
  // The expression drives exactly the new target it was bound to (viseme_aa or vrc.v_aa).
  const dict = mesh.morphTargetDictionary;
  const target = ['viseme_aa', 'vrc.v_aa'].find((n) => n in dict);
  const driven = Object.keys(dict).filter((n) => mesh.morphTargetInfluences[dict[n]] !== rest[dict[n]]);
  console.log(`${file}: VRM ${v.meta.metaVersion}, aa = 1 sets ${driven.join(' ') || 'nothing'} and moves ` +
              `${moved} vertices of ${meshName}, at most ${(most * 1000).toFixed(2)} mm`);
  if (driven.length !== 1 || driven[0] !== target || mesh.morphTargetInfluences[dict[target]] !== 1) bad = 1;
  if (most < 0.005) bad = 1;  // the lips open by millimetres, not a rounding error
}
process.exit(bad);
