// Times OpenMesh reading a mesh file into its half-edge PolyMesh, for
// tools/bench-io: `om_read_time FILE RUNS` prints "FACES CPU_S WALL_S",
// the medians over RUNS reads of process CPU time and wall time.
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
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
  if (argc != 3) return 2;
  int runs = std::atoi(argv[2]);
  std::vector<double> cpu, wall;
  size_t faces = 0;
  for (int i = 0; i < runs; ++i) {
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
    cpu.push_back(cpu_seconds() - c);
    wall.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - w).count());
  }
  std::printf("%zu %.6f %.6f\n", faces, median(cpu), median(wall));
  return 0;
}
