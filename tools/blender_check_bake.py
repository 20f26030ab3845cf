"""Check that Blender's own BVH importer poses Kinema's baked demo gaits as Kinema does.

Run with plain Python 3 (it drives both programs):
    python3 tools/blender_check_bake.py --kinema BUILD/app/kinema [--demos normal,crouch] [--tolerance 1e-3]
For each demo it runs `kinema demo NAME -o DIR/NAME.bvh`, imports that file with Blender
(`blender -b --python tools/blender_check_bake.py -- FILE FRAMES`, bpy.ops.import_anim.bvh, axis conversion
identity, scale 1), reads Kinema's positions (`kinema positions FILE --format json`) and compares every
joint at the first, middle and last frame. Exit 0 when all agree within the tolerance (file units, cm),
1 otherwise, 77 when Blender is not installed (CI may skip). Needs Debian's blender (apt-get install blender).
"""
import json
import os
import subprocess
import sys
import tempfile

try:
    import bpy  # noqa: F401  (only inside Blender)
except ImportError:
    bpy = None


def blender_main():
    import builtins
    # Debian's Blender 3.4 importer opens files with mode 'rU', which Python 3.11 refuses.
    _open = builtins.open
    builtins.open = lambda f, mode="r", *a, **k: _open(f, mode.replace("U", ""), *a, **k)
    args = sys.argv[sys.argv.index("--") + 1:]
    path, frames = args[0], [int(f) for f in args[1].split(",")]
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.import_anim.bvh(filepath=path, global_scale=1.0, frame_start=1, use_fps_scale=False,
                            update_scene_fps=False, update_scene_duration=True,
                            rotate_mode='NATIVE', axis_forward='Y', axis_up='Z')
    arm = next(o for o in bpy.context.scene.objects if o.type == 'ARMATURE')
    out = {}
    for f in frames:
        bpy.context.scene.frame_set(f + 1)  # row 0 lands on scene frame 1
        out[str(f)] = {pb.name: list(arm.matrix_world @ pb.head) for pb in arm.pose.bones}
    print("JSON:" + json.dumps(out))


def run(cmd):
    return subprocess.run(cmd, check=True, capture_output=True, text=True).stdout


def compare(kinema, name, workdir, tolerance):
    bvh = os.path.join(workdir, name + ".bvh")
    run([kinema, "demo", name, "-o", bvh])
    count = sum(1 for line in open(bvh) if line.strip() and line.lstrip()[0] in "-0123456789")
    frames = [0, count // 2, count - 1]
    spec = ",".join(str(f) for f in frames)
    ours = json.loads(run([kinema, "positions", bvh, "--frames", spec, "--format", "json"]))["frames"]
    text = run(["blender", "-b", "--factory-startup", "--python", os.path.abspath(__file__), "--", bvh, spec])
    theirs = json.loads(next(l for l in text.splitlines() if l.startswith("JSON:"))[5:])
    worst, where, joints = 0.0, "", 0
    for f in frames:
        for joint, p in theirs[str(f)].items():
            q = ours[str(f)][joint.replace("_", " ") if joint not in ours[str(f)] else joint]
            d = max(abs(a - b) for a, b in zip(p, q))
            joints += 1
            if d > worst:
                worst, where = d, "%s frame %d" % (joint, f)
    ok = worst <= tolerance
    print("%-16s %4d frames, %3d joint positions compared, worst |Blender - Kinema| = %.2e (%s) %s"
          % (name, count, joints, worst, where, "ok" if ok else "MISMATCH"))
    return ok


def main():
    import argparse
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--kinema", required=True, help="path to the kinema executable")
    p.add_argument("--demos", default="", help="comma list (default: every demo of `kinema demo --list`)")
    p.add_argument("--tolerance", type=float, default=1e-3, help="largest allowed difference, file units")
    a = p.parse_args()
    if subprocess.run(["sh", "-c", "command -v blender"], capture_output=True).returncode != 0:
        print("blender is not installed (apt-get install -y blender): skipped")
        return 77
    names = a.demos.split(",") if a.demos else [l.split("\t")[0] for l in run([a.kinema, "demo", "--list"]).splitlines()]
    with tempfile.TemporaryDirectory() as d:
        results = [compare(a.kinema, n, d, a.tolerance) for n in names]
    return 0 if all(results) else 1


if __name__ == "__main__":
    if bpy is not None:
        blender_main()
    else:
        sys.exit(main())
