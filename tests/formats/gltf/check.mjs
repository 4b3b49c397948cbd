// Checks one glTF or GLB that Kinema exported from a BVH clip with the two
// clients the web reads glTF with:
//   - the Khronos glTF validator must report no error and no warning;
//   - three.js's GLTFLoader must find a SkinnedMesh whose Skeleton has one
//     bone per BVH joint (same names, same order) and one animation lasting
//     (frames - 1) * frame time.
// The expectations come from the BVH text itself, not from Kinema.
//   node check.mjs CLIP.bvh EXPORT.glb|EXPORT.gltf
// Exit 0 when every check holds, 1 otherwise (each failure on stderr).
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import { pathToFileURL, fileURLToPath } from 'node:url';

import validator from 'gltf-validator';
import { PropertyBinding } from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';

const [clipPath, exportPath] = process.argv.slice(2);
if (!clipPath || !exportPath) {
    console.error('usage: node check.mjs CLIP.bvh EXPORT.glb|EXPORT.gltf');
    process.exit(64);
}

const failures = [];
const fail = (what) => failures.push(what);

// The BVH's joints, frame count and frame time.
function readClip(text) {
    const joints = [...text.matchAll(/^\s*(?:ROOT|JOINT)\s+(\S.*?)\s*$/gm)].map((m) => m[1]);
    const frames = Number(/^\s*Frames:\s*(\d+)/m.exec(text)?.[1]);
    const frameTime = Number(/^\s*Frame Time:\s*([0-9.eE+-]+)/m.exec(text)?.[1]);
    if (!joints.length || !(frames > 0) || !(frameTime > 0))
        throw new Error(`${clipPath}: not a BVH with joints, Frames and Frame Time`);
    return { joints, frames, frameTime };
}

const clip = readClip(await readFile(clipPath, 'utf8'));
const expectedDuration = (clip.frames - 1) * clip.frameTime;
const bytes = new Uint8Array(await readFile(exportPath));
const directory = path.dirname(path.resolve(exportPath));
const name = path.basename(exportPath);

// 1. The Khronos validator; a .gltf's buffer is read from beside it.
const report = await validator.validateBytes(bytes, {
    uri: name,
    maxIssues: 0,
    externalResourceFunction: async (uri) => new Uint8Array(await readFile(path.join(directory, decodeURIComponent(uri)))),
});
const issues = report.issues;
const codes = [...new Set(issues.messages.map((m) => `${['error', 'warning', 'info', 'hint'][m.severity]} ${m.code}`))];
console.log(`${name}: validator ${report.validatorVersion}: ${issues.numErrors} errors, ${issues.numWarnings} warnings, ` +
    `${issues.numInfos} infos, ${issues.numHints} hints${codes.length ? ` (${codes.join(', ')})` : ''}`);
for (const m of issues.messages.filter((m) => m.severity <= 1).slice(0, 20))
    fail(`validator ${m.severity === 0 ? 'error' : 'warning'} ${m.code} at ${m.pointer ?? '?'}: ${m.message}`);

// 2. three.js. GLTFLoader fetches a .gltf's buffer through fetch(), which in
// Node reads no file: URLs, so files are served here; there are no images.
const realFetch = globalThis.fetch;
globalThis.fetch = async (input, init) => {
    const url = typeof input === 'string' ? input : input.url;
    if (url.startsWith('file:'))
        return new Response(await readFile(fileURLToPath(url)));
    return realFetch(input, init);
};
// FileLoader reports progress with the browser's ProgressEvent.
globalThis.ProgressEvent ??= class ProgressEvent extends Event {
    constructor(type, init = {}) {
        super(type);
        Object.assign(this, { lengthComputable: false, loaded: 0, total: 0, ...init });
    }
};
const loader = new GLTFLoader();
const data = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
const gltf = await new Promise((resolve, reject) =>
    loader.parse(data, pathToFileURL(directory).href + '/', resolve, reject));

const skinned = [];
gltf.scene.traverse((object) => object.isSkinnedMesh && skinned.push(object));
const bones = skinned[0]?.skeleton?.bones ?? [];
const animation = gltf.animations[0];
console.log(`${name}: three.js: ${skinned.length} SkinnedMesh, ${bones.length} bones (BVH ${clip.joints.length} joints), ` +
    `${gltf.animations.length} animation of ${animation?.duration.toFixed(6)} s (clip ${expectedDuration.toFixed(6)} s)`);
if (skinned.length !== 1)
    fail(`three.js found ${skinned.length} skinned meshes, expected 1`);
if (bones.length !== clip.joints.length)
    fail(`three.js found ${bones.length} bones, the clip has ${clip.joints.length} joints`);
// three.js names objects as its animation bindings need them (no dots, ...).
const misnamed = clip.joints.findIndex((joint, i) => bones[i]?.name !== PropertyBinding.sanitizeNodeName(joint));
if (bones.length === clip.joints.length && misnamed >= 0)
    fail(`bone ${misnamed} is "${bones[misnamed].name}", the clip's joint is "${clip.joints[misnamed]}"`);
if (gltf.animations.length !== 1)
    fail(`three.js found ${gltf.animations.length} animations, expected 1`);
// Key times are floats: allow their rounding and no more.
if (animation && Math.abs(animation.duration - expectedDuration) > 1e-6 * expectedDuration + 1e-6)
    fail(`the animation lasts ${animation.duration} s, the clip ${expectedDuration} s`);

for (const failure of failures)
    console.error(`${name}: FAIL: ${failure}`);
process.exit(failures.length ? 1 : 0);
