// Writes a small file through the common writer, for tests/python/test_h5file.py.
#include <cstdio>
#include <exception>

#include "h5file.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: h5-sample OUT.h5\n");
    return 2;
  }
  try {
    granular::H5File f(argv[1]);
    f.provenance("h5-sample", {{"eps", 0.95}, {"seed", std::int64_t{7}}, {"walls", std::string("reflective")},
                               {"snapshots", std::vector<double>{0.3, 1.5}}});
    auto g = f.root().group("profiles");
    g.coordinate("time", {0.0, 0.05, 0.1}, "lambda1/u_rms1", "time");
    g.coordinate("x", {0.25, 0.75}, "lambda1", "distance from the piston");
    g.variable("density", {"time", "x"}, std::vector<double>{1, 2, 3, 4, 5, 6}, "rho1", "density");
    g.variable("count", {"time", "x"}, std::vector<std::int32_t>{1, 2, 3, 4, 5, 6});
    f.commit();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "h5-sample: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
