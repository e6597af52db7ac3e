#!/usr/bin/env python3
"""Compare hatched pictures written by ParaView, with nothing but the standard library.

    compare_images.py measure PICTURE
        prints the ink share (pixels darker than 50% grey) and the grey share (pixels
        between 25% and 75% grey, what smooth shading leaves and hatching does not)
    compare_images.py same PICTURE REFERENCE --max-differing F
        fails unless at most a share F of the pixels differ by more than 25% grey
    compare_images.py differ PICTURE REFERENCE --min-differing F
        fails unless at least a share F of the pixels differ (the comparison can fail)
    compare_images.py vector PICTURE --vector FILE.svg --vector FILE.pdf [--unchanged PNG]
        rasterizes each file at the picture's size (rsvg-convert, pdftoppm) and fails
        unless its ink (grey < 128) has an intersection over union of at least 0.9 with
        the picture's and its mean ink is within 0.02 of the picture's; with --unchanged,
        fails unless at most --max-differing of the pixels of PNG differ from PICTURE
    --min-ink/--max-ink/--max-grey check the measures of PICTURE.
"""
import argparse
import struct
import subprocess
import sys
import zlib


def read_png(path):
    """Grey levels (0..255, Rec. 601 luma) of an 8-bit RGB/RGBA/grey PNG."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("%s is not a PNG" % path)
    pos, idat, header = 8, b"", None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        chunk = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", chunk)
        elif kind == b"IDAT":
            idat += chunk
        pos += 12 + length
    width, height, depth, colour, _, _, interlace = header
    channels = {0: 1, 2: 3, 4: 2, 6: 4}.get(colour)
    if depth != 8 or channels is None or interlace:
        raise ValueError("%s: only 8-bit, non-interlaced grey/RGB(A) PNGs" % path)
    raw = zlib.decompress(idat)
    stride = width * channels
    rows, previous = [], bytearray(stride)
    for y in range(height):
        start = y * (stride + 1)
        kind, line = raw[start], bytearray(raw[start + 1:start + 1 + stride])
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b = previous[i]
            c = previous[i - channels] if i >= channels else 0
            if kind == 1:
                line[i] = (line[i] + a) & 255
            elif kind == 2:
                line[i] = (line[i] + b) & 255
            elif kind == 3:
                line[i] = (line[i] + ((a + b) >> 1)) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line)
        previous = line
    grey = []
    for line in rows:
        for x in range(width):
            px = line[x * channels:(x + 1) * channels]
            if channels >= 3:
                grey.append((299 * px[0] + 587 * px[1] + 114 * px[2]) // 1000)
            else:
                grey.append(px[0])
    return width, height, grey


def measure(grey):
    n = float(len(grey))
    ink = sum(1 for g in grey if g < 128) / n
    mid = sum(1 for g in grey if 64 <= g < 192) / n
    return ink, mid


def differing(a, b):
    if (a[0], a[1]) != (b[0], b[1]):
        raise ValueError("sizes differ: %dx%d and %dx%d" % (a[0], a[1], b[0], b[1]))
    return sum(1 for p, q in zip(a[2], b[2]) if abs(p - q) > 64) / float(len(a[2]))


def rasterize(path, width, height):
    """An SVG (rsvg-convert) or PDF (pdftoppm) rasterized at width x height, as grey."""
    png = path + ".png"
    if path.lower().endswith(".pdf"):
        # pdftoppm appends .png to the prefix it is given
        command = ["pdftoppm", "-png", "-singlefile", "-scale-to-x", str(width),
                   "-scale-to-y", str(height), path, path]
    else:
        command = ["rsvg-convert", "-w", str(width), "-h", str(height), "-o", png, path]
    subprocess.run(command, check=True)
    return read_png(png)


def vector_faithful(picture, paths):
    """Each vector file rasterized at the picture's size against the picture: ink
    (grey < 128) intersection over union >= 0.9, mean ink within 0.02."""
    failures = []
    width, height, grey = picture
    mean = 1.0 - sum(grey) / (255.0 * len(grey))
    for path in paths:
        file = rasterize(path, width, height)
        both = sum(1 for p, q in zip(grey, file[2]) if p < 128 and q < 128)
        either = sum(1 for p, q in zip(grey, file[2]) if p < 128 or q < 128)
        iou = both / float(either) if either else 1.0
        difference = abs(1.0 - sum(file[2]) / (255.0 * len(file[2])) - mean)
        print("compare_images: %s: ink IoU %.4f, mean ink difference %.4f" % (path, iou, difference))
        if iou < 0.9:
            failures.append("%s: ink IoU %.4f < 0.9" % (path, iou))
        if difference > 0.02:
            failures.append("%s: mean ink difference %.4f > 0.02" % (path, difference))
    return failures


def main(argv):
    parser = argparse.ArgumentParser()
    parser.add_argument("action", choices=["measure", "same", "differ", "vector"])
    parser.add_argument("picture")
    parser.add_argument("reference", nargs="?")
    parser.add_argument("--max-differing", type=float, default=0.01)
    parser.add_argument("--min-differing", type=float, default=0.05)
    parser.add_argument("--min-ink", type=float)
    parser.add_argument("--max-ink", type=float)
    parser.add_argument("--max-grey", type=float)
    parser.add_argument("--vector", action="append", default=[],
                        help="vector: an SVG or PDF to rasterize and compare with the picture")
    parser.add_argument("--unchanged",
                        help="vector: a screenshot after the export, which must be the picture")
    args = parser.parse_args(argv)

    picture = read_png(args.picture)
    ink, mid = measure(picture[2])
    print("compare_images: %s: %dx%d, ink %.4f, grey %.4f"
          % (args.picture, picture[0], picture[1], ink, mid))
    failures = []
    if args.min_ink is not None and ink < args.min_ink:
        failures.append("ink %.4f < %.4f" % (ink, args.min_ink))
    if args.max_ink is not None and ink > args.max_ink:
        failures.append("ink %.4f > %.4f" % (ink, args.max_ink))
    if args.max_grey is not None and mid > args.max_grey:
        failures.append("grey %.4f > %.4f (shaded, not hatched?)" % (mid, args.max_grey))
    if args.action == "vector":
        if not args.vector:
            parser.error("vector needs --vector files")
        failures += vector_faithful(picture, args.vector)
        if args.unchanged:
            share = differing(picture, read_png(args.unchanged))
            print("compare_images: %s: %.4f of the pixels differ after the export"
                  % (args.unchanged, share))
            if share > args.max_differing:
                failures.append("the view changed after the export: %.4f of the pixels differ"
                                % share)
    elif args.action != "measure":
        if not args.reference:
            parser.error("%s needs a reference picture" % args.action)
        reference = read_png(args.reference)
        share = differing(picture, reference)
        print("compare_images: %.4f of the pixels differ from %s" % (share, args.reference))
        if args.action == "same" and share > args.max_differing:
            failures.append("%.4f of the pixels differ (> %.4f)" % (share, args.max_differing))
        if args.action == "differ" and share < args.min_differing:
            failures.append("only %.4f of the pixels differ (< %.4f): the comparison cannot "
                            "tell these pictures apart" % (share, args.min_differing))
    for failure in failures:
        print("compare_images: FAILED: " + failure)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
