# Imports a GLB Kinema exported from a BVH clip into an empty Blender scene
# and checks it reads as a skeleton: ONE armature with a bone per BVH joint
# (same names) and ONE action as long as the clip. The expectations come from
# the BVH text. Run by run-clients.sh:
#   blender -b --factory-startup --python-exit-code 1 --python blender_check.py -- CLIP.bvh EXPORT.glb
import re
import sys

import bpy

try:
    import numpy  # noqa: F401 (Blender's glTF importer needs it; Debian's blender package does not depend on it)
except ImportError:
    print("blender_check: FAIL: Blender's glTF importer needs numpy: apt-get install python3-numpy", flush=True)
    sys.exit(1)

clip_path, export_path = sys.argv[sys.argv.index("--") + 1:][:2]


def report(line):
    print("blender_check: " + line, flush=True)


with open(clip_path, encoding="utf-8", errors="replace") as f:
    text = f.read()
joints = re.findall(r"^\s*(?:ROOT|JOINT)\s+(\S.*?)\s*$", text, re.M)
frames = int(re.search(r"^\s*Frames:\s*(\d+)", text, re.M).group(1))
frame_time = float(re.search(r"^\s*Frame Time:\s*(\S+)", text, re.M).group(1))
duration = (frames - 1) * frame_time

bpy.ops.wm.read_factory_settings(use_empty=True)
# FLAT: the proxy mesh has no normals, so every importer setting shades it
# flat; the default ("NORMALS") fails in Debian 12's Blender 3.4.1 on any mesh
# (it asks numpy 1.24 for np.bool, which numpy removed).
bpy.ops.import_scene.gltf(filepath=export_path, import_shading="FLAT")

scene = bpy.context.scene
fps = scene.render.fps / scene.render.fps_base
armatures = [o for o in scene.objects if o.type == "ARMATURE"]
others = sorted({o.type for o in scene.objects if o.type != "ARMATURE"})
actions = list(bpy.data.actions)
bones = [b.name for b in armatures[0].data.bones] if armatures else []
report(f"{export_path}: Blender {bpy.app.version_string}: {len(scene.objects)} objects, {len(armatures)} armature, "
       f"{len(bones)} bones (BVH {len(joints)} joints), {len(actions)} action; other objects: {', '.join(others) or 'none'}")

failures = []
if len(armatures) != 1:
    failures.append(f"{len(armatures)} armatures, expected 1")
if sorted(bones) != sorted(joints):
    extra = sorted(set(bones) - set(joints))[:5]
    lacking = sorted(set(joints) - set(bones))[:5]
    failures.append(f"the bones are not the joints (extra {extra}, missing {lacking})")
if len(actions) != 1:
    failures.append(f"{len(actions)} actions, expected 1: {[a.name for a in actions][:5]}")
else:
    first, last = actions[0].frame_range
    # Blender keys the clip at its scene rate; the ends are frames, so allow one.
    report(f"action \"{actions[0].name}\": frames {first:g}..{last:g} at {fps:g} fps = {(last - first) / fps:.4f} s "
           f"(clip {duration:.4f} s, {frames} frames at {1 / frame_time:g} fps)")
    if abs((last - first) - duration * fps) > 1.0:
        failures.append(f"the action spans {last - first:g} frames, the clip {duration * fps:g} at {fps:g} fps")
    if armatures and armatures[0].animation_data and armatures[0].animation_data.action != actions[0]:
        failures.append("the action is not the armature's")

for failure in failures:
    report("FAIL: " + failure)
sys.exit(1 if failures else 0)
