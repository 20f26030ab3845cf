#!/usr/bin/env python3
"""Makes a large BVH file for benchmarks by repeating the frame rows of a real capture.

Usage: tools/make-big-bvh.py [SOURCE.bvh] [OUTPUT.bvh] [SIZE_MB]
Defaults: ../shared/data/bvh/neuron_xyz_milad_125fps_blankline.bvh, /tmp/kinema-big.bvh, 100.
The hierarchy is copied as is; the rows are repeated until the file reaches SIZE_MB (10^6 bytes) and
"Frames:" is set to the number of rows written. Never commit the output.
"""
import os
import re
import sys

here = os.path.dirname(os.path.abspath(__file__))
default_source = os.path.join(here, "..", "..", "shared", "data", "bvh", "neuron_xyz_milad_125fps_blankline.bvh")
source = sys.argv[1] if len(sys.argv) > 1 else default_source
output = sys.argv[2] if len(sys.argv) > 2 else "/tmp/kinema-big.bvh"
target = int(float(sys.argv[3] if len(sys.argv) > 3 else 100) * 1e6)

data = open(source, "rb").read()
match = re.search(rb"Frame Time:[^\r\n]*(\r\n|\n|\r)", data)
if not match:
    sys.exit("no 'Frame Time:' line in " + source)
header, body = data[: match.end()], data[match.end():]
rows = [r for r in re.split(rb"\r\n|\n|\r", body) if r.strip()]
eol = match.group(1)
block = eol.join(rows) + eol
copies = max(1, (target - len(header)) // len(block) + 1)
frames = copies * len(rows)
header = re.sub(rb"Frames:[ \t]*\d+", b"Frames: " + str(frames).encode(), header, count=1)
with open(output, "wb") as out:
    out.write(header)
    for _ in range(copies):
        out.write(block)
print(f"{output}: {os.path.getsize(output)} bytes, {frames} frames from {os.path.basename(source)}")
