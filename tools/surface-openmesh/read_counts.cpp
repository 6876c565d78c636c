// Reads mesh files with OpenMesh 9 (PolyMesh) and prints one JSON line per
// file: what OpenMesh kept. Used by tools/surface-openmesh.sh to cross-check
// `chimesh surface` output. Written for chimesh (issue 6); not peer code.
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <cstdio>

typedef OpenMesh::PolyMesh_ArrayKernelT<> Mesh;

int main(int argc, char** argv) {
  int status = 0;
  for (int i = 1; i < argc; ++i) {
    Mesh mesh;
    OpenMesh::IO::Options opt;
    if (!OpenMesh::IO::read_mesh(mesh, argv[i], opt)) {
      std::printf("{\"file\": \"%s\", \"error\": \"read_mesh failed\"}\n", argv[i]);
      status = 2;
      continue;
    }
    long boundary = 0;
    for (auto e : mesh.edges()) boundary += mesh.is_boundary(e) ? 1 : 0;
    long v = mesh.n_vertices(), e = mesh.n_edges(), f = mesh.n_faces();
    std::printf("{\"file\": \"%s\", \"vertices\": %ld, \"edges\": %ld, \"faces\": %ld, \"euler\": %ld, \"boundary_edges\": %ld}\n",
                argv[i], v, e, f, v - e + f, boundary);
  }
  return status;
}
