#!/usr/bin/env python3
"""Writes the fuzz targets' seed corpora (tests/fuzz/corpus/, committed) from real files.

    tests/fuzz/make-corpus.py SKINSCREEN_CLI

measurements: the test data's CGATS, i1Profiler, ArgyllCMS and CSV files, the virtual lab's.
json: the reference device, two skins, the default machine profile, a small tattoo job, a
      project and a checkpoint, each behind the byte that picks its reader (fuzz_json.cpp).
grbl: replies of GRBL 1.1 as the studio meets them, and a job's G-code.
image: small real PNG, BMP, TGA, TIFF and PSD files behind the byte that picks their suffix.
"""
import json, os, shutil, struct, subprocess, sys, tempfile, zlib

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(os.path.dirname(here))
cli = sys.argv[1]
corpus = os.path.join(here, "corpus")
shutil.rmtree(corpus, ignore_errors=True)
for t in ("measurements", "json", "grbl", "image"):
    os.makedirs(os.path.join(corpus, t))


def put(target, name, data):
    with open(os.path.join(corpus, target, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode("utf-8"))


def read(path):
    with open(path, "rb") as f:
        return f.read()


for p in ("tests/data/tcs_argyll.ti3", "tests/data/tcs_i1profiler.txt", "tests/data/ciede2000_sharma.csv",
          "resources/virtual-lab/primaries.txt", "resources/virtual-lab/skin-monk-05.txt"):
    put("measurements", os.path.basename(p), read(os.path.join(root, p)))

with tempfile.TemporaryDirectory() as tmp:
    job = os.path.join(tmp, "small.job.json")
    subprocess.run([cli, "gcode", os.path.join(root, "resources/samples/fish.svg"), "--width-mm", "5", "-o", job],
                   check=True, capture_output=True)
    project = os.path.join(tmp, "small.skinscreen")
    subprocess.run([cli, "project", "new", os.path.join(root, "resources/samples/fish.svg"), "-o", project],
                   check=True, capture_output=True)
    profile = subprocess.run([cli, "machine-profile"], check=True, capture_output=True).stdout
    put("json", "device.json", b"\x00" + read(os.path.join(root, "resources/devices/reference-cmyk.json")))
    put("json", "substrate-monk-05.json", b"\x01" + read(os.path.join(root, "resources/substrates/monk-05.json")))
    put("json", "substrate-white.json", b"\x01" + read(os.path.join(root, "resources/substrates/white-silicone.json")))
    put("json", "machine-profile.json", b"\x02" + profile)
    put("json", "small.job.json", b"\x03" + read(job))
    put("json", "small.skinscreen", b"\x04" + read(project))
    put("json", "checkpoint.json", b"\x05" + json.dumps({
        "format": "skinscreen.checkpoint", "version": 1, "ink": 1, "acknowledged": 120, "executed": 118, "sent": 130,
        "position": [12.5, 8.25, 1.7], "position_exact": False, "position_age_s": 0.2,
        "may_have_continued": False, "gun_on": True, "reason": "ALARM:1", "design_sha1": "00"}).encode())
    gcode = json.load(open(job))["inks"][0]["gcode"][:200]
    put("grbl", "job.gcode", "\n".join(gcode) + "\n")

put("grbl", "session.txt", "\r\n".join([
    "Grbl 1.1h ['$' for help]", "[MSG:'$H'|'$X' to unlock]", "ok", "error:22", "ALARM:1", "ALARM:3",
    "<Idle|MPos:0.000,0.000,0.000|FS:0,0|WCO:0.000,0.000,0.000>",
    "<Run|MPos:12.500,8.250,1.700|FS:300,600|Ov:100,100,100>",
    "<Hold:0|WPos:1.000,2.000,3.000|Bf:15,128|Pn:XZ>", "<Alarm|MPos:0.000,0.000,-1.000|FS:0,0|Pn:P>",
    "<Check|MPos:0.000,0.000,0.000|FS:0,0>", "[GC:G0 G54 G17 G21 G90 G94 M5 M9 T0 F0 S0]",
    "[PRB:10.000,20.000,-1.250:1]", "[OPT:V,15,128]", "[VER:1.1h.20190830:]", "$130=300.000", "$20=1",
    "[echo:G1X1]", "ok", ""]))

def png_chunk(kind, payload):
    return struct.pack(">I", len(payload)) + kind + payload + struct.pack(">I", zlib.crc32(kind + payload) & 0xFFFFFFFF)

rows = b"".join(b"\x00" + bytes([x * 16, y * 16, 128]) * 1 for y in range(8) for x in range(8))
rgb = b"".join(b"\x00" + b"".join(bytes([x * 32, y * 32, 96]) for x in range(8)) for y in range(8))
png = b"\x89PNG\r\n\x1a\n" + png_chunk(b"IHDR", struct.pack(">IIBBBBB", 8, 8, 8, 2, 0, 0, 0)) + \
      png_chunk(b"IDAT", zlib.compress(rgb)) + png_chunk(b"IEND", b"")
put("image", "small.png", b"\x00" + png)
pixels = b"".join(bytes([96, y * 32, x * 32]) for y in range(8) for x in range(8))  # BGR
bmp = b"BM" + struct.pack("<IHHI", 54 + len(pixels), 0, 0, 54) + struct.pack("<IiiHHIIiiII", 40, 8, 8, 1, 24, 0, len(pixels), 2835, 2835, 0, 0) + pixels
put("image", "small.bmp", b"\x05" + bmp)
tga = struct.pack("<BBBHHBHHHHBB", 0, 0, 2, 0, 0, 0, 0, 0, 8, 8, 24, 0) + pixels
put("image", "small.tga", b"\x06" + tga)
strip = b"".join(bytes([x * 32, y * 32, 96]) for y in range(8) for x in range(8))
entries = [(256, 3, 1, 8), (257, 3, 1, 8), (258, 3, 3, 0), (259, 3, 1, 1), (262, 3, 1, 2), (273, 4, 1, 0),
           (277, 3, 1, 3), (278, 3, 1, 8), (279, 4, 1, len(strip))]
ifd_at = 8
ifd_len = 2 + len(entries) * 12 + 4
bps_at = ifd_at + ifd_len
data_at = bps_at + 6
ifd = struct.pack("<H", len(entries))
for tag, typ, count, value in entries:
    if tag == 258: value = bps_at
    if tag == 273: value = data_at
    ifd += struct.pack("<HHII", tag, typ, count, value) if typ == 4 or count > 1 else struct.pack("<HHIHH", tag, typ, count, value, 0)
ifd += struct.pack("<I", 0)
tif = b"II*\x00" + struct.pack("<I", ifd_at) + ifd + struct.pack("<HHH", 8, 8, 8) + strip
put("image", "small.tif", b"\x02" + tif)
psd = b"8BPS" + struct.pack(">H6xHIIHH", 1, 3, 8, 8, 8, 3) + struct.pack(">III", 0, 0, 0) + struct.pack(">H", 0) + \
      b"".join(bytes([c * 80] * 64) for c in range(3))
put("image", "small.psd", b"\x03" + psd)
for name in ("truncated.png", "huge-dimensions.png", "deflate-bomb.tif", "rle-bomb.psd"):
    put("image", name, bytes([{"png": 0, "tif": 2, "psd": 3}[name.rsplit(".", 1)[1]]]) + read(os.path.join(root, "tests/data/bad", name)))
print("corpus written to", corpus)
