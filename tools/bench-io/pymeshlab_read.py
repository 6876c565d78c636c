"""Times pymeshlab reading a mesh file, for tools/bench-io:
`python pymeshlab_read.py FILE RUNS fresh|warm` prints "FACES CPU_S WALL_S",
the medians over RUNS reads (after one untimed read) of process CPU time and
wall time, with glibc's allocator set up as bench-io's `Memory` says."""
import ctypes
import statistics
import sys
import time

import pymeshlab


M_TRIM_THRESHOLD, M_MMAP_THRESHOLD, M_MMAP_MAX = -1, -3, -4


def main():
    path, runs, mode = sys.argv[1], int(sys.argv[2]), sys.argv[3]
    libc = ctypes.CDLL("libc.so.6")
    fresh = mode == "fresh"
    if fresh:
        libc.mallopt(M_MMAP_THRESHOLD, 1 << 20)
    else:
        libc.mallopt(M_MMAP_MAX, 0)
        libc.mallopt(M_TRIM_THRESHOLD, 0x7FFFFFFF)
    cpu, wall, faces = [], [], 0
    for i in range(runs + 1):
        if fresh:
            libc.malloc_trim(0)
        c, w = time.process_time(), time.perf_counter()
        ms = pymeshlab.MeshSet()
        ms.load_new_mesh(path)
        faces = ms.current_mesh().face_number()
        del ms  # freed inside the timing, as chimesh's mesh is
        if i == 0:
            continue  # untimed, as bench-io's first call
        cpu.append(time.process_time() - c)
        wall.append(time.perf_counter() - w)
    print(faces, statistics.median_low(cpu), statistics.median_low(wall))


if __name__ == "__main__":
    main()
