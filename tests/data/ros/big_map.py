"""Writes big.pgm, big.png and their map_server YAML files (big.yaml, bigpng.yaml, bigrot.yaml
with origin yaw 0.3) into the current folder: a 4,000 x 4,000 map at 5 cm with an unknown border,
400 random racks and 20,000 isolated occupied pixels (seed 1), for timing import-ros:

    python3 tests/data/ros/big_map.py && time slimepath import-ros --yaml big.yaml \
        --start 10,10 --goal 150,150 --out big.ron
"""
import random
import struct
import zlib

random.seed(1)
W = H = 4000
img = bytearray([254]) * (W * H)
for y in range(H):
    for x in list(range(0, 100)) + list(range(W - 100, W)):
        img[y * W + x] = 205
for x in range(W):
    for y in list(range(0, 100)) + list(range(H - 100, H)):
        img[y * W + x] = 205
for _ in range(400):
    x0 = random.randrange(150, W - 400)
    y0 = random.randrange(150, H - 200)
    w = random.randrange(20, 300)
    h = random.randrange(10, 60)
    for y in range(y0, y0 + h):
        img[y * W + x0:y * W + x0 + w] = bytes([0]) * w
for _ in range(20000):
    img[random.randrange(W * H)] = 0
open("big.pgm", "wb").write(b"P5\n4000 4000\n255\n" + bytes(img))
raw = b"".join(b"\x00" + bytes(img[y * W:(y + 1) * W]) for y in range(H))


def chunk(kind, body):
    return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)


open("big.png", "wb").write(
    b"\x89PNG\r\n\x1a\n"
    + chunk(b"IHDR", struct.pack(">IIBBBBB", W, H, 8, 0, 0, 0, 0))
    + chunk(b"IDAT", zlib.compress(raw, 6))
    + chunk(b"IEND", b"")
)
meta = "resolution: 0.05\norigin: [0.0, 0.0, {yaw}]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n"
open("big.yaml", "w").write("image: big.pgm\n" + meta.format(yaw=0.0))
open("bigpng.yaml", "w").write("image: big.png\n" + meta.format(yaw=0.0))
open("bigrot.yaml", "w").write("image: big.pgm\n" + meta.format(yaw=0.3))
