// Times OpenMesh reading a mesh file into its half-edge PolyMesh, for
// tools/bench-io: `om_read_time FILE RUNS fresh|warm` prints
// "FACES CPU_S WALL_S", the medians over RUNS reads (after one untimed
// read) of process CPU time and wall time. The allocator is set up as
// bench-io's `Memory` does for chimesh: `fresh` gives every allocation of
// 1 MiB or more its own mmap and hands free memory back before each read;
// `warm` serves everything from a heap that is never given back.
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <cstring>
#include <malloc.h>
#include <vector>

typedef OpenMesh::PolyMesh_ArrayKernelT<> PolyMesh;

static double cpu_seconds() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + t.tv_nsec * 1e-9;
}

static double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

int main(int argc, char** argv) {
  if (argc != 4) return 2;
  int runs = std::atoi(argv[2]);
  bool fresh = std::strcmp(argv[3], "fresh") == 0;
  if (fresh) {
    mallopt(M_MMAP_THRESHOLD, 1 << 20);
  } else {
    mallopt(M_MMAP_MAX, 0);
    mallopt(M_TRIM_THRESHOLD, 0x7fffffff);
  }
  std::vector<double> cpu, wall;
  size_t faces = 0;
  for (int i = 0; i <= runs; ++i) {
    if (fresh) malloc_trim(0);
    double c = cpu_seconds();
    auto w = std::chrono::steady_clock::now();
    {
      PolyMesh mesh;
      if (!OpenMesh::IO::read_mesh(mesh, argv[1])) {
        std::fprintf(stderr, "OpenMesh cannot read %s\n", argv[1]);
        return 1;
      }
      faces = mesh.n_faces();
    }  // the mesh is freed inside the timing, as chimesh's is
    if (i == 0) continue;  // untimed, as bench-io's first call
    cpu.push_back(cpu_seconds() - c);
    wall.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - w).count());
  }
  std::printf("%zu %.6f %.6f\n", faces, median(cpu), median(wall));
  return 0;
}
