"""Times pymeshlab reading a mesh file, for tools/bench-io:
`python pymeshlab_read.py FILE RUNS` prints "FACES CPU_S WALL_S", the medians
over RUNS reads of process CPU time and wall time."""
import statistics
import sys
import time

import pymeshlab


def main():
    path, runs = sys.argv[1], int(sys.argv[2])
    cpu, wall, faces = [], [], 0
    for _ in range(runs):
        c, w = time.process_time(), time.perf_counter()
        ms = pymeshlab.MeshSet()
        ms.load_new_mesh(path)
        faces = ms.current_mesh().face_number()
        del ms  # freed inside the timing, as chimesh's mesh is
        cpu.append(time.process_time() - c)
        wall.append(time.perf_counter() - w)
    print(faces, statistics.median_low(cpu), statistics.median_low(wall))


if __name__ == "__main__":
    main()
