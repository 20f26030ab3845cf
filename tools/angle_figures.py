#!/usr/bin/env python3
"""Draws the clinical-angle convention figures of docs/angles.md (docs/images/angles/*.svg).

Standard library only. Each figure shows the proximal segment, the distal segment at zero (dashed) and
after a positive rotation (solid), with the arc and the name of the positive direction, in the plane
where the motion is seen. Run: python3 tools/angle_figures.py
"""
import math
import pathlib

OUT = pathlib.Path(__file__).resolve().parent.parent / "docs" / "images" / "angles"


def seg(x1, y1, x2, y2, dashed=False, width=6, colour="#333"):
    dash = ' stroke-dasharray="6,5"' if dashed else ""
    return (f'<line x1="{x1:.1f}" y1="{y1:.1f}" x2="{x2:.1f}" y2="{y2:.1f}" stroke="{colour}" '
            f'stroke-width="{width}" stroke-linecap="round"{dash}/>')


def arc(cx, cy, r, a0, a1, label):
    # angles in degrees, measured from "down" (0) counter-clockwise on screen.
    def pt(a):
        return cx + r * math.sin(math.radians(a)), cy + r * math.cos(math.radians(a))
    (x0, y0), (x1, y1) = pt(a0), pt(a1)
    sweep = 0 if a1 > a0 else 1
    lx, ly = pt((a0 + a1) / 2)
    return (f'<path d="M {x0:.1f} {y0:.1f} A {r} {r} 0 0 {sweep} {x1:.1f} {y1:.1f}" fill="none" stroke="#c0392b" '
            f'stroke-width="2.5" marker-end="url(#arrow)"/>'
            f'<text x="{lx + (12 if lx >= cx else -12):.1f}" y="{ly:.1f}" font-size="15" fill="#c0392b" '
            f'text-anchor="{"start" if lx >= cx else "end"}">{label}</text>')


def figure(name, title, view, parts):
    svg = ['<svg xmlns="http://www.w3.org/2000/svg" width="360" height="300" viewBox="0 0 360 300">',
           '<defs><marker id="arrow" viewBox="0 0 10 10" refX="8" refY="5" markerWidth="7" markerHeight="7" '
           'orient="auto-start-reverse"><path d="M 0 0 L 10 5 L 0 10 z" fill="#c0392b"/></marker></defs>',
           '<rect width="360" height="300" fill="white"/>',
           f'<text x="12" y="24" font-size="17" font-weight="bold">{title}</text>',
           f'<text x="12" y="44" font-size="13" fill="#555">{view}</text>']
    svg += parts
    svg.append('<text x="12" y="288" font-size="12" fill="#555">dashed: zero; solid: positive angle; same signs left and right</text>')
    svg.append("</svg>")
    (OUT / f"{name}.svg").write_text("\n".join(svg) + "\n")


def limb(cx, cy, length, angle_deg):
    """End point of a segment hanging from (cx, cy), rotated angle_deg counter-clockwise from down."""
    a = math.radians(angle_deg)
    return cx + length * math.sin(a), cy + length * math.cos(a)


def main():
    OUT.mkdir(parents=True, exist_ok=True)
    # Hip flexion: side view, facing right. Pelvis block, thigh from the hip.
    hx, hy = 170, 90
    fx, fy = limb(hx, hy, 150, 40)
    figure("hip", "Hip: flexion +, abduction +, internal rotation +", "side view, person facing right (sagittal plane)",
           ['<rect x="130" y="60" width="80" height="40" rx="10" fill="#ddd"/>', seg(hx, hy, hx, hy + 150, True),
            seg(hx, hy, fx, fy), arc(hx, hy, 80, 0, 40, "flexion +"), arc(hx, hy, 60, 0, -20, "extension \u2212"),
            f'<text x="220" y="250" font-size="13">abduction +: thigh away from the midline</text>',
            f'<text x="220" y="266" font-size="13">internal +: knee cap turns inwards</text>'])
    # Knee flexion: shank swings backwards.
    kx, ky = 180, 150
    ax, ay = limb(kx, ky, 110, -50)
    figure("knee", "Knee: flexion + (shank backwards)", "side view, person facing right",
           [seg(kx, 40, kx, ky, False, 7, "#777"), seg(kx, ky, kx, ky + 110, True), seg(kx, ky, ax, ay),
            arc(kx, ky, 60, 0, -50, "flexion +"), '<text x="200" y="60" font-size="13">thigh</text>'])
    # Ankle dorsiflexion: foot tip lifts.
    anx, any_ = 150, 170
    tx, ty = anx + 120 * math.cos(math.radians(-20)), any_ + 120 * math.sin(math.radians(-20))
    figure("ankle", "Ankle: dorsiflexion +, inversion +", "side view, person facing right",
           [seg(anx, 50, anx, any_, False, 7, "#777"), seg(anx, any_, anx + 120, any_, True), seg(anx, any_, tx, ty),
            arc(anx, any_, 80, 90, 110, "dorsiflexion +"),
            '<text x="12" y="250" font-size="13">plantarflexion \u2212; inversion +: sole turns inwards (medially)</text>'])
    # Shoulder abduction: front view, arm from down to T-pose.
    sx, sy = 140, 80
    ex, ey = limb(sx, sy, 130, 90)
    figure("shoulder", "Shoulder: humerus elevation vs thorax", "front view: T-pose = 90\u00b0 abduction, arms down = 0\u00b0",
           ['<rect x="60" y="60" width="70" height="150" rx="12" fill="#ddd"/>', seg(sx, sy, sx, sy + 130, True),
            seg(sx, sy, ex, ey), arc(sx, sy, 70, 0, 90, "abduction +"),
            '<text x="12" y="250" font-size="13">flexion +: arm forwards; internal rotation +: forearm (elbow at 90\u00b0) turns in</text>'])
    # Elbow flexion: side view, forearm forward/up.
    elx, ely = 170, 150
    wx, wy = limb(elx, ely, 110, 60)
    figure("elbow", "Elbow: flexion +, forearm pronation +", "side view, person facing right",
           [seg(elx, 40, elx, ely, False, 7, "#777"), seg(elx, ely, elx, ely + 110, True), seg(elx, ely, wx, wy),
            arc(elx, ely, 60, 0, 60, "flexion +"),
            '<text x="12" y="250" font-size="13">pronation +: palm turns down/backwards; supination \u2212</text>'])


if __name__ == "__main__":
    main()
