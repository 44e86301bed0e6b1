#!/usr/bin/env python3
"""tests/gif_frames.py FILE -- the number of images (frames) in a GIF, read from its blocks
(GIF89a: the header, the logical screen and its colour table, then extensions and images up
to the trailer). Prints the count; exit 1 if the file is not a well-formed GIF."""
import sys


def sub_blocks(data, i):
    """The offset past a chain of data sub-blocks (each a length byte, 0 ends the chain)."""
    while data[i] != 0:
        i += data[i] + 1
    return i + 1


def frames(data):
    if data[:6] not in (b"GIF87a", b"GIF89a"):
        raise ValueError("not a GIF")
    flags = data[10]
    i = 13 + (3 * 2 ** ((flags & 7) + 1) if flags & 0x80 else 0)
    count = 0
    while True:
        block = data[i]
        if block == 0x3B:  # trailer
            return count
        if block == 0x21:  # extension: label, then sub-blocks
            i = sub_blocks(data, i + 2)
        elif block == 0x2C:  # image descriptor, local colour table, LZW code size, data
            flags = data[i + 9]
            i += 10 + (3 * 2 ** ((flags & 7) + 1) if flags & 0x80 else 0)
            i = sub_blocks(data, i + 1)
            count += 1
        else:
            raise ValueError(f"unknown block 0x{block:02x} at byte {i}")


if __name__ == "__main__":
    try:
        with open(sys.argv[1], "rb") as f:
            print(frames(f.read()))
    except (OSError, ValueError, IndexError) as e:
        print(f"gif_frames.py: {sys.argv[1]}: {e}", file=sys.stderr)
        sys.exit(1)
