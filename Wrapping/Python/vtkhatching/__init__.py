"""vtkHatching: pen-and-ink hatching for VTK (Freudenberg's stroke-based halftoning).

    from vtkhatching import vtkHatchingPolyDataMapper, vtkStrokeMapSource

The classes are those of the C++ module vtkHatching::Hatching.
"""
# The mapper derives from vtkOpenGLPolyDataMapper, and render windows need VTK's
# OpenGL overrides: load VTK's OpenGL module first (the wrapped module's autoinit
# registers the same factory, so this is idempotent).
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401

from .vtkHatching import *  # noqa: F401,F403

__version__ = "@PROJECT_VERSION@"
