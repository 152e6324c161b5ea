# Sourced by the continuum benchmarks: builds granular-continuum if needed, then sets root (the
# project, also the working directory), bin, work (a scratch directory removed on exit) and
# attr FILE NAME (a root attribute of an output).
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
cd "$root"
[ -f build/CMakeCache.txt ] || cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build --target granular-continuum -j2 > /dev/null
bin=build/bin/granular-continuum
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
attr() { /usr/bin/python3 -c "import h5py,sys; print(h5py.File(sys.argv[1]).attrs[sys.argv[2]])" "$1" "$2"; }
