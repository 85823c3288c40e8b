#!/usr/bin/env python3
"""Writes docs/img/tilted_start.svg: why a tilted start needs its attitude.

Side view of a vehicle starting on a 6 deg slope and driving 200 m over rolling ground. SLAM
reports the path in its first sensor frame, which is tilted with the vehicle. Aligning it to
the GPS track with yaw + translation only (the old `first-metres` default) keeps that tilt:
the path climbs away from the GPS track by about sin(6 deg) per metre. The start-attitude
fit rotates it back. Everything drawn is computed here; no data files are read.
"""
import math
import sys

PITCH = math.radians(6.0)  # the slope at the start
LENGTH = 200.0


def ground(x):
    """Height of the rolling ground (m) at distance x along the trail."""
    return 0.6 * math.sin(2 * math.pi * x / 45.0) + 0.02 * x


def main(out):
    xs = [i * 2.0 for i in range(int(LENGTH / 2.0) + 1)]
    gps = [(x, ground(x)) for x in xs]
    # The start frame is pitched by PITCH relative to level; the slope of the trail at the
    # start is part of the path, so the SLAM frame sees the path rotated by -PITCH.
    c, s = math.cos(PITCH), math.sin(PITCH)
    level = [(x * c + z * s, -x * s + z * c) for x, z in gps]  # what yaw-only alignment keeps
    w, h, m = 640, 300, 50
    zmin = min(z for _, z in level + gps) - 2
    zmax = max(z for _, z in level + gps) + 2

    def px(x, z):
        return (m + (x / LENGTH) * (w - 2 * m), h - m - (z - zmin) / (zmax - zmin) * (h - 2 * m))

    def poly(points, style):
        d = " ".join("%.1f,%.1f" % px(x, z) for x, z in points)
        return '<polyline fill="none" %s points="%s"/>' % (style, d)

    end_gap = abs(level[-1][1] - gps[-1][1])
    parts = [
        '<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" font-family="sans-serif"'
        ' font-size="12">' % (w, h),
        '<rect width="100%" height="100%" fill="white"/>',
        '<text x="%d" y="20" font-size="14">A start tilted by 6 deg (side view)</text>' % m,
        poly(gps, 'stroke="black" stroke-width="2" stroke-dasharray="6,4"'),
        poly(level, 'stroke="#d62728" stroke-width="2"'),
        '<text x="%d" y="%d" fill="black">GPS track = trajectory after the start-attitude fit'
        '</text>' % (m + 10, h - 12),
        '<text x="%d" y="40" fill="#d62728">trajectory with yaw + translation only: %.1f m '
        'below the track after %d m</text>' % (m + 10, end_gap, LENGTH),
        '<line x1="%d" y1="%d" x2="%d" y2="%d" stroke="#888"/>' % (m, h - m, w - m, h - m),
        '<text x="%d" y="%d" fill="#888">0 m</text>' % (m, h - m + 15),
        '<text x="%d" y="%d" fill="#888">%d m</text>' % (w - m - 30, h - m + 15, LENGTH),
        "</svg>",
    ]
    with open(out, "w", encoding="utf-8") as f:
        f.write("\n".join(parts) + "\n")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "docs/img/tilted_start.svg")
