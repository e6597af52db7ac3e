# The "Hatched Surface" ParaView plugin: a separate project, built against
# ParaView's own VTK (not the VTK the main project uses). It builds the
# vtkHatching module from ../../Module inside the plugin, so the plugin is one
# shared library plus the module's.
#
#   cmake -S Plugins/ParaView -B build-paraview -DCMAKE_BUILD_TYPE=Release
#   cmake --build build-paraview
#   pvbatch Examples/ParaView/hatched_surface.py --plugin build-paraview/.../HatchedSurface.so
#
# The test label `paraview` of the main project does exactly this (Testing/Cxx/paraview.cmake).
cmake_minimum_required(VERSION 3.12)
project(vtkHatchingParaView VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 11)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

# ParaView's VTK links its Python wrapping in: the Python ParaView was built with
# (on Debian, pass -DPython3_EXECUTABLE=/usr/bin/python3 if another one is on PATH)
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
# components: without them ParaView's package asks for Qt and every optional package
find_package(ParaView REQUIRED COMPONENTS RemotingViews)
find_package(glm REQUIRED)
message(STATUS "vtkHatching plugin: ParaView ${ParaView_VERSION} (${ParaView_DIR})")

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
option(BUILD_SHARED_LIBS "Build shared libraries" ON)

if (CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options(-Wall -Wextra)
endif ()

paraview_plugin_scan(
  PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/HatchedSurface/paraview.plugin"
  ENABLE_BY_DEFAULT ON
  PROVIDES_PLUGINS  plugins)

paraview_plugin_build(
  PLUGINS           ${plugins}
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins"
  AUTOLOAD          ${plugins})
