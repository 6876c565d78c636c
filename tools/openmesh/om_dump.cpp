// Prints what OpenMesh reads from a mesh file, for tools/crosscheck-io:
// "V F" then one "x y z" line per vertex and one "d i0 .. i(d-1)" line per face.
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <cstdio>

typedef OpenMesh::PolyMesh_ArrayKernelT<> PolyMesh;

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  PolyMesh mesh;
  if (!OpenMesh::IO::read_mesh(mesh, argv[1])) {
    std::fprintf(stderr, "OpenMesh cannot read %s\n", argv[1]);
    return 1;
  }
  std::printf("%zu %zu\n", mesh.n_vertices(), mesh.n_faces());
  for (auto v : mesh.vertices()) {
    auto p = mesh.point(v);
    std::printf("%.9g %.9g %.9g\n", p[0], p[1], p[2]);
  }
  for (auto f : mesh.faces()) {
    std::printf("%u", mesh.valence(f));
    for (auto v : mesh.fv_range(f)) std::printf(" %d", v.idx());
    std::printf("\n");
  }
  return 0;
}
