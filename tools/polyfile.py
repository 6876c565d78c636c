"""The Triangle .poly writer and the write-or---check loop shared by the
fixture generators (tools/gen-pslg-quality-fixtures.py,
tools/gen-sizing-fixtures.py). Coordinates are printed with repr, so
they round-trip exactly."""
import os


def poly_text(comment, points, segments, holes=(), regions=(), base=0):
    """A .poly text: comment lines, points [(x, y)], segments [(i, j)]
    0-based in the arguments and numbered from `base` in the file, hole
    points, and regions [(x, y, attribute, max_area)] (the section only
    when there are some)."""
    out = [f"# {line}" for line in comment.splitlines()]
    out.append(f"{len(points)} 2 0 0")
    out += [f"{i + base} {x!r} {y!r}" for i, (x, y) in enumerate(points)]
    out.append(f"{len(segments)} 0")
    out += [f"{k + base} {a + base} {b + base}" for k, (a, b) in enumerate(segments)]
    out.append(f"{len(holes)}")
    out += [f"{k + base} {x!r} {y!r}" for k, (x, y) in enumerate(holes)]
    if regions:
        out.append(f"{len(regions)}")
        out += [f"{k + base} {x!r} {y!r} {a!r} {m!r}" for k, (x, y, a, m) in enumerate(regions)]
    return "\n".join(out) + "\n"


def write_or_check(out_dir, files, check):
    """Writes each (name, text) of `files` into out_dir, or with `check`
    compares instead; returns the exit code (1 when a file differs)."""
    bad = 0
    for name, text in files:
        path = os.path.join(out_dir, name)
        if check:
            old = open(path).read() if os.path.exists(path) else None
            if old != text:
                print(f"{path}: differs from what the generator writes")
                bad = 1
        else:
            with open(path, "w") as f:
                f.write(text)
    return bad
