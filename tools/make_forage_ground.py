#!/usr/bin/python3
"""Writes data/forage_ground.png, the floor of plugins/forage (config/forage.properties).

  1024x1024, a pale floor (e8e8e0, zone 0) with the nest, a disc of radius 120 px at the
  centre (f0c870, zone 1): exactly two colours, no anti-aliasing, as gGroundPalette requires.

Run from anywhere: /usr/bin/python3 tools/make_forage_ground.py
"""
import pathlib

from PIL import Image, ImageDraw

DATA = pathlib.Path(__file__).resolve().parent.parent / "data"
SIZE = 1024
FLOOR = (0xE8, 0xE8, 0xE0)
NEST = (0xF0, 0xC8, 0x70)
NEST_RADIUS = 120


def main():
    image = Image.new("RGB", (SIZE, SIZE), FLOOR)
    # the nest: every pixel whose centre lies within the radius of the arena's centre
    centre = SIZE / 2
    pixels = image.load()
    for y in range(SIZE):
        for x in range(SIZE):
            if (x + 0.5 - centre) ** 2 + (y + 0.5 - centre) ** 2 <= NEST_RADIUS ** 2:
                pixels[x, y] = NEST
    image.save(DATA / "forage_ground.png", optimize=True)


if __name__ == "__main__":
    main()
