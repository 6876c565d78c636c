// What the OpenMesh fixture writers share (gen_fixtures.cpp, gen_stl_off.cpp):
// the mesh types and a write that ends the program when OpenMesh refuses.
#pragma once
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <cstdio>
#include <cstdlib>
#include <string>

typedef OpenMesh::TriMesh_ArrayKernelT<> TriMesh;
typedef OpenMesh::PolyMesh_ArrayKernelT<> PolyMesh;
namespace IO = OpenMesh::IO;

static void write(const auto& mesh, const std::string& path, IO::Options opt) {
  if (!IO::write_mesh(mesh, path, opt)) {
    std::fprintf(stderr, "OpenMesh could not write %s\n", path.c_str());
    std::exit(1);
  }
}
