"""Blender imports handcode-cli's exports and checks their joints against core's kinematics.

    blender -b --python tools/blender_check_export.py -- \
        --expect EXPECTED.json [--glb FILE.glb] [--bvh FILE.bvh] [--render PNG]

EXPECTED.json is what tests/interop/export_expect.cpp (the handcode_export_expect program)
writes for the same source: every joint's world rotation and position at chosen frames. The
script imports the .glb with Blender's glTF importer and the .bvh with its BVH importer, plays
each to those frames and compares every bone's world position and its rotation relative to
its rest pose (a bone's own axes are Blender's choice; its turn from rest is not). Blender's
Z-up world is turned back to the files' Y-up. --render draws the imported .glb at the middle
expected frame, seen from the palm's side, to look at the skinned mesh in another renderer. Not part of the default tests (Blender is a
600 MB package); docs/interop.md, "Checks", gives the commands. Exit status 1 on a mismatch.
"""

import builtins
import json
import math
import sys

import bpy
import numpy
from mathutils import Matrix, Quaternion, Vector

# Debian 12's Blender 3.4 glTF importer still calls numpy.bool, which NumPy 1.24 removed.
if "bool" not in numpy.__dict__:
    numpy.bool = bool
# ... and its BVH importer opens files in mode 'rU', which Python 3.11 refuses.
_open = builtins.open
builtins.open = lambda file, mode="r", *args, **kw: _open(file, mode.replace("U", ""), *args, **kw)

ROTATION_TOLERANCE = math.radians(0.05)
POSITION_TOLERANCE_MM = 0.05
Y_UP_TO_Z_UP = Matrix.Rotation(math.radians(90), 4, "X")  # glTF/BVH +Y is Blender's +Z
Z_UP_TO_Y_UP = Y_UP_TO_Z_UP.inverted()


def arguments():
    args = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    options = {}
    while args:
        key = args.pop(0)
        options[key.lstrip("-")] = args.pop(0)
    if "expect" not in options:
        sys.exit("blender_check_export: --expect EXPECTED.json is required")
    return options


def quaternion(xyzw):
    return Quaternion((xyzw[3], xyzw[0], xyzw[1], xyzw[2]))


def clear_scene():
    bpy.ops.wm.read_factory_settings(use_empty=True)


def armature():
    found = [o for o in bpy.context.scene.objects if o.type == "ARMATURE"]
    if len(found) != 1:
        sys.exit(f"blender_check_export: {len(found)} armatures imported, expected 1")
    return found[0]


def check(label, expected, clip, frame_of, to_mm, names):
    """Plays the imported armature to each expected frame and compares the named joints."""
    arm = armature()
    worst_angle = worst_distance = 0.0
    failures = 0
    rest = {b.name: (arm.matrix_world @ b.matrix_local).to_quaternion() for b in arm.data.bones}
    for frame in clip["frames"]:
        f = frame_of(frame)
        bpy.context.scene.frame_set(int(math.floor(f)), subframe=f - math.floor(f))
        for name in names:
            pose = arm.pose.bones.get(name)
            if pose is None:
                print(f"FAIL {label}: no bone '{name}'")
                failures += 1
                continue
            world = arm.matrix_world @ pose.matrix
            turn = world.to_quaternion() @ rest[name].inverted()
            # Back to the file's Y-up frame: the turn conjugated, the head rotated.
            a = Z_UP_TO_Y_UP.to_quaternion()
            turn = a @ turn @ a.inverted()
            head = Z_UP_TO_Y_UP @ world.translation * to_mm
            want = frame["joints"][name]
            want_turn = quaternion(want["q"]) @ quaternion(expected["rest"][name]["q"]).inverted()
            angle = turn.rotation_difference(want_turn).angle
            angle = min(angle, 2 * math.pi - angle)
            distance = (head - Vector(want["p"])).length
            worst_angle, worst_distance = max(worst_angle, angle), max(worst_distance, distance)
            if angle > ROTATION_TOLERANCE or distance > POSITION_TOLERANCE_MM:
                failures += 1
                if failures <= 10:
                    print(f"FAIL {label} frame {frame['frame']} {name}: turn off by "
                          f"{math.degrees(angle):.3f} degrees, head by {distance:.3f} mm")
    print(f"{label}: {len(clip['frames'])} frames, {len(names)} joints; largest differences "
          f"{math.degrees(worst_angle):.4f} degrees, {worst_distance:.4f} mm; {failures} failures")
    return failures


def render(path, frame):
    """The imported hand at `frame` (Blender frames), from the palm's side, Workbench."""
    scene = bpy.context.scene
    scene.frame_set(int(math.floor(frame)), subframe=frame - math.floor(frame))
    target = bpy.data.objects.new("target", None)
    target.location = (0, 0, 0.09)
    scene.collection.objects.link(target)
    camera = bpy.data.objects.new("camera", bpy.data.cameras.new("camera"))
    camera.location = (0.15, -0.55, 0.2)  # palm toward the viewer: glTF +z is Blender's -y
    camera.constraints.new("TRACK_TO").target = target
    scene.collection.objects.link(camera)
    scene.camera = camera
    scene.render.engine = "BLENDER_WORKBENCH"
    scene.render.resolution_x = scene.render.resolution_y = 640
    scene.render.filepath = path
    bpy.ops.render.render(write_still=True)
    print(f"rendered {path} at frame {frame:.2f}")


def main():
    options = arguments()
    with open(options["expect"], encoding="utf-8") as f:
        expected = json.load(f)
    clip = expected["clips"][0]
    joints = list(clip["frames"][0]["joints"].keys())
    failures = 0
    if "glb" in options:
        clear_scene()
        bpy.ops.import_scene.gltf(filepath=options["glb"])
        fps = bpy.context.scene.render.fps / bpy.context.scene.render.fps_base
        # The importer keys glTF seconds at Blender frames (seconds * fps); it names every
        # bone after its node.
        failures += check(options["glb"], expected, clip, lambda fr: fr["t"] * fps, 1000,
                          joints)
        if "render" in options:
            render(options["render"], clip["frames"][len(clip["frames"]) // 4]["t"] * fps)
    if "bvh" in options:
        clear_scene()
        bpy.ops.import_anim.bvh(filepath=options["bvh"], global_scale=0.001, frame_start=1,
                                use_fps_scale=False, rotate_mode="NATIVE")
        # BVH frame i is Blender frame frame_start + i; an end site is no bone.
        named = [j for j in joints if not j.endswith("_tip")]
        failures += check(options["bvh"], expected, clip, lambda fr: fr["frame"] + 1, 1000, named)
    sys.exit(1 if failures else 0)


main()
