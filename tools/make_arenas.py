#!/usr/bin/python3
"""Writes the arena images in data/: white (255) is free space, black (0) is wall.

  arena_square.png     1024x1024, 8 px border wall (the study's default arena)
  arena_obstacles.png  1024x1024, the same border plus rectangles and discs inside
  arena_small.png      256x256, 8 px border wall (for fast tests)
  arena_square_N.png   NxN for N = 2048, 4096, 10240, the same border, 1-bit gray: the
                       density-scaling benchmarks (400, 1,600 and 10,000 robots at the study's
                       density of 100 robots per 1024x1024 px; swarmsim_bench --scaling)

Run from anywhere: /usr/bin/python3 tools/make_arenas.py
"""
import pathlib

from PIL import Image, ImageDraw

BORDER = 8  # px of wall on every side
SCALED_SIZES = (2048, 4096, 10240)  # the density-scaling arenas' sides, px
DATA = pathlib.Path(__file__).resolve().parent.parent / "data"


def walled_square(size):
    """a white square image with a black border BORDER px thick"""
    image = Image.new("RGB", (size, size), (255, 255, 255))
    draw = ImageDraw.Draw(image)
    # four border bands; rectangle() includes both corner pixels
    draw.rectangle([0, 0, size - 1, BORDER - 1], fill=(0, 0, 0))
    draw.rectangle([0, size - BORDER, size - 1, size - 1], fill=(0, 0, 0))
    draw.rectangle([0, 0, BORDER - 1, size - 1], fill=(0, 0, 0))
    draw.rectangle([size - BORDER, 0, size - 1, size - 1], fill=(0, 0, 0))
    return image


def with_obstacles(image):
    """adds inner obstacles: axis-aligned rectangles and two discs"""
    draw = ImageDraw.Draw(image)
    # rectangles as [left, top, right, bottom], inclusive pixel bounds
    rectangles = [
        [200, 200, 319, 259],
        [600, 150, 639, 449],
        [150, 650, 449, 689],
        [700, 700, 859, 759],
        [420, 880, 479, 1015],
    ]
    for box in rectangles:
        draw.rectangle(box, fill=(0, 0, 0))
    # discs as (centre x, centre y, radius)
    for cx, cy, r in [(480, 480, 60), (820, 300, 40)]:
        draw.ellipse([cx - r, cy - r, cx + r - 1, cy + r - 1], fill=(0, 0, 0))
    return image


def main():
    DATA.mkdir(exist_ok=True)
    walled_square(1024).save(DATA / "arena_square.png")
    with_obstacles(walled_square(1024)).save(DATA / "arena_obstacles.png")
    walled_square(256).save(DATA / "arena_small.png")
    # (1-bit: a 10240x10240 square is 25 KB instead of 330 KB as RGB)
    for size in SCALED_SIZES:
        walled_square(size).convert("1").save(DATA / f"arena_square_{size}.png", optimize=True)


if __name__ == "__main__":
    main()
