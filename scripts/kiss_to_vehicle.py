#!/usr/bin/env python3
"""Turns kiss_run's LiDAR trajectory into the vehicle trajectory lidar_slam writes and scores.

    scripts/kiss_to_vehicle.py CONFIG KISS_TUM OUT_TUM

kiss_run writes S(t), the LiDAR's pose in the first scan's LiDAR frame. lidar_slam moves every
point into the vehicle frame by the config's sensor.mount M (vehicle_T_lidar: Rz(yaw) Ry(pitch)
Rx(roll), then x y z) and writes T_world_vehicle, which `lidar_slam eval` compares with the
reference placed at the vehicle. With the first vehicle pose as the world, V(t) = M S(t) M^-1.
Without this a tilted mount (offroad_atv pitches 7 degrees) would tilt KISS-ICP's whole path.
A config without a mount, or with a zero one (KITTI), leaves the poses as they are.
"""
import math
import sys

import yaml


def rot_xyz(roll, pitch, yaw):
    """Rz(yaw) Ry(pitch) Rx(roll), angles in degrees, as a 3x3 row list."""
    r, p, y = (math.radians(a) for a in (roll, pitch, yaw))
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return [[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr]]


def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def matvec(a, v):
    return [sum(a[i][k] * v[k] for k in range(3)) for i in range(3)]


def transpose(a):
    return [[a[j][i] for j in range(3)] for i in range(3)]


def quat_to_rot(x, y, z, w):
    n = math.sqrt(x * x + y * y + z * z + w * w)
    x, y, z, w = x / n, y / n, z / n, w / n
    return [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]


def rot_to_quat(m):
    """Shepperd's method: stable for every rotation."""
    t = m[0][0] + m[1][1] + m[2][2]
    if t > 0:
        s = 2 * math.sqrt(t + 1)
        return ((m[2][1] - m[1][2]) / s, (m[0][2] - m[2][0]) / s, (m[1][0] - m[0][1]) / s, s / 4)
    i = max(range(3), key=lambda k: m[k][k])
    j, k = (i + 1) % 3, (i + 2) % 3
    s = 2 * math.sqrt(1 + m[i][i] - m[j][j] - m[k][k])
    q = [0.0, 0.0, 0.0]
    q[i] = s / 4
    q[j] = (m[j][i] + m[i][j]) / s
    q[k] = (m[k][i] + m[i][k]) / s
    return (q[0], q[1], q[2], (m[k][j] - m[j][k]) / s)


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    config, src, dst = sys.argv[1:]
    mount = ((yaml.safe_load(open(config)) or {}).get("sensor") or {}).get("mount") or {}
    rm = rot_xyz(*(float(mount.get(k, 0.0)) for k in ("roll", "pitch", "yaw")))
    tm = [float(mount.get(k, 0.0)) for k in ("x", "y", "z")]
    rm_t = transpose(rm)
    out = []
    for line in open(src):
        f = line.split()
        if not f or f[0].startswith("#"):
            continue
        t, pos, quat = f[0], [float(v) for v in f[1:4]], [float(v) for v in f[4:8]]
        rs = quat_to_rot(*quat)
        # V = M S M^-1: rotation Rm Rs Rm^T; translation Rm ts + tm - Rm Rs Rm^T tm.
        rv = matmul(matmul(rm, rs), rm_t)
        tv = [a + b - c for a, b, c in zip(matvec(rm, pos), tm, matvec(rv, tm))]
        q = rot_to_quat(rv)
        out.append(f"{t} " + " ".join(f"{v:.9f}" for v in tv + list(q)) + "\n")
    with open(dst, "w") as f:
        f.writelines(out)


if __name__ == "__main__":
    main()
