// OpenMesh's add_face loop over the same n×n torus grid as bench-core:
// the peer for chimesh's bulk and incremental build.
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

typedef OpenMesh::TriMesh_ArrayKernelT<> Mesh;

int main(int argc, char** argv) {
    const unsigned n = argc > 1 ? std::atoi(argv[1]) : 1000;
    const int runs = argc > 2 ? std::atoi(argv[2]) : 5;
    std::vector<double> times, cpu;
    auto cpu_now = [] { timespec ts; clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts); return ts.tv_sec + ts.tv_nsec * 1e-9; };
    for (int r = 0; r < runs; ++r) {
        auto t0 = std::chrono::steady_clock::now();
        double c0 = cpu_now();
        Mesh mesh;
        std::vector<Mesh::VertexHandle> vh(n * n);
        for (unsigned j = 0; j < n; ++j)
            for (unsigned i = 0; i < n; ++i) {
                double u = 2 * M_PI * i / n, v = 2 * M_PI * j / n, rr = 2 + 0.7 * std::cos(v);
                vh[j * n + i] = mesh.add_vertex(Mesh::Point(rr * std::cos(u), rr * std::sin(u), 0.7 * std::sin(v)));
            }
        auto id = [n](unsigned i, unsigned j) { return (j % n) * n + (i % n); };
        for (unsigned j = 0; j < n; ++j)
            for (unsigned i = 0; i < n; ++i) {
                unsigned a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
                mesh.add_face(vh[a], vh[b], vh[c]);
                mesh.add_face(vh[a], vh[c], vh[d]);
            }
        times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        cpu.push_back(cpu_now() - c0);
        if (mesh.n_faces() != 2 * n * n) { std::fprintf(stderr, "openmesh dropped faces\n"); return 1; }
    }
    std::sort(times.begin(), times.end());
    std::sort(cpu.begin(), cpu.end());
    double s = times[times.size() / 2], c = cpu[cpu.size() / 2], f = 2.0 * n * n;
    std::printf("{\"tool\":\"openmesh\",\"op\":\"add_face_loop\",\"faces\":%.0f,\"seconds\":%g,\"cpu_seconds\":%g,\"faces_per_s\":%g,\"faces_per_cpu_s\":%g}\n", f, s, c, f / s, f / c);
    return 0;
}
