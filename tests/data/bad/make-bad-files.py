#!/usr/bin/env python3
"""Writes the bad-input corpus of tests/data/bad/ (committed; rerun to regenerate).

    tests/data/bad/make-bad-files.py SKINSCREEN_CLI

Each file is something the studio meets in the wild: truncated, a wrong grid, NaN, huge claimed
dimensions, decompression bombs, a JSON whose arrays claim gigabytes, wrong text encodings, a job
edited to move out of the bed. The test Cli.EveryBadFileIsRefusedWithItsNameAndNothingIsWritten
(tests/integration/cli_test.cpp) runs each through the command that reads it (bad-files.txt).
"""
import json, os, struct, subprocess, sys, tempfile, zlib

here = os.path.dirname(os.path.abspath(__file__))
data = os.path.dirname(here)
root = os.path.dirname(os.path.dirname(data))
cli = sys.argv[1]


def write(name, content):
    mode = "wb" if isinstance(content, (bytes, bytearray)) else "w"
    with open(os.path.join(here, name), mode, **({} if mode == "wb" else {"encoding": "utf-8", "newline": "\n"})) as f:
        f.write(content)


def png_chunk(kind, payload):
    return struct.pack(">I", len(payload)) + kind + payload + struct.pack(">I", zlib.crc32(kind + payload) & 0xFFFFFFFF)


def png(width, height, idat):
    ihdr = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + png_chunk(b"IHDR", ihdr) + png_chunk(b"IDAT", idat) + png_chunk(b"IEND", b"")


# Images ------------------------------------------------------------------------------------------
small = png(16, 16, zlib.compress(b"".join(b"\x00" + b"\x80\x40\x20" * 16 for _ in range(16))))
write("truncated.png", small[: len(small) // 2])
# 200 000 x 200 000 pixels claimed by a valid header, with a few bytes of data.
write("huge-dimensions.png", png(200000, 200000, zlib.compress(b"\x00" * 1024)))
write("not-an-image.png", "This is a text file someone renamed to .png.\n")
write("empty.png", b"")

# A deflate bomb in TIFF: 20 000 x 20 000 RGB (1.2 GB decoded) whose 200 strips all point at the
# same 12 KB of compressed zeros (file about 14 KB).
def tiff_bomb(width, height, rows_per_strip):
    strip = zlib.compress(b"\x00" * (width * 3 * rows_per_strip), 9)
    strips = (height + rows_per_strip - 1) // rows_per_strip
    entries = []
    header = b"II*\x00" + struct.pack("<I", 8)
    n_entries = 11
    ifd_size = 2 + n_entries * 12 + 4
    offsets_at = 8 + ifd_size
    counts_at = offsets_at + 4 * strips
    bps_at = counts_at + 4 * strips
    data_at = bps_at + 6
    def entry(tag, typ, count, value):
        return struct.pack("<HHII", tag, typ, count, value)
    entries += [entry(256, 4, 1, width), entry(257, 4, 1, height), entry(258, 3, 3, bps_at),
                entry(259, 3, 1, 8), entry(262, 3, 1, 2), entry(273, 4, strips, offsets_at),
                entry(277, 3, 1, 3), entry(278, 4, 1, rows_per_strip), entry(279, 4, strips, counts_at),
                entry(284, 3, 1, 1), entry(339, 3, 1, 1)]
    ifd = struct.pack("<H", n_entries) + b"".join(entries) + struct.pack("<I", 0)
    body = struct.pack("<" + "I" * strips, *([data_at] * strips)) + struct.pack("<" + "I" * strips, *([len(strip)] * strips))
    return header + ifd + body + struct.pack("<HHH", 8, 8, 8) + strip

write("deflate-bomb.tif", tiff_bomb(20000, 20000, 100))

# A PSD claiming 30 000 x 30 000 x 3 channels, RLE (PackBits) with tiny runs.
def psd_bomb(width, height):
    head = b"8BPS" + struct.pack(">H6xHIIHH", 1, 3, height, width, 8, 3)
    sections = struct.pack(">I", 0) + struct.pack(">I", 0) + struct.pack(">I", 0)
    row = bytes([0x81, 0x00]) * (width // 128)  # each pair: 128 zero bytes
    counts = struct.pack(">" + "H" * (3 * 4), *([len(row)] * 12))  # only 4 rows' counts given
    return head + sections + struct.pack(">H", 1) + counts + row * 4

write("rle-bomb.psd", psd_bomb(30000, 30000))
# claims-3gb.psd is not written here: it is fuzz_image's find (tests/fuzz/regressions/image/
# psd-section-claims-gigabytes-1 without its first byte), a PSD whose colour-mode section claims
# 3 GB, which OpenImageIO 2.4 allocated.

# Measurements ------------------------------------------------------------------------------------
with open(os.path.join(data, "tcs_i1profiler.txt"), encoding="utf-8") as f:
    cgats = f.read()
write("wrong-grid.txt", cgats.replace("NUMBER_OF_SETS\t3", "NUMBER_OF_SETS\t7"))
lines = cgats.split("\n")
write("nan-spectrum.txt", "\n".join(l.replace("0.3600\t0.3600", "nan\tnan", 1) if l.startswith("TCS13") else l for l in lines))
write("missing-columns.txt", "\n".join(l.rsplit("\t", 5)[0] if l.startswith(("white", "TCS")) else l for l in lines))
write("utf16.txt", "\ufeff".encode("utf-16-le") + cgats.encode("utf-16-le"))
write("latin1.txt", cgats.replace('white\t"white patch"', 'blanc-cassé\t"blanc cassé"').encode("cp1252"))
write("utf16-without-mark.txt", cgats.encode("utf-16-le"))
write("truncated.txt", cgats[: len(cgats) // 2])
write("nan-lab.csv", "L1,a1,b1,L2,a2,b2\n50,0,0,50,nan,0\n")

# Device, substrate, project and job JSON -----------------------------------------------------------
with open(os.path.join(root, "resources", "devices", "reference-cmyk.json"), encoding="utf-8") as f:
    device = json.load(f)
with open(os.path.join(root, "resources", "substrates", "monk-05.json"), encoding="utf-8") as f:
    substrate = json.load(f)
text = json.dumps(device, indent=1)
write("truncated-device.json", text[: len(text) // 2])
d = json.loads(text)
d["inks"][0]["K"][3] = -1.0
write("negative-k-device.json", json.dumps(d, indent=1))
# A number beyond a double (found by fuzz_json: it terminated the program).
write("huge-number-device.json", text.replace(json.dumps(device["inks"][0]["K"][0]), "0.25E0208465", 1))
write("nan-device.json", text.replace(json.dumps(device["inks"][1]["S"][2]), "NaN", 1))
s = json.loads(json.dumps(substrate))
s["K"] = s["K"][:20]
write("short-spectrum-substrate.json", json.dumps(s, indent=1))
write("utf16-substrate.json", json.dumps(substrate, indent=1).encode("utf-16"))

with tempfile.TemporaryDirectory() as tmp:
    job_path = os.path.join(tmp, "fish.job.json")
    subprocess.run([cli, "gcode", os.path.join(root, "resources", "samples", "fish.svg"), "--width-mm", "20",
                    "-o", job_path], check=True, capture_output=True)
    with open(job_path, encoding="utf-8") as f:
        job = json.load(f)
    project_path = os.path.join(tmp, "fish.skinscreen")
    subprocess.run([cli, "project", "new", os.path.join(root, "resources", "samples", "fish.svg"), "-o", project_path],
                   check=True, capture_output=True)
    with open(project_path, encoding="utf-8") as f:
        project = f.read()

jtext = json.dumps(job, indent=1)
write("truncated.job.json", jtext[: len(jtext) // 2])
j = json.loads(jtext)
j["design"]["columns"] = 2000000000
j["design"]["rows"] = 2000000000
write("huge-grid.job.json", json.dumps(j, indent=1))
# Out of the bed: one tattooing move of the first ink sent 900 mm to the right.
j = json.loads(jtext)
lines = j["inks"][0]["gcode"]
for i, l in enumerate(lines):
    if l.startswith("X") and "F" in l:
        lines[i] = "X900.000 " + " ".join(l.split(" ")[1:])
        break
write("out-of-bed.job.json", json.dumps(j, indent=1))
write("truncated.skinscreen", project[: len(project) // 2])
# A project whose embedded design is cut short (its SHA-1 no longer matches), and one whose
# placement is NaN.
p = json.loads(project)
p["design"]["data_base64"] = p["design"]["data_base64"][:64]
write("short-design.skinscreen", json.dumps(p, indent=1))
write("nan-placement.skinscreen", project.replace('"placement": {', '"placement": {"width_mm": NaN, "x": ', 1))
write("future.skinscreen", project.replace('"version": 1', '"version": 99', 1))
print("wrote", len([n for n in os.listdir(here) if not n.endswith((".py", ".md"))]), "files to", here)
