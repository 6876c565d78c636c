// Writes OpenMesh's STL and OFF fixtures of fixtures/io/peers/ (see fixtures/io/README.md):
// reads the torus fixture OpenMesh wrote before (openmesh-torus-normals-colors-binary.ply)
// and saves it as binary and ASCII STL and as OFF. Built and run by
// tools/gen-fixtures-peers-stl-off.sh against Debian's libopenmesh-dev.
#include "fixture_io.hh"

template <typename Mesh>
static void read(Mesh& mesh, const std::string& path, IO::Options opt) {
  if (!IO::read_mesh(mesh, path, opt)) {
    std::fprintf(stderr, "OpenMesh could not read %s\n", path.c_str());
    std::exit(1);
  }
}

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: gen_stl_off FIXTURES_IO_DIR OUT_DIR\n");
    return 2;
  }
  const std::string in = argv[1], out = argv[2];
  TriMesh t;
  t.request_vertex_colors();
  t.request_face_normals();
  IO::Options colours = IO::Options::VertexColor;
  read(t, in + "/openmesh-torus-normals-colors-binary.ply", colours);
  t.update_face_normals();
  write(t, out + "/openmesh-torus-binary.stl", IO::Options::Binary);
  write(t, out + "/openmesh-torus-ascii.stl", IO::Options::Default);
  write(t, out + "/openmesh-torus.off", IO::Options::Default);
  write(t, out + "/openmesh-torus-colors.off", colours);
  write(t, out + "/openmesh-torus-binary.off", IO::Options::Binary);
  PolyMesh c;
  read(c, in + "/openmesh-cube-quads.ply", IO::Options::Default);
  write(c, out + "/openmesh-cube-quads.off", IO::Options::Default);
  return 0;
}
