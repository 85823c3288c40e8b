#!/usr/bin/env python3
"""Lays out a sequence the way the KISS-ICP anchor runner (kiss_run) reads it.

    scripts/kiss_input.py SEQUENCE STRIDE OUT

SEQUENCE is a simulator output folder (frames/*.bin + times.txt) or a KITTI raw drive
(velodyne_points/data/*.pcd + velodyne_points/ or oxts/timestamps.txt). OUT gets frames/ (every
STRIDE-th frame: .pcd files linked, KITTI .bin files rewritten as binary PCD with the same
x y z intensity floats, so both tools read the same points) and times.txt (one time in
seconds per kept frame, the same times `lidar_slam run --stride STRIDE` stamps them with), so
kiss_run --times OUT/times.txt writes a TUM file that `lidar_slam eval` matches by time.
"""
import datetime
import os
import re
import sys


def seconds(line):
    """A times line as seconds: a plain number, or a KITTI UTC date-time with nanoseconds."""
    line = line.strip()
    m = re.fullmatch(r"(\d{4}-\d\d-\d\d \d\d:\d\d:\d\d)(\.\d+)?", line)
    if not m:
        return float(line)
    whole = datetime.datetime.strptime(m.group(1), "%Y-%m-%d %H:%M:%S")
    whole = whole.replace(tzinfo=datetime.timezone.utc).timestamp()
    return whole + (float(m.group(2)) if m.group(2) else 0.0)


def layout(sequence):
    """The frames folder and the times file, first found as lidar_slam's FrameSource finds it."""
    for frames, times in (("frames", ["times.txt"]),
                          ("velodyne_points/data",
                           ["velodyne_points/timestamps.txt", "oxts/timestamps.txt"])):
        if os.path.isdir(os.path.join(sequence, frames)):
            for t in times:
                if os.path.isfile(os.path.join(sequence, t)):
                    return os.path.join(sequence, frames), os.path.join(sequence, t)
            sys.exit(f"kiss_input.py: {sequence}: no times file ({', '.join(times)})")
    sys.exit(f"kiss_input.py: {sequence}: neither frames/ nor velodyne_points/data/")


def frame_number(name):
    return int(re.findall(r"\d+", name)[-1])


def bin_as_pcd(src, dst):
    data = open(src, "rb").read()
    if len(data) % 16:
        sys.exit(f"kiss_input.py: {src}: {len(data)} bytes is not a whole number of points")
    n = len(data) // 16
    header = ("VERSION 0.7\nFIELDS x y z intensity\nSIZE 4 4 4 4\nTYPE F F F F\n"
              f"COUNT 1 1 1 1\nWIDTH {n}\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS {n}\n"
              "DATA binary\n")
    with open(dst, "wb") as f:
        f.write(header.encode() + data)


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    sequence, stride, out = sys.argv[1], int(sys.argv[2]), sys.argv[3]
    if stride < 1:
        sys.exit("kiss_input.py: STRIDE must be at least 1")
    frames_dir, times_file = layout(sequence)
    names = sorted((n for n in os.listdir(frames_dir) if n.endswith((".bin", ".pcd"))),
                   key=frame_number)
    times = [seconds(l) for l in open(times_file) if l.strip()]
    if len(times) != len(names):
        sys.exit(f"kiss_input.py: {times_file}: {len(times)} times for {len(names)} frames")
    os.makedirs(os.path.join(out, "frames"), exist_ok=True)
    kept = range(0, len(names), stride)
    for k in kept:
        src = os.path.abspath(os.path.join(frames_dir, names[k]))
        stem = os.path.splitext(names[k])[0]
        dst = os.path.join(out, "frames", stem + ".pcd")
        if names[k].endswith(".pcd"):
            os.symlink(src, dst)
        else:
            bin_as_pcd(src, dst)
    with open(os.path.join(out, "times.txt"), "w") as f:
        f.writelines(f"{times[k]:.9f}\n" for k in kept)


if __name__ == "__main__":
    main()
