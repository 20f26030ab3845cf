#!/usr/bin/env python3
"""Plots the feet of a walking BVH capture for marking gait events by hand (tests/data/gait-events/).

Runs `kinema positions FILE --format csv` and draws, in panels of --window frames, three charts over
the same frame axis (a thin grid line at every frame, a darker one every 5, a label every 10):
  1, 2. height above the clip's lowest value of the ankle (heel) and the toe's tip of the left and of the
     right foot (the lowest --height-zoom of the range, where contact shows),
  3. their position along the walking direction relative to the pelvis (Zeni 2008),
  4. their horizontal speed (file units per second).
Left is red, right blue; ankle solid, toe dashed. Writes PREFIX_NN.svg and, with --png, PREFIX_NN.png
through ImageMagick's `convert`. Plain Python (no numpy).

  tools/mark_gait_events.py build/gaitA/app/kinema FILE.bvh /tmp/plots/name [--up y] [--window 120]
"""

import argparse
import csv
import io
import math
import subprocess

COLOURS = {"left": "#d62728", "right": "#1f77b4"}
CANDIDATES = {
    "pelvis": ["Hips", "Hip", "pelvis", "Pelvis"],
    "left_ankle": ["LeftFoot", "LeftAnkle", "lFoot", "foot_l"],
    "right_ankle": ["RightFoot", "RightAnkle", "rFoot", "foot_r"],
    # The toe's tip (the toe joint's End Site) first: it is the last point of the foot to leave the floor.
    "left_toe": ["LeftToeBase/End", "LeftToe/End", "LeftToeBase", "LeftToe", "lToe", "ball_l"],
    "right_toe": ["RightToeBase/End", "RightToe/End", "RightToeBase", "RightToe", "rToe", "ball_r"],
}


def read_positions(kinema, bvh):
    out = subprocess.run([kinema, "positions", bvh, "--format", "csv"], check=True, capture_output=True,
                         text=True).stdout
    frames = {}
    for row in csv.DictReader(io.StringIO(out)):
        frames.setdefault(int(row["frame"]), {})[row["joint"]] = (float(row["x"]), float(row["y"]),
                                                                  float(row["z"]))
    return [frames[f] for f in sorted(frames)]


def pick(names, frame):
    for n in names:
        if n in frame:
            return n
    raise SystemExit("none of %s in the file" % names)


def sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def signals(frames, up, fps, half_window):
    joints = {k: pick(v, frames[0]) for k, v in CANDIDATES.items()}
    n = len(frames)
    pel = [f[joints["pelvis"]] for f in frames]

    def horizontal(v):
        d = dot(v, up)
        return tuple(x - d * u for x, u in zip(v, up))

    dirs = []
    for i in range(n):
        d = horizontal(sub(pel[min(n - 1, i + half_window)], pel[max(0, i - half_window)]))
        length = math.sqrt(dot(d, d)) or 1.0
        dirs.append(tuple(x / length for x in d))
    out = {}
    for key in ("left_ankle", "left_toe", "right_ankle", "right_toe"):
        p = [f[joints[key]] for f in frames]
        h = [dot(q, up) for q in p]
        low = min(h)
        fwd = [dot(sub(p[i], pel[i]), dirs[i]) for i in range(n)]
        speed = []
        for i in range(n):
            a, b = max(0, i - 1), min(n - 1, i + 1)
            v = horizontal(sub(p[b], p[a]))
            speed.append(math.sqrt(dot(v, v)) * fps / max(1, b - a))
        out[key] = (
            [x - low for x in h], fwd, speed)
    return joints, out


def chart(svg, x0, y0, w, h, first, last, series, title, zoom=1.0):
    lo = min(min(s[first:last + 1]) for s, _, _ in series)
    hi = lo + zoom * (max(max(s[first:last + 1]) for s, _, _ in series) - lo)
    hi = hi if hi > lo else lo + 1.0
    sx = lambda f: x0 + (f - first) * w / max(1, last - first)
    sy = lambda v: y0 + h - (v - lo) * h / (hi - lo)
    svg.append('<rect x="%g" y="%g" width="%g" height="%g" fill="white" stroke="black"/>' % (x0, y0, w, h))
    for f in range(first, last + 1):
        colour, width = ("#bbbbbb", 1.0) if f % 10 == 0 else (("#dddddd", 0.8) if f % 5 == 0 else ("#f0f0f0", 0.5))
        svg.append('<line x1="%g" y1="%g" x2="%g" y2="%g" stroke="%s" stroke-width="%g"/>' %
                   (sx(f), y0, sx(f), y0 + h, colour, width))
        if f % 10 == 0:
            svg.append('<text x="%g" y="%g" font-size="11" text-anchor="middle">%d</text>' % (sx(f), y0 + h + 12, f))
    for k in range(5):
        v = lo + (hi - lo) * k / 4
        svg.append('<text x="%g" y="%g" font-size="10" text-anchor="end">%.3g</text>' % (x0 - 3, sy(v) + 3, v))
    for s, colour, dash in series:
        pts = " ".join("%g,%g" % (sx(f), sy(min(hi, s[f]))) for f in range(first, last + 1))
        svg.append('<polyline points="%s" fill="none" stroke="%s" stroke-width="1.3" %s/>' %
                   (pts, colour, 'stroke-dasharray="5,3"' if dash else ""))
    svg.append('<text x="%g" y="%g" font-size="13">%s</text>' % (x0 + 4, y0 + 14, title))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("kinema")
    ap.add_argument("bvh")
    ap.add_argument("prefix")
    ap.add_argument("--up", default="y", choices=["x", "y", "z"])
    ap.add_argument("--window", type=int, default=80, help="frames per panel")
    ap.add_argument("--png", action="store_true")
    ap.add_argument("--zoom", type=float, default=0.4, help="speed chart shows this lowest fraction of its range")
    ap.add_argument("--height-zoom", type=float, default=0.25, help="height charts show this lowest fraction")
    ap.add_argument("--first", type=int, default=0, help="first frame plotted (skip a leading T-pose)")
    args = ap.parse_args()
    frames = read_positions(args.kinema, args.bvh)
    lead = frames[:args.first]
    frames = frames[args.first:]
    up = {"x": (1, 0, 0), "y": (0, 1, 0), "z": (0, 0, 1)}[args.up]
    fps = 120.0
    with open(args.bvh) as f:
        for line in f:
            if line.strip().lower().startswith("frame time"):
                fps = 1.0 / float(line.split(":")[1])
                break
    joints, sig = signals(frames, up, fps, int(round(0.5 * fps)))
    if lead:  # plotted at their own frame numbers: pad the signals
        for key in sig:
            sig[key] = tuple([s[0]] * len(lead) + list(s) for s in sig[key])
    n = len(frames) + len(lead)
    for panel, first in enumerate(range(len(lead), n, args.window)):
        last = min(n - 1, first + args.window)
        width, height = 1400, 1180
        svg = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d">' % (width, height),
               '<rect width="100%" height="100%" fill="white"/>',
               '<text x="60" y="20" font-size="14">%s frames %d-%d (%.1f fps) %s</text>' %
               (args.bvh.split("/")[-1], first, last, fps, joints)]
        charts = [
            ("left: heel (ankle, solid) and toe tip (dashed) height, lowest %d %%" % (100 * args.height_zoom),
             0, ["left_ankle", "left_toe"], args.height_zoom),
            ("right: heel (ankle, solid) and toe tip (dashed) height, lowest %d %%" % (100 * args.height_zoom),
             0, ["right_ankle", "right_toe"], args.height_zoom),
            ("forward of pelvis along walking direction (Zeni 2008)", 1,
             ["left_ankle", "left_toe", "right_ankle", "right_toe"], 1.0),
            ("horizontal speed, units/s (lowest %d %%)" % (100 * args.zoom), 2,
             ["left_ankle", "left_toe", "right_ankle", "right_toe"], args.zoom)]
        for row, (title, index, keys, zoom) in enumerate(charts):
            series = [(sig[key][index], COLOURS[key.split("_")[0]], key.endswith("toe")) for key in keys]
            chart(svg, 60, 35 + row * 285, width - 80, 245, first, last, series, title, zoom)
        svg.append("</svg>")
        path = "%s_%02d.svg" % (args.prefix, panel)
        with open(path, "w") as f:
            f.write("\n".join(svg))
        if args.png:
            subprocess.run(["convert", path, path[:-4] + ".png"], check=True)
        print(path)


if __name__ == "__main__":
    main()
