#!/usr/bin/env bash
# Debian 12 ships ParaView's Python modules in python3-paraview, which conflicts with
# python3-vtk9 (both install vtkmodules/); libvtk9-dev, which the main project builds
# against, needs python3-vtk9. ParaView's CMake package refers to those Python
# modules (and to pvpython) and refuses to load without them. So when
# python3-paraview is not installed, quickstart.sh unpacks it into a folder (no dpkg
# involved) and this script builds a prefix that looks like /usr to ParaView's CMake
# package:
#
#   PREFIX/lib/<arch>/cmake/paraview-X.Y   a copy of ParaView's CMake files
#   PREFIX/lib/<arch>/*                    links to the system's libraries (and the
#                                          package's wrapping hierarchy files)
#   PREFIX/lib/python3/dist-packages       link to the unpacked Python modules
#   PREFIX/bin/*                           links to /usr/bin's and the unpacked pvpython
#   PREFIX/include, PREFIX/share           links to /usr's
#
# A copy, not a link, of the CMake folder: its files map any path that resolves to
# the installed location back to /usr.
#
#   paraview-prefix.sh /usr/lib/x86_64-linux-gnu/cmake/paraview-5.11 UNPACKED PREFIX
set -euo pipefail
config="$1"    # ParaView's CMake folder
unpacked="$2"  # python3-paraview unpacked with dpkg-deb -x
prefix="$3"

cmake_dir="$(dirname "$config")"
lib_dir="$(dirname "$cmake_dir")"
arch="$(basename "$lib_dir")"
usr="$(dirname "$(dirname "$lib_dir")")"

rm -rf "$prefix"
mkdir -p "$prefix/lib/$arch/cmake" "$prefix/lib/python3" "$prefix/bin"
ln -s "$usr/include" "$prefix/include"
ln -s "$usr/share" "$prefix/share"
ln -s "$unpacked/usr/lib/python3/dist-packages" "$prefix/lib/python3/dist-packages"
# thousands of entries: one ln per folder
find "$lib_dir" -mindepth 1 -maxdepth 1 ! -name cmake -exec ln -s -t "$prefix/lib/$arch" {} +
find "$cmake_dir" -mindepth 1 -maxdepth 1 ! -path "$config" -exec ln -s -t "$prefix/lib/$arch/cmake" {} +
cp -r "$config" "$prefix/lib/$arch/cmake/"
# the package's own lib/<arch> entries (the wrapping hierarchy, vtk/hierarchy/ParaView)
# merged with the system's: trees of links
for entry in "$unpacked/usr/lib/$arch"/*; do
  [ -e "$entry" ] || continue
  name="$(basename "$entry")"
  rm -f "$prefix/lib/$arch/$name"
  [ -e "$lib_dir/$name" ] && cp -rs "$lib_dir/$name" "$prefix/lib/$arch/"
  cp -rs "$entry" "$prefix/lib/$arch/"
done
ln -s -t "$prefix/bin" "$unpacked/usr/bin"/*
find "$usr/bin" -mindepth 1 -maxdepth 1 ! -name pvpython ! -name 'pvpython3*' -exec ln -s -t "$prefix/bin" {} +
