#!/usr/bin/env python3
"""Checks a fetrans HTML report: its structure, then (unless --no-browser) how it renders in
headless Chromium. The page writes its own status on <body>: data-status ("rendered" once the
player or the chart is drawn; for the player opened as #selftest, once it has played a few
frames, paused and been scrubbed to the last frame), data-errors (uncaught errors and console.error calls) and, for the
player, data-inked-pixels (canvas pixels that differ from the background). The screenshot must
show coloured pixels (the markers). Exits 77 (a CTest skip) when no Chromium is installed.

usage: check_report.py --kind transfer|evaluation [--no-browser] [--screenshot OUT.png] REPORT.html
"""
import argparse
import base64
import json
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import zlib

SKIP = 77


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def page_data(html):
    match = re.search(r'<script type="application/json" id="fetrans-data">(.*?)</script>', html, re.S)
    if not match:
        fail("no fetrans-data script in the page")
    return json.loads(match.group(1))


def clip_values(clip):
    """A clip's values (None for gaps), decoded as the page decodes them."""
    encoded = clip["values"]
    if encoded["encoding"] != "int16-base64":
        fail("unknown encoding " + encoded["encoding"])
    raw = base64.b64decode(encoded["data"])
    words = struct.unpack("<%dh" % (len(raw) // 2), raw)
    origin, quantum, columns = encoded["origin"], encoded["quantum"], len(encoded["origin"])
    return [None if k == -32768 else origin[i % columns] + quantum * k for i, k in enumerate(words)]


def check_structure(html, kind):
    if "http" in html or "src=" in html or "<link" in html:
        fail("the page refers to something outside itself (http, src= or <link)")
    data = page_data(html)
    if kind == "transfer":
        frames, markers, dims = data["frames"], len(data["markers"]), data["dims"]
        if len(data["clips"]) < 2:
            fail("expected the input and the output clips, got %d" % len(data["clips"]))
        for clip in data["clips"]:
            values = clip_values(clip)
            if len(values) != frames * markers * dims:
                fail("clip %s has %d values, expected %d" % (clip["name"], len(values), frames * markers * dims))
            if len(clip["values"]["origin"]) != markers * dims:
                fail("clip %s has %d origins, expected %d" % (clip["name"], len(clip["values"]["origin"]), markers * dims))
        if len(data["error"]) != frames:
            fail("the error curve has %d values, expected %d" % (len(data["error"]), frames))
        if not data["links"]:
            fail("no wireframe links")
    else:
        for table in ('id="table-1"', 'id="bar-chart"', 'id="configuration"'):
            if table not in html:
                fail("no element with " + table)
        bars = html.count('<rect class="bar"')
        expected = len(data["models"]) * (len(data["splits"]) + 1)
        if bars != expected:
            fail("%d bars in the chart, expected %d" % (bars, expected))
    print("structure: ok")


def find_chromium():
    for name in (os.environ.get("FETRANS_CHROMIUM"), "chromium", "chromium-browser", "google-chrome", "chrome"):
        if name and shutil.which(name):
            return shutil.which(name)
    return None


def run_chromium(chromium, profile, args):
    command = [chromium, "--headless", "--disable-gpu", "--no-sandbox", "--no-first-run",
               "--disable-extensions", "--disable-background-networking", "--hide-scrollbars",
               "--user-data-dir=" + profile, "--window-size=1280,1100", "--virtual-time-budget=8000"] + args
    result = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=150)
    return result.stdout.decode("utf-8", "replace"), result.stderr.decode("utf-8", "replace")


def png_pixels(path):
    """(width, height, rows of RGB(A) bytes) of an 8-bit RGB or RGBA PNG."""
    with open(path, "rb") as f:
        blob = f.read()
    if blob[:8] != b"\x89PNG\r\n\x1a\n":
        fail(path + " is not a PNG")
    at, idat, header = 8, b"", None
    while at < len(blob):
        length, kind = struct.unpack(">I4s", blob[at:at + 8])
        chunk = blob[at + 8:at + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", chunk)
        elif kind == b"IDAT":
            idat += chunk
        at += 12 + length
    width, height, depth, colour = header[:4]
    if depth != 8 or colour not in (2, 6):
        fail("unexpected PNG format (bit depth %d, colour type %d)" % (depth, colour))
    channels = 3 if colour == 2 else 4
    raw, stride, rows, previous = zlib.decompress(idat), width * channels, [], bytearray(width * channels)
    for y in range(height):
        start = y * (stride + 1)
        kind, row = raw[start], bytearray(raw[start + 1:start + 1 + stride])
        for i in range(stride):
            left = row[i - channels] if i >= channels else 0
            up = previous[i]
            corner = previous[i - channels] if i >= channels else 0
            if kind == 1:
                row[i] = (row[i] + left) & 255
            elif kind == 2:
                row[i] = (row[i] + up) & 255
            elif kind == 3:
                row[i] = (row[i] + (left + up) // 2) & 255
            elif kind == 4:
                p = left + up - corner
                pa, pb, pc = abs(p - left), abs(p - up), abs(p - corner)
                row[i] = (row[i] + (left if pa <= pb and pa <= pc else up if pb <= pc else corner)) & 255
        rows.append(row)
        previous = row
    return width, height, channels, rows


def coloured_pixels(path):
    """Pixels whose channels differ by more than 60: the markers and bars, not text or rules."""
    width, height, channels, rows = png_pixels(path)
    count = 0
    for row in rows:
        for x in range(0, width * channels, channels):
            r, g, b = row[x], row[x + 1], row[x + 2]
            if max(r, g, b) - min(r, g, b) > 60:
                count += 1
    return count


def check_in_browser(path, kind, screenshot):
    chromium = find_chromium()
    if not chromium:
        print("SKIP: no Chromium found (apt-get install chromium, or set FETRANS_CHROMIUM)")
        sys.exit(SKIP)
    url = "file://" + os.path.abspath(path) + ("#selftest" if kind == "transfer" else "")
    with tempfile.TemporaryDirectory() as profile:
        dom, log = run_chromium(chromium, profile, ["--dump-dom", url])
        body = re.search(r"<body([^>]*)>", dom)
        if not body:
            fail("Chromium returned no DOM; its log:\n" + log[-3000:])
        attributes = dict(re.findall(r'data-([a-z-]+)="([^"]*)"', body.group(1)))
        print("page status:", attributes)
        errors = re.search(r'<pre id="fetrans-errors"[^>]*>(.*?)</pre>', dom, re.S)
        if attributes.get("errors") != "0":
            fail("the page logged errors: " + (errors.group(1) if errors else "?"))
        if attributes.get("status") != "rendered":
            fail("the page did not finish rendering (status %s)" % attributes.get("status"))
        if kind == "transfer":
            if int(attributes.get("inked-pixels", "0")) < 100:
                fail("the player's canvas is blank (%s inked pixels)" % attributes.get("inked-pixels"))
            if int(attributes.get("frames-drawn", "0")) < 12 or attributes.get("seek") != "ok":
                fail("the player did not play and seek (%s frames drawn, seek %s)"
                     % (attributes.get("frames-drawn"), attributes.get("seek")))
        elif int(attributes.get("bars", "0")) < 1:
            fail("the chart has no bars")
        shot = screenshot or os.path.join(profile, "screenshot.png")
        run_chromium(chromium, profile, ["--screenshot=" + shot, url])
        if not os.path.exists(shot):
            fail("Chromium wrote no screenshot")
        coloured = coloured_pixels(shot)
        print("screenshot: %s, %d coloured pixels" % (shot, coloured))
        if coloured < 100:
            fail("the screenshot shows nothing drawn (%d coloured pixels)" % coloured)
    print("browser: ok")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--kind", choices=("transfer", "evaluation"), required=True)
    parser.add_argument("--no-browser", action="store_true", help="check the structure only")
    parser.add_argument("--screenshot", help="keep the screenshot here")
    parser.add_argument("report")
    args = parser.parse_args()
    with open(args.report, encoding="utf-8") as f:
        html = f.read()
    check_structure(html, args.kind)
    if not args.no_browser:
        check_in_browser(args.report, args.kind, args.screenshot)


if __name__ == "__main__":
    main()
