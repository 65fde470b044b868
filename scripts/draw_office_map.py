#!/usr/bin/env python3
"""Draws maps/walkmate_office.{pgm,yaml}: an office floor that the scenario generator was not
built on (walkmate's own map, same licence as walkmate).

The floor is 32 m x 20 m (map frame: x east 0..32, y north 0..20, metres), at 0.05 m per cell,
with a 1 m band of unknown space around it. A 2 m corridor runs east-west through the middle
into an entrance lobby at the east end. North of it: four offices (desk, chair, cabinet) and a
meeting room (a table with chairs), each behind a 0.9 m door (the meeting room a 1.6 m double
door). South of it: an open-plan office with three by two desk blocks, reached through a 2.5 m
opening and a door; a kitchen (counter, round table, fridge); a store room split by an inner
wall with its own door. Walls are 0.1-0.2 m thick, furniture is drawn as occupied cells.

Pure standard library and deterministic: running it again writes the same bytes.
    python3 scripts/draw_office_map.py [OUT_DIR]   (default: maps/ next to this script)
Cell values as map_server reads them with the thresholds below: 254 free, 0 occupied, 205 unknown.
"""
import math
import os
import sys

RES = 0.05
MARGIN = 1.0          # unknown band around the building (m)
WIDTH_M, HEIGHT_M = 32.0, 20.0
FREE, OCCUPIED, UNKNOWN = 254, 0, 205

COLS = int(round((WIDTH_M + 2 * MARGIN) / RES))
ROWS = int(round((HEIGHT_M + 2 * MARGIN) / RES))
pixels = bytearray([UNKNOWN]) * (COLS * ROWS)


def cells(x0, y0, x1, y1):
    """Cells whose centres lie in the box [x0, x1] x [y0, y1] (building metres)."""
    c0 = int(math.ceil((x0 + MARGIN) / RES - 0.5))
    c1 = int(math.floor((x1 + MARGIN) / RES - 0.5))
    r0 = int(math.ceil((y0 + MARGIN) / RES - 0.5))
    r1 = int(math.floor((y1 + MARGIN) / RES - 0.5))
    for r in range(max(r0, 0), min(r1, ROWS - 1) + 1):
        for c in range(max(c0, 0), min(c1, COLS - 1) + 1):
            yield c, r


def fill(x0, y0, x1, y1, value):
    for c, r in cells(x0, y0, x1, y1):
        pixels[(ROWS - 1 - r) * COLS + c] = value  # PGM row 0 is the top (max y)


def wall(x0, y0, x1, y1):
    fill(x0, y0, x1, y1, OCCUPIED)


def opening(x0, y0, x1, y1):
    fill(x0, y0, x1, y1, FREE)


def disc(cx, cy, radius):
    for c, r in cells(cx - radius, cy - radius, cx + radius, cy + radius):
        x, y = (c + 0.5) * RES - MARGIN, (r + 0.5) * RES - MARGIN
        if (x - cx) ** 2 + (y - cy) ** 2 <= radius ** 2:
            pixels[(ROWS - 1 - r) * COLS + c] = OCCUPIED


def chair(x, y):
    wall(x, y, x + 0.45, y + 0.45)


# The floor and its outer walls.
fill(0.0, 0.0, WIDTH_M, HEIGHT_M, FREE)
wall(0.0, 0.0, 32.0, 0.2)
wall(0.0, 19.8, 32.0, 20.0)
wall(0.0, 0.0, 0.2, 20.0)
wall(31.8, 0.0, 32.0, 20.0)

# Corridor (y 9.0 .. 11.0) between the north rooms and the south rooms, open to the lobby (x > 28).
wall(0.2, 8.9, 28.0, 9.0)
wall(0.2, 11.0, 28.0, 11.1)

# North rooms: four offices and a meeting room, with their doors onto the corridor.
north_rooms = [(0.2, 5.5), (5.6, 11.0), (11.1, 19.5), (19.6, 23.8), (23.9, 27.9)]
for x0, x1 in north_rooms[1:]:
    wall(x0 - 0.1, 11.1, x0, 19.8)
wall(27.9, 11.1, 28.0, 19.8)
for i, (x0, x1) in enumerate(north_rooms):
    if i == 2:  # meeting room: a double door, a table and six chairs
        opening(x0 + 1.0, 10.95, x0 + 2.6, 11.15)
        wall(13.5, 13.8, 17.0, 15.2)
        for cx in (13.8, 15.0, 16.2):
            chair(cx, 13.1)
            chair(cx, 15.45)
        wall(18.6, 18.0, 19.4, 19.7)  # a sideboard
    else:  # office: a door, a desk on the north wall, its chair, a cabinet
        opening(x0 + 1.0, 10.95, x0 + 1.9, 11.15)
        wall(x0 + 0.5, 18.9, x0 + 2.1, 19.7)
        chair(x0 + 1.1, 18.2)
        wall(x1 - 0.8, 12.0, x1 - 0.3, 13.2)

# South: the open-plan office (x 0.2 .. 15.9) with desk blocks, a 2.5 m opening and a door.
wall(15.9, 0.2, 16.0, 8.9)
opening(6.0, 8.85, 8.5, 9.05)
opening(13.0, 8.85, 13.9, 9.05)
for bx in (2.0, 6.5, 11.0):
    for by in (1.6, 5.0):
        wall(bx, by, bx + 3.2, by + 1.6)
        chair(bx + 0.4, by - 0.55)
        chair(bx + 2.3, by + 1.7)

# Kitchen (x 16.0 .. 23.9): counter on the south wall, a round table, a fridge.
wall(23.9, 0.2, 24.0, 8.9)
opening(17.0, 8.85, 17.9, 9.05)
wall(16.0, 0.2, 23.9, 0.8)
disc(20.0, 4.5, 0.6)
chair(18.9, 4.3)
chair(20.65, 4.3)
wall(23.2, 6.5, 23.9, 7.3)

# Store room (x 24.0 .. 27.9): door from the corridor, an inner wall with a door, shelves.
wall(27.9, 0.2, 28.0, 8.9)
opening(25.0, 8.85, 25.8, 9.05)
wall(24.0, 4.4, 27.9, 4.5)
opening(26.5, 4.35, 27.3, 4.55)
wall(24.0, 0.2, 24.5, 4.4)
wall(27.4, 5.0, 27.9, 8.4)

# Entrance lobby (x 28.0 .. 31.8): a reception desk, a plant, a bench.
wall(29.5, 14.0, 31.0, 14.8)
disc(28.6, 17.5, 0.3)
wall(31.2, 2.0, 31.8, 5.0)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    out_dir = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "maps")
    with open(os.path.join(out_dir, "walkmate_office.pgm"), "wb") as f:
        f.write(b"P5\n# walkmate_office: drawn by scripts/draw_office_map.py\n%d %d\n255\n" % (COLS, ROWS))
        f.write(bytes(pixels))
    with open(os.path.join(out_dir, "walkmate_office.yaml"), "w") as f:
        f.write("image: walkmate_office.pgm\nresolution: 0.05\norigin: [-1.0, -1.0, 0.0]\n"
                "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n")


if __name__ == "__main__":
    main()
