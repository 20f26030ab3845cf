#!/usr/bin/env python3
"""Draws docs/images/angles/calibration.svg: how Kinema finds the segment frames from the motion itself
(docs/angles.md, "Segment frames and the neutral"). Standard library only. Run: python3 tools/calibration_figure.py
"""
import math
import pathlib

OUT = pathlib.Path(__file__).resolve().parent.parent / "docs" / "images" / "angles" / "calibration.svg"
INK, RED, BLUE, GREY = "#333", "#c0392b", "#1f5fa8", "#888"


def line(x1, y1, x2, y2, colour=INK, width=5, dash=None, arrow=False):
    d = f' stroke-dasharray="{dash}"' if dash else ""
    m = ' marker-end="url(#arrow)"' if arrow else ""
    return (f'<line x1="{x1:.1f}" y1="{y1:.1f}" x2="{x2:.1f}" y2="{y2:.1f}" stroke="{colour}" '
            f'stroke-width="{width}" stroke-linecap="round"{d}{m}/>')


def dot(x, y, r=6, colour=INK):
    return f'<circle cx="{x:.1f}" cy="{y:.1f}" r="{r}" fill="{colour}"/>'


def text(x, y, s, size=13, colour=INK, anchor="start", weight="normal"):
    return (f'<text x="{x:.1f}" y="{y:.1f}" font-size="{size}" fill="{colour}" text-anchor="{anchor}" '
            f'font-weight="{weight}" font-family="sans-serif">{s}</text>')


def panel_knee(ox):
    """A bent leg seen from the side: the hip-knee-ankle plane's normal is the flexion axis."""
    hip, knee = (ox + 90, 90), (ox + 120, 190)
    a = math.radians(35)
    ankle = (knee[0] - 95 * math.sin(a), knee[1] + 95 * math.cos(a))
    parts = [text(ox + 10, 30, "1. Knee and elbow: flexion axis", 15, weight="bold"),
             text(ox + 10, 48, "frames where the joint bends > 20\u00b0", 12, GREY),
             line(*hip, *knee), line(*knee, *ankle), dot(*hip), dot(*knee), dot(*ankle),
             text(hip[0] - 10, hip[1] - 8, "hip", anchor="end"), text(knee[0] + 4, knee[1] + 34, "knee"),
             text(ankle[0] - 10, ankle[1] + 4, "ankle", anchor="end"),
             # The normal to the plane of the drawing, shown as a circled dot (pointing at the reader).
             f'<circle cx="{knee[0]:.1f}" cy="{knee[1]:.1f}" r="14" fill="none" stroke="{RED}" stroke-width="2.5"/>',
             dot(knee[0], knee[1], 3, RED),
             text(knee[0] + 22, knee[1] - 8, "normal of the plane", 12, RED),
             text(knee[0] + 22, knee[1] + 8, "= flexion axis (Z, right)", 12, RED),
             text(ox + 10, 300, "averaged in the thigh's joint frame", 12),
             text(ox + 10, 316, "over those frames; long axis from", 12),
             text(ox + 10, 332, "the joint positions in every frame", 12)]
    return parts


def panel_foot(ox):
    """A flat foot: ankle and toe both at their lowest and still; the foot frame is levelled there."""
    ankle, toe = (ox + 90, 200), (ox + 200, 232)
    knee = (ox + 90, 80)
    floor = 250
    parts = [text(ox + 10, 30, "2. Foot: levelled where it stands flat", 15, weight="bold"),
             text(ox + 10, 48, "ankle and toe near their lowest, both still", 12, GREY),
             line(*knee, *ankle), line(*ankle, *toe), dot(*knee), dot(*ankle), dot(*toe),
             line(ox + 40, floor, ox + 250, floor, GREY, 3),
             text(ankle[0] - 10, ankle[1], "ankle", anchor="end"), text(toe[0] + 8, toe[1] - 8, "toe"),
             line(ankle[0], ankle[1], ankle[0] + 120, ankle[1], RED, 2.5, "6,4", arrow=True),
             text(ankle[0] + 60, ankle[1] - 10, "anterior (X): level", 12, RED, "middle"),
             line(ankle[0], ankle[1], ankle[0], ankle[1] - 70, RED, 2.5, "6,4", arrow=True),
             text(ankle[0] + 8, ankle[1] - 60, "up (Y): vertical", 12, RED),
             text(ox + 10, 300, "the toe joint sits below the ankle: its", 12),
             text(ox + 10, 316, "slope is absorbed, so a flat foot under", 12),
             text(ox + 10, 332, "an upright shank reads 0\u00b0 dorsiflexion", 12)]
    return parts


def panel_pelvis(ox):
    """Top view: the hip line, the shoulders' line and the knees' axes must agree within 45 degrees."""
    cx, cy = ox + 130, 170
    parts = [text(ox + 10, 30, "3. Pelvis: lines that check each other", 15, weight="bold"),
             text(ox + 10, 48, "seen from above, averaged in the pelvis frame", 12, GREY),
             line(cx - 90, cy, cx + 90, cy, INK, 5), dot(cx - 90, cy), dot(cx + 90, cy),
             text(cx + 96, cy + 5, "hips L\u2192R"),
             line(cx - 80, cy - 40, cx + 80, cy - 34, BLUE, 3, "8,5"), text(cx + 86, cy - 34, "shoulders", 12, BLUE),
             line(cx - 70, cy + 42, cx + 70, cy + 36, RED, 3, "3,4"), text(cx + 76, cy + 42, "knee axes", 12, RED),
             line(cx, cy, cx, cy - 90, GREY, 2.5, arrow=True), text(cx + 6, cy - 80, "forward", 12, GREY),
             text(ox + 10, 300, "one line far from the two others (Axis", 12),
             text(ox + 10, 316, "Neuron's hips): built from the two that", 12),
             text(ox + 10, 332, "agree, and said so; knees bending forward", 12),
             text(ox + 10, 348, "for the names' facing: mirrored, sides swapped", 12)]
    return parts


def main():
    w, h = 900, 370
    svg = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}">',
           '<defs><marker id="arrow" viewBox="0 0 10 10" refX="8" refY="5" markerWidth="7" markerHeight="7" '
           f'orient="auto-start-reverse"><path d="M 0 0 L 10 5 L 0 10 z" fill="{RED}"/></marker></defs>',
           f'<rect width="{w}" height="{h}" fill="white"/>']
    svg += panel_knee(0) + panel_foot(300) + panel_pelvis(600)
    svg.append("</svg>")
    OUT.parent.mkdir(parents=True, exist_ok=True)
    OUT.write_text("\n".join(svg) + "\n")


if __name__ == "__main__":
    main()
