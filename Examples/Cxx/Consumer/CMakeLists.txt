# A separate project that uses an installed vtkHatching, as an application would:
#
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<vtkHatching install prefix>
#   cmake --build build && ./build/HatchedSphere sphere.png
cmake_minimum_required(VERSION 3.12)
project(HatchedSphere LANGUAGES C CXX)

find_package(vtkHatching REQUIRED)
find_package(VTK REQUIRED COMPONENTS FiltersSources IOImage)

add_executable(HatchedSphere HatchedSphere.cxx)
target_link_libraries(HatchedSphere PRIVATE vtkHatching::Hatching VTK::FiltersSources VTK::IOImage)
vtk_module_autoinit(TARGETS HatchedSphere MODULES vtkHatching::Hatching VTK::RenderingOpenGL2)
