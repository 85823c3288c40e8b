#!/usr/bin/env python3
"""Writes the seed inputs of fuzz_velodyne_pcap, fuzz_ros2_db3 and fuzz_cdr: packets made
here to the Velodyne manuals' layout (no bytes from a real recording). Run from the repo root:
python3 tests/fuzz/corpus/make_recording_seeds.py"""
import os
import sqlite3
import struct

HERE = os.path.dirname(os.path.abspath(__file__))


def data_packet(factory, mode, start, step, usec):
    out = bytearray()
    for b in range(12):
        out += b"\xff\xee" + struct.pack("<H", (start + step * b) % 36000)
        for l in range(32):
            out += struct.pack("<HB", 0 if (b + l) % 5 == 0 else 2000 + 37 * l + b, l * 7 % 256)
    return bytes(out + struct.pack("<IBB", usec, mode, factory))


def position_packet(sentence):
    out = bytearray(512)
    out[206:206 + len(sentence)] = sentence.encode()
    return bytes(out)


def frame(payload, port):
    udp = struct.pack(">HHHH", port, port, 8 + len(payload), 0) + payload
    ip = struct.pack(">BBHHHBBH4s4s", 0x45, 0, 20 + len(udp), 0, 0, 64, 17, 0,
                     bytes([192, 168, 1, 201]), bytes([255, 255, 255, 255]))
    return b"\xff" * 6 + b"\x60\x76\x88\x00\x00\x00" + b"\x08\x00" + ip + udp


def pcap(payloads):
    out = struct.pack("<IHHiIII", 0xA1B2C3D4, 2, 4, 0, 0, 65535, 1)
    for i, (payload, port) in enumerate(payloads):
        f = frame(payload, port)
        out += struct.pack("<IIII", 1355263365, 1000 * i, len(f), len(f)) + f
    return out


def write(name, data):
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(data)


def main():
    rmc = "$GPRMC,220243,A,3708.5809,N,12139.7813,W,028.8,158.3,111212,013.8,E,D*03"
    packets = [(data_packet(0x22, 0x37, 35000 + 240 * i, 20, 1000 + 1327 * i), 2368)
               for i in range(6)]
    write("fuzz_velodyne_pcap/vlp16_cut_and_gprmc.pcap",
          pcap(packets[:3] + [(position_packet(rmc), 8308)] + packets[3:]))
    write("fuzz_velodyne_pcap/hdl32_dual.pcap",
          pcap([(data_packet(0x21, 0x39, 17900, 17, 5000 + 553 * i), 2368) for i in range(3)]))
    scan = bytearray(b"\x00\x01\x00\x00") + struct.pack("<iI", 1673400471, 5) + \
        struct.pack("<I", 9) + b"velodyne\x00" + b"\x00" * 3 + struct.pack("<I", 2)
    for i in range(2):
        scan += struct.pack("<iI", 1673400471, 1000 * i) + packets[i][0]
        scan += b"\x00" * ((4 - len(scan) % 4) % 4)  # CDR alignment counts from byte 4
    write("fuzz_cdr/velodyne_scan.cdr", bytes(scan))
    path = os.path.join(HERE, "fuzz_ros2_db3", "velodyne_scan.db3")
    if os.path.exists(path):
        os.remove(path)
    db = sqlite3.connect(path)
    db.executescript(
        "CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, type TEXT NOT NULL,"
        " serialization_format TEXT NOT NULL, offered_qos_profiles TEXT NOT NULL);"
        "CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL,"
        " timestamp INTEGER NOT NULL, data BLOB NOT NULL);")
    db.execute("INSERT INTO topics VALUES (1, '/velodyne_packets',"
               " 'velodyne_msgs/msg/VelodyneScan', 'cdr', '')")
    db.execute("INSERT INTO messages VALUES (1, 1, 1673400471000000000, ?)", (bytes(scan),))
    db.commit()
    db.close()


if __name__ == "__main__":
    main()
