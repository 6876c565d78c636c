#!/usr/bin/env python3
"""Writes the hand-made STL fixtures of fixtures/io/ (stl-*, quirk-stl-*, err-stl-*).

Plain Python: ASCII written as text, binary packed with `struct`, independently of
chimesh's writer. Regenerate with `python3 tools/gen-fixtures-stl.py`; see
fixtures/io/README.md for what each file exercises.
"""

import os
import struct

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "fixtures", "io")

# The unit cube: 8 corners, 12 outward triangles (two per side), with normals.
CUBE_V = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]
CUBE_SIDES = [  # (quad, normal)
    ((0, 3, 2, 1), (0, 0, -1)),
    ((4, 5, 6, 7), (0, 0, 1)),
    ((0, 1, 5, 4), (0, -1, 0)),
    ((1, 2, 6, 5), (1, 0, 0)),
    ((2, 3, 7, 6), (0, 1, 0)),
    ((3, 0, 4, 7), (-1, 0, 0)),
]


def cube_facets():
    """[(normal, (a, b, c))] with positions, two triangles per side."""
    out = []
    for (a, b, c, d), n in CUBE_SIDES:
        out.append((n, (CUBE_V[a], CUBE_V[b], CUBE_V[c])))
        out.append((n, (CUBE_V[a], CUBE_V[c], CUBE_V[d])))
    return out


# A tetrahedron, for a second solid.
TETRA = [
    ((0, 0, -1), ((2, 0, 0), (2, 1, 0), (3, 0, 0))),
    ((0, -1, 0), ((2, 0, 0), (3, 0, 0), (2, 0, 1))),
    ((-1, 0, 0), ((2, 0, 0), (2, 0, 1), (2, 1, 0))),
    ((0.57735026, 0.57735026, 0.57735026), ((3, 0, 0), (2, 1, 0), (2, 0, 1))),
]


def ascii_solid(name, facets, nl="\n", end_name=None):
    lines = [f"solid {name}".rstrip()]
    for n, tri in facets:
        lines.append("  facet normal %s %s %s" % n)
        lines.append("    outer loop")
        for v in tri:
            lines.append("      vertex %s %s %s" % v)
        lines.append("    endloop")
        lines.append("  endfacet")
    lines.append(f"endsolid {name if end_name is None else end_name}".rstrip())
    return nl.join(lines) + nl


def binary(header, facets, attributes=None, count=None):
    h = header.ljust(80, b" ")[:80]
    body = b"".join(
        struct.pack("<12fH", *n, *tri[0], *tri[1], *tri[2], attributes[i] if attributes else 0)
        for i, (n, tri) in enumerate(facets)
    )
    return h + struct.pack("<I", len(facets) if count is None else count) + body


def write(name, data):
    mode = "wb" if isinstance(data, bytes) else "w"
    kw = {} if mode == "wb" else {"newline": ""}
    with open(os.path.join(OUT, name), mode, **kw) as f:
        f.write(data)


def viscam(r, g, b):
    """Bit 15 set (valid), red in bits 10-14, blue in bits 0-4."""
    return 0x8000 | r << 10 | g << 5 | b


def materialise(r, g, b):
    """Bit 15 clear (the facet's own colour), red in bits 0-4, blue in bits 10-14."""
    return b << 10 | g << 5 | r


def main():
    cube = cube_facets()
    write("stl-ascii-cube.stl", ascii_solid("cube", cube))
    write(
        "stl-multi-solid.stl",
        ascii_solid("unit cube", cube) + "\n" + ascii_solid("tetra hedron", TETRA, end_name=""),
    )
    # Mixed-case keywords, tabs, CRLF, exponents and signed zeros, no final line end.
    text = ascii_solid("Mixed", cube, nl="\r\n")
    text = text.replace("facet normal", "FACET\tNormal").replace("outer loop", "Outer  LOOP")
    text = text.replace("      vertex 1 ", "\t\tVERTEX\t1.0e0 ").replace("vertex 0 ", "vertex -0 ")
    write("stl-mixed-case-tabs-crlf.stl", text.replace("endsolid Mixed\r\n", "ENDSOLID"))
    write("stl-binary-header-solid.stl", binary(b"solid cube (a binary header that starts with solid)", cube))
    # Side by side: red, green, blue, white, then four without a colour, then grey.
    colours = [(31, 0, 0), (0, 31, 0), (0, 0, 31), (31, 31, 31)]
    write(
        "stl-binary-colours-viscam.stl",
        binary(b"VisCAM colours", cube, [viscam(*c) for c in colours] + [0] * 4 + [viscam(16, 16, 16)] * 4),
    )
    # The part colour (10, 20, 30, 255) in the header; the last four facets take it (0x8000:
    # bit 15 set, no colour bits).
    header = b"COLOR=" + bytes([10, 20, 30, 255]) + b",MATERIAL=" + bytes([10, 20, 30, 255] * 3)
    write(
        "stl-binary-colours-materialise.stl",
        binary(header, cube, [materialise(*c) for c in colours] + [materialise(16, 16, 16)] * 4 + [0x8000] * 4),
    )
    whole = binary(b"truncated cube", cube)
    write("err-stl-truncated-binary.stl", whole[: 84 + 50 * 6 + 20])
    write("err-stl-wrong-count.stl", binary(b"count 13, 12 facets", cube, count=13))
    write("quirk-stl-trailing-bytes.stl", binary(b"count 11, 12 facets", cube, count=11))
    huge = binary(b"claims 10^9 facets", cube[:18], count=10**9)
    write("err-stl-huge-count.stl", (huge + bytes(1024))[:1024])
    four = ascii_solid("quad", cube[:2])
    four = four.replace("      vertex 1 1 0\n    endloop", "      vertex 1 1 0\n      vertex 1 0 0\n    endloop", 1)
    write("err-stl-four-vertex-facet.stl", four)
    write("err-stl-missing-endloop.stl", ascii_solid("cube", cube[:3]).replace("    endloop\n", "", 2)[:])
    nan = ascii_solid("nan", cube[:4]).replace("vertex 1 1 0", "vertex nan 1 inf", 1)
    write("quirk-stl-nan.stl", nan)
    write("err-stl-empty.stl", b"")


if __name__ == "__main__":
    main()
