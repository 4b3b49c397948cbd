"""Makes the interchange fixtures (FBX, Collada, glTF) from an excerpt of a
shipped CMU clip, with Blender's own importers and exporters, so the tests read
files that were not written by Assimp (whose FBX and Collada exports do not
re-import in Assimp itself).

Run from the repository root:
    blender -b --factory-startup --python tests/data/interchange/make_fixtures.py -- \
        tests/data/mocap/walk_cmu_05_01.bvh tests/data/interchange 100
"""

import builtins
import os
import sys
import tempfile

import bpy

# Debian's Blender 3.4 BVH importer opens the file with mode 'rU', which
# Python 3.11 refuses; the 'U' flag has meant nothing since Python 3.
_open = builtins.open


def _open_without_u(file, mode="r", *args, **kwargs):
    if isinstance(mode, str):
        mode = mode.replace("U", "")
    return _open(file, mode, *args, **kwargs)


builtins.open = _open_without_u


def write_excerpt(source, target, frame_count):
    """Copies the hierarchy and the first frame_count frames of a BVH file."""
    with _open(source, "r", newline="") as f:
        lines = f.read().splitlines()
    motion = next(i for i, line in enumerate(lines) if line.strip().upper() == "MOTION")
    frames = next(i for i in range(motion, len(lines)) if lines[i].strip().lower().startswith("frames:"))
    frame_time = next(i for i in range(frames, len(lines)) if lines[i].strip().lower().startswith("frame time:"))
    data = [line for line in lines[frame_time + 1:] if line.strip()]
    count = min(frame_count, len(data))
    out = lines[:frames] + ["Frames: %d" % count, lines[frame_time].strip()] + data[:count]
    with _open(target, "w", newline="\n") as f:
        f.write("\n".join(out) + "\n")
    return count


def main():
    args = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    source = args[0] if len(args) > 0 else "tests/data/mocap/walk_cmu_05_01.bvh"
    out_dir = args[1] if len(args) > 1 else "tests/data/interchange"
    frame_count = int(args[2]) if len(args) > 2 else 100
    stem = os.path.splitext(os.path.basename(source))[0] + "_%d" % frame_count

    # The armature takes the excerpt's name, which the exporters write as the root object.
    excerpt = os.path.join(tempfile.mkdtemp(), stem + ".bvh")
    count = write_excerpt(source, excerpt, frame_count)

    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj, do_unlink=True)

    # One Blender frame per BVH frame at the BVH rate; Blender's default Y-up
    # to Z-up conversion (axis_forward -Z, axis_up Y) and no scaling.
    bpy.ops.import_anim.bvh(filepath=excerpt, target='ARMATURE', global_scale=1.0, rotate_mode='NATIVE',
                            axis_forward='-Z', axis_up='Y', update_scene_fps=True, update_scene_duration=True)
    scene = bpy.context.scene
    # update_scene_duration only ever lengthens the default 1..250 range.
    scene.frame_start = 1
    scene.frame_end = count
    print("KINEMA scene fps %d / %f, frames %d..%d" % (scene.render.fps, scene.render.fps_base,
                                                       scene.frame_start, scene.frame_end))

    # Every frame keyed (no curve simplification), leaf bones for the End Sites.
    bpy.ops.export_scene.fbx(filepath=os.path.join(out_dir, stem + "_blender.fbx"), object_types={'ARMATURE'},
                             use_selection=False, apply_unit_scale=True, global_scale=1.0,
                             axis_forward='-Z', axis_up='Y', add_leaf_bones=True, bake_anim=True,
                             bake_anim_use_all_bones=True, bake_anim_use_nla_strips=False,
                             bake_anim_use_all_actions=False, bake_anim_force_startend_keying=True,
                             bake_anim_step=1.0, bake_anim_simplify_factor=0.0)

    bpy.ops.wm.collada_export(filepath=os.path.join(out_dir, stem + "_blender.dae"), include_animations=True,
                              export_animation_type_selection='sample', sampling_rate=1,
                              keep_smooth_curves=False, keep_keyframes=False, include_all_actions=False)

    bpy.ops.export_scene.gltf(filepath=os.path.join(out_dir, stem + "_blender.glb"), export_format='GLB',
                              export_animations=True, export_force_sampling=True, export_frame_step=1,
                              export_optimize_animation_size=False, export_yup=True)


main()
