#!/usr/bin/env python3
"""Checks that a PNG screenshot is not blank: decodes it with the standard library (zlib) and
requires enough non-background pixels and several distinct colours.
Usage: png_not_blank.py SHOT.png [min_fraction_non_white] [min_colours]"""
import struct
import sys
import zlib


def decode(path):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise SystemExit(f"{path}: not a PNG")
    pos, idat, width = 8, b"", None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        pos += 12 + length
        if kind == b"IHDR":
            width, height, depth, ctype, _, _, interlace = struct.unpack(">IIBBBBB", body)
            if depth != 8 or ctype not in (2, 6) or interlace:
                raise SystemExit(f"{path}: unsupported PNG (depth {depth}, colour type {ctype})")
            bpp = 3 if ctype == 2 else 4
        elif kind == b"IDAT":
            idat += body
        elif kind == b"IEND":
            break
    raw = zlib.decompress(idat)
    stride = width * bpp
    rows, prev = [], bytearray(stride)
    for y in range(height):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                pred = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                line[i] = (line[i] + pred) & 255
        rows.append(bytes(line))
        prev = line
    return width, height, bpp, rows


def main():
    path = sys.argv[1]
    min_fraction = float(sys.argv[2]) if len(sys.argv) > 2 else 0.05
    min_colours = int(sys.argv[3]) if len(sys.argv) > 3 else 8
    width, height, bpp, rows = decode(path)
    non_white, colours = 0, set()
    for line in rows:
        for x in range(0, width * bpp, bpp):
            rgb = line[x:x + 3]
            if rgb != b"\xff\xff\xff":
                non_white += 1
            if len(colours) < 10000:
                colours.add(bytes(rgb))
    fraction = non_white / float(width * height)
    print(f"{path}: {width}x{height}, {fraction:.3f} non-white, {len(colours)} colours")
    if fraction < min_fraction or len(colours) < min_colours:
        raise SystemExit(f"{path}: looks blank (need >= {min_fraction} non-white and >= {min_colours} colours)")


if __name__ == "__main__":
    main()
