# What the console's scene panel shows, from a raw 8-bit RGB screenshot on stdin.
#
#   overlay_pixels.py count W H X0 X1 Y0 Y1
#     Pixels of the analysis overlay in the rectangle [X0,X1) x [Y0,Y1):
#     prints "TEAL RED".
#   overlay_pixels.py cell W H X0 X1 Y0 Y1 IMG_W IMG_H ROWS COLS ROW COL
#     Finds the one capture image shown in the rectangle (IMG_W x IMG_H pixels,
#     a ROWS x COLS grid) and prints the screen point of cell (ROW, COL)'s
#     centre and the image's screen rectangle: "X Y LEFT TOP WIDTH HEIGHT",
#     or "0 0 0 0 0 0" when no image of that aspect is found.
#   overlay_pixels.py tag W H X0 X1 Y0 Y1
#     The robot's marker in the topmost image of the rectangle (the tracking
#     panel's nadir camera frame): prints "X Y N", the centroid of its N white
#     pixels, or "0 0 0" when there is no image or no marker in it.
#   overlay_pixels.py heading W H X0 X1 Y0 Y1
#     Pixels of the robot's heading arrows (ui/robot_direction.h and the
#     nadir frame's arrow, both (255, 210, 0)) in the rectangle: prints "N".
#   overlay_pixels.py green W H X0 X1 Y0 Y1
#     Where the console's green text is (the mission list's "completed"):
#     prints "X Y N", the centroid of N such pixels, or "0 0 0".
#
# Colours, sampled from screenshots of the console (gui-artifacts/*.png):
# - teal: the largest traversable region, the image tinted 35 % toward
#   (0, 200, 200) (engine/analysis/site_overlay.cpp), e.g. (82, 152, 115) and
#   (79, 131, 115); acceptable cells tint toward green (60, 200, 60) and keep
#   blue below red; ImGui's blue widgets, e.g. (66, 150, 250), have far more
#   blue than green.
# - red: primary cables and drop-offs, drawn (255, 0, 0); the hidden-cable
#   labels' (220, 45, 45) and the alarm strip's darker reds do not count.
# - the marker's white border: at least (235, 235, 235); the robot's body
#   and the terrain stay darker.
# - green text (ui/style.h kGreenText): (115, 217, 115) inside, anti-aliased
#   toward the background at its edges.
# - the panels' background: (16, 16, 16).
import sys


def main():
    mode = sys.argv[1]
    W, H, x0, x1, y0, y1 = (int(a) for a in sys.argv[2:8])
    px = sys.stdin.buffer.read()
    if len(px) != W * H * 3:
        sys.exit("overlay_pixels.py: %d bytes, want %d" % (len(px), W * H * 3))
    if mode == "count":
        count(px, W, x0, x1, y0, y1)
    elif mode == "cell":
        cell(px, W, x0, x1, y0, y1, *(int(a) for a in sys.argv[8:14]))
    elif mode == "tag":
        tag(px, W, x0, x1, y0, y1)
    elif mode == "green":
        green(px, W, x0, x1, y0, y1)
    elif mode == "heading":
        heading(px, W, x0, x1, y0, y1)
    else:
        sys.exit("overlay_pixels.py: unknown mode " + mode)


def heading(px, W, x0, x1, y0, y1):
    # (255, 210, 0) with room for anti-aliasing and the camera frame's JPEG-free
    # scaling; the wood, the ground and the amber captions (230+, 150-, ...) differ.
    n = 0
    for y in range(y0, y1):
        base = y * W * 3
        for x in range(x0, x1):
            i = base + x * 3
            if px[i] >= 230 and 185 <= px[i + 1] <= 230 and px[i + 2] <= 50:
                n += 1
    print(n)


def count(px, W, x0, x1, y0, y1):
    teal = red = 0
    for y in range(y0, y1):
        base = y * W * 3
        for i in range(base + x0 * 3, base + x1 * 3, 3):
            r, g, b = px[i], px[i + 1], px[i + 2]
            if g >= r + 40 and b >= r + 25 and b <= g + 30:
                teal += 1
            elif r >= 230 and g <= 40 and b <= 40:
                red += 1
    print(teal, red)


def background(px, i):
    return max(abs(px[i] - 16), abs(px[i + 1] - 16), abs(px[i + 2] - 16)) <= 6


def runs(flags):
    """The [start, end) runs of True, top to bottom."""
    out, start = [], None
    for k, f in enumerate(flags + [False]):
        if f and start is None:
            start = k
        elif not f and start is not None:
            out.append((start, k))
            start = None
    return out


def span(flags):
    """The longest run of True."""
    return max(runs(flags), key=lambda r: r[1] - r[0], default=(0, 0))


def cell(px, W, x0, x1, y0, y1, img_w, img_h, rows, cols, row, col):
    # The image: the columns, then the rows, that are mostly not background
    # (captions and radio buttons above it are thin text on background).
    col_fill = []
    for x in range(x0, x1):
        n = sum(0 if background(px, (y * W + x) * 3) else 1 for y in range(y0, y1, 2))
        col_fill.append(n / len(range(y0, y1, 2)) > 0.5)
    left, right = span(col_fill)
    row_fill = []
    for y in range(y0, y1):
        base = y * W * 3
        n = sum(0 if background(px, base + x * 3) else 1 for x in range(x0 + left, x0 + right, 2))
        row_fill.append(n / max(1, len(range(x0 + left, x0 + right, 2))) > 0.9)
    # The image's top is where its first tall run of rows begins; its height
    # follows from its width. Captions drawn on it (a dark box across part of
    # its width) split the run, so the run's end is not its bottom.
    w = right - left
    h = round(w * img_h / img_w)
    tall = [r for r in runs(row_fill) if r[1] - r[0] >= 40]
    top = tall[0][0] if tall else 0
    filled = sum(row_fill[top:top + h]) if tall else 0
    if w < 50 or not tall or top + h > len(row_fill) or filled < 0.8 * h:
        print(0, 0, 0, 0, 0, 0)
        return
    # Cell (row, col) spans pixels [k * size / parts, (k + 1) * size / parts).
    cx = ((col * img_w // cols) + ((col + 1) * img_w // cols)) / 2
    cy = ((row * img_h // rows) + ((row + 1) * img_h // rows)) / 2
    print(round(x0 + left + cx * w / img_w), round(y0 + top + cy * h / img_h),
          x0 + left, y0 + top, w, h)


def tag(px, W, x0, x1, y0, y1):
    # The topmost block of rows that are mostly image (not background).
    fill = []
    for y in range(y0, y1):
        base = y * W * 3
        n = sum(0 if background(px, base + x * 3) else 1 for x in range(x0, x1, 2))
        fill.append(n / len(range(x0, x1, 2)) > 0.8)
    blocks = [r for r in runs(fill) if r[1] - r[0] >= 80]
    if not blocks:
        print(0, 0, 0)
        return
    top, bottom = y0 + blocks[0][0], y0 + blocks[0][1]
    # The tag's white is the frame's brightest grey, but not always 255: in
    # a box's shadow it is darker. Pixels within 25 of the brightest grey
    # (the least of the three channels), and at least 150.
    brightest = 0
    for y in range(top, bottom):
        base = y * W * 3
        for x in range(x0, x1):
            i = base + x * 3
            brightest = max(brightest, min(px[i], px[i + 1], px[i + 2]))
    level = max(150, min(235, brightest - 25))
    sx = sy = n = 0
    for y in range(top, bottom):
        base = y * W * 3
        for x in range(x0, x1):
            i = base + x * 3
            if px[i] >= level and px[i + 1] >= level and px[i + 2] >= level:
                sx, sy, n = sx + x, sy + y, n + 1
    if n < 50:
        print(0, 0, 0)
    else:
        print(round(sx / n), round(sy / n), n)


def green(px, W, x0, x1, y0, y1):
    sx = sy = n = 0
    for y in range(y0, y1):
        base = y * W * 3
        for x in range(x0, x1):
            i = base + x * 3
            r, g, b = px[i], px[i + 1], px[i + 2]
            if g >= 180 and g - r >= 70 and g - b >= 70 and abs(r - b) <= 25:
                sx, sy, n = sx + x, sy + y, n + 1
    if n < 10:
        print(0, 0, 0)
    else:
        print(round(sx / n), round(sy / n), n)


main()
