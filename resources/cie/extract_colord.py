#!/usr/bin/env python3
"""Convert the CIE tables that Debian's colord-data package ships into the plain CSV files in this
folder. Run from this folder: `python3 extract_colord.py /usr/share/colord`. The output is
committed; the application never reads colord's files at run time (see PROVENANCE.md)."""
import sys, pathlib

def read_cgats(path):
    """Returns (wavelengths or None per field, rows). Wavelengths come from the header's
    SPECTRAL_START_NM / SPECTRAL_END_NM / SPECTRAL_BANDS (colord names CIE A's 1 nm fields in pm)."""
    lines = pathlib.Path(path).read_text().splitlines()
    fmt, data, mode, hdr = [], [], None, {}
    for line in lines:
        s = line.strip()
        parts = s.split()
        if mode is None and len(parts) == 2 and parts[0].startswith("SPECTRAL_"):
            hdr[parts[0]] = float(parts[1])
        if s == "BEGIN_DATA_FORMAT": mode = "fmt"; continue
        if s == "END_DATA_FORMAT": mode = None; continue
        if s == "BEGIN_DATA": mode = "data"; continue
        if s == "END_DATA": mode = None; continue
        if mode == "fmt": fmt += s.split()
        elif mode == "data" and s: data.append(s.split())
    start, end, n = hdr["SPECTRAL_START_NM"], hdr["SPECTRAL_END_NM"], int(hdr["SPECTRAL_BANDS"])
    step = (end - start) / (n - 1)
    spec = [f for f in fmt if f.startswith("SPEC_")]
    assert len(spec) == n, path
    wls = {f: round(start + i * step, 6) for i, f in enumerate(spec)}
    return [wls.get(f) for f in fmt], data

def keep(w):
    return w is not None and abs(w - round(w / 5) * 5) < 1e-6

root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "/usr/share/colord")
for name, src in [("cie1931_2deg", "cmf/CIE1931-2deg-XYZ.cmf"), ("cie1964_10deg", "cmf/CIE1964-10deg-XYZ.cmf")]:
    wls, rows = read_cgats(root / src)
    with open(f"{name}.csv", "w") as f:
        f.write("wavelength_nm,x_bar,y_bar,z_bar\n")
        for i, w in enumerate(wls):
            if keep(w): f.write(f"{int(round(w))},{rows[0][i]},{rows[1][i]},{rows[2][i]}\n")
for ill in ["D65", "D50", "A", "F2", "F11"]:
    wls, rows = read_cgats(root / f"illuminant/CIE-{ill}.sp")
    with open(f"illuminant_{ill.lower()}.csv", "w") as f:
        f.write("wavelength_nm,relative_power\n")
        for i, w in enumerate(wls):
            if keep(w): f.write(f"{int(round(w))},{rows[0][i]}\n")
wls, rows = read_cgats(root / "ref/CIE-TCS.sp")
ids = [r[0] for r in rows]
with open("cie_tcs.csv", "w") as f:
    f.write("wavelength_nm," + ",".join(ids) + "\n")
    for i, w in enumerate(wls):
        if not keep(w): continue
        w = int(round(w))
        vals = []
        for r in rows:
            v = r[i]
            # TCS15 is defined only on 380-780 nm; colord fills the rest with 0.0. Leave it blank.
            if r[0] == "TCS15" and (w < 380 or w > 780): v = ""
            vals.append(v)
        f.write(f"{w}," + ",".join(vals) + "\n")
