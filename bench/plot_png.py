"""A tiny PNG scatter plot (zlib + struct only): run time against error, one colour per implementation."""
import math
import struct
import zlib

# 3x5 glyphs, rows top to bottom, '#' = ink. Only what the plot's labels use.
GLYPHS = {
    "0": "#### ## ## ####", "1": " #  #  #  #  # ", "2": "###  #####  ###", "3": "###  ####  ####",
    "4": "# ## ####  #  #", "5": "####  ###  ####", "6": "####  #### ####", "7": "###  #  #  #  #",
    "8": "#### ##### ####", "9": "#### ####  ####", ".": "            #  ", "-": "      ###      ",
    "/": "  #  # #  #    ", "(": " # #  #  #   # ", ")": " #   #  #  # # ", "=": "   ###   ###   ",
    "+": "    # ### #    ", " ": "               ", ">": "#   #   # # #  ", ",": "         #  #  ",
    "A": " # # ##### ## #", "B": "## # ### # ### ", "C": " ### #  #   ###", "D": "## # ## ## ### ",
    "E": "####  ####  ###", "F": "####  ####  #  ", "G": " ###  # ## # ##", "H": "# ## ##### ## #",
    "I": "### #  #  # ###", "J": "  #  #  ## # # ", "K": "# ## ### # ## #", "L": "#  #  #  #  ###",
    "M": "# ######## ## #", "N": "## # ## ## ## #", "O": " # # ## ## # # ", "P": "## # ### #  #  ",
    "Q": " # # ## #### ##", "R": "## # ### # ## #", "S": " ###   #   ### ", "T": "### #  #  #  # ",
    "U": "# ## ## ## ####", "V": "# ## ## ## # # ", "W": "# ## ######## #", "X": "# ## # # # ## #",
    "Y": "# ## # #  #  # ", "Z": "###  # # #  ###",
}

PALETTE = [(220, 40, 40), (40, 120, 220), (30, 160, 60), (230, 150, 20), (140, 60, 200), (20, 170, 170),
           (120, 120, 120), (200, 60, 150), (110, 70, 20), (0, 0, 0)]


class Canvas:
    def __init__(self, width, height):
        self.width, self.height = width, height
        self.rows = [bytearray(b"\xff" * (3 * width)) for _ in range(height)]

    def dot(self, x, y, colour):
        if 0 <= x < self.width and 0 <= y < self.height:
            self.rows[y][3 * x:3 * x + 3] = bytes(colour)

    def box(self, x0, y0, x1, y1, colour):
        for y in range(y0, y1 + 1):
            for x in range(x0, x1 + 1):
                self.dot(x, y, colour)

    def text(self, x, y, words, colour=(0, 0, 0), scale=2):
        for index, char in enumerate(words.upper()):
            glyph = GLYPHS.get(char, GLYPHS[" "])
            for cell, ink in enumerate(glyph):
                if ink == "#":
                    gx, gy = x + (index * 4 + cell % 3) * scale, y + (cell // 3) * scale
                    self.box(gx, gy, gx + scale - 1, gy + scale - 1, colour)

    def png(self):
        raw = b"".join(b"\x00" + bytes(row) for row in self.rows)
        def chunk(kind, data):
            return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
        header = struct.pack(">IIBBBBB", self.width, self.height, 8, 2, 0, 0, 0)
        return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(raw, 9)) +
                chunk(b"IEND", b""))


def scatter(path, series, against, psnr_cap=100.0):
    """series: {label: [(time_ratio, psnr_db), ...]}. x: log2 of the time ratio, y: PSNR (capped) against
    the image named by `against`."""
    width, height, left, right, top, bottom = 900, 560, 70, 200, 30, 60
    canvas = Canvas(width, height)
    ratios = [r for points in series.values() for r, _ in points if r > 0] or [1.0]
    low = math.floor(math.log2(min(ratios + [0.5])))
    high = math.ceil(math.log2(max(ratios + [2.0])))
    plot_w, plot_h = width - left - right, height - top - bottom

    def to_pixel(ratio, psnr):
        x = left + (math.log2(ratio) - low) / (high - low) * plot_w
        y = top + (1.0 - min(psnr, psnr_cap) / psnr_cap) * plot_h
        return int(round(x)), int(round(y))

    grey, black = (215, 215, 215), (0, 0, 0)
    for step in range(low, high + 1):
        x, _ = to_pixel(2.0 ** step, 0)
        canvas.box(x, top, x, top + plot_h, grey)
        label = f"{2.0 ** step:g}"
        canvas.text(x - len(label) * 4, top + plot_h + 8, label)
    for psnr in range(0, int(psnr_cap) + 1, 10):
        _, y = to_pixel(1.0, psnr)
        canvas.box(left, y, left + plot_w, y, grey)
        canvas.text(left - 30, y - 5, f"{psnr}")
    canvas.box(left, top, left, top + plot_h, black)
    canvas.box(left, top + plot_h, left + plot_w, top + plot_h, black)
    canvas.text(left + plot_w // 2 - 150, height - 22, "TIME / LLVMPIPE-2 (LOG)")
    canvas.text(8, 8, f"PSNR DB VS {against} (TOP = {psnr_cap:g} OR SAME)")
    for index, (label, points) in enumerate(series.items()):
        colour = PALETTE[index % len(PALETTE)]
        for ratio, psnr in points:
            if ratio > 0:
                x, y = to_pixel(ratio, psnr)
                canvas.box(x - 3, y - 3, x + 3, y + 3, colour)
        legend_y = top + 20 * index
        canvas.box(width - right + 15, legend_y, width - right + 25, legend_y + 10, colour)
        canvas.text(width - right + 32, legend_y, label)
    with open(path, "wb") as out:
        out.write(canvas.png())
