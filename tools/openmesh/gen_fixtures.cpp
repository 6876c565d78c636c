// Writes the OpenMesh-made fixtures of fixtures/io/ (see fixtures/io/README.md).
// Built and run by tools/gen-fixtures-openmesh.sh against Debian's libopenmesh-dev.
#include "fixture_io.hh"
#include <cmath>
#include <vector>

// A 12 x 8 torus grid of triangles with per-vertex normals and colours.
static TriMesh torus() {
  TriMesh t;
  t.request_vertex_normals();
  t.request_vertex_colors();
  t.request_face_normals();
  const int n = 12, m = 8;
  std::vector<TriMesh::VertexHandle> v;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      double u = 2 * M_PI * i / n, w = 2 * M_PI * j / m;
      auto h = t.add_vertex(TriMesh::Point((2 + std::cos(w)) * std::cos(u), (2 + std::cos(w)) * std::sin(u), std::sin(w)));
      t.set_color(h, TriMesh::Color(20 * i, 30 * j, 255 - 20 * i));
      v.push_back(h);
    }
  auto id = [&](int i, int j) { return v[(i % n) * m + (j % m)]; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      t.add_face(id(i, j), id(i + 1, j), id(i + 1, j + 1));
      t.add_face(id(i, j), id(i + 1, j + 1), id(i, j + 1));
    }
  t.update_normals();
  return t;
}

// The unit cube as six quads.
static PolyMesh cube() {
  PolyMesh c;
  std::vector<PolyMesh::VertexHandle> v;
  const int p[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  for (auto& q : p) v.push_back(c.add_vertex(PolyMesh::Point(q[0], q[1], q[2])));
  const int f[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  for (auto& q : f) c.add_face(std::vector<PolyMesh::VertexHandle>{v[q[0]], v[q[1]], v[q[2]], v[q[3]]});
  return c;
}

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: gen_fixtures OUT_DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  TriMesh t = torus();
  IO::Options attrs = IO::Options::VertexNormal | IO::Options::VertexColor;
  write(t, dir + "/openmesh-torus-normals-colors-binary.ply", attrs | IO::Options::Binary);
  write(t, dir + "/openmesh-torus-normals-colors-ascii.ply", attrs);
  write(t, dir + "/openmesh-torus-normals.obj", IO::Options::VertexNormal);
  PolyMesh c = cube();
  write(c, dir + "/openmesh-cube-quads.ply", IO::Options::Default);
  write(c, dir + "/openmesh-cube-quads.obj", IO::Options::Default);
  return 0;
}
