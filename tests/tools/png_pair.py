#!/usr/bin/env python3
"""Puts PNG pictures side by side, each with a caption bar, in one PNG:

    python3 tests/tools/png_pair.py OUT.png A.png "caption A" B.png "caption B" ...

For the before-and-after figures of the docs. Reads 8-bit RGB or RGBA PNGs
without interlacing (what nurnie render writes); needs nothing but python3."""
import struct
import sys
import zlib

# A 5x7 pixel font for the captions: digits, letters, a few signs.
FONT = {
    'A': "01110100011000111111100011000110001", 'B': "11110100011000111110100011000111110",
    'C': "01110100011000010000100001000101110", 'D': "11110100011000110001100011000111110",
    'E': "11111100001000011110100001000011111", 'F': "11111100001000011110100001000010000",
    'G': "01110100011000010111100011000101111", 'H': "10001100011000111111100011000110001",
    'I': "01110001000010000100001000010001110", 'J': "00111000100001000010000101001001100",
    'K': "10001100101010011000101001001010001", 'L': "10000100001000010000100001000011111",
    'M': "10001110111010110101100011000110001", 'N': "10001100011100110101100111000110001",
    'O': "01110100011000110001100011000101110", 'P': "11110100011000111110100001000010000",
    'Q': "01110100011000110001101011001001101", 'R': "11110100011000111110101001001010001",
    'S': "01111100001000001110000010000111110", 'T': "11111001000010000100001000010000100",
    'U': "10001100011000110001100011000101110", 'V': "10001100011000110001100010101000100",
    'W': "10001100011000110101101011010101010", 'X': "10001100010101000100010101000110001",
    'Y': "10001100010101000100001000010000100", 'Z': "11111000010001000100010001000011111",
    '0': "01110100011001110101110011000101110", '1': "00100011000010000100001000010001110",
    '2': "01110100010000100010001000100011111", '3': "11111000100010000010000011000101110",
    '4': "00010001100101010010111110001000010", '5': "11111100001111000001000011000101110",
    '6': "00110010001000011110100011000101110", '7': "11111000010001000100010000100001000",
    '8': "01110100011000101110100011000101110", '9': "01110100011000101111000010001001100",
    ' ': "0" * 35, '.': "0" * 30 + "01100", ',': "0" * 25 + "0011000100", '-': "0" * 15 + "11111" + "0" * 15,
    '=': "0" * 5 + "11111" + "0" * 5 + "11111" + "0" * 10, '(': "00010001000100001000010000010000010",
    ')': "01000001000001000010000100010001000", ':': "0000001100011000000001100011000000",
    '_': "0" * 30 + "11111", '/': "00001000010001000100010001000010000",
}


def read_png(path):
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        sys.exit(f"{path}: not a PNG")
    pos, idat, w = 8, b"", 0
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
            if depth != 8 or colour not in (2, 6) or interlace:
                sys.exit(f"{path}: only 8-bit RGB or RGBA PNGs without interlacing")
            bpp = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw, stride = zlib.decompress(idat), w * bpp
    rows, prev = [], bytearray(stride)
    for y in range(h):
        ft, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b, c = prev[i], prev[i - bpp] if i >= bpp else 0
            if ft == 1: line[i] = (line[i] + a) & 255
            elif ft == 2: line[i] = (line[i] + b) & 255
            elif ft == 3: line[i] = (line[i] + (a + b) // 2) & 255
            elif ft == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line) if bpp == 3 else bytes(v for k, v in enumerate(line) if k % 4 != 3))
        prev = line
    return w, h, rows


def caption_rows(text, width, scale=3):
    bar_h = 7 * scale + 2 * 8
    rows = [bytearray(b"\xff" * (width * 3)) for _ in range(bar_h)]
    x = 10
    for ch in text.upper():
        glyph = FONT.get(ch, FONT[' '])
        for gy in range(7):
            for gx in range(5):
                if glyph[gy * 5 + gx] == "1":
                    for sy in range(scale):
                        for sx in range(scale):
                            px = x + gx * scale + sx
                            if px < width:
                                rows[8 + gy * scale + sy][px * 3:px * 3 + 3] = b"\x20\x20\x20"
        x += 6 * scale
    return rows


def write_png(path, w, rows):
    raw = b"".join(b"\x00" + bytes(r) for r in rows)
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xffffffff)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, len(rows), 8, 2, 0, 0, 0))
                + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def main(argv):
    if len(argv) < 4 or len(argv) % 2:
        sys.exit(__doc__)
    pics = [(read_png(argv[i]), argv[i + 1]) for i in range(2, len(argv), 2)]
    height = max(p[1] for p, _ in pics)
    gap = 12
    width = sum(p[0] for p, _ in pics) + gap * (len(pics) - 1)
    cols = []
    for (w, h, rows), text in pics:
        cap = caption_rows(text, w)
        body = [bytearray(r) for r in rows] + [bytearray(b"\xff" * (w * 3)) for _ in range(height - h)]
        cols.append((w, cap + body))
    out = []
    for y in range(len(cols[0][1])):
        line = bytearray()
        for k, (w, rows) in enumerate(cols):
            if k: line += b"\xff" * (gap * 3)
            line += rows[y]
        out.append(line)
    write_png(argv[1], width, out)


if __name__ == "__main__":
    main(sys.argv)
