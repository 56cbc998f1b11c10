#!/usr/bin/env python3
"""Write the seed corpus of tests/fuzz/fuzz_proto.c into tests/fuzz/corpus/proto.

Structured seeds (byte 0 even): records [type][len][payload] of every
request with valid and boundary payloads; raw seeds (byte 0 odd): wire
frames (COBS + CRC-16/CCITT-FALSE + 0x00) as the UART would carry them.
Run once; the output is committed (docs/PROTOCOL.md, "Fuzzing")."""
import os
import struct
import sys

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus", "proto")


def crc16(b):
    c = 0xFFFF
    for x in b:
        c ^= x << 8
        for _ in range(8):
            c = ((c << 1) ^ 0x1021) & 0xFFFF if c & 0x8000 else (c << 1) & 0xFFFF
    return c


def cobs(b):
    out, block = bytearray(), bytearray()
    for x in b:
        if x == 0:
            out += bytes([len(block) + 1]) + block
            block = bytearray()
        else:
            block.append(x)
            if len(block) == 254:
                out += bytes([255]) + block
                block = bytearray()
    out += bytes([len(block) + 1]) + block
    return bytes(out)


def frame(t, seq, p=b""):
    raw = bytes([t]) + struct.pack("<H", seq) + p
    return cobs(raw + struct.pack("<H", crc16(raw))) + b"\x00"


f32 = lambda *v: struct.pack("<%df" % len(v), *v)
# every angle in deg (protocol 2)
REQ = {
    "hello": (0x10, b""),
    "text": (0x11, b""),
    "stats": (0x12, b""),
    "reset": (0x13, b""),
    "mode_ic": (0x14, b"\x00"),
    "mode_op": (0x14, b"\x01"),
    "mode_hold": (0x14, b"\x02"),
    "inputs": (0x15, b""),
    "op_coll": (0x16, b"\x02" + f32(9.0)),
    "op_speed": (0x16, b"\x00" + f32(40.0)),
    "op_bad": (0x16, b"\x01" + f32(1e9)),
    "harm": (0x17, b"\x00\x04" + f32(1.0, 17.0)),
    "ext": (0x18, f32(0.5, -0.5, 0.0, 1.0)),
    "pinfo": (0x19, b"\x00"),
    "pget": (0x1A, b"\x03"),
    "pset_zeta": (0x1B, b"\x03" + f32(0.01)),
    "pset_rpm": (0x1B, b"\x00" + f32(1000.0)),
    "pset_steps": (0x1B, b"\x01" + f32(120.0)),
    "pset_scen": (0x1B, b"\x02" + f32(3.0)),
    "pset_dec": (0x1B, b"\x0d" + f32(3.0)),
    "catalog": (0x1C, b"\x00"),
    "catalog_mid": (0x1C, b"\x20"),
    "tel_f32": (0x1D, b"\x00" + struct.pack("<H", 1) + bytes([4, 0, 40, 37, 45])),
    "tel_i16": (0x1D, b"\x01" + struct.pack("<H", 2) + bytes([32]) + bytes(range(32))),
    "snap": (0x1E, b"\x02" + struct.pack("<H", 10)),
    "lock_on": (0x1F, b"\x01\x02"),
    "lock_off": (0x1F, b"\x00\x02"),
    "pitch_cmd": (0x20, struct.pack("<I", 3) + f32(0.5, 0.0, 0.0, -0.5)),
}


def rec(t, p):
    return bytes([t, len(p)]) + p


def main():
    os.makedirs(OUT, exist_ok=True)
    seeds = {}
    for name, (t, p) in REQ.items():
        seeds["s_" + name] = b"\x00" + rec(t, p)
    # sequences that reach deeper states
    seq = lambda *names: b"".join(rec(*REQ[n]) for n in names)
    seeds["s_run_telemetry"] = b"\x06" + seq("tel_f32", "mode_op", "stats", "snap", "inputs")
    seeds["s_run_lockstep"] = b"\x02" + seq("tel_i16", "lock_on", "mode_op", "pitch_cmd", "stats",
                                            "lock_off")
    seeds["s_ic_params"] = b"\x00" + seq("mode_ic", "pset_zeta", "pset_rpm", "pset_steps", "pinfo",
                                         "pset_scen", "mode_op")
    seeds["s_corrupt"] = b"\x08" + seq("hello", "op_coll", "stats")
    # raw wire bytes
    seeds["r_hello"] = b"\x01" + frame(0x10, 1)
    seeds["r_two"] = b"\x01" + frame(0x12, 2) + frame(*(lambda t, p: (t, 3, p))(*REQ["op_coll"]))
    seeds["r_garbage"] = b"\x01" + b"\n\x13\x37\xff\x00" + frame(0x10, 4) + b"\x00\x00"
    seeds["r_long"] = b"\x03" + frame(0x1D, 5, REQ["tel_i16"][1]) + frame(0x14, 6, b"\x01")
    for name, data in seeds.items():
        with open(os.path.join(OUT, name), "wb") as f:
            f.write(data)
    print("%d seeds in %s" % (len(seeds), OUT))


if __name__ == "__main__":
    sys.exit(main())
